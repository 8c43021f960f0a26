<?xml version="1.0"?>
<package format="2">
  <name>mbot_forklift</name>
  <version>0.1.0</version>
  <description>The MBot forklift's core (no ROS): the DC lift controller (homing on the bottom stop, trapezoidal PID position control with gravity feedforward, soft limits, stall / timeout / wrong-polarity faults), the tag approach controller (polar pose control to a standoff pose that never passes the standoff line, tag carried by odometry between sightings) and the pick / place / set-height state machine. The node forklift_node: the `forklift` action server (PICK, PLACE, SET_HEIGHT, APPROACH), the lift loop on forklift/lift_encoder -> forklift/lift_pwm, forklift_state and markers.</description>
  <maintainer email="mbot@example.org">MBot workspace team</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>
  <depend>actionlib</depend>
  <depend>diagnostic_updater</depend>
  <depend>geometry_msgs</depend>
  <depend>mbot_common</depend>
  <depend>mbot_msgs</depend>
  <depend>nav_msgs</depend>
  <depend>roscpp</depend>
  <depend>std_msgs</depend>
  <depend>std_srvs</depend>
  <depend>tf2</depend>
  <depend>tf2_geometry_msgs</depend>
  <depend>tf2_ros</depend>
  <depend>visualization_msgs</depend>
  <test_depend>rosunit</test_depend>
  <test_depend>rostest</test_depend>
  <test_depend>roslaunch</test_depend>
  <test_depend>rospy</test_depend>
  <test_depend>actionlib_msgs</test_depend>
</package>

<?xml version="1.0"?>
<package format="2">
  <name>mbot_sim</name>
  <version>0.1.0</version>
  <description>A 2D simulator of the MBot Classic: world grid, virtual firmware (wheel controller on true motor models), differential drive with slip, encoders, IMU, a rotating lidar with per-beam timing, a camera (walls, floor, tag36h11 AprilTags, coloured cones; needs Debian's libapriltag-dev, which has no rosdep key), ground truth and /clock faster than real time.</description>
  <maintainer email="mbot@example.org">MBot workspace team</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>
  <depend>diagnostic_updater</depend>
  <depend>geometry_msgs</depend>
  <depend>mbot_common</depend>
  <depend>mbot_firmware_bridge</depend>
  <depend>mbot_msgs</depend>
  <depend>nav_msgs</depend>
  <depend>rosgraph_msgs</depend>
  <depend>roscpp</depend>
  <depend>roslib</depend>
  <depend>sensor_msgs</depend>
  <depend>std_msgs</depend>
  <depend>visualization_msgs</depend>
  <depend>yaml-cpp</depend>
  <test_depend>rostest</test_depend>
  <test_depend>rospy</test_depend>
  <test_depend>roslaunch</test_depend>
</package>

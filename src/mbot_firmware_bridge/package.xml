<?xml version="1.0"?>
<package format="2">
  <name>mbot_firmware_bridge</name>
  <version>0.1.0</version>
  <description>The MBot Classic's low layer: serial link to the Pico firmware, wheel-speed control, wheel calibration, odometry and gyrodometry.</description>
  <maintainer email="mbot@example.org">MBot workspace team</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>
  <depend>diagnostic_updater</depend>
  <depend>geometry_msgs</depend>
  <depend>mbot_common</depend>
  <depend>mbot_msgs</depend>
  <depend>nav_msgs</depend>
  <depend>roscpp</depend>
  <depend>sensor_msgs</depend>
  <depend>std_msgs</depend>
  <depend>std_srvs</depend>
  <depend>tf2</depend>
  <depend>tf2_ros</depend>
  <test_depend>rosbag</test_depend>
  <test_depend>roslaunch</test_depend>
  <test_depend>rosgraph_msgs</test_depend>
  <test_depend>python3-yaml</test_depend>
  <test_depend>rospy</test_depend>
  <test_depend>rostest</test_depend>
  <test_depend>tf2_msgs</test_depend>
</package>

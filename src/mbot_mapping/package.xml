<?xml version="1.0"?>
<package format="2">
  <name>mbot_mapping</name>
  <version>0.1.0</version>
  <description>Occupancy-grid mapping for the MBot: int8 log-odds grid, Bresenham and step-along-ray traversal, scan insertion with per-beam motion de-skew, map comparison, map_server PGM+YAML and BotLab .map files, map_server / map_saver / mapping nodes, offline bag tools and MRPT cross-checks.</description>
  <maintainer email="mbot@example.org">MBot workspace team</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>
  <depend>diagnostic_updater</depend>
  <depend>geometry_msgs</depend>
  <depend>mbot_common</depend>
  <depend>nav_msgs</depend>
  <depend>rosbag</depend>
  <depend>roscpp</depend>
  <depend>sensor_msgs</depend>
  <depend>std_srvs</depend>
  <depend>tf2</depend>
  <depend>tf2_msgs</depend>
  <depend>tf2_ros</depend>
  <depend>yaml-cpp</depend>
  <depend>mrpt2</depend>
  <exec_depend>rospy</exec_depend>
  <test_depend>rostest</test_depend>
  <test_depend>roslaunch</test_depend>
  <test_depend>mbot_sim</test_depend>
  <test_depend>mbot_firmware_bridge</test_depend>
</package>

<?xml version="1.0"?>
<package format="2">
  <name>mbot_localization</name>
  <version>0.1.0</version>
  <description>Monte Carlo localization for the MBot: odometry action model, beam and likelihood-field sensor models, low-variance resampling, global localization over known free space, augmented-MCL recovery, SLAM against the map being built, mcl_node, offline tools and accuracy evaluation.</description>
  <maintainer email="mbot@example.org">MBot workspace team</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>
  <depend>diagnostic_msgs</depend>
  <depend>eigen</depend>
  <depend>diagnostic_updater</depend>
  <depend>geometry_msgs</depend>
  <depend>libopencv-dev</depend>
  <depend>mbot_common</depend>
  <depend>mbot_mapping</depend>
  <depend>mbot_msgs</depend>
  <depend>mrpt2</depend>
  <depend>nav_msgs</depend>
  <depend>roscpp</depend>
  <depend>sensor_msgs</depend>
  <depend>std_srvs</depend>
  <depend>tf2_ros</depend>
  <depend>visualization_msgs</depend>
  <test_depend>rostest</test_depend>
  <test_depend>rospy</test_depend>
  <test_depend>roslaunch</test_depend>
  <test_depend>rosbag</test_depend>
  <test_depend>rosgraph_msgs</test_depend>
  <test_depend>tf2_msgs</test_depend>
</package>

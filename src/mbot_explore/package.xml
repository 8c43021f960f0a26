<?xml version="1.0"?>
<package format="2">
  <name>mbot_explore</name>
  <version>0.1.0</version>
  <description>Autonomous frontier exploration: incremental frontier detection, safe goal cells in lidar view, target choice by planned path cost and information gain with commitment and a blacklist, the exploration state machine (IDLE, IN_PROGRESS, RETURNING_HOME, COMPLETE, FAILED) and explore_node; a coverage metric.</description>
  <maintainer email="mbot@example.org">MBot workspace team</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>
  <depend>diagnostic_updater</depend>
  <depend>geometry_msgs</depend>
  <depend>mbot_common</depend>
  <depend>mbot_mapping</depend>
  <depend>mbot_msgs</depend>
  <depend>mbot_planner</depend>
  <depend>nav_msgs</depend>
  <depend>roscpp</depend>
  <depend>std_srvs</depend>
  <depend>tf2_ros</depend>
  <depend>visualization_msgs</depend>
  <test_depend>mbot_sim</test_depend>
  <test_depend>rosbag</test_depend>
  <test_depend>rostest</test_depend>
  <test_depend>roslaunch</test_depend>
  <test_depend>rospy</test_depend>
  <test_depend>python3-numpy</test_depend>
  <test_depend>std_msgs</test_depend>
</package>

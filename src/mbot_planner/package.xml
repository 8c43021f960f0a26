<?xml version="1.0"?>
<package format="2">
  <name>mbot_planner</name>
  <version>0.1.0</version>
  <description>Obstacle-distance grid (exact Euclidean distance transform), A* with a clearance cost and typed failures, path simplification, the planner node (plan_path / make_plan services, move_base_simple/goal, replanning, typed plan_status) and the Pure Pursuit path follower (cmd_vel).</description>
  <maintainer email="mbot@example.org">MBot workspace team</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>
  <depend>diagnostic_updater</depend>
  <depend>geometry_msgs</depend>
  <depend>mbot_common</depend>
  <depend>mbot_mapping</depend>
  <depend>mbot_msgs</depend>
  <depend>nav_msgs</depend>
  <depend>roscpp</depend>
  <depend>std_srvs</depend>
  <depend>tf2_ros</depend>
  <depend>visualization_msgs</depend>
  <depend>mrpt2</depend>
  <exec_depend>rospy</exec_depend>
  <exec_depend>std_msgs</exec_depend>
  <test_depend>mbot_sim</test_depend>
  <test_depend>rosbag</test_depend>
  <test_depend>rostest</test_depend>
  <test_depend>roslaunch</test_depend>
  <test_depend>python3-numpy</test_depend>
  <test_depend>python3-yaml</test_depend>
</package>

<?xml version="1.0"?>
<package format="2">
  <name>mbot_common</name>
  <version>0.1.0</version>
  <description>The base layer of the MBot workspace: 2D poses and angles, pose history, grid geometry, laser scans, the parameter tables with their YAML reader and checks, the offline tools' argument parser (core, no ROS); OccupancyGrid / pose / scan conversions, the tf helper, ROS parameters and the bag reader (ROS glue); and a Python module for yaw, quaternions and waypoints.</description>
  <maintainer email="mbot@example.org">MBot workspace team</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>
  <depend>diagnostic_updater</depend>
  <depend>geometry_msgs</depend>
  <depend>nav_msgs</depend>
  <depend>rosbag</depend>
  <depend>roscpp</depend>
  <depend>sensor_msgs</depend>
  <depend>tf2</depend>
  <depend>tf2_msgs</depend>
  <depend>tf2_ros</depend>
  <depend>yaml-cpp</depend>
  <exec_depend>python3-numpy</exec_depend>
  <exec_depend>rospy</exec_depend>
  <test_depend>python3-pytest</test_depend>
</package>

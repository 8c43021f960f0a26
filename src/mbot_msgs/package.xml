<?xml version="1.0"?>
<package format="2">
  <name>mbot_msgs</name>
  <version>0.1.0</version>
  <description>Message, service and action types of the MBot workspace that no standard ROS package provides.</description>
  <maintainer email="mbot@example.org">MBot workspace team</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>
  <build_depend>message_generation</build_depend>
  <depend>actionlib_msgs</depend>
  <depend>geometry_msgs</depend>
  <depend>nav_msgs</depend>
  <depend>std_msgs</depend>
  <exec_depend>message_runtime</exec_depend>
</package>

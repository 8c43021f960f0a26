<?xml version="1.0"?>
<package format="2">
  <name>mbot_bringup</name>
  <version>0.1.0</version>
  <description>Launch files, robot description (URDF), rviz configurations and mission scripts of the MBot workspace.</description>
  <maintainer email="mbot@example.org">MBot workspace team</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>
  <build_depend>roslaunch</build_depend>
  <exec_depend>actionlib_msgs</exec_depend>
  <depend>geometry_msgs</depend>
  <!-- rosdep keys of ros/rosdistro's base.yaml (Debian: liblcm-dev / liblcm1); lcm-gen, which the
       build runs, is Debian's liblcm-bin (no rosdep key; tools/debian-packages.txt installs it). -->
  <build_depend>liblcm-dev</build_depend>
  <exec_depend>liblcm</exec_depend>
  <depend>mbot_common</depend>
  <depend>mbot_firmware_bridge</depend>
  <depend>mbot_msgs</depend>
  <exec_depend>mbot_sim</exec_depend>
  <exec_depend>mbot_localization</exec_depend>
  <exec_depend>mbot_mapping</exec_depend>
  <exec_depend>mbot_planner</exec_depend>
  <exec_depend>mbot_rviz</exec_depend>
  <exec_depend>mbot_explore</exec_depend>
  <exec_depend>mbot_forklift</exec_depend>
  <exec_depend>mbot_vision</exec_depend>
  <exec_depend>python3-matplotlib</exec_depend>
  <exec_depend>python3-numpy</exec_depend>
  <exec_depend>python3-yaml</exec_depend>
  <depend>nav_msgs</depend>
  <exec_depend>robot_state_publisher</exec_depend>
  <depend>rosbag</depend>
  <exec_depend>rospy</exec_depend>
  <exec_depend>rviz</exec_depend>
  <depend>sensor_msgs</depend>
  <exec_depend>std_msgs</exec_depend>
  <exec_depend>std_srvs</exec_depend>
  <depend>tf2_msgs</depend>
  <exec_depend>tf2_ros</exec_depend>
  <test_depend>rosunit</test_depend>
  <test_depend>rostest</test_depend>
  <test_depend>python3-pytest</test_depend>
  <test_depend>python3-yaml</test_depend>
</package>

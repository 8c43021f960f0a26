<?xml version="1.0"?>
<package format="2">
  <name>mbot_rviz</name>
  <version>0.1.0</version>
  <description>The MBot rviz panel (mbot_rviz/MBotPanel): localization, exploration, battery, serial link and forklift status at a glance, the last error, and buttons that call the nodes' services and the forklift action (start / stop exploration, save map, global localization, SLAM / localization-only switch, cancel goal, stop robot, pick / place / set height). No logic of its own: every button is a documented service or action call that also works from the command line, made off rviz's GUI thread.</description>
  <maintainer email="mbot@example.org">MBot workspace team</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>
  <depend>actionlib</depend>
  <depend>actionlib_msgs</depend>
  <depend>diagnostic_msgs</depend>
  <depend>geometry_msgs</depend>
  <depend>mbot_msgs</depend>
  <depend>pluginlib</depend>
  <depend>roscpp</depend>
  <depend>rviz</depend>
  <depend>sensor_msgs</depend>
  <depend>std_msgs</depend>
  <depend>std_srvs</depend>
  <build_depend>qtbase5-dev</build_depend>
  <exec_depend>libqt5-widgets</exec_depend>
  <test_depend>rosgraph</test_depend>
  <test_depend>rospy</test_depend>
  <test_depend>python3-yaml</test_depend>
  <test_depend>rostest</test_depend>
  <test_depend>tesseract-ocr</test_depend>

  <export>
    <rviz plugin="${prefix}/plugin_description.xml"/>
  </export>
</package>

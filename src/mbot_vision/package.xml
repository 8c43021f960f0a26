<?xml version="1.0"?>
<package format="2">
  <name>mbot_vision</name>
  <version>0.1.0</version>
  <description>Camera perception of the MBot (rospy): a V4L2 / OpenCV camera driver with a calibration file, AprilTag detection with pose and covariance, coloured-cone detection with map positions and a cone registry, and offline command-line detectors.</description>
  <maintainer email="mbot@example.org">MBot workspace team</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>
  <build_depend>python3-setuptools</build_depend>
  <exec_depend>cv_bridge</exec_depend>
  <exec_depend>diagnostic_msgs</exec_depend>
  <exec_depend>diagnostic_updater</exec_depend>
  <exec_depend>geometry_msgs</exec_depend>
  <exec_depend>mbot_common</exec_depend>
  <exec_depend>mbot_msgs</exec_depend>
  <exec_depend>python3-apriltag</exec_depend>
  <exec_depend>python3-numpy</exec_depend>
  <exec_depend>python3-opencv</exec_depend>
  <exec_depend>python3-yaml</exec_depend>
  <exec_depend>rospy</exec_depend>
  <exec_depend>sensor_msgs</exec_depend>
  <exec_depend>std_srvs</exec_depend>
  <exec_depend>tf2_ros</exec_depend>
  <exec_depend>visualization_msgs</exec_depend>
  <test_depend>nav_msgs</test_depend>
  <test_depend>python3-onnx</test_depend>
  <test_depend>python3-pytest</test_depend>
  <test_depend>rosgraph_msgs</test_depend>
  <test_depend>rosbag</test_depend>
  <test_depend>rosnode</test_depend>
  <test_depend>rostest</test_depend>
</package>

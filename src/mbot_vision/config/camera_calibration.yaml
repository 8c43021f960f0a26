# Default calibration of the MBot's forward camera (ROS camera_calibration format, as
# camera_calibration_parsers / camera_info_manager read it), used by launch/camera.launch.
#
# Where the numbers come from: they are the simulated camera's, mbot_sim/config/camera_info.yaml
# (640 x 480, fx = fy = 500 px, principal point at the image centre, no distortion), so that the
# real robot and the simulator start from the same intrinsics. They are NOT a calibration of a
# real MBot camera: pose estimates from a real camera with these numbers are only roughly right
# (the focal length of the MBot's camera module is not known here, and its lens distortion is
# ignored). Calibrate each robot's camera (camera_calibration's cameracalibrator.py with a
# checkerboard, at the size the node requests) and pass the file as calibration:=...
# test/test_camera_driver.py checks that this file equals mbot_sim's.
image_width: 640
image_height: 480
camera_name: mbot_camera
camera_matrix:
  rows: 3
  cols: 3
  data: [500.0, 0.0, 319.5, 0.0, 500.0, 239.5, 0.0, 0.0, 1.0]
distortion_model: plumb_bob
distortion_coefficients:
  rows: 1
  cols: 5
  data: [0.0, 0.0, 0.0, 0.0, 0.0]
rectification_matrix:
  rows: 3
  cols: 3
  data: [1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0]
projection_matrix:
  rows: 3
  cols: 4
  data: [500.0, 0.0, 319.5, 0.0, 0.0, 500.0, 239.5, 0.0, 0.0, 0.0, 1.0, 0.0]

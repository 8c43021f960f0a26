# The simulated camera's calibration (ROS camera_calibration format, as camera_info_manager
# reads it): 640 x 480, fx = fy = 500 px, the principal point at the image centre, no
# distortion. mbot_sim_node publishes it on camera/camera_info (~camera_info_file).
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

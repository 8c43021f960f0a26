"""mbot_vision: camera perception of the MBot, without ROS in the logic.

AprilTags (detection, pose with covariance), coloured cones (segmentation, geometry, map
positions, the registry) and the optional learned cone detector. The node scripts in
scripts/ are thin rospy wrappers around these modules.
"""

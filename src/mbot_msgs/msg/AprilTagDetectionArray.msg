# All AprilTags detected in one camera image (topic `tag_detections`).
Header header               # stamp and frame of the image
AprilTagDetection[] detections

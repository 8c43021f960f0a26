"""The ROS side of camera_node: frames of a V4L2 camera (or a replayed file) on
`camera/image_raw` with `camera/camera_info` from a calibration file.

The logic (calibration file, capture loop, reopening, size checks) is
mbot_vision.camera_driver; this module reads the parameters, publishes, and runs the loop in
the main thread until shutdown. Each image is stamped when it was grabbed, and its camera_info
carries the same header. Invalid parameters or an unusable calibration file are a logfatal
naming the parameter or the key, then exit; a missing or failing device is not (the loop logs
and reopens it).
"""
import rospy
from sensor_msgs.msg import CameraInfo, Image

from mbot_common.params import read_private_params
from mbot_vision.camera_driver import (CalibrationError, CaptureLoop, CaptureOptions, image_fields,
                                       load_calibration)
from mbot_vision.health import FrameHealth, start_diagnostics
from mbot_vision.params import CAMERA_NODE_PARAMS


def validate(p):
    """Messages naming each invalid parameter (empty: all valid)."""
    problems = CaptureOptions.from_params(p).problems()
    if not p["frame_id"]:
        problems.append("frame_id must not be empty")
    return ["~" + m for m in problems]


class CameraNode:
    def __init__(self, p, calibration, node_name):
        self.p = p
        self.name = node_name
        self.image_pub = rospy.Publisher("camera/image_raw", Image, queue_size=2)
        self.info_pub = rospy.Publisher("camera/camera_info", CameraInfo, queue_size=2)
        self.seq = 0
        prefix = node_name + ": "
        # A source that stops delivering (or cannot be opened) shows as "no frames for N s".
        fps = p["fps"] if p["fps"] > 0 else 30.0
        self.health = FrameHealth("frames", stale_after=max(2.0, 3.0 / fps))
        self.diagnostics = start_diagnostics("camera", self.health)
        self.loop = CaptureLoop(CaptureOptions.from_params(p), calibration, self.publish, rospy.Time.now,
                                info=lambda s: rospy.loginfo(prefix + s), warn=lambda s: rospy.logwarn(prefix + s),
                                error=lambda s: rospy.logerr(prefix + s))

    def publish(self, frame, stamp, calibration):
        try:
            encoding, h, w, step, data = image_fields(frame)
        except ValueError as e:
            self.loop.error("encoding", "%s: frame dropped" % e)
            self.health.skipped("unsupported frame")
            return
        img = Image()
        img.header.seq = self.seq
        img.header.stamp = stamp
        img.header.frame_id = self.p["frame_id"]
        img.height, img.width, img.encoding, img.step, img.data = h, w, encoding, step, data
        info = calibration.fill(CameraInfo())
        info.header = img.header
        self.seq += 1
        self.image_pub.publish(img)
        self.info_pub.publish(info)
        self.health.frame()


def main(node_name="camera"):
    import cv2

    rospy.init_node(node_name)
    node_name = rospy.get_name().lstrip("/")  # the launch file's name: several cameras can run
    p = read_private_params(CAMERA_NODE_PARAMS, node_name)
    if p is None:
        return 2
    problems = validate(p)
    if problems:
        rospy.logfatal("%s: %s", node_name, "; ".join(problems))
        return 2
    calibration = None
    if p["calibration_file"]:
        try:
            calibration = load_calibration(p["calibration_file"])
        except CalibrationError as e:
            rospy.logfatal("%s: ~calibration_file: %s", node_name, e)
            return 2
    # The loop's own throttled lines say what failed; OpenCV's backends would add several
    # lines per reopen attempt (GStreamer, CAP_IMAGES) otherwise.
    cv2.setLogLevel(1)  # fatal only
    node = CameraNode(p, calibration, node_name)
    if calibration is None:
        rospy.logwarn("%s: no ~calibration_file: camera_info has a zero K, and pose estimation "
                      "(tag_detector_node, cone_detector_node) will refuse it", node_name)
    else:
        rospy.loginfo("%s: calibration %s (%s, %dx%d, fx %.1f fy %.1f cx %.1f cy %.1f, %s)", node_name,
                      p["calibration_file"], calibration.camera_name or "unnamed", calibration.width,
                      calibration.height, calibration.K[0], calibration.K[4], calibration.K[2], calibration.K[5],
                      calibration.distortion_model)
    rospy.loginfo("%s: %s -> %s, %s (frame %s)", node_name, p["device"], node.image_pub.resolved_name,
                  node.info_pub.resolved_name, p["frame_id"])
    node.loop.run(rospy.is_shutdown)
    return 0

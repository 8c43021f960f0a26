"""The ROS side of tag_detector_node: AprilTags on `camera/image_raw` with `camera/camera_info`.

The image callback only hands the message to a LatestFrameWorker (never blocks); the worker
thread converts the newest image to grey, runs the TagPipeline (mbot_vision.tag_pipeline) and
publishes

- `tag_detections` (mbot_msgs/AprilTagDetectionArray, header = the image's header): id, family,
  size, corners (library order), decision margin, pose with covariance in the camera frame;
- tf camera frame -> `tag_<id>` per tag when ~publish_tf (the tag with the largest margin when
  an id is seen twice);
- `tag_detections_image` (sensor_msgs/Image bgr8: outlines, ids, axes) only while someone
  subscribes;
- `tag_markers` (visualization_msgs/MarkerArray: each tag's axes and id, mbot_vision.tag_markers)
  only while someone subscribes;
- `/diagnostics` (`<node>: tag detection`, mbot_vision.health): images handled and skipped by
  reason, their rate, detections, the newest image's age.

Bad input is a throttled warning naming the problem, and the image is skipped (no message):
corrupt or truncated image data, an unsupported encoding, no camera_info yet, a camera_info
with a zero or non-finite K, or one whose size differs from the image's. Without valid
intrinsics there is no pose, and a detection with a made-up pose would look like a tag at
the camera: the node publishes nothing until the camera_info is usable.
"""
import threading
import time

import numpy as np
import rospy
import tf2_ros
from geometry_msgs.msg import TransformStamped
from mbot_msgs.msg import AprilTagDetection, AprilTagDetectionArray
from sensor_msgs.msg import CameraInfo, Image
from visualization_msgs.msg import MarkerArray

from mbot_common.params import read_private_params
from mbot_vision.camera import CameraModelError, PinholeCamera
from mbot_vision.health import FrameHealth, start_diagnostics
from mbot_vision.latest_frame import LatestFrameWorker
from mbot_vision.params import TAG_DETECTOR_PARAMS
from mbot_vision.tag_cli import options_from_params
from mbot_vision.tag_pipeline import TagPipeline, TagSizes, TagSizesError
from mbot_vision.tag_markers import tag_markers
from mbot_vision.tag_pose import quaternion_from_rotation
from mbot_vision.tags import ImageError, TagOptionsError, gray_from_buffer

WARN_PERIOD = 5.0  # s between two warnings of the same kind


def validate(p):
    """Messages naming each invalid parameter (empty: all valid)."""
    problems = options_from_params(p).problems()
    if not p["tag_size"] > 0:
        problems.append("tag_size must be > 0, got %g" % p["tag_size"])
    if not p["corner_sigma"] > 0:
        problems.append("corner_sigma must be > 0, got %g" % p["corner_sigma"])
    if not p["camera_frame"]:
        problems.append("camera_frame must not be empty")
    return ["~" + m for m in problems]


def tag_frame(prefix, families, family, tag_id):
    return "%s%d" % (prefix, tag_id) if family == families[0] else "%s%s_%d" % (prefix, family, tag_id)


def draw_detections(gray, estimates, camera):
    """BGR image with each tag's outline, id and axes (x red, y green, z blue, half a size)."""
    import cv2

    img = cv2.cvtColor(gray, cv2.COLOR_GRAY2BGR)
    for e in estimates:
        c = e.detection.corners
        cv2.polylines(img, [np.round(c).astype(np.int32)], True, (0, 255, 0), 2, cv2.LINE_AA)
        cv2.circle(img, tuple(int(v) for v in np.round(c[0])), 4, (255, 0, 255), -1)
        cv2.putText(img, str(e.detection.id), tuple(int(v) for v in np.round(e.detection.center)),
                    cv2.FONT_HERSHEY_SIMPLEX, 0.6, (0, 0, 255), 2, cv2.LINE_AA)
        if e.pose is not None and camera is not None:
            a = 0.5 * e.size
            pts = np.array([[0, 0, 0], [a, 0, 0], [0, a, 0], [0, 0, a]]) @ e.pose.R.T + e.pose.t
            uv = camera.project(pts)
            if np.all(np.isfinite(uv)):
                o = tuple(int(v) for v in np.round(uv[0]))
                for k, colour in ((1, (0, 0, 255)), (2, (0, 255, 0)), (3, (255, 0, 0))):
                    cv2.line(img, o, tuple(int(v) for v in np.round(uv[k])), colour, 2, cv2.LINE_AA)
    return img


class TagDetectorNode:
    def __init__(self, p, node_name):
        self.p = p
        self.name = node_name
        if p["tag_sizes_file"]:
            sizes = TagSizes.from_yaml(p["tag_sizes_file"], p["tag_size"])
        else:
            sizes = TagSizes(p["tag_size"])
        self.sizes = sizes
        self.pipeline = TagPipeline(options_from_params(p), sizes, p["corner_sigma"], p["refine_pose"])
        self.families = p["families"]
        self._info = None
        self._info_lock = threading.Lock()
        self._camera_key = None
        self._camera = None
        self._camera_problem = None
        self._last_warn = {}
        self.det_pub = rospy.Publisher("tag_detections", AprilTagDetectionArray, queue_size=5)
        self.image_pub = rospy.Publisher("tag_detections_image", Image, queue_size=1)
        self.markers_pub = rospy.Publisher("tag_markers", MarkerArray, queue_size=2)
        self.tf_pub = tf2_ros.TransformBroadcaster() if p["publish_tf"] else None
        self.health = FrameHealth("images")
        self.diagnostics = start_diagnostics("tag detection", self.health)
        self.worker = LatestFrameWorker(self.process, name="tag_detector", on_error=self._on_error).start()
        self.info_sub = rospy.Subscriber("camera/camera_info", CameraInfo, self.info_callback, queue_size=1)
        self.image_sub = rospy.Subscriber("camera/image_raw", Image, self.image_callback, queue_size=1,
                                          buff_size=1 << 24)

    # -- callbacks (never block) -------------------------------------------------------------
    def image_callback(self, msg):
        self.worker.submit(msg)

    def info_callback(self, msg):
        with self._info_lock:
            self._info = msg

    # -- worker thread ---------------------------------------------------------------------
    def warn(self, kind, text):
        now = time.monotonic()
        if now - self._last_warn.get(kind, -1e9) >= WARN_PERIOD:
            self._last_warn[kind] = now
            rospy.logwarn("%s: %s", self.name, text)

    def _on_error(self, exc, msg):
        self.warn("exception", "image skipped: %s: %s" % (type(exc).__name__, exc))
        self.health.skipped("exception")

    def camera_for(self, width, height):
        """The PinholeCamera of the newest camera_info, or None after a warning."""
        with self._info_lock:
            info = self._info
        if info is None:
            self.warn("no_info", "no camera_info on %s yet: image skipped (no pose without intrinsics)"
                      % self.info_sub.resolved_name)
            return None
        key = (tuple(info.K), tuple(info.D), info.width, info.height)
        if key != self._camera_key:
            self._camera_key = key
            try:
                self._camera, self._camera_problem = PinholeCamera.from_camera_info(info), None
            except CameraModelError as e:
                self._camera, self._camera_problem = None, str(e)
        if self._camera is None:
            self.warn("bad_info", "unusable camera_info on %s: %s; image skipped"
                      % (self.info_sub.resolved_name, self._camera_problem))
            return None
        cam = self._camera
        if (cam.width and cam.width != width) or (cam.height and cam.height != height):
            self.warn("info_size", "camera_info is for %dx%d images, the image is %dx%d: image skipped"
                      % (cam.width, cam.height, width, height))
            return None
        return cam

    def process(self, msg):
        try:
            gray = gray_from_buffer(msg.encoding, msg.width, msg.height, msg.step, msg.data, msg.is_bigendian)
        except ImageError as e:
            self.warn("image", "bad image on %s: %s; skipped" % (self.image_sub.resolved_name, e))
            self.health.skipped("bad image")
            return
        camera = self.camera_for(msg.width, msg.height)
        if camera is None:
            self.health.skipped("no usable camera_info")
            return
        estimates = self.pipeline.process(gray, camera)
        parent = msg.header.frame_id or self.p["camera_frame"]
        out = AprilTagDetectionArray()
        out.header = msg.header
        out.header.frame_id = parent
        best = {}
        for e in estimates:
            if e.pose is None:
                self.warn("pose", "tag %d: no pose (%s): left out" % (e.detection.id, e.pose_problem))
                continue
            d = AprilTagDetection()
            d.id = e.detection.id
            d.family = e.detection.family
            d.size = e.size
            d.corners = [float(v) for v in e.detection.corners.ravel()]
            d.decision_margin = e.detection.margin
            d.pose.header = out.header
            pose = d.pose.pose.pose
            pose.position.x, pose.position.y, pose.position.z = (float(v) for v in e.pose.t)
            q = quaternion_from_rotation(e.pose.R)
            pose.orientation.x, pose.orientation.y, pose.orientation.z, pose.orientation.w = (float(v) for v in q)
            d.pose.pose.covariance = [float(v) for v in e.pose.covariance.ravel()]
            out.detections.append(d)
            key = (d.family, d.id)
            if key not in best or d.decision_margin > best[key].decision_margin:
                best[key] = d
        self.det_pub.publish(out)
        self.health.frame(len(out.detections))
        if self.markers_pub.get_num_connections() > 0:
            self.markers_pub.publish(tag_markers(out))
        if self.tf_pub is not None and best:
            transforms = []
            for (family, tag_id), d in sorted(best.items()):
                t = TransformStamped()
                t.header = out.header
                t.child_frame_id = tag_frame(self.p["tag_frame_prefix"], self.families, family, tag_id)
                p = d.pose.pose.pose
                t.transform.translation.x, t.transform.translation.y, t.transform.translation.z = (
                    p.position.x, p.position.y, p.position.z)
                t.transform.rotation = p.orientation
                transforms.append(t)
            self.tf_pub.sendTransform(transforms)
        if self.image_pub.get_num_connections() > 0:
            img = draw_detections(gray, [e for e in estimates if e.pose is not None], camera)
            im = Image()
            im.header = out.header
            im.height, im.width = img.shape[:2]
            im.encoding = "bgr8"
            im.step = 3 * im.width
            im.data = img.tobytes()
            self.image_pub.publish(im)

    def shutdown(self):
        self.worker.stop()


def main(node_name="tag_detector"):
    import sys

    # The worker thread and rospy's receive thread share the GIL (the detection itself releases
    # it: mbot_vision.apriltag_lib); a shorter switch interval than the default 5 ms hands it to
    # the receive thread sooner, so the next image is in when the worker is ready for it.
    sys.setswitchinterval(0.0005)
    rospy.init_node(node_name)
    p = read_private_params(TAG_DETECTOR_PARAMS, node_name)
    if p is None:
        return 2
    problems = validate(p)
    if problems:
        rospy.logfatal("%s: %s", node_name, "; ".join(problems))
        return 2
    try:
        node = TagDetectorNode(p, node_name)
    except (TagSizesError, TagOptionsError) as e:
        rospy.logfatal("%s: %s", node_name, e)
        return 2
    rospy.on_shutdown(node.shutdown)
    rospy.loginfo("%s: %s on %s (decimate %g, blur %g, max_hamming %d, min_margin %g); sizes: default %.3f m, %d per id",
                  node_name, ", ".join(p["families"]), node.image_sub.resolved_name, p["decimate"], p["blur"],
                  p["max_hamming"], p["min_margin"], node.sizes.default, len(node.sizes.sizes))
    rospy.spin()
    return 0

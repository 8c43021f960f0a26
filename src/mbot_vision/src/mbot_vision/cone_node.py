"""The ROS side of scripts/cone_detector_node: coloured cones in the camera, their map
positions and the cone registry.

The image callback only hands the message to a LatestFrameWorker; the worker converts the
newest image, finds cones (colour segmentation, or the learned detector when `~onnx_model` is
set), cross-checks each with the laser scan nearest in time, transforms them into `map` with tf
at the image stamp and adds them to the ConeRegistry. A timer publishes the registry (`cones`,
`cone_markers`); `cone_detections` carries each frame's accepted detections, and
`cone_detections_image` an overlay, built only while someone subscribes. Bad input (a corrupt
image, an unknown encoding, no camera_info, missing tf) is a throttled warning and the frame is
skipped.
"""
import bisect
import math
import os
import threading

import cv2
import numpy as np
import rospy
import tf2_ros
import yaml
from cv_bridge import CvBridge, CvBridgeError
from geometry_msgs.msg import Point
from mbot_msgs.msg import Cone, ConeArray
from sensor_msgs.msg import CameraInfo, Image, LaserScan
from std_srvs.srv import Trigger, TriggerResponse
from visualization_msgs.msg import Marker, MarkerArray

from mbot_common.params import read_private_params
from mbot_common.tf_lookup import TfLookup, matrix
from mbot_vision import cones
from mbot_vision.camera import CameraModelError, PinholeCamera
from mbot_vision.cone_cli import load_colours
from mbot_vision.cone_registry import ConeRegistry
from mbot_vision.health import FrameHealth, start_diagnostics
from mbot_vision.latest_frame import LatestFrameWorker
from mbot_vision.params import CONE_DETECTOR_PARAMS

NODE = "cone_detector_node"
MARKER_RGB = {"red": (0.85, 0.1, 0.1), "orange": (1.0, 0.5, 0.05), "yellow": (0.95, 0.85, 0.1),
              "green": (0.15, 0.7, 0.25), "blue": (0.1, 0.3, 0.9), "violet": (0.55, 0.2, 0.75)}


class ScanBuffer:
    """The last second of scans, to find the one nearest in time to an image."""

    def __init__(self, keep=1.0):
        self.keep = keep
        self.stamps, self.scans = [], []
        self.lock = threading.Lock()

    def add(self, scan):
        t = scan.header.stamp.to_sec()
        with self.lock:
            if self.stamps and t < self.stamps[-1]:  # time jumped back (a bag loop): start over
                self.stamps, self.scans = [], []
            self.stamps.append(t)
            self.scans.append(scan)
            while self.stamps and self.stamps[0] < t - self.keep:
                self.stamps.pop(0)
                self.scans.pop(0)

    def nearest(self, t, max_age):
        with self.lock:
            if not self.stamps:
                return None
            i = bisect.bisect_left(self.stamps, t)
            best = min((j for j in (i - 1, i) if 0 <= j < len(self.stamps)), key=lambda j: abs(self.stamps[j] - t))
            return self.scans[best] if abs(self.stamps[best] - t) <= max_age else None


class ConeDetectorNode:
    def __init__(self):
        p = read_private_params(CONE_DETECTOR_PARAMS, NODE)
        if p is None:
            raise SystemExit(1)
        self.p = p
        try:
            self.detector = cones.ConeDetector(cones.options_from_params(p, load_colours(p["colours_file"])))
            self.registry = ConeRegistry(p["merge_radius"], p["outlier_gate"], p["min_sightings"], p["sigma_base"],
                                         p["sigma_per_m"])
            if not p["publish_rate"] > 0:
                raise ValueError("~publish_rate must be > 0")
        except (cones.ConeConfigError, ValueError) as e:
            rospy.logfatal("%s: %s", NODE, e)
            raise SystemExit(1)
        self.yolo = None
        if p["onnx_model"]:
            from mbot_vision.yolo import YoloDetector, YoloError

            try:
                self.yolo = YoloDetector(p["onnx_model"], p["onnx_labels"], p["onnx_input_size"],
                                         p["onnx_confidence"], p["onnx_nms"])
            except YoloError as e:
                rospy.logfatal("%s: ~onnx_model: %s", NODE, e)
                raise SystemExit(1)
        self.bridge = CvBridge()
        self.camera = None
        self.camera_lock = threading.Lock()
        self.scans = ScanBuffer()
        self.tf_buffer = tf2_ros.Buffer(rospy.Duration(10.0))
        self.tf_listener = tf2_ros.TransformListener(self.tf_buffer)
        self.tf = TfLookup(self.tf_buffer, p["tf_timeout"], NODE)
        self.frames = 0
        self.cones_pub = rospy.Publisher("cones", ConeArray, queue_size=1, latch=True)
        self.detections_pub = rospy.Publisher("cone_detections", ConeArray, queue_size=5)
        self.markers_pub = rospy.Publisher("cone_markers", MarkerArray, queue_size=1, latch=True)
        self.image_pub = rospy.Publisher("cone_detections_image", Image, queue_size=1)
        self.health = FrameHealth("images")
        self.diagnostics = start_diagnostics("cone detection", self.health)
        self.worker = LatestFrameWorker(self.process, name=NODE, on_error=self.on_error).start()
        rospy.Subscriber("camera/camera_info", CameraInfo, self.on_info, queue_size=1)
        rospy.Subscriber("camera/image_raw", Image, self.worker.submit, queue_size=1, buff_size=2 ** 24)
        if p["use_scan"]:
            rospy.Subscriber("scan", LaserScan, self.scans.add, queue_size=5)
        rospy.Service("save_cones", Trigger, self.on_save)
        rospy.Service("clear_cones", Trigger, self.on_clear)
        rospy.Timer(rospy.Duration(1.0 / p["publish_rate"]), self.publish)
        rospy.on_shutdown(self.worker.stop)
        rospy.loginfo("%s: %s, colours %s, cones %.2f m tall", NODE,
                      "ONNX model %s" % p["onnx_model"] if self.yolo else "colour segmentation",
                      ", ".join(self.detector.o.colours), p["cone_height"])

    # -- callbacks -----------------------------------------------------------------------------
    def on_info(self, msg):
        try:
            cam = PinholeCamera.from_camera_info(msg)
        except CameraModelError as e:
            rospy.logwarn_throttle(5.0, "%s: camera_info unusable (%s): images are skipped", NODE, e)
            cam = None
        with self.camera_lock:
            self.camera = cam

    def on_error(self, exc, msg):
        rospy.logwarn_throttle(5.0, "%s: frame at t=%.3f failed: %s: %s", NODE, msg.header.stamp.to_sec(),
                               type(exc).__name__, exc)
        self.health.skipped("exception")

    def on_save(self, _req):
        path = os.path.abspath(os.path.expanduser(self.p["cones_file"]))
        data = self.registry.to_yaml_dict(self.p["map_frame"])
        try:
            d = os.path.dirname(path)
            if d:
                os.makedirs(d, exist_ok=True)
            with open(path, "w") as f:
                f.write("# Cones found by cone_detector_node, in rainbow order (positions in %s, metres).\n"
                        % self.p["map_frame"])
                yaml.safe_dump(data, f, sort_keys=False)
        except OSError as e:
            return TriggerResponse(False, "cannot write %s: %s" % (path, e.strerror or e))
        return TriggerResponse(True, "%d cones written to %s" % (len(data["cones"]), path))

    def on_clear(self, _req):
        self.registry.clear()
        return TriggerResponse(True, "cone registry cleared")

    # -- the worker ----------------------------------------------------------------------------
    def process(self, msg):
        with self.camera_lock:
            cam = self.camera
        if cam is None:
            rospy.logwarn_throttle(5.0, "%s: no usable camera/camera_info yet: image skipped", NODE)
            self.health.skipped("no usable camera_info")
            return
        if cam.width and (msg.width != cam.width or msg.height != cam.height):
            rospy.logwarn_throttle(5.0, "%s: image %dx%d but camera_info %dx%d: image skipped", NODE, msg.width,
                                   msg.height, cam.width, cam.height)
            self.health.skipped("size differs from camera_info")
            return
        try:
            bgr = self.bridge.imgmsg_to_cv2(msg, "bgr8")
        except (CvBridgeError, ValueError, TypeError) as e:
            rospy.logwarn_throttle(5.0, "%s: cannot convert image (encoding %r, %dx%d, %d bytes): %s", NODE,
                                   msg.encoding, msg.width, msg.height, len(msg.data), e)
            self.health.skipped("bad image")
            return
        stamp = msg.header.stamp
        optical = msg.header.frame_id or "camera_optical"
        mount_tf = self.tf.lookup(self.p["base_frame"], optical, stamp)
        map_tf = self.tf.lookup(self.p["map_frame"], self.p["base_frame"], stamp)
        if mount_tf is None or map_tf is None:
            self.health.skipped("no tf")
            return
        m_mount, m_map = matrix(mount_tf), matrix(map_tf)
        if m_mount is None or m_map is None:
            rospy.logwarn_throttle(5.0, "%s: degenerate transform at t=%.3f: image skipped", NODE, stamp.to_sec())
            self.health.skipped("degenerate tf")
            return
        mount = cones.CameraMount(cam, m_mount[0], m_mount[1])
        found = self.detect(bgr, mount)
        found = self.check_scans(found, stamp)
        R, t = m_map
        out = ConeArray()
        out.header.stamp, out.header.frame_id = stamp, self.p["map_frame"]
        for d in found:
            pm = R @ np.array([d.position[0], d.position[1], 0.0]) + t
            self.registry.add(d.colour, pm[0], pm[1], d.confidence, d.range)
            out.cones.append(Cone(colour=d.colour, position=Point(pm[0], pm[1], 0.0), confidence=d.confidence,
                                  sightings=1))
        self.detections_pub.publish(out)
        self.frames += 1
        self.health.frame(len(out.cones))
        if self.image_pub.get_num_connections() > 0:
            self.image_pub.publish(self.overlay(bgr, found, msg.header))

    def detect(self, bgr, mount):
        if self.yolo is None:
            return self.detector.detect(bgr, mount)
        out = []
        for b in self.yolo.detect(bgr):
            if b.label not in cones.COLOURS:
                continue
            base, apex = (b.x + 0.5 * b.w, b.y + b.h), (b.x + 0.5 * b.w, b.y)
            bbox = (int(b.x), int(b.y), int(round(b.w)), int(round(b.h)))
            d = cones.locate_cone(self.detector.o, mount, b.label, bbox, int(b.w * b.h), b.confidence, base, apex)
            if d is not None:
                out.append(d)
        return out

    def check_scans(self, found, stamp):
        if not self.p["use_scan"] or not found:
            return found
        scan = self.scans.nearest(stamp.to_sec(), self.p["scan_max_age"])
        if scan is None:
            return found
        laser_tf = self.tf.lookup(self.p["base_frame"], scan.header.frame_id, stamp)
        if laser_tf is None or matrix(laser_tf) is None:
            return found
        R, t = matrix(laser_tf)
        laser = (t[0], t[1], math.atan2(R[1, 0], R[0, 0]))
        kept = []
        for d in found:
            d2, _ = cones.check_with_scan(d, laser, t[2], scan.ranges, scan.angle_min, scan.angle_increment,
                                          scan.range_min, scan.range_max, self.detector.o,
                                          self.p["occlusion_margin"], self.p["fuse_tolerance"])
            if d2 is not None:
                kept.append(d2)
        return kept

    def overlay(self, bgr, found, header):
        img = bgr.copy()
        for d in found:
            x, y, w, h = d.bbox
            c = tuple(int(255 * v) for v in reversed(MARKER_RGB[d.colour]))
            cv2.rectangle(img, (x, y), (x + w, y + h), c, 2)
            cv2.putText(img, "%s %.2fm %.2f" % (d.colour, d.range, d.confidence), (x, max(12, y - 4)),
                        cv2.FONT_HERSHEY_SIMPLEX, 0.45, c, 1, cv2.LINE_AA)
        msg = self.bridge.cv2_to_imgmsg(img, "bgr8")
        msg.header = header
        return msg

    # -- output --------------------------------------------------------------------------------
    def publish(self, _event=None):
        now = rospy.Time.now()
        arr = ConeArray()
        arr.header.stamp, arr.header.frame_id = now, self.p["map_frame"]
        markers = MarkerArray()
        clear = Marker(action=Marker.DELETEALL)
        clear.header = arr.header
        markers.markers.append(clear)
        h = self.p["cone_height"]
        for i, e in enumerate(self.registry.entries()):
            arr.cones.append(Cone(colour=e.colour, position=Point(e.x, e.y, 0.0), confidence=e.confidence,
                                  sightings=e.sightings))
            rgb = MARKER_RGB[e.colour]
            body = Marker(type=Marker.CYLINDER, action=Marker.ADD, ns="cones", id=i)
            body.header = arr.header
            body.pose.position = Point(e.x, e.y, 0.5 * h)
            body.pose.orientation.w = 1.0
            body.scale.x = body.scale.y = 2 * self.p["cone_radius"]
            body.scale.z = h
            body.color.r, body.color.g, body.color.b, body.color.a = rgb[0], rgb[1], rgb[2], 0.9
            label = Marker(type=Marker.TEXT_VIEW_FACING, action=Marker.ADD, ns="cone_labels", id=i)
            label.header = arr.header
            label.pose.position = Point(e.x, e.y, h + 0.08)
            label.pose.orientation.w = 1.0
            label.scale.z = 0.07
            label.color.r = label.color.g = label.color.b = label.color.a = 1.0
            label.text = "%s (%d)" % (e.colour, e.sightings)
            markers.markers += [body, label]
        self.cones_pub.publish(arr)
        self.markers_pub.publish(markers)


def main():
    rospy.init_node(NODE)
    try:
        ConeDetectorNode()
    except SystemExit:
        rospy.signal_shutdown("bad parameters")
        return 1
    rospy.spin()
    return 0

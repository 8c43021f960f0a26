#!/usr/bin/env python3
"""rostest for cone_detector_node without a simulator: this checker publishes the transforms
(map -> base_link, the camera and the laser as in the MBot's URDF), a camera_info, a scan and
synthetic images (test/cone_scene.py: exact projections of cones), and checks that

- images before any camera_info are skipped (no detections), and an unusable camera_info
  (K all zero) is skipped too, without a crash;
- a frame with nothing in it publishes an empty `cone_detections`;
- a corrupt image and an unknown encoding are skipped, the node goes on;
- three cones in view end up in `cones` at their map positions (within 5 cm), with markers;
- a cone whose bearing the scan shows blocked by a closer wall is not reported;
- `save_cones` writes them in rainbow order.
"""
import math
import os
import sys
import time
import unittest

import rospy
import rostest
import tf2_ros
import yaml
from geometry_msgs.msg import TransformStamped
from mbot_msgs.msg import ConeArray
from sensor_msgs.msg import CameraInfo, Image, LaserScan
from std_srvs.srv import Trigger
from visualization_msgs.msg import MarkerArray

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "src"))
from cone_scene import blank, draw_cone  # noqa: E402
from mbot_vision.camera import PinholeCamera  # noqa: E402
from mbot_vision.cones import CameraMount  # noqa: E402

ROBOT = (1.0, 0.5, 0.3)  # map -> base_link (x, y, yaw)
CONES = {"red": (0.7, 0.15), "green": (1.0, -0.2), "blue": (1.3, -0.5)}  # base_link
HIDDEN = ("yellow", (0.9, 0.45))  # behind a wall the scan sees at 0.5 m on its bearing
FX = 500.0


def tf_msg(parent, child, xyz, quat):
    t = TransformStamped()
    t.header.stamp = rospy.Time.now()
    t.header.frame_id, t.child_frame_id = parent, child
    t.transform.translation.x, t.transform.translation.y, t.transform.translation.z = xyz
    (t.transform.rotation.x, t.transform.rotation.y, t.transform.rotation.z, t.transform.rotation.w) = quat
    return t


def in_map(x, y):
    c, s = math.cos(ROBOT[2]), math.sin(ROBOT[2])
    return ROBOT[0] + c * x - s * y, ROBOT[1] + s * x + c * y


class ConeNodeTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("cone_detector_check")
        cls.static = tf2_ros.StaticTransformBroadcaster()
        cls.static.sendTransform([
            tf_msg("map", "base_link", (ROBOT[0], ROBOT[1], 0.0), (0, 0, math.sin(ROBOT[2] / 2), math.cos(ROBOT[2] / 2))),
            # camera_link at (0.08, 0, 0.10); camera_optical = rpy(-pi/2, 0, -pi/2) of it.
            tf_msg("base_link", "camera_optical", (0.08, 0.0, 0.10), (-0.5, 0.5, -0.5, 0.5)),
            tf_msg("base_link", "laser", (0.0, 0.0, 0.172), (0, 0, 0, 1))])
        cls.image_pub = rospy.Publisher("camera/image_raw", Image, queue_size=2)
        cls.info_pub = rospy.Publisher("camera/camera_info", CameraInfo, queue_size=2)
        cls.scan_pub = rospy.Publisher("scan", LaserScan, queue_size=2)
        cls.detections = []
        rospy.Subscriber("cone_detections", ConeArray, cls.detections.append)
        cls.cones = None
        cls.markers = None
        rospy.Subscriber("cones", ConeArray, lambda m: setattr(cls, "cones", m))
        rospy.Subscriber("cone_markers", MarkerArray, lambda m: setattr(cls, "markers", m))
        mount = CameraMount(PinholeCamera.from_intrinsics(FX, FX, 319.5, 239.5, 640, 480))
        cls.empty = blank()
        cls.scene = blank()
        items = list(CONES.items()) + [HIDDEN]
        for colour, (x, y) in sorted(items, key=lambda kv: -kv[1][0]):
            draw_cone(cls.scene, mount, x, y, colour)
        deadline = time.time() + 20
        while cls.image_pub.get_num_connections() == 0 and time.time() < deadline:
            time.sleep(0.1)

    def image(self, bgr, encoding="bgr8", corrupt=False):
        m = Image()
        m.header.stamp = rospy.Time.now()
        m.header.frame_id = "camera_optical"
        m.height, m.width = bgr.shape[:2]
        m.encoding = encoding
        m.step = m.width * 3
        data = bgr.tobytes()
        m.data = data[: len(data) // 2] if corrupt else data
        return m

    def info(self, zero=False):
        m = CameraInfo()
        m.header.stamp = rospy.Time.now()
        m.header.frame_id = "camera_optical"
        m.width, m.height = 640, 480
        m.distortion_model = "plumb_bob"
        m.D = [0.0] * 5
        m.K = [0.0] * 9 if zero else [FX, 0, 319.5, 0, FX, 239.5, 0, 0, 1]
        m.P = [FX, 0, 319.5, 0, 0, FX, 239.5, 0, 0, 0, 1, 0]
        return m

    def scan(self):
        """A wall 2.5 m away all around, except 0.5 m away on the hidden cone's bearing."""
        m = LaserScan()
        m.header.stamp = rospy.Time.now()
        m.header.frame_id = "laser"
        m.angle_min, m.angle_increment = -math.pi, 2 * math.pi / 720
        m.angle_max = m.angle_min + 719 * m.angle_increment
        m.range_min, m.range_max = 0.05, 12.0
        hx, hy = HIDDEN[1]
        hb = math.atan2(hy, hx)
        m.ranges = [0.5 if abs(math.atan2(math.sin(m.angle_min + k * m.angle_increment - hb),
                                          math.cos(m.angle_min + k * m.angle_increment - hb))) < 0.1 else 2.5
                    for k in range(720)]
        return m

    def stream(self, seconds, bgr=None, info=True, zero_info=False, **kw):
        end = time.time() + seconds
        while time.time() < end and not rospy.is_shutdown():
            if info:
                self.info_pub.publish(self.info(zero_info))
            self.scan_pub.publish(self.scan())
            self.image_pub.publish(self.image(self.empty if bgr is None else bgr, **kw))
            time.sleep(0.1)

    def test_cone_node(self):
        # Images before any camera_info, then with an unusable one: skipped.
        self.stream(1.5, self.scene, info=False)
        self.stream(1.0, self.scene, zero_info=True)
        self.assertEqual(self.detections, [], "detections without a usable camera_info")
        # An empty frame: empty arrays.
        self.stream(1.5)
        self.assertTrue(self.detections, "no cone_detections on empty frames")
        self.assertTrue(all(len(d.cones) == 0 for d in self.detections))
        # A corrupt image and an unknown encoding: skipped, node alive.
        n = len(self.detections)
        self.stream(0.6, self.scene, corrupt=True)
        self.stream(0.6, self.scene, encoding="weird8")
        self.assertEqual(len(self.detections), n, "a broken image was processed")
        # The scene: three cones reported at their map positions; the hidden one not.
        self.stream(3.0, self.scene)
        self.assertIsNotNone(self.cones)
        found = {c.colour: c for c in self.cones.cones}
        self.assertEqual(sorted(found), sorted(CONES), "cones reported: %s" % sorted(found))
        for colour, (x, y) in CONES.items():
            mx, my = in_map(x, y)
            err = math.hypot(found[colour].position.x - mx, found[colour].position.y - my)
            self.assertLess(err, 0.05, "%s off by %.3f m" % (colour, err))
            self.assertGreaterEqual(found[colour].sightings, 2)
        self.assertEqual(self.cones.header.frame_id, "map")
        self.assertIsNotNone(self.markers)
        self.assertGreaterEqual(len([m for m in self.markers.markers if m.ns == "cones"]), 3)
        # save_cones: rainbow order.
        rospy.wait_for_service("save_cones", 5)
        res = rospy.ServiceProxy("save_cones", Trigger)()
        self.assertTrue(res.success, res.message)
        path = rospy.get_param("/cone_detector/cones_file")
        data = yaml.safe_load(open(path))
        self.assertEqual([c["colour"] for c in data["cones"]], ["red", "green", "blue"])


if __name__ == "__main__":
    rostest.rosrun("mbot_vision", "cone_detector", ConeNodeTest)

#!/usr/bin/env python3
"""rostest: tag_detector_node on rendered images with a matching camera_info at 10 Hz: the
published ids and poses are the rendered ones within 2 cm / 2 degrees (per-id sizes from the
YAML), tf camera_optical -> tag_<id> agrees, an empty image gives an empty array, and a corrupt
image, a wrong encoding and a missing camera_info do not kill the node."""
import math
import unittest

import numpy as np
import rospy
import rostest
import tf2_ros
from diagnostic_msgs.msg import DiagnosticArray
from mbot_msgs.msg import AprilTagDetectionArray
from sensor_msgs.msg import CameraInfo, Image
from visualization_msgs.msg import MarkerArray

from mbot_vision.camera import PinholeCamera
from mbot_vision.tag_pose import rotation_angle, rotation_from_quaternion
from mbot_vision.tag_render import look_at, render_scene, rotation_xyz

CAM = PinholeCamera.from_intrinsics(500.0, 500.0, 319.5, 239.5, 640, 480)
SIZES = {3: 0.10, 7: 0.16, 42: 0.10}  # test/tag_sizes_test.yaml


def image_msg(gray, encoding="mono8", stamp=None):
    m = Image()
    m.header.stamp = stamp or rospy.Time.now()
    m.header.frame_id = "camera_optical"
    m.height, m.width = gray.shape[:2]
    m.encoding = encoding
    m.step = gray.shape[1] * (1 if gray.ndim == 2 else gray.shape[2])
    m.data = gray.tobytes()
    return m


def info_msg(stamp):
    m = CameraInfo()
    m.header.stamp = stamp
    m.header.frame_id = "camera_optical"
    m.width, m.height = CAM.width, CAM.height
    m.K = list(CAM.K.ravel())
    m.D = [0.0] * 5
    m.distortion_model = "plumb_bob"
    m.P = [CAM.fx, 0, CAM.cx, 0, 0, CAM.fy, CAM.cy, 0, 0, 0, 1, 0]
    return m


class TagDetectorCheck(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("tag_detector_check")
        cls.img_pub = rospy.Publisher("camera/image_raw", Image, queue_size=1)
        cls.info_pub = rospy.Publisher("camera/camera_info", CameraInfo, queue_size=1)
        cls.received = []
        rospy.Subscriber("tag_detections", AprilTagDetectionArray, cls.received.append)
        cls.markers = []
        cls.diag = []
        rospy.Subscriber("/diagnostics", DiagnosticArray, cls.diag.append)
        rospy.Subscriber("tag_markers", MarkerArray, cls.markers.append)
        cls.tf = tf2_ros.Buffer(rospy.Duration(30.0))
        cls.listener = tf2_ros.TransformListener(cls.tf)
        truth = []
        for tag_id, t, tilt in ((3, [-0.25, 0.05, 1.0], (0.4, 0.2)), (7, [0.2, -0.1, 1.2], (-0.3, 0.5)),
                                (42, [0.05, 0.15, 0.8], (0.0, -0.6))):
            t = np.array(t)
            truth.append((tag_id, SIZES[tag_id], look_at(t, roll=0.3 * tag_id) @ rotation_xyz(*tilt, 0.0), t))
        cls.truth = {i: (R, t) for i, _, R, t in truth}
        cls.scene, _ = render_scene(CAM, truth, background=130.0, blur_sigma=0.5, noise_sigma=1.5, seed=1)
        cls.empty, _ = render_scene(CAM, [], background=130.0, noise_sigma=1.5, seed=2)
        deadline = rospy.Time.now() + rospy.Duration(20.0)
        while cls.img_pub.get_num_connections() == 0 and rospy.Time.now() < deadline:
            rospy.sleep(0.1)

    def publish_until(self, gray, accept, encoding="mono8", info=True, seconds=10.0):
        """Publishes `gray` at 10 Hz (with a camera_info when `info`) until a tag_detections
        message stamped with one of our images satisfies accept(msg); returns it or None."""
        stamps = set()
        start = len(self.received)
        end = rospy.Time.now() + rospy.Duration(seconds)
        while rospy.Time.now() < end and not rospy.is_shutdown():
            stamp = rospy.Time.now()
            stamps.add(stamp.to_nsec())
            if info:
                self.info_pub.publish(info_msg(stamp))
            self.img_pub.publish(image_msg(gray, encoding, stamp))
            rospy.sleep(0.1)
            for m in self.received[start:]:
                if m.header.stamp.to_nsec() in stamps and accept(m):
                    return m
        return None

    def check_scene(self):
        m = self.publish_until(self.scene, lambda m: len(m.detections) > 0)
        self.assertIsNotNone(m, "no tag_detections for the rendered scene")
        self.assertEqual(sorted(d.id for d in m.detections), sorted(self.truth))
        self.assertEqual(m.header.frame_id, "camera_optical")
        for d in m.detections:
            R, t = self.truth[d.id]
            p = d.pose.pose.pose
            pos = np.array([p.position.x, p.position.y, p.position.z])
            q = [p.orientation.x, p.orientation.y, p.orientation.z, p.orientation.w]
            self.assertLess(np.linalg.norm(pos - t), 0.02, "tag %d at %s, truth %s" % (d.id, pos, t))
            self.assertLess(math.degrees(rotation_angle(rotation_from_quaternion(q), R)), 2.0, "tag %d" % d.id)
            self.assertAlmostEqual(d.size, SIZES[d.id])
            cov = np.array(d.pose.pose.covariance).reshape(6, 6)
            self.assertTrue(np.all(np.linalg.eigvalsh(cov) > 0), "tag %d covariance %s" % (d.id, np.diag(cov)))
            self.assertEqual(d.family, "tag36h11")
            self.assertGreater(d.decision_margin, 30.0)
        return m

    def test_1_tags_poses_and_tf(self):
        m = self.check_scene()
        for d in m.detections:
            tr = self.tf.lookup_transform("camera_optical", "tag_%d" % d.id, m.header.stamp, rospy.Duration(3.0))
            p = d.pose.pose.pose.position
            self.assertAlmostEqual(tr.transform.translation.x, p.x, places=6)
            self.assertAlmostEqual(tr.transform.translation.z, p.z, places=6)
        # rviz markers of the same image: per tag its axes from its position and its id.
        end = rospy.Time.now() + rospy.Duration(3.0)
        arrays = []
        while not arrays and rospy.Time.now() < end:
            arrays = [a for a in self.markers if len(a.markers) > 1 and a.markers[1].header.stamp == m.header.stamp]
            rospy.sleep(0.05)
        self.assertTrue(arrays, "no tag_markers for the detections")
        ids = sorted(x.text for x in arrays[-1].markers if x.ns == "tag_ids")
        self.assertEqual(ids, sorted("id %d" % d.id for d in m.detections))
        for x, d in zip([x for x in arrays[-1].markers if x.ns == "tag_axes"], m.detections):
            self.assertEqual(x.header.frame_id, "camera_optical")
            self.assertAlmostEqual(x.points[0].z, d.pose.pose.pose.position.z, places=6)

    def test_2_empty_image_gives_an_empty_array(self):
        m = self.publish_until(self.empty, lambda m: True)
        self.assertIsNotNone(m, "no tag_detections for the empty image")
        self.assertEqual(len(m.detections), 0)

    def test_3_bad_input_does_not_kill_the_node(self):
        stamp = rospy.Time.now()
        corrupt = image_msg(self.scene, stamp=stamp)
        corrupt.data = corrupt.data[:1000]  # truncated
        self.info_pub.publish(info_msg(stamp))
        self.img_pub.publish(corrupt)
        rospy.sleep(0.3)
        wrong = image_msg(np.zeros((480, 640 * 2), np.uint8), encoding="yuv422")
        self.img_pub.publish(wrong)
        rospy.sleep(0.3)
        zero_k = info_msg(rospy.Time.now())
        zero_k.K = [0.0] * 9
        for _ in range(5):
            self.info_pub.publish(zero_k)
            self.img_pub.publish(image_msg(self.scene))
            rospy.sleep(0.1)
        # still alive: the scene is detected again once a valid camera_info arrives
        self.check_scene()
        # The diagnostics counted the bad images and the frames without intrinsics.
        v = self.wait_diagnostics(lambda st, v: int(v.get("skipped: bad image", 0)) >= 2 and
                                  int(v.get("skipped: no usable camera_info", 0)) >= 1)
        self.assertGreater(int(v["detections"]), 0)

    def wait_diagnostics(self, pred, seconds=4.0):
        """The values of the newest 'tag detection' diagnostics status for which pred(status,
        values) holds, within `seconds`."""
        end = rospy.Time.now() + rospy.Duration(seconds)
        while rospy.Time.now() < end:
            for a in reversed(self.diag):
                for st in a.status:
                    v = {kv.key: kv.value for kv in st.values}
                    if st.name.endswith(": tag detection") and pred(st, v):
                        return v
            rospy.sleep(0.1)
        self.fail("no tag detection diagnostics as expected")

    def test_4_no_camera_info_publishes_nothing_and_recovers(self):
        # a fresh node name is not possible here; a camera_info with zero K stands for "no
        # usable intrinsics" (the node treats both alike): images are skipped...
        zero_k = info_msg(rospy.Time.now())
        zero_k.K = [0.0] * 9
        self.info_pub.publish(zero_k)
        rospy.sleep(0.3)
        m = self.publish_until(self.scene, lambda m: True, info=False, seconds=2.0)
        self.assertIsNone(m, "published detections without usable intrinsics")
        # ...and the node answers again with a valid one
        self.check_scene()


if __name__ == "__main__":
    rostest.rosrun("mbot_vision", "tag_detector_check", TagDetectorCheck)

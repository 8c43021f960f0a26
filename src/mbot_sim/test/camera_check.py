#!/usr/bin/env python3
"""rostest: the simulator's camera topics: image_raw at camera_rate (10 Hz) of simulated time,
640 x 480 rgb8, frame camera_optical, every image stamp also a camera_info stamp, the
calibration of config/camera_info.yaml, and an image with content (the start view: tag 0's
black square in the middle of a lit wall). Also ground_truth/cones: the built-in maze's six
cones (README's table) in rainbow order, latched."""
import time
import unittest

import rospy
import rostest
from rosgraph_msgs.msg import Clock
from mbot_msgs.msg import ConeArray
from sensor_msgs.msg import CameraInfo, Image

NODE = "/mbot_sim"


class CameraTest(unittest.TestCase):
    def test_camera_topics(self):
        images, infos, clock = [], [], []
        rospy.Subscriber("camera/image_raw", Image, images.append, queue_size=100)
        rospy.Subscriber("camera/camera_info", CameraInfo, infos.append, queue_size=100)
        rospy.Subscriber("/clock", Clock, lambda m: clock.append(m.clock.to_sec()))
        start = time.time()
        while len(images) < 25 and time.time() - start < 60.0:
            time.sleep(0.05)
        self.assertGreaterEqual(len(images), 25, "fewer than 25 images in 60 s")
        rate = rospy.get_param(NODE + "/camera_rate")
        self.assertAlmostEqual(rate, 10.0)
        stamps = [m.header.stamp.to_sec() for m in images]
        # Consecutive images 1 / rate apart in simulated time (none dropped at 2x real time;
        # the stamp is the physics step the image was rendered at, 1 ms steps).
        gaps = [b - a for a, b in zip(stamps, stamps[1:])]
        for g in gaps:
            self.assertAlmostEqual(g, 1.0 / rate, delta=1.5e-3, msg="image stamps %s" % stamps)
        info_stamps = set(round(m.header.stamp.to_sec(), 6) for m in infos)
        for s in stamps[:-1]:  # the last image's camera_info may still be on its way
            self.assertIn(round(s, 6), info_stamps, "image stamp %.6f has no camera_info" % s)
        self.assertLessEqual(stamps[-1], clock[-1] + 1.0)
        for m in images:
            self.assertEqual(m.header.frame_id, "camera_optical")
            self.assertEqual((m.width, m.height), (640, 480))
            self.assertEqual(m.encoding, "rgb8")
            self.assertEqual(m.step, 640 * 3)
            self.assertEqual(len(m.data), 640 * 480 * 3)
        for m in infos:
            self.assertEqual(m.header.frame_id, "camera_optical")
            self.assertEqual((m.width, m.height), (640, 480))
            self.assertEqual(m.distortion_model, "plumb_bob")
            self.assertEqual(list(m.K), [500.0, 0.0, 319.5, 0.0, 500.0, 239.5, 0.0, 0.0, 1.0])
            self.assertEqual(list(m.P), [500.0, 0.0, 319.5, 0.0, 0.0, 500.0, 239.5, 0.0, 0.0, 0.0, 1.0, 0.0])
            self.assertEqual(list(m.D), [0.0] * 5)
        # The start view (robot at the origin facing +x): tag 0 fills the middle of the image.
        img = images[0].data
        centre = [img[(240 * 640 + u) * 3] for u in range(250, 390)]
        self.assertLess(min(centre), 40, "no black tag pixels in the middle row")
        self.assertGreater(max(centre), 150, "no white tag pixels in the middle row")
        corner = img[(5 * 640 + 5) * 3]
        self.assertTrue(60 < corner < 200, "the wall around the tag")

    def test_ground_truth_cones(self):
        got = []
        rospy.Subscriber("ground_truth/cones", ConeArray, got.append, queue_size=2)
        deadline = time.time() + 30.0
        while not got and time.time() < deadline:
            time.sleep(0.1)
        self.assertTrue(got, "no ground_truth/cones (latched)")
        m = got[0]
        self.assertEqual(m.header.frame_id, "map")
        want = [("red", 0.07, 1.27), ("orange", 2.33, 1.27), ("yellow", -0.07, -1.27), ("green", 0.53, -0.67),
                ("blue", 1.27, 0.53), ("violet", 1.87, 0.07)]
        self.assertEqual([c.colour for c in m.cones], [w[0] for w in want])
        for c, (_, x, y) in zip(m.cones, want):
            self.assertAlmostEqual(c.position.x, x, places=6)
            self.assertAlmostEqual(c.position.y, y, places=6)
            self.assertEqual(c.position.z, 0.0)


if __name__ == "__main__":
    rospy.init_node("sim_camera_check")
    rostest.rosrun("mbot_sim", "sim_camera", CameraTest)

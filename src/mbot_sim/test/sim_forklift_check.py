#!/usr/bin/env python3
"""rostest: the simulator's forklift topics. forklift/lift_encoder at lift/encoder_rate with the
applied duty, forklift/lift_pwm moving the lift (clamped, NaN ignored, the watchdog stopping it),
ground_truth/lift_height, ground_truth/pallets (the scene file's pallets, frame map), the latched
ground_truth/pallet_markers, the lidar and the camera seeing the pallet (its tag at the standoff),
and a pick: drive into the pocket and lift, the pallet is carried and the markers follow."""
import math
import time
import unittest

import rospy
import rostest
from geometry_msgs.msg import Twist
from mbot_common import yaw_from_quaternion
from mbot_msgs.msg import LiftEncoder, PalletArray
from nav_msgs.msg import Odometry
from rosgraph_msgs.msg import Clock
from sensor_msgs.msg import Image, LaserScan
from std_msgs.msg import Float32
from visualization_msgs.msg import MarkerArray


class SimForkliftTest(unittest.TestCase):
    def setUp(self):
        self.lift = []
        self.height = []
        self.pallets = []
        self.markers = []
        self.truth = []
        self.scans = []
        self.clock = []
        self.images = []
        rospy.Subscriber("camera/image_raw", Image, self.images.append, queue_size=2)
        rospy.Subscriber("forklift/lift_encoder", LiftEncoder, self.lift.append)
        rospy.Subscriber("ground_truth/lift_height", Float32, lambda m: self.height.append(m.data))
        rospy.Subscriber("ground_truth/pallets", PalletArray, self.pallets.append)
        rospy.Subscriber("ground_truth/pallet_markers", MarkerArray, self.markers.append)
        rospy.Subscriber("ground_truth/odom", Odometry, self.truth.append)
        rospy.Subscriber("scan", LaserScan, self.scans.append)
        rospy.Subscriber("/clock", Clock, lambda m: self.clock.append(m.clock.to_sec()))
        self.lift_pub = rospy.Publisher("forklift/lift_pwm", Float32, queue_size=10)
        self.cmd_pub = rospy.Publisher("cmd_vel", Twist, queue_size=10)
        start = time.time()
        while (not self.lift or not self.pallets or not self.markers or not self.scans or not self.images or
               self.lift_pub.get_num_connections() == 0 or self.cmd_pub.get_num_connections() == 0) and \
                time.time() - start < 30.0:
            time.sleep(0.05)
        self.assertTrue(self.lift, "no forklift/lift_encoder")
        self.assertTrue(self.pallets, "no ground_truth/pallets")
        self.assertTrue(self.markers, "no latched ground_truth/pallet_markers")

    def hold(self, duty, seconds, v=None):
        """Publishes the lift duty (and cmd_vel v when given) at 20 Hz of simulated time."""
        end = rospy.Time.now() + rospy.Duration(seconds)
        rate = rospy.Rate(20.0)
        while rospy.Time.now() < end and not rospy.is_shutdown():
            if duty is not None:
                self.lift_pub.publish(Float32(duty))
            if v is not None:
                t = Twist()
                t.linear.x = v
                self.cmd_pub.publish(t)
            rate.sleep()

    def wait(self, seconds):
        end = rospy.Time.now() + rospy.Duration(seconds)
        while rospy.Time.now() < end and not rospy.is_shutdown():
            time.sleep(0.01)

    def test_forklift_topics(self):
        # --- the scene file's pallets, at rest, in map; the markers: a cube and a label each ---
        p = self.pallets[-1]
        self.assertEqual(p.header.frame_id, "map")
        self.assertEqual([q.tag_id for q in p.pallets], [4, -1])
        self.assertEqual([q.id for q in p.pallets], [0, 1])
        self.assertAlmostEqual(p.pallets[0].pose.position.x, 0.31, places=6)
        self.assertAlmostEqual(abs(yaw_from_quaternion(p.pallets[0].pose.orientation)), math.pi, places=5)
        self.assertAlmostEqual(p.pallets[1].pose.position.y, 0.8, places=6)
        self.assertTrue(all(q.lift == 0.0 and not q.carried for q in p.pallets))
        m = self.markers[-1]
        self.assertEqual(len(m.markers), 4)
        self.assertEqual(m.markers[0].header.frame_id, "map")
        self.assertAlmostEqual(m.markers[0].scale.x, 0.12, places=6)
        self.assertAlmostEqual(m.markers[0].pose.position.z, 0.06, places=6)
        self.assertIn("tag 4", m.markers[1].text)
        # --- the lidar sees the pallet's face 0.25 m ahead (beam 180 of 360: angle 0) ---
        s = self.scans[-1]
        ahead = [r for r in s.ranges[178:183] if math.isfinite(r)]
        self.assertTrue(ahead, "no return ahead")
        self.assertAlmostEqual(min(ahead), 0.25, delta=0.04)
        # --- the camera at the standoff: the pallet's tag fills the middle, wood beside it ---
        img = self.images[-1]
        self.assertEqual((img.width, img.height, img.encoding), (640, 480, "rgb8"))
        row = 300 * img.step  # the tag's lower half (its centre projects to row 313)
        middle = [img.data[row + 3 * u] for u in range(240, 400)]
        self.assertLess(min(middle), 40, "no black tag pixels")
        self.assertGreater(max(middle), 150, "no white tag pixels")
        r, g, b = img.data[row + 3 * 60], img.data[row + 3 * 60 + 1], img.data[row + 3 * 60 + 2]
        self.assertTrue(r > g + 20 and g > b + 20, "no wood beside the tag: %s" % ((r, g, b),))
        # --- the lift encoder: 100 Hz of simulated time, duty 0 without a command ---
        e = self.lift[-20:]
        dt = [(b.header.stamp - a.header.stamp).to_sec() for a, b in zip(e, e[1:])]
        self.assertTrue(all(abs(d - 0.01) < 1e-6 for d in dt), dt)
        self.assertTrue(all(abs(x.delta_time - 0.01) < 1e-6 for x in e))
        self.assertTrue(all(x.duty == 0.0 and x.delta_ticks == 0 for x in e))
        ticks0 = e[-1].ticks
        i0 = len(self.lift) - 1
        # --- up at 0.5 for 0.4 s: about (0.5 - 0.03) * 0.1 m/s, the duty reported ---
        self.hold(0.5, 0.4)
        e = self.lift[-1]
        self.assertAlmostEqual(e.duty, 0.5, places=6)
        self.assertGreater(e.ticks - ticks0, 1200)
        self.assertLess(e.ticks - ticks0, 2000)
        self.assertAlmostEqual(self.height[-1], e.ticks * 1e-5, delta=0.002)  # counts from 0 at the bottom
        self.assertEqual(sum(x.delta_ticks for x in self.lift[i0 + 1:]), self.lift[-1].ticks - ticks0)
        # --- clamped beyond 1, NaN ignored (the node lives), the watchdog stops it after 0.5 s ---
        self.hold(-5.0, 0.3)
        self.assertAlmostEqual(self.lift[-1].duty, -1.0, places=6)
        self.lift_pub.publish(Float32(float("nan")))
        self.wait(1.0)
        self.assertEqual(self.lift[-1].duty, 0.0)
        self.hold(-0.6, 1.5)  # back to the bottom stop
        self.assertAlmostEqual(self.height[-1], 0.0, places=6)
        self.wait(0.8)
        # --- pick: drive 0.14 m into the pocket (closed on ground truth), lift 4 cm ---
        x0 = self.truth[-1].pose.pose.position.x
        rate = rospy.Rate(20.0)
        deadline = rospy.Time.now() + rospy.Duration(5.0)
        while self.truth[-1].pose.pose.position.x - x0 < 0.139 and rospy.Time.now() < deadline:
            t = Twist()
            t.linear.x = 0.1
            self.cmd_pub.publish(t)
            rate.sleep()
        self.hold(None, 0.0, v=0.0)
        self.wait(0.5)
        self.assertAlmostEqual(self.truth[-1].pose.pose.position.x - x0, 0.14, delta=0.01)
        deadline = rospy.Time.now() + rospy.Duration(3.0)
        while self.height[-1] < 0.04 and rospy.Time.now() < deadline:
            self.lift_pub.publish(Float32(0.6))
            rate.sleep()
        self.hold(0.15, 0.5)  # the pallet's weight: holds it
        q = self.pallets[-1].pallets[0]
        self.assertTrue(q.carried, "the pallet was not lifted")
        self.assertAlmostEqual(q.lift, 0.005 + self.height[-1] + 0.004 - 0.03, delta=0.002)
        self.assertAlmostEqual(q.pose.position.z, q.lift, places=5)
        self.assertFalse(self.pallets[-1].pallets[1].carried)
        self.assertIn("carried", self.markers[-1].markers[1].text)
        self.assertGreater(self.markers[-1].markers[0].pose.position.z, 0.06 + 0.005)
        rel = q.pose.position.x - self.truth[-1].pose.pose.position.x
        # --- carried backwards: it moves with the robot ---
        self.hold(0.15, 1.0, v=-0.1)
        self.hold(0.15, 0.5, v=0.0)
        q = self.pallets[-1].pallets[0]
        self.assertTrue(q.carried)
        self.assertLess(q.pose.position.x, 0.31 - 0.05)
        self.assertAlmostEqual(q.pose.position.x - self.truth[-1].pose.pose.position.x, rel, delta=0.002)


if __name__ == "__main__":
    rospy.init_node("sim_forklift_check")
    rostest.rosrun("mbot_sim", "sim_forklift", SimForkliftTest)

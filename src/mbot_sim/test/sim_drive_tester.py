#!/usr/bin/env python3
"""rostest: drive the simulator with known commands and check ground truth, scan and /clock."""
import math
import time
import unittest

import rospy
import rostest
from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus
from geometry_msgs.msg import Twist
from mbot_common import wrap_angle, yaw_from_quaternion
from mbot_msgs.msg import WheelState
from nav_msgs.msg import Odometry
from rosgraph_msgs.msg import Clock
from sensor_msgs.msg import Imu, LaserScan


class SimDriveTest(unittest.TestCase):
    def setUp(self):
        self.truth = []
        self.scans = []
        self.wheel = []
        self.imu = []
        self.clock = []
        rospy.Subscriber("ground_truth/odom", Odometry, self.truth.append)
        rospy.Subscriber("scan", LaserScan, self.scans.append)
        rospy.Subscriber("wheel_state", WheelState, self.wheel.append)
        rospy.Subscriber("imu", Imu, self.imu.append)
        rospy.Subscriber("/clock", Clock, lambda m: self.clock.append(m.clock.to_sec()))
        self.diag = []
        rospy.Subscriber("/diagnostics", DiagnosticArray, self.diag.append)
        self.pub = rospy.Publisher("cmd_vel", Twist, queue_size=10)
        start = time.time()
        while (not self.clock or not self.truth or self.pub.get_num_connections() == 0) and \
                time.time() - start < 30.0:
            time.sleep(0.05)
        self.assertTrue(self.clock, "no /clock from the simulator")
        self.assertTrue(self.truth, "no ground_truth/odom from the simulator")

    def command(self, v, w, seconds):
        """Publishes (v, w) at 20 Hz of simulated time for `seconds` simulated seconds."""
        t = Twist()
        t.linear.x = v
        t.angular.z = w
        end = rospy.Time.now() + rospy.Duration(seconds)
        rate = rospy.Rate(20.0)
        while rospy.Time.now() < end and not rospy.is_shutdown():
            self.pub.publish(t)
            rate.sleep()

    def truth_at(self, t):
        return min(self.truth, key=lambda m: abs(m.header.stamp.to_sec() - t))

    def test_drive(self):
        # Each motion is followed by a stop, and measured once the robot stands still (the
        # motor lag's deficit at the start is made up by coasting at the end).
        t0 = rospy.Time.now().to_sec()
        p0 = self.truth_at(t0).pose.pose
        self.command(0.2, 0.0, 5.0)
        self.command(0.0, 0.0, 1.0)
        t1 = rospy.Time.now().to_sec()
        p1 = self.truth_at(t1).pose.pose
        dist = math.hypot(p1.position.x - p0.position.x, p1.position.y - p0.position.y)
        rospy.loginfo("straight: %.4f m for 1 m", dist)
        self.assertAlmostEqual(dist, 1.0, delta=0.05, msg="straight: %.3f m for 1 m" % dist)
        dyaw = wrap_angle(yaw_from_quaternion(p1.orientation) - yaw_from_quaternion(p0.orientation))
        self.assertLess(abs(dyaw), 0.05)

        # A NaN command is ignored: the node keeps running.
        bad = Twist()
        bad.linear.x = float("nan")
        self.pub.publish(bad)

        self.command(0.0, 1.0, 3.0)
        self.command(0.0, 0.0, 1.0)
        t2 = rospy.Time.now().to_sec()
        turned = 0.0
        prev = None
        for m in self.truth:
            s = m.header.stamp.to_sec()
            if s < t1 or s > t2:
                continue
            y = yaw_from_quaternion(m.pose.pose.orientation)
            if prev is not None:
                turned += wrap_angle(y - prev)
            prev = y
        rospy.loginfo("spin: %.4f rad for 3 rad", turned)
        self.assertAlmostEqual(turned, 3.0, delta=0.15, msg="spin: %.3f rad for 3 rad" % turned)
        p2 = self.truth_at(t2).pose.pose
        self.assertLess(math.hypot(p2.position.x - p1.position.x, p2.position.y - p1.position.y), 0.05)

        # The node is still alive and /clock advances.
        n_clock = len(self.clock)
        rospy.sleep(1.0)
        self.assertGreater(len(self.clock), n_clock, "/clock stopped")
        self.assertGreater(self.clock[-1] - self.clock[0], 10.0)
        self.assertTrue(all(b >= a for a, b in zip(self.clock, self.clock[1:])), "/clock went back")

        # Scans: RPLidar-like shape, +Inf dropouts (REP 117), stamped at the first beam.
        self.assertGreater(len(self.scans), 50)
        inf = 0
        total = 0
        for s in self.scans:
            self.assertEqual(s.header.frame_id, "laser")
            self.assertEqual(len(s.ranges), 360)
            self.assertAlmostEqual(s.angle_min, -math.pi, places=5)
            self.assertAlmostEqual(s.angle_increment, 2.0 * math.pi / 360, places=6)
            self.assertAlmostEqual(s.time_increment, 1.0 / (8.0 * 360), places=8)
            self.assertAlmostEqual(s.scan_time, 0.125, places=6)
            self.assertAlmostEqual(s.range_max, 12.0, places=5)
            for r in s.ranges:
                self.assertFalse(math.isnan(r))
                total += 1
                if math.isinf(r) and r > 0:
                    inf += 1
        self.assertGreater(inf, 0, "no +Inf dropouts")
        self.assertLess(inf / float(total), 0.1)
        stamps = [s.header.stamp.to_sec() for s in self.scans]
        for a, b in zip(stamps, stamps[1:]):
            self.assertAlmostEqual(b - a, 0.125, delta=1e-6)

        # wheel_state at the firmware rate (220 Hz simulated), imu at 200 Hz in imu_link.
        span = self.wheel[-1].header.stamp.to_sec() - self.wheel[0].header.stamp.to_sec()
        self.assertAlmostEqual((len(self.wheel) - 1) / span, 220.0, delta=5.0)
        span = self.imu[-1].header.stamp.to_sec() - self.imu[0].header.stamp.to_sec()
        self.assertAlmostEqual((len(self.imu) - 1) / span, 200.0, delta=5.0)
        self.assertEqual(self.imu[-1].header.frame_id, "imu_link")
        self.assertEqual(self.truth[-1].header.frame_id, "map")
        self.assertEqual(self.truth[-1].child_frame_id, "base_link")
        # Diagnostics: OK at about the speed-up (2x), no contact in the empty arena.
        sims = [st for a in self.diag for st in a.status if st.name.endswith(": simulator")]
        self.assertTrue(sims, "no simulator diagnostics")
        v = {kv.key: kv.value for kv in sims[-1].values}
        self.assertEqual(sims[-1].level, DiagnosticStatus.OK, sims[-1].message)
        self.assertAlmostEqual(float(v["real-time factor"]), 2.0, delta=0.4)
        self.assertEqual(v["contacts"], "0")


    def test_world_map(self):
        # The empty world: a 4 x 4 m arena whose border is occupied and whose start is free.
        from nav_msgs.msg import OccupancyGrid
        m = rospy.wait_for_message("ground_truth/map", OccupancyGrid, timeout=20.0)
        self.assertEqual(m.header.frame_id, "map")
        self.assertAlmostEqual(m.info.resolution, 0.01, places=6)
        w, h = m.info.width, m.info.height
        self.assertEqual(len(m.data), w * h)
        self.assertGreaterEqual(w * m.info.resolution, 4.0)
        self.assertGreaterEqual(h * m.info.resolution, 4.0)
        self.assertEqual(set(m.data), {0, 100})

        def cell(x, y):
            cx = int((x - m.info.origin.position.x) / m.info.resolution)
            cy = int((y - m.info.origin.position.y) / m.info.resolution)
            return m.data[cy * w + cx]
        self.assertEqual(cell(0.0, 0.0), 0, "start pose must be free")
        # Walk from the start to the right: a wall must be met before the grid ends.
        x = 0.0
        while x < m.info.origin.position.x + w * m.info.resolution - 0.011 and cell(x, 0.0) == 0:
            x += 0.01
        self.assertEqual(cell(x, 0.0), 100, "no wall to the right of the start")


if __name__ == "__main__":
    rospy.init_node("sim_drive_tester")
    rostest.rosrun("mbot_sim", "sim_drive", SimDriveTest)

#!/usr/bin/env python3
"""mcl_node with bad input; this test owns /clock (use_sim_time), the tf odom -> base_link and
base_link -> laser, the scans (ray cast in a 4 m x 3 m room) and the map topic.
 - no map yet: scans are dropped with a warning, no pose, global_localization fails, the node lives;
   its diagnostics say ERROR "no map";
 - the map arrives on `map`: poses follow the robot (driving at 0.1 m/s) within 5 cm; the
   `pose_ellipse` marker sits at the pose, in `map`, with the 95 % axes of its covariance; the
   diagnostics say OK "localized" with the scans used counted;
 - NaN / +Inf / -Inf / empty scans, scans with 90 and 720 beams instead of 360, non-finite angle
   fields: the node keeps running, every pose it publishes stays finite and within 5 cm;
 - tf 0.3 s behind the scans (a slow relay, another machine): every scan waits for its odometry
   and is used (a pose for each, within 5 cm);
 - initialpose in the wrong frame, with NaN, or outside the map: ignored;
 - time going backwards by 30 s: the filter resets (a status of the restarted filter: lost, no
   fit mean yet) and tracks again;
 - global_localization then succeeds."""
import math
import time
import unittest

import rospy
import rostest
from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus
from geometry_msgs.msg import PoseWithCovarianceStamped, TransformStamped
from mbot_msgs.msg import LocalizationStatus
from nav_msgs.msg import OccupancyGrid
from rosgraph_msgs.msg import Clock
from sensor_msgs.msg import LaserScan
from std_srvs.srv import Empty
from tf2_msgs.msg import TFMessage
from visualization_msgs.msg import Marker

RES = 0.05


def room_grid():
    g = OccupancyGrid()
    g.header.frame_id = "map"
    g.info.resolution = RES
    g.info.width, g.info.height = 100, 80
    g.info.origin.position.x, g.info.origin.position.y = -0.5, -0.5
    g.info.origin.orientation.w = 1.0
    data = []
    for cy in range(80):
        for cx in range(100):
            x, y = -0.5 + (cx + 0.5) * RES, -0.5 + (cy + 0.5) * RES
            inside = 0 < x < 4 and 0 < y < 3
            wall = -0.1 < x < 4.1 and -0.1 < y < 3.1 and not inside
            box = 2.5 < x < 2.8 and 0.6 < y < 1.2  # breaks the room's symmetry
            data.append(100 if (wall or box) else (0 if inside else -1))
    g.data = data
    return g


def cast(x, y, a):
    """Range to the room walls or the box from (x, y) along a (analytic)."""
    c, s = math.cos(a), math.sin(a)
    best = float("inf")
    for (x0, x1, y0, y1) in ((0, 4, 0, 3),):
        for t in ([(x0 - x) / c, (x1 - x) / c] if abs(c) > 1e-9 else []) + ([(y0 - y) / s, (y1 - y) / s] if abs(s) > 1e-9 else []):
            if t > 1e-9:
                px, py = x + t * c, y + t * s
                if -1e-6 <= px - x0 <= x1 - x0 + 1e-6 and -1e-6 <= py - y0 <= y1 - y0 + 1e-6:
                    best = min(best, t)
    bx0, bx1, by0, by1 = 2.5, 2.8, 0.6, 1.2
    for t in ([(bx0 - x) / c, (bx1 - x) / c] if abs(c) > 1e-9 else []) + ([(by0 - y) / s, (by1 - y) / s] if abs(s) > 1e-9 else []):
        if t > 1e-9:
            px, py = x + t * c, y + t * s
            if bx0 - 1e-6 <= px <= bx1 + 1e-6 and by0 - 1e-6 <= py <= by1 + 1e-6:
                best = min(best, t)
    return best


class BadInputTest(unittest.TestCase):
    def setUp(self):
        rospy.init_node("mcl_bad_input_test")
        self.clock = rospy.Publisher("/clock", Clock, queue_size=10)
        self.tf = rospy.Publisher("/tf", TFMessage, queue_size=50)
        self.tf_static = rospy.Publisher("/tf_static", TFMessage, queue_size=1, latch=True)
        self.scan = rospy.Publisher("scan", LaserScan, queue_size=10)
        self.map = rospy.Publisher("map", OccupancyGrid, queue_size=1, latch=True)
        self.initial = rospy.Publisher("initialpose", PoseWithCovarianceStamped, queue_size=2)
        self.poses, self.status = [], []
        rospy.Subscriber("pose", PoseWithCovarianceStamped, lambda m: self.poses.append(m), queue_size=100)
        self.ellipses = []
        self.diag = []
        rospy.Subscriber("/diagnostics", DiagnosticArray, lambda m: self.diag.append(m), queue_size=100)
        rospy.Subscriber("pose_ellipse", Marker, lambda m: self.ellipses.append(m), queue_size=100)
        rospy.Subscriber("localization_status", LocalizationStatus, lambda m: self.status.append(m), queue_size=100)
        self.t = 100.0
        self.x0 = 1.0  # robot x at t = 100 s; y 1.5, heading 0, drives +x at 0.1 m/s (odom == map)
        self.t_drive0 = 100.0
        self.tf_queue = []  # odom -> base_link not yet published (tick's tf_lag)

    def robot(self):
        return self.x0 + 0.1 * (self.t - self.t_drive0), 1.5, 0.0

    def tick(self, steps, scan_kind="ok", tf_lag=0.0):
        """Advances sim time by steps * 0.05 s; a scan every other step (kind decides what);
        odom -> base_link published `tf_lag` s after its stamp."""
        for k in range(steps):
            self.t += 0.05
            stamp = rospy.Time.from_sec(self.t)
            self.clock.publish(Clock(clock=stamp))
            x, y, a = self.robot()
            tr = TransformStamped()
            tr.header.stamp = stamp
            tr.header.frame_id, tr.child_frame_id = "odom", "base_link"
            tr.transform.translation.x, tr.transform.translation.y = x, y
            tr.transform.rotation.z, tr.transform.rotation.w = math.sin(a / 2), math.cos(a / 2)
            if not hasattr(self, "tf_queue"):  # slam_bad_input_test reuses tick with its own setUp
                self.tf_queue = []
            self.tf_queue.append(tr)
            while self.tf_queue and self.tf_queue[0].header.stamp.to_sec() <= self.t - tf_lag + 1e-6:
                self.tf.publish(TFMessage(transforms=[self.tf_queue.pop(0)]))
            if k % 2 == 1:
                self.scan.publish(self.make_scan(stamp - rospy.Duration(0.05), scan_kind))
            time.sleep(0.02)

    def make_scan(self, stamp, kind):
        n = {"beams90": 90, "beams720": 720, "empty": 0}.get(kind, 360)
        s = LaserScan()
        s.header.stamp = stamp
        s.header.frame_id = "laser"
        s.angle_min = -math.pi
        s.angle_increment = 2 * math.pi / n if n else 0.0
        if kind == "sick180":
            # A SICK-like front laser whose scans alternate between 180 and 181 beams at 1
            # degree (a real log's mix).
            self.sick_odd = not getattr(self, "sick_odd", False)
            n = 181 if self.sick_odd else 180
            s.angle_min, s.angle_increment = -math.pi / 2, math.pi / 180
        s.angle_max = s.angle_min + s.angle_increment * max(n - 1, 0)
        s.range_min, s.range_max = 0.15, 12.0
        x, y, a = self.robot()
        if kind == "nan":
            s.ranges = [float("nan")] * n
        elif kind == "inf":
            s.ranges = [float("inf")] * n
        elif kind == "neginf":
            s.ranges = [float("-inf")] * n
        elif kind == "badangle":
            s.angle_increment = float("nan")
            s.ranges = [1.0] * n
        else:
            s.ranges = [cast(x, y, a + s.angle_min + i * s.angle_increment) for i in range(n)]
            if kind == "mixed":
                for i in range(0, n, 3):
                    s.ranges[i] = float("nan") if i % 2 else float("inf")
        return s

    def check_poses(self, since, first_index=0):
        got = [p for p in self.poses[first_index:] if p.header.stamp.to_sec() > since]
        self.assertGreater(len(got), 3, "no poses since %.2f" % since)
        for p in got:
            q = p.pose.pose
            vals = [q.position.x, q.position.y, q.orientation.z, q.orientation.w] + list(p.pose.covariance)
            self.assertTrue(all(math.isfinite(v) for v in vals), "non-finite pose published")
            t = p.header.stamp.to_sec()
            tx = self.x0 + 0.1 * (t - self.t_drive0)
            self.assertLess(math.hypot(q.position.x - tx, q.position.y - 1.5), 0.05,
                            "pose (%.3f, %.3f) vs truth (%.3f, 1.5) at %.2f" % (q.position.x, q.position.y, tx, t))
        return got

    def diagnostics(self, level, message, timeout=4.0):
        """The latest 'localization' diagnostics status, waiting (while ticking the clock) until
        it has `level` and `message`."""
        end = time.time() + timeout
        last = None
        while time.time() < end:
            for a in reversed(self.diag):
                sts = [x for x in a.status if x.name.endswith(": localization")]
                if sts:
                    last = sts[0]
                    break
            if last is not None and last.level == level and last.message == message:
                return {kv.key: kv.value for kv in last.values}
            self.tick(2)
        self.fail("diagnostics: %s" % (None if last is None else (last.level, last.message)))

    def check_ellipse(self):
        by_stamp = {p.header.stamp: p for p in self.poses}
        pairs = [(m, by_stamp[m.header.stamp]) for m in self.ellipses if m.header.stamp in by_stamp]
        self.assertTrue(pairs, "no pose_ellipse marker with the stamp of a pose")
        m, p = pairs[-1]
        self.assertEqual(m.header.frame_id, "map")
        self.assertEqual(m.type, Marker.CYLINDER)
        self.assertAlmostEqual(m.pose.position.x, p.pose.pose.position.x, places=6)
        self.assertAlmostEqual(m.pose.position.y, p.pose.pose.position.y, places=6)
        c = p.pose.covariance
        a, b, d = c[0], c[1], c[7]
        half = math.hypot((a - d) / 2, b)
        major = 2 * math.sqrt(5.991) * math.sqrt(max(0.0, (a + d) / 2 + half))
        minor = 2 * math.sqrt(5.991) * math.sqrt(max(0.0, (a + d) / 2 - half))
        self.assertAlmostEqual(m.scale.x, max(0.001, major), delta=1e-4)
        self.assertAlmostEqual(m.scale.y, max(0.001, minor), delta=1e-4)
        self.assertGreater(m.scale.x, 0.001, "a tracking cloud has some spread")

    def test_bad_input(self):
        static = TransformStamped()
        static.header.frame_id, static.child_frame_id = "base_link", "laser"
        static.transform.rotation.w = 1.0
        self.tf_static.publish(TFMessage(transforms=[static]))
        time.sleep(1.0)
        # 1. No map.
        self.tick(30)
        self.assertEqual(len(self.poses), 0)
        rospy.wait_for_service("global_localization", 10.0)
        with self.assertRaises(rospy.ServiceException):
            rospy.ServiceProxy("global_localization", Empty)()
        self.diagnostics(DiagnosticStatus.ERROR, "no map")
        # 2. The map arrives.
        self.map.publish(room_grid())
        time.sleep(1.0)
        since = self.t
        self.tick(40)
        self.check_poses(since + 0.5)
        self.check_ellipse()
        v = self.diagnostics(DiagnosticStatus.OK, "localized")
        self.assertGreater(int(v["scans used"]), 10)
        self.assertEqual(v["status"], "localized")
        # 3. Garbage scans, each followed by good ones.
        for kind in ("nan", "inf", "neginf", "empty", "beams90", "beams720", "mixed", "badangle"):
            since = self.t
            self.tick(8, kind)
            self.tick(8)
            got = self.check_poses(since)
            rospy.loginfo("after %s scans: %d poses, last x %.3f", kind, len(got), got[-1].pose.pose.position.x)
        # 3b. tf lags the scans by 0.3 s: each scan waits for it (tf_timeout 0.5 s) and is used.
        since, n_poses = self.t, len(self.poses)
        self.tick(40, tf_lag=0.3)
        self.tick(10)
        got = self.check_poses(since, n_poses)
        self.assertGreaterEqual(len(got), 22, "%d poses from 25 scans behind a lagging tf" % len(got))
        # 4. Bad initial poses are ignored.
        bad = PoseWithCovarianceStamped()
        bad.header.frame_id = "odom"
        bad.pose.pose.position.x, bad.pose.pose.orientation.w = 3.0, 1.0
        self.initial.publish(bad)
        bad.header.frame_id = "map"
        bad.pose.pose.position.x = float("nan")
        self.initial.publish(bad)
        bad.pose.pose.position.x = 50.0
        self.initial.publish(bad)
        time.sleep(0.5)
        since = self.t
        self.tick(16)
        self.check_poses(since)
        # 5. Time goes back by 30 s, and the robot is back at its start, as when a bag loops: the
        # node resets to its ~initial_pose (the start) and tracks again.
        n_status, n_poses = len(self.status), len(self.poses)
        self.t -= 30.0
        self.t_drive0 = self.t
        self.tick(6)
        time.sleep(0.5)
        restarted = [m for m in self.status[n_status:] if m.state == LocalizationStatus.LOST and m.fit_mean == 0.0]
        self.assertTrue(restarted, "no status of a restarted filter after the time jump")
        since = self.t
        self.tick(30)
        self.check_poses(since + 0.5, n_poses)
        # 6. Global localization with a map works.
        rospy.ServiceProxy("global_localization", Empty)()
        time.sleep(0.5)
        self.assertEqual(self.status[-1].state, LocalizationStatus.GLOBAL)
        self.assertEqual(self.status[-1].state_name, "global")


if __name__ == "__main__":
    rostest.rosrun("mbot_localization", "mcl_bad_input", BadInputTest)

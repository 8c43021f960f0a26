#!/usr/bin/env python3
"""Checks mcl_node while bags/maze_turns.bag plays: the published pose against the bag's
/ground_truth/odom (interpolated at each pose's stamp), the status, and map -> odom stamps.
~mode:
  known:  every pose within ~max_error (5 cm) of the ground truth; status localized, and never
          lost once localized.
  global: localized and within ~max_error within ~converge_within (10 s) of the first pose,
          and within ~max_error from then on; never lost once localized.
  slam:   (slam_node) RMS position error below ~max_rms (3 cm) over the drive; the latched map
          arrives with occupied cells; save_map writes a map_server YAML + PGM; `pose_graph`
          (rviz markers) has at least 10 nodes, each within ~max_error of the true track, and
          one chain edge between each pair of consecutive nodes.
  kidnap: (tf_relay shifts the odometry at /kidnap_stamp) the error first exceeds ~kidnap_min_error;
          status lost within ~lost_within (2 s) of the jump, then localized again, every pose
          from ~settle (3 s) after that within ~max_error, and within ~max_error over the last
          ~final_window seconds.
map -> odom is stamped with a scan's stamp plus the node's ~transform_tolerance."""
import bisect
import math
import os
import tempfile
import threading
import unittest

import rospy
import rostest
from geometry_msgs.msg import PoseWithCovarianceStamped
from mbot_common import yaw_from_quaternion
from mbot_msgs.msg import LocalizationStatus
from nav_msgs.msg import OccupancyGrid, Odometry
from sensor_msgs.msg import LaserScan
from std_srvs.srv import Trigger
from tf2_msgs.msg import TFMessage
from visualization_msgs.msg import MarkerArray

GLOBAL, LOCALIZED, LOST = LocalizationStatus.GLOBAL, LocalizationStatus.LOCALIZED, LocalizationStatus.LOST
NAMES = {LocalizationStatus.UNINITIALIZED: "uninitialized", GLOBAL: "global", LOCALIZED: "localized", LOST: "lost"}


class MclBagCheck(unittest.TestCase):
    def setUp(self):
        rospy.init_node("mcl_bag_check", anonymous=True)
        self.mode = rospy.get_param("~mode", "known")
        self.max_error = rospy.get_param("~max_error", 0.05)
        self.lock = threading.Lock()
        self.gt_t, self.gt = [], []
        self.poses = []
        self.status = []
        self.bad_status = []  # messages whose state_name does not match the state constant
        self.scan_stamps = set()
        self.beam_counts = set()
        self.odd_scans = 0  # scans with an Inf or NaN reading
        self.tf_stamps = []
        self.last_msg = rospy.get_time()
        rospy.Subscriber("/ground_truth/odom", Odometry, self.on_gt, queue_size=500)
        rospy.Subscriber("pose", PoseWithCovarianceStamped, self.on_pose, queue_size=100)
        # Published with every estimate (and on every change): a queue that holds a few seconds.
        rospy.Subscriber("localization_status", LocalizationStatus, self.on_status, queue_size=200)
        rospy.Subscriber("scan", LaserScan, self.on_scan, queue_size=50)
        rospy.Subscriber("/tf", TFMessage, self.on_tf, queue_size=500)
        self.graphs = []
        if self.mode == "slam":
            rospy.Subscriber("pose_graph", MarkerArray, self.graphs.append, queue_size=5)

    def on_gt(self, m):
        with self.lock:
            t = m.header.stamp.to_sec()
            if not self.gt_t or t > self.gt_t[-1]:
                self.gt_t.append(t)
                self.gt.append((m.pose.pose.position.x, m.pose.pose.position.y,
                                yaw_from_quaternion(m.pose.pose.orientation)))

    def on_pose(self, m):
        with self.lock:
            self.poses.append((m.header.stamp.to_sec(), m.pose.pose.position.x, m.pose.pose.position.y,
                               yaw_from_quaternion(m.pose.pose.orientation)))

    def on_status(self, m):
        with self.lock:
            if m.state_name != NAMES.get(m.state):
                self.bad_status.append((m.state, m.state_name))
            self.status.append((rospy.get_time(), m.state))

    def on_scan(self, m):
        with self.lock:
            self.scan_stamps.add(round(m.header.stamp.to_sec(), 6))
            self.beam_counts.add(len(m.ranges))
            if any(math.isinf(r) or math.isnan(r) for r in m.ranges):
                self.odd_scans += 1

    def on_tf(self, m):
        with self.lock:
            for t in m.transforms:
                if t.header.frame_id.lstrip("/") == "map" and t.child_frame_id.lstrip("/") == "odom":
                    self.tf_stamps.append(t.header.stamp.to_sec())

    def truth(self, t):
        i = bisect.bisect_left(self.gt_t, t)
        if i <= 0 or i >= len(self.gt_t):
            return None
        a, b = self.gt[i - 1], self.gt[i]
        s = (t - self.gt_t[i - 1]) / (self.gt_t[i] - self.gt_t[i - 1])
        return a[0] + s * (b[0] - a[0]), a[1] + s * (b[1] - a[1])

    def errors(self):
        out = []
        for t, x, y, _ in self.poses:
            g = self.truth(t)
            if g is not None:
                out.append((t, math.hypot(x - g[0], y - g[1])))
        return out

    def test_bag(self):
        duration = rospy.get_param("~bag_duration", 80.0)
        wall_limit = rospy.get_param("~wall_limit", 150.0)
        start = None
        t0 = rospy.Time.now().to_sec()
        import time
        w0 = time.time()
        while not rospy.is_shutdown() and time.time() - w0 < wall_limit:
            time.sleep(0.5)
            with self.lock:
                if self.gt_t and start is None:
                    start = self.gt_t[0]
                if start is not None and self.gt_t and self.gt_t[-1] - start > duration:
                    break
        time.sleep(1.0)
        with self.lock:
            errs = self.errors()
            status = list(self.status)
            bad_status = list(self.bad_status)
            tf_stamps = list(self.tf_stamps)
            scans = set(self.scan_stamps)
            beam_counts, odd_scans = set(self.beam_counts), self.odd_scans
        # ~mixed_scans: the scans must really have come with mixed beam counts and Inf / NaN readings.
        if rospy.get_param("~mixed_scans", False):
            self.assertGreaterEqual(len(beam_counts), 2, "scans with one beam count only: %s" % sorted(beam_counts))
            self.assertGreater(odd_scans, 50, "too few scans with Inf / NaN readings")
        self.assertEqual(bad_status, [], "state_name does not match state")
        self.assertGreater(len(errs), 300, "too few poses with ground truth (%d)" % len(errs))
        tol = rospy.get_param("/%s/transform_tolerance" % rospy.get_param("~node", "mcl_node"))
        matched = sum(1 for s in tf_stamps if round(s - tol, 6) in scans)
        self.assertGreater(len(tf_stamps), 300)
        self.assertGreaterEqual(matched, 0.95 * len(tf_stamps), "map -> odom not stamped scan time + tolerance")
        first = errs[0][0]
        rospy.loginfo("mode %s: %d poses, max error %.4f m, final %.4f m, status %s", self.mode, len(errs),
                      max(e for _, e in errs), errs[-1][1], [NAMES[s] for _, s in self.transitions(status)])
        if self.mode == "known":
            worst = max(e for _, e in errs)
            rms = math.sqrt(sum(e * e for _, e in errs) / len(errs))
            rospy.loginfo("known start: RMS %.4f m, max %.4f m", rms, worst)
            self.assertLess(worst, self.max_error)
            self.assertEqual(status[-1][1], LOCALIZED)
            self.assertNeverLostOnceLocalized(status)
        elif self.mode == "global":
            within = rospy.get_param("~converge_within", 10.0)
            conv = next((t for t, e in errs if e < self.max_error), None)
            self.assertIsNotNone(conv, "never converged")
            rospy.loginfo("global: converged %.2f s after the first pose", conv - first)
            self.assertLess(conv - first, within)
            later = [e for t, e in errs if t >= first + within]
            self.assertLess(max(later), self.max_error)
            self.assertIn(GLOBAL, [s for _, s in status])
            self.assertEqual(status[-1][1], LOCALIZED)
            self.assertNeverLostOnceLocalized(status)
        elif self.mode == "slam":
            rms = math.sqrt(sum(e * e for _, e in errs) / len(errs))
            rospy.loginfo("slam: RMS %.4f m, max %.4f m over %d poses", rms, max(e for _, e in errs), len(errs))
            self.assertLess(rms, rospy.get_param("~max_rms", 0.03))
            m = rospy.wait_for_message("map", OccupancyGrid, timeout=10.0)
            occupied = sum(1 for v in m.data if v > 50)
            rospy.loginfo("slam: map %d x %d, %d occupied cells", m.info.width, m.info.height, occupied)
            self.assertGreater(occupied, 200)
            path = os.path.join(tempfile.mkdtemp(), "slam_map.yaml")
            rospy.set_param("/%s/save_path" % rospy.get_param("~node"), path)
            rospy.wait_for_service("save_map", 10.0)
            res = rospy.ServiceProxy("save_map", Trigger)()
            self.assertTrue(res.success, res.message)
            self.assertTrue(os.path.exists(path) and os.path.exists(path[:-5] + ".pgm"))
            self.assertTrue(self.graphs, "no pose_graph markers")
            by_ns = {x.ns: x for x in self.graphs[-1].markers}
            nodes = by_ns["nodes"].points
            self.assertGreaterEqual(len(nodes), 10)
            self.assertEqual(by_ns["nodes"].header.frame_id, "map")
            with self.lock:
                track = list(self.gt)
            far = max(min(math.hypot(n.x - g[0], n.y - g[1]) for g in track) for n in nodes)
            rospy.loginfo("slam: pose graph %d nodes, %d loop closures, farthest node %.4f m from the true track",
                          len(nodes), len(by_ns["loop_closures"].points) // 2 if "loop_closures" in by_ns else 0, far)
            self.assertLess(far, self.max_error)
            self.assertEqual(len(by_ns["edges"].points), 2 * (len(nodes) - 1))
        elif self.mode == "kidnap":
            k = rospy.get_param("/kidnap_stamp")
            after = [(t, e) for t, e in errs if t > k]
            self.assertGreater(max(e for _, e in after), rospy.get_param("~kidnap_min_error", 0.2), "no kidnapping seen")
            window = rospy.get_param("~final_window", 10.0)
            final = [e for t, e in errs if t > errs[-1][0] - window]
            rec = next((t for t, e in after if e < self.max_error and t > k + 1.0), None)
            rospy.loginfo("kidnap at %.2f: max error after %.3f m, recovered after %s s, final max %.4f m", k,
                          max(e for _, e in after), None if rec is None else "%.2f" % (rec - k), max(final))
            self.assertLess(max(final), self.max_error)
            rospy.loginfo("kidnap: status after the kidnapping %s",
                          [(round(t - k, 2), NAMES[s]) for t, s in self.transitions([x for x in status if x[0] > k])])
            lost_within = rospy.get_param("~lost_within", 2.0)
            lost = next((t for t, s in status if t > k and s == LOST), None)
            self.assertIsNotNone(lost, "status never went lost after the kidnapping")
            self.assertLess(lost - k, lost_within, "lost %.2f s after the kidnapping" % (lost - k))
            self.assertEqual(status[[t for t, _ in status].index(lost) - 1][1], LOCALIZED,
                             "not localized before the kidnapping")
            back = next((t for t, s in status if t > lost and s == LOCALIZED), None)
            self.assertIsNotNone(back, "never localized again after the kidnapping")
            settle = rospy.get_param("~settle", 3.0)
            later = [e for t, e in errs if t > back + settle]
            self.assertGreater(len(later), 20, "too few poses after the recovery")
            rospy.loginfo("kidnap: lost %.2f s after the jump, localized again after %.2f s; max error from %.1f s "
                          "after that %.4f m", lost - k, back - k, settle, max(later))
            self.assertLess(max(later), self.max_error)

    @staticmethod
    def transitions(status):
        """The (time, state) entries where the state changed (the topic repeats it with each estimate)."""
        return [(t, s) for i, (t, s) in enumerate(status) if i == 0 or status[i - 1][1] != s]

    def assertNeverLostOnceLocalized(self, status):
        states = [s for _, s in status]
        self.assertIn(LOCALIZED, states)
        after = states[states.index(LOCALIZED):]
        self.assertNotIn(LOST, after, "status went lost after localizing: %s" %
                         [NAMES[s] for _, s in self.transitions(status)])


if __name__ == "__main__":
    rostest.rosrun("mbot_localization", "mcl_bag_check", MclBagCheck)

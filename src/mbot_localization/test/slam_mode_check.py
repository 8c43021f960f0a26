#!/usr/bin/env python3
"""rostest of set_slam_mode (slam_node) while bags/maze_turns.bag plays (5x, its clock). The
SLAM map frame is the bag's ground-truth frame (both start at the first odometry pose), and so
is bags/maze_world.yaml, the simulator's world.

Bag time (s after the first ground truth), and what is checked:
- 0-15: full SLAM; `slam_mode` is "full".
- 15: refused, nothing changed (slam_mode stays "full"): an unknown mode, a map file that does
  not exist, an initial_pose that is not three numbers. Then localization_only on "the map built
  so far" is accepted: slam_mode "localization_only", every map published after it has the same
  data (frozen), localization_status is published and LOCALIZED at 20 s.
- 20: localization_only on maze_world.yaml (same frame: no initial_pose): the published map has
  the file's size.
- 45: localization_only on that file with initial_pose = the true pose + (3 cm, -3 cm, 0.03 rad).
- 60: full SLAM again: slam_mode "full", a new map with fewer known cells than the world's.
Every pose more than 3 s (bag time) after a switch is within 5 cm of the ground truth (the map
built by 15 s covers the route until 20 s only)."""
import bisect
import math
import os
import threading
import time
import unittest

import rospkg
import rospy
import rostest
from geometry_msgs.msg import PoseWithCovarianceStamped
from mbot_common import yaw_from_quaternion
from mbot_msgs.msg import LocalizationStatus
from mbot_msgs.srv import SetSlamMode, SetSlamModeRequest
from nav_msgs.msg import OccupancyGrid, Odometry
from std_msgs.msg import String

MAX_ERROR = 0.05
WORLD = os.path.normpath(os.path.join(rospkg.RosPack().get_path("mbot_localization"), "..", "..", "bags", "maze_world.yaml"))


class SlamModeCheck(unittest.TestCase):
    def setUp(self):
        rospy.init_node("slam_mode_check")
        self.lock = threading.Lock()
        self.gt_t, self.gt = [], []
        self.poses, self.maps, self.modes, self.status = [], [], [], []
        rospy.Subscriber("/ground_truth/odom", Odometry, self.on_gt, queue_size=500)
        rospy.Subscriber("pose", PoseWithCovarianceStamped, self.on_pose, queue_size=100)
        rospy.Subscriber("map", OccupancyGrid, lambda m: self.add(self.maps, (rospy.get_time(), m)), queue_size=5)
        rospy.Subscriber("slam_mode", String, lambda m: self.add(self.modes, m.data), queue_size=10)
        rospy.Subscriber("localization_status", LocalizationStatus, lambda m: self.add(self.status, m), queue_size=100)
        rospy.wait_for_service("set_slam_mode", 20.0)
        self.set_mode = rospy.ServiceProxy("set_slam_mode", SetSlamMode)

    def add(self, lst, item):
        with self.lock:
            lst.append(item)

    def on_gt(self, m):
        with self.lock:
            t = m.header.stamp.to_sec()
            if not self.gt_t or t > self.gt_t[-1]:
                self.gt_t.append(t)
                self.gt.append((m.pose.pose.position.x, m.pose.pose.position.y,
                                yaw_from_quaternion(m.pose.pose.orientation)))

    def on_pose(self, m):
        with self.lock:
            self.poses.append((m.header.stamp.to_sec(), m.pose.pose.position.x, m.pose.pose.position.y))

    def truth(self, t):
        i = bisect.bisect_left(self.gt_t, t)
        if i <= 0 or i >= len(self.gt_t):
            return None
        a, b = self.gt[i - 1], self.gt[i]
        s = (t - self.gt_t[i - 1]) / (self.gt_t[i] - self.gt_t[i - 1])
        return a[0] + s * (b[0] - a[0]), a[1] + s * (b[1] - a[1]), a[2] + s * math.atan2(math.sin(b[2] - a[2]), math.cos(b[2] - a[2]))

    def wait_bag(self, t):
        """Until the ground truth is t s past its first message (wall limit 60 s)."""
        end = time.time() + 60.0
        while time.time() < end and not rospy.is_shutdown():
            with self.lock:
                if self.gt_t and self.gt_t[-1] - self.gt_t[0] >= t:
                    return self.gt_t[-1]
            time.sleep(0.05)
        self.fail("the bag did not reach %.0f s" % t)

    def call(self, mode, map_file="", initial_pose=""):
        return self.set_mode(SetSlamModeRequest(mode=mode, map_file=map_file, initial_pose=initial_pose))

    def wait_mode(self, name):
        end = time.time() + 3.0
        while time.time() < end:
            with self.lock:
                if self.modes and self.modes[-1] == name:
                    return
            time.sleep(0.02)
        self.fail("slam_mode is not %s: %s" % (name, self.modes[-3:]))

    def test_switches(self):
        self.wait_mode("full")
        self.wait_bag(15.0)
        # Refusals change nothing.
        for req, why in ((("mapping",), "mode must be"), (("localization_only", "/nonexistent/map.yaml"), "cannot load"),
                         (("localization_only", "", "1 2"), "initial_pose must be")):
            res = self.call(*req)
            self.assertFalse(res.success, res.message)
            self.assertIn(why, res.message)
        time.sleep(0.2)
        self.assertEqual(self.modes[-1], "full")
        switches = []
        t = self.wait_bag(15.0)
        t_call = rospy.get_time()
        res = self.call("localization_only")
        self.assertTrue(res.success, res.message)
        self.assertIn("the map built so far", res.message)
        switches.append(t)
        self.wait_mode("localization_only")
        self.wait_bag(20.0)
        with self.lock:
            # The switch publishes the frozen map once; a map of full SLAM published just before
            # it may still arrive after the call: left out when it differs and came at once.
            frozen = [(w, m) for w, m in self.maps if w >= t_call]
            status = list(self.status)
        if len(frozen) >= 2 and frozen[0][1].data != frozen[-1][1].data and frozen[0][0] < t_call + 0.3:
            frozen = frozen[1:]
        frozen = [m for _, m in frozen]
        self.assertGreaterEqual(len(frozen), 1, "no map after the switch")
        self.assertTrue(all(m.data == frozen[0].data for m in frozen), "the map changed in localization_only")
        self.assertTrue(status, "no localization_status in localization_only")
        self.assertEqual(status[-1].state, LocalizationStatus.LOCALIZED, status[-1])
        # The world's map file, in the same frame.
        t = self.wait_bag(20.0)
        n_maps = len(self.maps)
        res = self.call("localization_only", WORLD)
        self.assertTrue(res.success, res.message)
        self.assertIn(WORLD, res.message)
        switches.append(t)
        with open(WORLD[:-5] + ".pgm", "rb") as f:
            f.readline()
            line = f.readline()
            while line.startswith(b"#"):
                line = f.readline()
            width, height = (int(v) for v in line.split())
        self.wait_bag(25.0)
        with self.lock:
            after = [m for _, m in self.maps[n_maps:]]
        self.assertTrue(after, "no map after the switch to the file")
        # The published map is at slam_node's resolution (0.05 m) over the file's extent.
        res_m = after[-1].info.resolution
        self.assertAlmostEqual(after[-1].info.width * res_m, width * 0.01, delta=2 * res_m)
        self.assertAlmostEqual(after[-1].info.height * res_m, height * 0.01, delta=2 * res_m)
        # A given initial pose, 3 cm and 0.03 rad off.
        t = self.wait_bag(45.0)
        with self.lock:
            gx, gy, gth = self.gt[-1]
        res = self.call("localization_only", WORLD, "%.4f %.4f %.4f" % (gx + 0.03, gy - 0.03, gth + 0.03))
        self.assertTrue(res.success, res.message)
        self.assertIn("starting at (", res.message)
        switches.append(t)
        # Full SLAM again.
        t = self.wait_bag(60.0)
        n_maps = len(self.maps)
        res = self.call("full")
        self.assertTrue(res.success, res.message)
        switches.append(t)
        self.wait_mode("full")
        self.wait_bag(80.0)
        with self.lock:
            new_maps = [m for _, m in self.maps[n_maps:]]
            poses = list(self.poses)
            world_map = after[-1]
        self.assertTrue(new_maps, "no map after switching back to full SLAM")
        known = lambda m: sum(1 for v in m.data if v >= 0)  # noqa: E731
        self.assertLess(known(new_maps[0]), known(world_map), "full SLAM did not start a new map")
        errs = []
        for ts, x, y in poses:
            g = self.truth(ts)
            if g is None or any(s <= ts < s + 3.0 for s in switches):
                continue
            errs.append((ts - self.gt_t[0], math.hypot(x - g[0], y - g[1])))
        self.assertGreater(len(errs), 300)
        worst = max(errs, key=lambda e: e[1])
        bins = {}
        for t_, e in errs:
            bins[int(t_ // 2) * 2] = max(bins.get(int(t_ // 2) * 2, 0.0), e)
        rospy.loginfo("slam_mode: %d poses, worst %.4f m at %.1f s; max error per 2 s of bag time: %s", len(errs),
                      worst[1], worst[0], ", ".join("%d: %.3f" % kv for kv in sorted(bins.items())))
        self.assertLess(worst[1], MAX_ERROR, "pose error %.3f m at bag time %.1f s" % (worst[1], worst[0]))
        for a, b in ((0, 15), (15, 20), (20, 45), (45, 60), (60, 80)):
            self.assertTrue([e for t_, e in errs if a < t_ < b], "no poses between %d and %d s" % (a, b))


if __name__ == "__main__":
    rostest.rosrun("mbot_localization", "slam_mode", SlamModeCheck)

#!/usr/bin/env python3
"""rostest checker of planner_bag.test: planner_node on a map that mapping_node builds from
bags/maze_turns.bag while the bag plays.

- Before the robot has seen `~unseen_goal`, a plan there fails with GOAL_NOT_SAFE or NO_PATH
  (unknown cells are obstacles), never with a path.
- Every `~period` seconds of bag time, `plan_path` from the robot's pose (tf) to `~home`:
  every one is found; it starts within `~max_start_offset` of the robot's true position and ends
  at home; every point along it (sampled every 1 cm) is at least `~min_true_clearance` from the
  nearest wall of the *true* world (`/world/map`, the occupied cell centres); the plans were made
  on at least `~min_map_versions` different maps.
- The last plan (from where the bag ends, across the whole maze) takes the same route as a second
  planner_node on the true world (`/world/plan_path`) from the same start: the lengths within a
  factor `~max_length_ratio`.
"""
import math
import statistics
import sys
import time
import unittest

import numpy as np
import rospy
import rostest
from geometry_msgs.msg import PoseStamped
from mbot_msgs.msg import PlanStatus
from mbot_msgs.srv import PlanPath, PlanPathRequest
from nav_msgs.msg import OccupancyGrid, Odometry


def pose_stamped(x, y, frame="map"):
    p = PoseStamped()
    p.header.frame_id = frame
    p.pose.position.x, p.pose.position.y = x, y
    p.pose.orientation.w = 1.0
    return p


def path_points(plan):
    return [(q.pose.position.x, q.pose.position.y) for q in plan.poses]


def path_length(points):
    return sum(math.hypot(b[0] - a[0], b[1] - a[1]) for a, b in zip(points, points[1:]))


class PlannerOnBag(unittest.TestCase):
    def setUp(self):
        self.home = rospy.get_param("~home", [0.0, 0.0])
        self.unseen = rospy.get_param("~unseen_goal", [2.4, -1.2])
        self.period = rospy.get_param("~period", 1.0)
        self.min_clear = rospy.get_param("~min_true_clearance", 0.09)
        self.max_start_offset = rospy.get_param("~max_start_offset", 0.35)
        self.min_versions = rospy.get_param("~min_map_versions", 10)
        self.max_ratio = rospy.get_param("~max_length_ratio", 1.1)
        self.walls = None
        self.gt = None
        self.gt_wall = None
        self.map_version = 0
        rospy.Subscriber("world/map", OccupancyGrid, self.on_world)
        rospy.Subscriber("map", OccupancyGrid, self.on_map)
        rospy.Subscriber("ground_truth/odom", Odometry, self.on_gt)

    def on_world(self, m):
        data = np.array(m.data, dtype=np.int16).reshape(m.info.height, m.info.width)
        ys, xs = np.nonzero(data >= 50)
        res = m.info.resolution
        self.walls = np.column_stack([m.info.origin.position.x + (xs + 0.5) * res,
                                      m.info.origin.position.y + (ys + 0.5) * res])

    def on_map(self, _m):
        self.map_version += 1

    def on_gt(self, m):
        self.gt = (m.pose.pose.position.x, m.pose.pose.position.y)
        self.gt_wall = time.monotonic()

    def true_clearance(self, points):
        """Smallest distance from the polyline (sampled every 1 cm) to a true wall cell centre."""
        samples = []
        for a, b in zip(points, points[1:]):
            n = max(1, int(math.ceil(math.hypot(b[0] - a[0], b[1] - a[1]) / 0.01)))
            samples.extend((a[0] + (b[0] - a[0]) * k / n, a[1] + (b[1] - a[1]) * k / n) for k in range(n))
        samples.append(points[-1])
        best = float("inf")
        for x, y in samples:
            best = min(best, float(np.min((self.walls[:, 0] - x) ** 2 + (self.walls[:, 1] - y) ** 2)))
        return math.sqrt(best)

    def wait_for(self, cond, timeout, what):
        # Wall time: the bag's clock stops when it ends (and has not started before it plays).
        end = time.monotonic() + timeout
        while not rospy.is_shutdown() and not cond():
            self.assertLess(time.monotonic(), end, "timed out waiting for %s" % what)
            time.sleep(0.05)

    def test_plans_while_the_map_grows(self):
        self.wait_for(lambda: self.walls is not None and self.gt is not None and self.map_version > 0, 60.0,
                      "the world map, ground truth and the first map")
        rospy.wait_for_service("plan_path", 30.0)
        rospy.wait_for_service("world/plan_path", 30.0)
        plan = rospy.ServiceProxy("plan_path", PlanPath)
        world_plan = rospy.ServiceProxy("world/plan_path", PlanPath)

        # Once the first scans have mapped the start (a plan home is found), a goal in space not
        # yet seen: refused with a reason, no path.
        self.wait_for(lambda: plan(PlanPathRequest(start=PoseStamped(), goal=pose_stamped(*self.home))).status.found,
                      30.0, "a first plan home")
        r = plan(PlanPathRequest(start=PoseStamped(), goal=pose_stamped(*self.unseen)))
        rospy.loginfo("planner_bag: unseen goal %s: %s (%s)", self.unseen, r.status.error_name, r.status.message)
        self.assertFalse(r.status.found)
        self.assertIn(r.status.error, (PlanStatus.GOAL_NOT_SAFE, PlanStatus.NO_PATH), r.status)
        self.assertEqual(len(r.plan.poses), 0)

        results = []  # (robot true position, points, status, map version)
        next_t = rospy.Time.now()
        # Until the bag has ended: its ground truth silent for 2 s of wall time.
        while not rospy.is_shutdown() and time.monotonic() - self.gt_wall < 2.0:
            if rospy.Time.now() < next_t:
                time.sleep(0.02)
                continue
            next_t = rospy.Time.now() + rospy.Duration(self.period)
            robot = self.gt
            version = self.map_version
            r = plan(PlanPathRequest(start=PoseStamped(), goal=pose_stamped(*self.home)))
            results.append((robot, path_points(r.plan), r.status, version))
        self.assertGreater(len(results), 15, "too few plans: did the bag play?")

        failed = [(robot, s.error_name, s.message) for robot, _p, s, _v in results if not s.found]
        self.assertEqual(failed, [], "plans home that failed")
        worst = float("inf")
        for robot, points, status, _v in results:
            self.assertGreaterEqual(len(points), 2)
            self.assertLess(math.hypot(points[0][0] - robot[0], points[0][1] - robot[1]), self.max_start_offset,
                            "the plan starts at %s, the robot is at %s" % (points[0], robot))
            self.assertLess(math.hypot(points[-1][0] - self.home[0], points[-1][1] - self.home[1]), 0.05)
            clear = self.true_clearance(points)
            worst = min(worst, clear)
            self.assertGreaterEqual(clear, self.min_clear, "a plan from %s passes %.3f m from a true wall" % (robot, clear))
        versions = len(set(v for _r, _p, _s, v in results))
        self.assertGreaterEqual(versions, self.min_versions, "the map hardly changed")

        # The last plan against the plan on the true world from the same start.
        _robot, points, status, _v = results[-1]
        ref = world_plan(PlanPathRequest(start=pose_stamped(*points[0]), goal=pose_stamped(*self.home)))
        self.assertTrue(ref.status.found, ref.status)
        ours, best = path_length(points), path_length(path_points(ref.plan))
        times = [s.time_ms for _r, _p, s, _v in results]
        rospy.loginfo("planner_bag: %d plans home on %d map versions, all found; min true clearance %.3f m; "
                      "planning time median %.1f ms, max %.1f ms; last plan %.2f m, on the true world %.2f m (x%.3f)",
                      len(results), versions, worst, statistics.median(times), max(times), ours, best, ours / best)
        # The same route as on the true world: A* minimises length plus a clearance cost, so on the
        # two grids (0.05 m mapped, 0.01 m true) the lengths differ by a few per cent either way.
        self.assertLessEqual(ours, self.max_ratio * best)
        self.assertGreaterEqual(ours, best / self.max_ratio)


if __name__ == "__main__":
    rospy.init_node("planner_bag_check")
    rostest.rosrun("mbot_planner", "planner_bag", PlannerOnBag, sys.argv)

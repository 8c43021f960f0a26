#!/usr/bin/env python3
"""rostest checker for explore_node: waits for COMPLETE or FAILED on exploration_status and
asserts the outcome: COMPLETE, the share of the reachable area the map knows, coverage of the reachable area (ground_truth/map, the definition
of mbot_explore's coverage(): floor cells whose centre is >= robot_radius from every wall
centre, 8-connected to the start, plus one robot radius around them) by the final `map`, the
ground-truth home error, no ground_truth/collision, and the saved map file."""
import math
import os
import sys
import unittest

import numpy as np
import rospy
import rostest
from mbot_msgs.msg import ExplorationStatus
from nav_msgs.msg import OccupancyGrid, Odometry
from scipy import ndimage
from std_msgs.msg import Bool

NAMES = {0: "IN_PROGRESS", 1: "RETURNING_HOME", 2: "COMPLETE", 3: "FAILED", 4: "IDLE"}


def grid_array(msg):
    return np.array(msg.data, dtype=np.int16).reshape(msg.info.height, msg.info.width)


def coverage(world, slam_map, start, radius):
    w = grid_array(world)
    res = world.info.resolution
    ox, oy = world.info.origin.position.x, world.info.origin.position.y
    free = (w >= 0) & (w < 50)
    dist = ndimage.distance_transform_edt(free) * res  # centre to the nearest wall centre
    centres = dist >= radius - 1e-6
    labels, _ = ndimage.label(centres, structure=np.ones((3, 3)))
    sx, sy = int(math.floor((start[0] - ox) / res)), int(math.floor((start[1] - oy) / res))
    lab = labels[sy, sx]
    if lab == 0:
        return None, 0
    reach = labels == lab
    near = ndimage.distance_transform_edt(~reach) * res <= radius + 1e-6
    area = near & free
    m = grid_array(slam_map)
    mres = slam_map.info.resolution
    mox, moy = slam_map.info.origin.position.x, slam_map.info.origin.position.y
    ys, xs = np.nonzero(area)
    wx, wy = ox + (xs + 0.5) * res, oy + (ys + 0.5) * res
    mx, my = np.floor((wx - mox) / mres).astype(int), np.floor((wy - moy) / mres).astype(int)
    inside = (mx >= 0) & (my >= 0) & (mx < m.shape[1]) & (my < m.shape[0])
    covered = np.zeros(len(xs), dtype=bool)
    v = m[my[inside], mx[inside]]
    covered[inside] = (v >= 0) & (v < 50)
    unknown = int(np.count_nonzero(v < 0))
    occupied = int(np.count_nonzero(v >= 50))
    rospy.loginfo("explore_check: reachable cells %d: covered %d, unknown in the map %d, occupied in the map %d, "
                  "outside the map %d", len(xs), int(covered.sum()), unknown, occupied,
                  int(np.count_nonzero(~inside)))
    if os.environ.get("EXPLORE_CHECK_DUMP"):
        np.save(os.environ["EXPLORE_CHECK_DUMP"] + "_area.npy", area)
        np.save(os.environ["EXPLORE_CHECK_DUMP"] + "_map.npy", m)
    known = np.zeros(len(xs), dtype=bool)
    known[inside] = v >= 0
    return covered.mean(), len(xs), known.mean()


class ExploreCheck(unittest.TestCase):
    def test_explore(self):
        timeout = rospy.get_param("~timeout", 300.0)
        min_cov = rospy.get_param("~min_coverage", 0.95)
        max_home = rospy.get_param("~max_home_error", 0.10)
        radius = rospy.get_param("~robot_radius", 0.1)
        saved = rospy.get_param("~saved_map", "")
        state = {"status": None, "collision": False, "gt": None, "start": None, "world": None, "map": None}

        def on_status(m):
            state["status"] = m

        def on_collision(m):
            state["collision"] = state["collision"] or m.data

        def on_gt(m):
            p = (m.pose.pose.position.x, m.pose.pose.position.y)
            state["gt"] = p
            if state["start"] is None:
                state["start"] = p

        rospy.Subscriber("exploration_status", ExplorationStatus, on_status)
        rospy.Subscriber("ground_truth/collision", Bool, on_collision)
        rospy.Subscriber("ground_truth/odom", Odometry, on_gt)
        rospy.Subscriber("ground_truth/map", OccupancyGrid, lambda m: state.update(world=m))
        rospy.Subscriber("map", OccupancyGrid, lambda m: state.update(map=m))
        deadline = rospy.Time.now() + rospy.Duration(timeout)
        last = None
        while not rospy.is_shutdown() and rospy.Time.now() < deadline:
            s = state["status"]
            if s is not None and s.state != last:
                rospy.loginfo("explore_check: %s (%s)", NAMES.get(s.state), s.reason)
                last = s.state
            if s is not None and s.state in (ExplorationStatus.COMPLETE, ExplorationStatus.FAILED):
                break
            rospy.sleep(0.2)
        s = state["status"]
        self.assertIsNotNone(s, "no exploration_status")
        self.assertEqual(NAMES.get(s.state), "COMPLETE", "ended %s: %s" % (NAMES.get(s.state), s.reason))
        rospy.sleep(1.5)  # the last map publication
        self.assertIsNotNone(state["world"], "no ground_truth/map")
        self.assertIsNotNone(state["map"], "no map")
        cov, cells, known = coverage(state["world"], state["map"], state["start"], radius)
        home = math.hypot(state["gt"][0] - state["start"][0], state["gt"][1] - state["start"][1])
        rospy.loginfo("explore_check: known %.4f, coverage %.4f of %d cells, home error %.3f m, %.1f s sim, %.2f m, "
                      "%d switches, %d blacklisted", known, cov, cells, home, s.elapsed_s, s.distance_m,
                      s.target_switches, s.frontiers_blacklisted)
        print("explore_check: coverage %.4f, home error %.3f m, elapsed %.1f s, distance %.2f m, switches %d, "
              "blacklisted %d" % (cov, home, s.elapsed_s, s.distance_m, s.target_switches, s.frontiers_blacklisted))
        self.assertFalse(state["collision"], "ground_truth/collision")
        self.assertGreaterEqual(cov, min_cov)
        self.assertGreaterEqual(known, rospy.get_param("~min_known", 0.99))
        self.assertLess(home, max_home)
        if saved:
            self.assertTrue(os.path.exists(saved), "map not saved to %s" % saved)


if __name__ == "__main__":
    rospy.init_node("explore_check")
    rostest.rosrun("mbot_explore", "explore_check", ExploreCheck, sys.argv)

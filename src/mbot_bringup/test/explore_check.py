#!/usr/bin/env python3
"""rostest checker for explore_node: waits for COMPLETE or FAILED on exploration_status and
asserts the outcome: COMPLETE, the coverage of the reachable area (ground_truth/map) by the
final `map` and the share of it the map knows, both from mbot_explore's explore_eval (the
definition of coverage(): floor cells whose centre is >= robot_radius from every wall centre,
8-connected to the start, plus one robot radius around them, less the band within one map cell
of a wall), the ground-truth home error, no ground_truth/collision, and the saved map file."""
import math
import os
import subprocess
import sys
import tempfile
import unittest

import rospy
import rostest
from mbot_msgs.msg import ExplorationStatus
from mbot_bringup.exploration_report import coverage_command, parse_coverage_output, write_map_pgm_yaml
from nav_msgs.msg import OccupancyGrid, Odometry
from std_msgs.msg import Bool

NAMES = {0: "IN_PROGRESS", 1: "RETURNING_HOME", 2: "COMPLETE", 3: "FAILED", 4: "IDLE"}


def coverage(world, slam_map, start, radius):
    """(coverage, known share, the tool's JSON) of `slam_map` against `world` from
    mbot_explore's explore_eval (the one implementation of the metric), via PGM+YAML files."""
    tmp = tempfile.mkdtemp(prefix="explore_check_")
    paths = []
    for name, m in (("world", world), ("map", slam_map)):
        path = os.path.join(tmp, name + ".yaml")
        o = m.info.origin.position
        write_map_pgm_yaml(path, m.info.width, m.info.height, m.info.resolution, (o.x, o.y, 0.0), m.data)
        paths.append(path)
    out = subprocess.run(coverage_command(paths[0], paths[1], start, radius), capture_output=True, text=True, timeout=120)
    if out.returncode != 0:
        raise AssertionError("explore_eval failed: %s" % out.stderr.strip())
    cov, obj = parse_coverage_output(out.stdout)
    rospy.loginfo("explore_check: explore_eval %s", out.stdout.strip())
    return cov, obj["known"], obj


class ExploreCheck(unittest.TestCase):
    def test_explore(self):
        timeout = rospy.get_param("~timeout", 300.0)
        min_cov = rospy.get_param("~min_coverage", 0.95)
        max_home = rospy.get_param("~max_home_error", 0.10)
        radius = rospy.get_param("~robot_radius", 0.1)
        saved = rospy.get_param("~saved_map", "")
        expect = rospy.get_param("~expect", "COMPLETE")
        expect_reason = rospy.get_param("~expect_reason", "")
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
        self.assertEqual(NAMES.get(s.state), expect, "ended %s: %s" % (NAMES.get(s.state), s.reason))
        self.assertIn(expect_reason, s.reason)
        if expect != "COMPLETE":  # a failed run: it must have stopped safely where it was
            rospy.sleep(1.0)
            home = math.hypot(state["gt"][0] - state["start"][0], state["gt"][1] - state["start"][1])
            print("explore_check: %s (%s), %.3f m from the start" % (expect, s.reason, home))
            self.assertFalse(state["collision"], "ground_truth/collision")
            self.assertLess(home, max_home)
            return
        rospy.sleep(1.5)  # the last map publication
        self.assertIsNotNone(state["world"], "no ground_truth/map")
        self.assertIsNotNone(state["map"], "no map")
        cov, known, obj = coverage(state["world"], state["map"], state["start"], radius)
        cells = int(round(obj["reachable_area_m2"] / state["world"].info.resolution ** 2))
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
    rostest.rosrun("mbot_bringup", "explore_check", ExploreCheck, sys.argv)

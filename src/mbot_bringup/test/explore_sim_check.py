#!/usr/bin/env python3
"""rostest: waits (wall ~wait s) for a fresh ~output/report.json of explore_sim.launch and
checks the run: COMPLETE, coverage >= ~min_coverage, home error < ~max_home_error, no
collision, minimum wall clearance >= ~min_clearance; map, world and path files exist."""
import json
import os
import time
import unittest

import rospy
import rostest


class ExploreSim(unittest.TestCase):
    def test_exploration_completes_safely(self):
        rospy.init_node("explore_sim_check")
        out = rospy.get_param("~output")
        wait = rospy.get_param("~wait", 400.0)
        path = os.path.join(out, "report.json")
        t0 = time.time()
        report = None
        while time.time() - t0 < wait and not rospy.is_shutdown():
            if os.path.exists(path) and os.path.getmtime(path) >= t0 - 1.0:
                time.sleep(0.5)  # written in one go; let it close
                report = json.load(open(path))
                break
            time.sleep(1.0)
        self.assertIsNotNone(report, "no report.json in %s after %.0f s" % (out, wait))
        msg = json.dumps(report)
        self.assertEqual(report["status"], "COMPLETE", msg)
        self.assertIsNotNone(report["coverage"], "coverage unknown: " + msg)
        self.assertGreaterEqual(report["coverage"], rospy.get_param("~min_coverage", 0.95), msg)
        self.assertLess(report["home_error_m"], rospy.get_param("~max_home_error", 0.10), msg)
        self.assertEqual(report["collisions"], 0, msg)
        self.assertGreaterEqual(report["min_wall_clearance_m"], rospy.get_param("~min_clearance", 0.09), msg)
        self.assertGreater(report["distance_m"], 1.0, msg)
        self.assertIsNotNone(report["slam_rms_m"], msg)
        for name in ("map.yaml", "map.pgm", "world.yaml", "path.csv"):
            self.assertTrue(os.path.exists(os.path.join(out, name)), name)
        with open(os.path.join(out, "path.csv")) as f:
            self.assertEqual(f.readline().strip(), "t,x,y,theta,gt_x,gt_y,gt_theta")
            self.assertGreater(sum(1 for _ in f), 50)


if __name__ == "__main__":
    rostest.rosrun("mbot_bringup", "explore_sim_check", ExploreSim)

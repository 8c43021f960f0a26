#!/usr/bin/env python3
"""rostest checker for event2_sim.launch (exit_when_done false): waits for OUTPUT/report.json
and asserts the event: COMPLETE; the exploration COMPLETE; every cone of the world registered
(its colour, within ~max_cone_error of the true one) and written to cones.yaml in rainbow order;
a random start away from home and a global localization; every cone visited in rainbow order,
the robot (ground truth) within 0.3 m of the true cone and facing it (~max_facing_error); back
within ~max_return_error of the random start; no collision."""
import os
import unittest

import rospy
import rostest
import yaml

from mbot_bringup.event2 import RAINBOW
from mbot_bringup.exploration_report import wait_for_report


class Event2Check(unittest.TestCase):
    def test_event2(self):
        out = rospy.get_param("~output")
        timeout = float(rospy.get_param("~timeout", 700.0))
        r = wait_for_report(os.path.join(out, "report.json"), timeout)
        self.assertIsNotNone(r, "no report.json after %.0f s" % timeout)
        rospy.loginfo("event2_check: %s", r)
        self.assertEqual(r["status"], "COMPLETE", r["reason"])
        self.assertEqual(r["exploration"]["status"], "COMPLETE")
        n = r["cones_in_world"]
        self.assertGreaterEqual(n, 1)
        self.assertEqual(r["cones_found"], n)
        colours = [c["colour"] for c in r["cones"]]
        self.assertEqual(colours, sorted(colours, key=RAINBOW.index))
        max_cone = float(rospy.get_param("~max_cone_error", 0.05))
        for c in r["cones"]:
            self.assertLess(c["error_m"], max_cone, c)
        saved = yaml.safe_load(open(os.path.join(out, "cones.yaml")))
        self.assertEqual([c["colour"] for c in saved["cones"]], colours)
        self.assertIsNotNone(r["start"])
        self.assertIsNotNone(r["localization_time_s"])
        self.assertEqual([v["colour"] for v in r["visits"]], colours)
        max_facing = float(rospy.get_param("~max_facing_error", 0.3))
        for v in r["visits"]:
            self.assertTrue(v["completed"], v)
            self.assertTrue(v["within_visit_radius"], v)
            self.assertLess(v["distance_to_cone_m"], 0.3, v)
            self.assertLess(v["facing_error_rad"], max_facing, v)
        self.assertLess(r["return_error_m"], float(rospy.get_param("~max_return_error", 0.1)))
        self.assertEqual(r["collisions"], 0)


if __name__ == "__main__":
    rospy.init_node("event2_check")
    rostest.rosrun("mbot_bringup", "event2_check", Event2Check)

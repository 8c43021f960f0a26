#!/usr/bin/env python3
"""rostest checker for event1_sim.launch (exit_when_done false): waits for OUTPUT/report.json
and asserts the event: COMPLETE, the mapping lap and every fast lap completed, each fast lap
faster than the mapping lap, the final distance to the origin after every lap below
~max_final_error (ground truth), the estimate at each lap's end within ~max_estimate_error of
the truth, no collision, the saved map readable with free floor and walls."""
import json
import os
import unittest

import rospy
import rostest

from mbot_bringup.exploration_report import read_map_pgm_yaml, wait_for_report


class Event1Check(unittest.TestCase):
    def test_event1(self):
        out = rospy.get_param("~output")
        timeout = float(rospy.get_param("~timeout", 400.0))
        path = os.path.join(out, "report.json")
        r = wait_for_report(path, timeout)
        self.assertIsNotNone(r, "no %s after %.0f s" % (path, timeout))
        rospy.loginfo("event1_check: %s", json.dumps(r))
        self.assertEqual(r["status"], "COMPLETE", r["reason"])
        fast_laps = int(rospy.get_param("~fast_laps", 2))
        self.assertEqual([l["phase"] for l in r["laps"]], ["mapping"] + ["fast"] * fast_laps)
        max_final = float(rospy.get_param("~max_final_error", 0.05))
        max_est = float(rospy.get_param("~max_estimate_error", 0.05))
        for l in r["laps"]:
            self.assertTrue(l["completed"], l)
            self.assertLess(l["final_error_m"], max_final, l)
            self.assertLess(l["estimate_error_m"], max_est, l)
        mapping = r["laps"][0]["time_s"]
        for l in r["laps"][1:]:
            self.assertLess(l["time_s"], mapping, "a fast lap is not faster than the mapping lap: %s" % l)
        self.assertTrue(r["target_met"])
        self.assertEqual(r["collisions"], 0)
        self.assertTrue(r["map_saved"])
        img, res, _ = read_map_pgm_yaml(os.path.join(out, "map.yaml"))
        self.assertGreater((img == 254).sum() * res * res, 5.0)
        self.assertGreater((img == 0).sum(), 200)


if __name__ == "__main__":
    rospy.init_node("event1_check")
    rostest.rosrun("mbot_bringup", "event1_check", Event1Check)

#!/usr/bin/env python3
"""rostest checker for replay.launch output:=DIR: waits for DIR/report.json (replay_report
writes it when the bag has played) and asserts the report: the mode, enough samples with
ground truth, RMS and maximum position error below ~max_rms / ~max_error, the saved map
(map.yaml + .pgm readable, at least ~min_free_m2 of free floor and some walls), path.csv with
one row per sample and the path.png plot."""
import os
import unittest

import rospy
import rostest

from mbot_bringup.exploration_report import read_map_pgm_yaml, wait_for_report, read_path_csv


class ReplayCheck(unittest.TestCase):
    def test_replay(self):
        out = rospy.get_param("~output")
        timeout = float(rospy.get_param("~timeout", 150.0))
        path = os.path.join(out, "report.json")
        r = wait_for_report(path, timeout)
        self.assertIsNotNone(r, "no %s after %.0f s" % (path, timeout))
        rospy.loginfo("replay_check: %s", r)
        self.assertEqual(r["mode"], rospy.get_param("~mode"))
        self.assertTrue(r["ground_truth"])
        self.assertGreater(r["samples"], int(rospy.get_param("~min_samples", 300)))
        self.assertLess(r["rms_m"], float(rospy.get_param("~max_rms")))
        self.assertLess(r["max_m"], float(rospy.get_param("~max_error")))
        self.assertTrue(r["map_saved"])
        img, res, _ = read_map_pgm_yaml(os.path.join(out, "map.yaml"))
        free_m2 = (img == 254).sum() * res * res
        self.assertGreater(free_m2, float(rospy.get_param("~min_free_m2", 3.0)))
        self.assertGreater((img == 0).sum(), 100)
        self.assertEqual(len(read_path_csv(os.path.join(out, "path.csv"))), r["samples"])
        self.assertTrue(os.path.getsize(os.path.join(out, "path.png")) > 10000)


if __name__ == "__main__":
    rospy.init_node("replay_check")
    rostest.rosrun("mbot_bringup", "replay_check", ReplayCheck)

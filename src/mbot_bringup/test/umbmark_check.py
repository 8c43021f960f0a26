#!/usr/bin/env python3
"""rostest node: waits (wall time) for umbmark's calibration file and checks its kinematic
keys against the simulator's truth, and that the motor keys of the input calibration are kept.

Params: ~output (the file), ~timeout (wall s), ~track [m] and ~track_tolerance (relative),
~diameter_ratio and ~diameter_ratio_tolerance (absolute), ~mean_radius [m] (kept to 1e-6).
"""
import os
import time
import unittest

import rospy
import rostest
import yaml


class UmbmarkResult(unittest.TestCase):
    def test_recovers_the_true_kinematics(self):
        rospy.init_node("umbmark_check")
        path = rospy.get_param("~output")
        end = time.time() + rospy.get_param("~timeout", 300.0)
        while not os.path.exists(path):
            self.assertLess(time.time(), end, "umbmark wrote no %s" % path)
            self.assertFalse(rospy.is_shutdown())
            time.sleep(0.5)
        with open(path) as f:
            text = f.read()
        data = yaml.safe_load(text)
        rospy.loginfo("umbmark wrote:\n%s", text)
        track, (left, right) = data["track"], data["wheel_radius"]
        want_track = rospy.get_param("~track")
        want_ratio = rospy.get_param("~diameter_ratio")
        rel = abs(track - want_track) / want_track
        rospy.loginfo("track %.6f m (truth %.6f, %.3f %% off), D_R/D_L %.5f (truth %.5f)",
                      track, want_track, 100.0 * rel, right / left, want_ratio)
        self.assertLessEqual(rel, rospy.get_param("~track_tolerance"))
        self.assertAlmostEqual(right / left, want_ratio, delta=rospy.get_param("~diameter_ratio_tolerance"))
        self.assertAlmostEqual(0.5 * (left + right), rospy.get_param("~mean_radius"), delta=1e-6)
        for key in ("motor_polarity", "encoder_polarity", "slope_pos", "intercept_pos", "slope_neg", "intercept_neg"):
            self.assertIn(key, data)


if __name__ == "__main__":
    rostest.rosrun("mbot_bringup", "umbmark_check", UmbmarkResult)

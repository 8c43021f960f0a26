#!/usr/bin/env python3
"""rostest node: waits for drive_square's result and checks the odometry errors.

Params: ~timeout (wall s), ~max_ratio (gyro heading error / encoder heading error),
~max_gyro_position_error (m).
"""
import math
import unittest

import rospy
import rostest
from mbot_msgs.msg import DriveResult


class SquareResult(unittest.TestCase):
    def test_gyrodometry_beats_encoders(self):
        rospy.init_node("square_result_check")
        timeout = rospy.get_param("~timeout", 240.0)
        max_ratio = rospy.get_param("~max_ratio", 0.5)
        max_gyro_pos = rospy.get_param("~max_gyro_position_error", 0.25)
        result = rospy.wait_for_message("drive_square/result", DriveResult, timeout=timeout)
        self.assertTrue(result.completed, "the square drive did not complete")
        topics = list(result.odometry_topics)
        self.assertIn("odom_encoders", topics)
        self.assertIn("odom", topics)
        enc = abs(result.heading_error_rad[topics.index("odom_encoders")])
        gyro = abs(result.heading_error_rad[topics.index("odom")])
        gyro_pos = result.position_error_m[topics.index("odom")]
        rospy.loginfo("heading error: encoders %.2f deg, gyrodometry %.2f deg; gyro position error %.3f m",
                      math.degrees(enc), math.degrees(gyro), gyro_pos)
        # The simulator's wheel slip and systematic errors must make encoder-only heading drift
        # measurably, or the comparison says nothing.
        self.assertGreater(enc, math.radians(2.0))
        self.assertLessEqual(gyro, max_ratio * enc)
        self.assertLess(gyro_pos, max_gyro_pos)


if __name__ == "__main__":
    rostest.rosrun("mbot_bringup", "square_result_check", SquareResult)

#!/usr/bin/env python3
"""rostest: drive_path sends four laps of a 1 m square as one plan; the motion controller
follows it on tf map -> base_link. Asserts the controller arrives and the ground truth ends
within ~max_error_m of the start (the odometry's drift included when localization is none)."""
import math
import sys
import unittest

import rospy
import rostest
from mbot_common import angle_diff, yaw_from_quaternion
from nav_msgs.msg import Odometry
from mbot_msgs.msg import DriveResult


class SquareDrive(unittest.TestCase):
    def test_square(self):
        max_err = rospy.get_param("~max_error_m", 0.05)
        min_travel = rospy.get_param("~min_travel_m", 13.0)
        state = {"result": None, "start": None, "last": None, "travel": 0.0}

        def on_gt(m):
            state["gt_yaw"] = yaw_from_quaternion(m.pose.pose.orientation)
            p = (m.pose.pose.position.x, m.pose.pose.position.y)
            if state["start"] is None:
                state["start"] = p
            if state["last"] is not None:
                state["travel"] += math.hypot(p[0] - state["last"][0], p[1] - state["last"][1])
            state["last"] = p

        rospy.Subscriber("ground_truth/odom", Odometry, on_gt)
        def on_odom(m):
            state["odom"] = (m.pose.pose.position.x, m.pose.pose.position.y)
            state["odom_yaw"] = yaw_from_quaternion(m.pose.pose.orientation)

        rospy.Subscriber("odom", Odometry, on_odom)
        rospy.Subscriber("drive_path/result", DriveResult, lambda m: state.__setitem__("result", m))
        end = rospy.Time.now() + rospy.Duration(200.0)
        while not rospy.is_shutdown() and state["result"] is None:
            self.assertLess(rospy.Time.now(), end, "no result from drive_path")
            rospy.sleep(0.1)
        res = state["result"]
        sx, sy = state["start"]
        fx, fy = state["last"]
        # The first ground truth this node saw must be the robot at rest at the start (drive_path
        # waits ~start_delay before sending the plan), else the start is unknown.
        x0, y0 = rospy.get_param("~start", [0.0, 0.0])
        self.assertLess(math.hypot(sx - x0, sy - y0), 0.01, "the checker missed the start: first pose %s" % ((sx, sy),))
        err = math.hypot(fx - sx, fy - sy)
        # The odometry's heading error at the end (the gyro's drift when it steers by the gyro).
        yaw_err = float("nan")
        if "odom_yaw" in state:
            yaw_err = math.degrees(angle_diff(state["odom_yaw"], state["gt_yaw"]))
        rospy.loginfo("square: arrived %s after %.1f s; ground truth travelled %.2f m, final error vs start %.4f m; odom final %s, "
                      "ground truth final (%.4f, %.4f); odom heading error %.2f deg", res.completed, res.duration_s,
                      state["travel"], err, state.get("odom"), fx, fy, yaw_err)
        self.assertTrue(res.completed, res)
        self.assertGreater(state["travel"], min_travel, "it did not drive four laps")
        self.assertLessEqual(err, max_err, "ended %.3f m from the start" % err)


if __name__ == "__main__":
    rospy.init_node("square_drive_check")
    rostest.rosrun("mbot_bringup", "square_drive", SquareDrive, sys.argv)

#!/usr/bin/env python3
"""rostest: with sim.launch localization:=ground_truth, tf map -> base_link is the true pose
while the robot drives (odometry drifts; the published map -> odom absorbs the drift)."""
import math
import unittest

import rospy
import rostest
import tf2_ros
from geometry_msgs.msg import Twist
from nav_msgs.msg import Odometry

from mbot_common import wrap_angle, yaw_from_quaternion


class GroundTruthLocalization(unittest.TestCase):
    def test_map_to_base_link_is_truth(self):
        rospy.init_node("ground_truth_localization_check")
        buf = tf2_ros.Buffer(rospy.Duration(30.0))
        self.listener = tf2_ros.TransformListener(buf)
        truths = []
        rospy.Subscriber("ground_truth/odom", Odometry, truths.append)
        pub = rospy.Publisher("cmd_vel", Twist, queue_size=1)
        rospy.wait_for_message("ground_truth/odom", Odometry, timeout=30.0)
        # Drive an arc, turning fast enough that the wheels scrub and odometry drifts.
        cmd = Twist()
        cmd.linear.x, cmd.angular.z = 0.15, 1.2
        end = rospy.Time.now() + rospy.Duration(6.0)
        while rospy.Time.now() < end:
            pub.publish(cmd)
            rospy.sleep(0.05)
        pub.publish(Twist())
        rospy.sleep(0.5)
        checked = 0
        last_error = ""
        worst_pos = worst_yaw = 0.0
        for m in truths[-100::10]:
            try:
                t = buf.lookup_transform("map", "base_link", m.header.stamp, rospy.Duration(3.0))
            except tf2_ros.TransformException as e:
                last_error = str(e)
                continue
            p = m.pose.pose
            dp = math.hypot(t.transform.translation.x - p.position.x,
                            t.transform.translation.y - p.position.y)
            dyaw = abs(wrap_angle(yaw_from_quaternion(t.transform.rotation) - yaw_from_quaternion(p.orientation)))
            worst_pos, worst_yaw = max(worst_pos, dp), max(worst_yaw, dyaw)
            checked += 1
        self.assertGreaterEqual(checked, 5, "no map -> base_link tf at the ground-truth stamps: " + last_error + "; frames: " + buf.all_frames_as_string())
        self.assertLess(worst_pos, 0.01)
        self.assertLess(worst_yaw, 0.01)
        # And the correction is not the identity: odometry did drift.
        t = buf.lookup_transform("map", "odom", rospy.Time(0))
        self.assertGreater(abs(yaw_from_quaternion(t.transform.rotation)) + abs(t.transform.translation.x), 1e-3)


if __name__ == "__main__":
    rostest.rosrun("mbot_bringup", "ground_truth_localization_check", GroundTruthLocalization)

#!/usr/bin/env python3
"""rostest checker of square_bag.test: odometry evaluation on bags/square.bag (four laps of the
1 m square driven by ground truth in the simulator). odometry_node runs twice on the bag's
wheel_state + imu: gyrodometry on `~gyro_topic`, encoders only on `~encoder_topic`. Once the bag
has played, each estimate's final pose is compared with ground truth after aligning the start
poses (mbot_common.start_aligned_error, as mbot_bringup's drive_square reports it):

- gyrodometry within `~max_gyro_position_error` [m] and `~max_gyro_heading_error` [rad];
- the encoder odometry's heading error at least 1 / `~max_ratio` times gyrodometry's (the
  simulator's slip and track error turn the encoders' heading; the gyro does not);
- the replayed gyrodometry's final pose within `~max_bag_odom_difference` [m] of the bag's own
  `odom` (`~bag_odom_topic`, recorded live from the same messages by the same node), so the
  replay lost nothing;
- the path: the replayed gyrodometry's RMS position error against ground truth over the drive
  (interpolated at each estimate's stamp, after aligning the start) below `~max_gyro_rms` [m]."""
import bisect
import math
import sys
import threading
import time
import unittest

import rospy
import rostest
from nav_msgs.msg import Odometry

from mbot_common import compose, inverse, pose_from_msg, start_aligned_error, wait_until_quiet


class Track:
    def __init__(self, topic, lock):
        self.topic, self.lock = topic, lock
        self.stamps, self.poses = [], []
        rospy.Subscriber(topic, Odometry, self.on_msg, queue_size=2000)

    def on_msg(self, m):
        with self.lock:
            self.stamps.append(m.header.stamp.to_sec())
            self.poses.append(pose_from_msg(m))

    def at(self, t):
        """Pose interpolated at t (None outside the track)."""
        i = bisect.bisect_left(self.stamps, t)
        if i <= 0 or i >= len(self.stamps):
            return None
        a, b = self.poses[i - 1], self.poses[i]
        s = (t - self.stamps[i - 1]) / (self.stamps[i] - self.stamps[i - 1])
        return a[0] + s * (b[0] - a[0]), a[1] + s * (b[1] - a[1])


class SquareBagCheck(unittest.TestCase):
    def test_odometry_on_square_bag(self):
        rospy.init_node("square_bag_check")
        lock = threading.Lock()
        gyro = Track(rospy.get_param("~gyro_topic", "odom_replay"), lock)
        enc = Track(rospy.get_param("~encoder_topic", "odom_encoders_replay"), lock)
        bag_odom = Track(rospy.get_param("~bag_odom_topic", "odom_bag"), lock)
        gt = Track("ground_truth/odom", lock)
        wait_until_quiet(lambda: len(gt.stamps), rospy.get_param("~quiet", 3.0), rospy.get_param("~wall_limit", 100.0),
                         rospy.is_shutdown)
        time.sleep(1.0)
        with lock:
            for tr in (gyro, enc, bag_odom, gt):
                self.assertGreater(len(tr.poses), 1000, "%d messages on %s" % (len(tr.poses), tr.topic))
            self.assertGreater(gt.stamps[-1] - gt.stamps[0], rospy.get_param("~min_duration", 100.0),
                               "the bag did not play to its end")
            gyro_pos, gyro_head = start_aligned_error(gyro.poses[0], gyro.poses[-1], self.gt_pose(gt, gyro.stamps[0]),
                                                 gt.poses[-1])
            enc_pos, enc_head = start_aligned_error(enc.poses[0], enc.poses[-1], self.gt_pose(gt, enc.stamps[0]),
                                               gt.poses[-1])
            bag_pos, bag_head = start_aligned_error(bag_odom.poses[0], bag_odom.poses[-1],
                                               self.gt_pose(gt, bag_odom.stamps[0]), gt.poses[-1])
            rms = self.path_rms(gyro, gt)
            diff = math.hypot(gyro.poses[-1][0] - bag_odom.poses[-1][0], gyro.poses[-1][1] - bag_odom.poses[-1][1])
        rospy.loginfo("square.bag: final error gyrodometry %.4f m / %.2f deg (path RMS %.4f m), encoders %.4f m / "
                      "%.2f deg, the bag's odom %.4f m / %.2f deg; replayed gyrodometry vs the bag's odom %.4f m",
                      gyro_pos, math.degrees(gyro_head), rms, enc_pos, math.degrees(enc_head), bag_pos,
                      math.degrees(bag_head), diff)
        self.assertLess(gyro_pos, rospy.get_param("~max_gyro_position_error", 0.2))
        self.assertLess(abs(gyro_head), rospy.get_param("~max_gyro_heading_error", math.radians(10.0)))
        self.assertLess(abs(gyro_head), rospy.get_param("~max_ratio", 0.5) * abs(enc_head),
                        "gyrodometry's heading error is not well below the encoders'")
        self.assertLess(diff, rospy.get_param("~max_bag_odom_difference", 0.02))
        self.assertLess(rms, rospy.get_param("~max_gyro_rms", 0.1))

    @staticmethod
    def gt_pose(gt, t):
        """Ground truth (x, y, theta) at the sample nearest to t."""
        i = bisect.bisect_left(gt.stamps, t)
        near = [k for k in (i - 1, i) if 0 <= k < len(gt.stamps)]
        return gt.poses[min(near, key=lambda k: abs(gt.stamps[k] - t))]

    @staticmethod
    def path_rms(est, gt):
        """RMS distance of the estimate (its start aligned on ground truth's pose there) from
        ground truth at the estimate's stamps."""
        g0 = SquareBagCheck.gt_pose(gt, est.stamps[0])
        align = compose(g0, inverse(est.poses[0]))
        sq = []
        for t, p in zip(est.stamps, est.poses):
            g = gt.at(t)
            if g is None:
                continue
            a = compose(align, p)
            sq.append((a[0] - g[0]) ** 2 + (a[1] - g[1]) ** 2)
        return math.sqrt(sum(sq) / len(sq)) if sq else float("inf")


if __name__ == "__main__":
    rostest.rosrun("mbot_bringup", "square_bag_check", SquareBagCheck, sys.argv)

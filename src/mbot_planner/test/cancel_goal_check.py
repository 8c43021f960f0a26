#!/usr/bin/env python3
"""rostest of cancel_goal (std_srvs/Trigger on planner_node), without the simulator.

- with no goal: success, "no goal", an empty plan published;
- a 2D Nav Goal makes a plan and the controller drives; cancel_goal then publishes an empty
  plan, the controller's last command is zero within 0.3 s and stays zero, follow_status goes
  IDLE, and the message names the cancelled goal;
- afterwards a map change that would have made the old path unsafe does not bring it back
  (the goal is forgotten, no replan).
"""
import os
import sys
import time
import unittest

import rospkg
import rospy
import rostest
import tf2_ros
from geometry_msgs.msg import PoseStamped, TransformStamped, Twist
from mbot_common import quaternion_msg_from_yaw
from mbot_msgs.msg import FollowStatus
from nav_msgs.msg import OccupancyGrid, Path
from std_srvs.srv import Trigger

sys.path.insert(0, os.path.join(rospkg.RosPack().get_path("mbot_planner"), "test"))
from nodes_check import make_map, pose  # noqa: E402  (the synthetic map of nodes.test)


class CancelGoal(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.plans, cls.cmds, cls.follow = [], [], []
        rospy.Subscriber("plan", Path, lambda m: cls.plans.append((time.time(), m)))
        rospy.Subscriber("cmd_vel", Twist, lambda m: cls.cmds.append((time.time(), m.linear.x, m.angular.z)))
        rospy.Subscriber("follow_status", FollowStatus, lambda m: cls.follow.append(m))
        cls.map_pub = rospy.Publisher("map", OccupancyGrid, queue_size=1, latch=True)
        cls.goal_pub = rospy.Publisher("move_base_simple/goal", PoseStamped, queue_size=1)
        cls.tf = tf2_ros.TransformBroadcaster()
        rospy.Timer(rospy.Duration(0.05), cls.tick)
        rospy.wait_for_service("cancel_goal", 20.0)
        cls.cancel = rospy.ServiceProxy("cancel_goal", Trigger)
        cls.map_pub.publish(make_map())
        rospy.sleep(1.0)

    @classmethod
    def tick(cls, _):
        now = rospy.Time.now()
        c = TransformStamped()
        c.header.stamp = now
        c.header.frame_id, c.child_frame_id = "map", "odom"
        c.transform.rotation.w = 1.0
        t = TransformStamped()
        t.header.stamp = now
        t.header.frame_id, t.child_frame_id = "odom", "base_link"
        t.transform.translation.x, t.transform.translation.y = 0.5, 1.0
        t.transform.rotation = quaternion_msg_from_yaw(0.0)
        cls.tf.sendTransform([c, t])

    def wait(self, pred, timeout):
        end = time.time() + timeout
        while time.time() < end:
            if pred():
                return True
            time.sleep(0.02)
        return False

    def test_1_without_a_goal(self):
        n = len(self.plans)
        res = self.cancel()
        self.assertTrue(res.success, res.message)
        self.assertIn("no goal", res.message)
        self.assertTrue(self.wait(lambda: len(self.plans) > n, 2.0), "no empty plan published")
        self.assertEqual(len(self.plans[-1][1].poses), 0)

    def test_2_cancel_stops_the_robot(self):
        n = len(self.plans)
        self.goal_pub.publish(pose(2.5, 1.0))
        self.assertTrue(self.wait(lambda: len(self.plans) > n and len(self.plans[-1][1].poses) > 1, 5.0), "no plan")
        self.assertTrue(self.wait(lambda: self.cmds and abs(self.cmds[-1][1]) > 0.01, 5.0), "the controller does not drive")
        n = len(self.plans)
        t_cancel = time.time()
        res = self.cancel()
        self.assertTrue(res.success, res.message)
        self.assertIn("cancelled the goal (2.50, 1.00)", res.message)
        self.assertTrue(self.wait(lambda: len(self.plans) > n, 2.0), "no plan after cancel_goal")
        self.assertEqual(len(self.plans[-1][1].poses), 0, "the plan after cancel_goal is not empty")
        self.assertTrue(self.wait(lambda: [c for c in self.cmds if c[0] > t_cancel and c[1] == 0.0 and c[2] == 0.0], 1.0),
                        "no zero command after cancel_goal")
        first_zero = next(c[0] for c in self.cmds if c[0] > t_cancel and c[1] == 0.0 and c[2] == 0.0)
        self.assertLess(first_zero - t_cancel, 0.3)
        time.sleep(1.0)
        moving = [c for c in self.cmds if c[0] > first_zero and (c[1] != 0.0 or c[2] != 0.0)]
        self.assertEqual(moving, [], "moved after the cancel")
        self.assertTrue(self.wait(lambda: self.follow and self.follow[-1].state == FollowStatus.IDLE, 2.0),
                        "follow_status not IDLE: %s" % (self.follow[-1] if self.follow else None))
        # The goal is forgotten: a map that blocks the old straight path does not replan it.
        n = len(self.plans)
        self.map_pub.publish(make_map(wall_x=30, gap=(30, 36)))
        time.sleep(1.5)
        self.assertEqual([p for _, p in self.plans[n:] if p.poses], [], "the cancelled goal was replanned")
        self.map_pub.publish(make_map())


if __name__ == "__main__":
    rospy.init_node("cancel_goal_check")
    rostest.rosrun("mbot_planner", "cancel_goal", CancelGoal, sys.argv)

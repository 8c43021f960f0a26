#!/usr/bin/env python3
"""rostest: plan and follow in the simulated maze (ground-truth localization).

1. A goal outside the maze's outer wall (free, but unreachable) sent on move_base_simple/goal:
   plan_status (mbot_msgs/PlanStatus) reports NO_PATH, an empty plan is published and the robot
   stays still.
2. Two goals through the plan_path service (mbot_msgs/PlanPath, start = the robot's pose), each
   plan published on `plan` for the controller; one goal sent as a move_base_simple/goal message.
   Arrival is follow_status (mbot_msgs/FollowStatus) ARRIVED.
   Each: arrival within ~goal_tolerance (+ ~arrival_slack) of the goal, from ground truth.
Throughout: the ground truth never comes closer than ~robot_radius to a wall (distance from the
robot centre to the nearest occupied cell centre of ground_truth/map).
"""
import copy
import math
import sys
import unittest

import numpy as np
import rospy
import rostest
import tf2_ros
from geometry_msgs.msg import PoseStamped
from mbot_common import quaternion_msg_from_yaw
from mbot_msgs.msg import FollowStatus, PlanStatus
from mbot_msgs.srv import PlanPath, PlanPathRequest
from nav_msgs.msg import OccupancyGrid, Odometry, Path


def without_seq(msg):
    """A copy with header.seq 0: the published status carries the publisher's sequence number."""
    m = copy.deepcopy(msg)
    m.header.seq = 0
    return m


class MazeFollow(unittest.TestCase):
    def setUp(self):
        self.radius = rospy.get_param("~robot_radius", 0.1)
        self.tol = rospy.get_param("~goal_tolerance", 0.02)
        self.slack = rospy.get_param("~arrival_slack", 0.01)
        self.goals = rospy.get_param("~goals", [[0.6, -1.2], [1.2, 0.0], [0.0, 1.2]])
        self.unreachable = rospy.get_param("~unreachable_goal", [-0.45, 0.0])
        self.tree = None
        self.pose = None
        self.min_wall = float("inf")
        self.min_wall_at = None
        self.statuses = []
        self.follow = None
        self.plans = []
        rospy.Subscriber("ground_truth/map", OccupancyGrid, self.on_map)
        rospy.Subscriber("ground_truth/odom", Odometry, self.on_odom)
        rospy.Subscriber("plan_status", PlanStatus, lambda m: self.statuses.append(m))
        rospy.Subscriber("follow_status", FollowStatus, self.on_follow)
        rospy.Subscriber("plan", Path, lambda m: self.plans.append(m))
        self.goal_pub = rospy.Publisher("move_base_simple/goal", PoseStamped, queue_size=1)
        self.plan_pub = rospy.Publisher("plan", Path, queue_size=1, latch=True)

    def on_map(self, m):
        data = np.array(m.data, dtype=np.int16).reshape(m.info.height, m.info.width)
        ys, xs = np.nonzero(data >= 50)
        res = m.info.resolution
        pts = np.column_stack([m.info.origin.position.x + (xs + 0.5) * res, m.info.origin.position.y + (ys + 0.5) * res])
        self.tree = pts  # occupied cell centres (brute-force nearest distance per pose)

    def on_odom(self, m):
        p = m.pose.pose.position
        self.pose = (p.x, p.y)
        if self.tree is not None:
            d = math.sqrt(float(np.min((self.tree[:, 0] - p.x) ** 2 + (self.tree[:, 1] - p.y) ** 2)))
            if d < self.min_wall:
                self.min_wall, self.min_wall_at = d, (p.x, p.y)

    def on_follow(self, m):
        self.follow = m.state

    def wait(self, cond, timeout, what):
        end = rospy.Time.now() + rospy.Duration(timeout)
        while not rospy.is_shutdown() and not cond():
            if rospy.Time.now() > end:
                self.fail("timed out (%.0f s sim) waiting for %s" % (timeout, what))
            rospy.sleep(0.05)

    def goal_msg(self, x, y):
        g = PoseStamped()
        g.header.frame_id = "map"
        g.header.stamp = rospy.Time.now()
        g.pose.position.x, g.pose.position.y = x, y
        g.pose.orientation = quaternion_msg_from_yaw(0.0)
        return g

    def wait_arrival(self, goal, timeout):
        rospy.sleep(0.5)
        self.wait(lambda: self.follow == FollowStatus.ARRIVED, timeout, "arrival at %s" % (goal,))
        rospy.sleep(1.0)  # come to rest
        err = math.hypot(self.pose[0] - goal[0], self.pose[1] - goal[1])
        rospy.loginfo("arrived at (%.3f, %.3f): %.3f m from the goal %s", self.pose[0], self.pose[1], err, goal)
        self.assertLessEqual(err, self.tol + self.slack, "stopped %.3f m from the goal %s" % (err, goal))

    def test_maze(self):
        self.wait(lambda: self.tree is not None and self.pose is not None, 30.0, "the world map and ground truth")
        rospy.wait_for_service("plan_path", 30.0)
        plan_path = rospy.ServiceProxy("plan_path", PlanPath)
        self.wait(lambda: self.goal_pub.get_num_connections() > 0, 10.0, "the planner's goal subscriber")
        tf = tf2_ros.Buffer()
        tf2_ros.TransformListener(tf)
        self.wait(lambda: tf.can_transform("map", "base_link", rospy.Time(0)), 120.0, "tf map -> base_link")  # 20 s wall at 6x: Python nodes start slowly on a busy machine
        rospy.sleep(1.0)  # the nodes' tf buffers fill too

        # 1. Unreachable goal: NoPath, empty plan, robot still.
        start = self.pose
        n_status, n_plans = len(self.statuses), len(self.plans)
        self.goal_pub.publish(self.goal_msg(*self.unreachable))
        self.wait(lambda: len(self.statuses) > n_status, 10.0, "plan_status after the unreachable goal")
        st = self.statuses[-1]
        self.assertFalse(st.found)
        self.assertEqual(st.error, PlanStatus.NO_PATH, st)
        self.assertEqual(st.error_name, "NoPath")
        self.assertEqual(st.source, "goal")
        self.wait(lambda: len(self.plans) > n_plans, 5.0, "the empty plan")
        self.assertEqual(len(self.plans[-1].poses), 0)
        rospy.sleep(3.0)
        moved = math.hypot(self.pose[0] - start[0], self.pose[1] - start[1])
        self.assertLess(moved, 0.01, "the robot moved %.3f m after an unreachable goal" % moved)

        # 2. Goals through the service, the last one as a move_base_simple/goal message.
        for i, goal in enumerate(self.goals):
            if i < len(self.goals) - 1:
                req = PlanPathRequest()
                req.start.header.frame_id = ""  # the robot's pose
                req.goal = self.goal_msg(*goal)
                n_status = len(self.statuses)
                res = plan_path(req)
                self.wait(lambda: len(self.statuses) > n_status, 5.0, "plan_status after plan_path")
                self.assertGreater(len(res.plan.poses), 1, "no plan to %s: %s" % (goal, res.status))
                self.assertTrue(res.status.found)
                self.assertEqual(without_seq(res.status), without_seq(self.statuses[-1]))
                self.assertEqual(res.plan.header.frame_id, "map")
                last = res.plan.poses[-1].pose.position
                self.assertAlmostEqual(last.x, goal[0], places=6)
                self.assertAlmostEqual(last.y, goal[1], places=6)
                self.assertGreaterEqual(self.statuses[-1].min_clearance_m, self.radius)
                self.plan_pub.publish(res.plan)
            else:
                n_plans, n_status = len(self.plans), len(self.statuses)
                self.goal_pub.publish(self.goal_msg(*goal))
                self.wait(lambda: len(self.plans) > n_plans and len(self.plans[-1].poses) > 1, 10.0,
                          "a plan for the move_base_simple/goal message")
                self.wait(lambda: len(self.statuses) > n_status, 5.0, "plan_status after the goal")
                self.assertEqual(self.statuses[-1].source, "goal")
                self.assertTrue(self.statuses[-1].found)
                self.assertGreaterEqual(self.statuses[-1].min_clearance_m, self.radius)
            self.wait_arrival(goal, 90.0)
        rospy.loginfo("closest approach of the ground truth to a wall: %.3f m at %s", self.min_wall, self.min_wall_at)
        self.assertGreaterEqual(self.min_wall, self.radius,
                                "came %.3f m close to a wall at %s" % (self.min_wall, self.min_wall_at))


if __name__ == "__main__":
    rospy.init_node("maze_follow_check")
    rostest.rosrun("mbot_bringup", "maze_follow", MazeFollow, sys.argv)

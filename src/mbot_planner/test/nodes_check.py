#!/usr/bin/env python3
"""rostest without the simulator: the planner and controller nodes on a synthetic map and tf.

- every key of the shipped config/*.yaml is loaded on the parameter server with its value and
  documented in the README's parameter tables;
- plan_path (mbot_msgs/PlanPath) and make_plan (nav_msgs/GetPlan) before a map: NO_MAP;
- bad input keeps the nodes running with a typed status (mbot_msgs/PlanStatus on plan_status and
  in the PlanPath response): NaN / outside-map / in-obstacle goals, wrong frames, a start outside
  the map, no robot pose from tf, a malformed map; make_plan answers nav_msgs/GetPlan;
- plan_path's tolerance adjusts an unsafe goal; a map update that blocks the current plan makes
  the planner replan around the new wall;
- the controller rejects NaN / wrong-frame plans, drives on a fresh pose, stops when the pose is
  stale (follow_status STALE_POSE) and on an empty plan (mbot_msgs/FollowStatus);
- invalid parameters stop each node with a FATAL naming the parameter;
- astar_cli: the maze case file passes, exit codes 0 / 3 / 2, a BotLab .map with a narrow and a
  wide gap.
"""
import copy
import json
import math
import os
import subprocess
import sys
import tempfile
import unittest

import rospkg
import rospy
import rostest
import tf2_ros
import yaml
from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus
from geometry_msgs.msg import PoseStamped, TransformStamped, Twist
from mbot_common import quaternion_msg_from_yaw
from mbot_msgs.msg import FollowStatus, PlanStatus
from mbot_msgs.srv import PlanPath, PlanPathRequest
from nav_msgs.msg import OccupancyGrid, Path
from nav_msgs.srv import GetPlan, GetPlanRequest
from visualization_msgs.msg import MarkerArray

PKG = rospkg.RosPack().get_path("mbot_planner")
RES = 0.05
W, H = 60, 40  # 3 m x 2 m, origin (0, 0)


def make_map(wall_x=None, gap=None):
    """Border walls; optionally a wall at column wall_x with a gap (rows gap[0]..gap[1])."""
    data = [0] * (W * H)
    for x in range(W):
        data[x] = data[(H - 1) * W + x] = 100
    for y in range(H):
        data[y * W] = data[y * W + W - 1] = 100
    if wall_x is not None:
        for y in range(H):
            if gap is None or not (gap[0] <= y <= gap[1]):
                data[y * W + wall_x] = 100
    m = OccupancyGrid()
    m.header.frame_id = "map"
    m.header.stamp = rospy.Time.now()
    m.info.resolution = RES
    m.info.width, m.info.height = W, H
    m.info.origin.orientation.w = 1.0
    m.data = data
    return m


def pose(x, y, frame="map"):
    p = PoseStamped()
    p.header.frame_id = frame
    p.header.stamp = rospy.Time.now()
    p.pose.position.x, p.pose.position.y = x, y
    p.pose.orientation = quaternion_msg_from_yaw(0.0)
    return p


def path_msg(points, frame="map"):
    m = Path()
    m.header.frame_id = frame
    m.header.stamp = rospy.Time.now()
    m.poses = [pose(x, y, frame) for x, y in points]
    return m


def without_seq(msg):
    """A copy with header.seq 0: the published status carries the publisher's sequence number."""
    m = copy.deepcopy(msg)
    m.header.seq = 0
    return m


def segment_distance(p, a, b):
    """Distance from point p to the segment a-b."""
    dx, dy = b[0] - a[0], b[1] - a[1]
    L2 = dx * dx + dy * dy
    t = 0.0 if L2 == 0 else max(0.0, min(1.0, ((p[0] - a[0]) * dx + (p[1] - a[1]) * dy) / L2))
    return math.hypot(p[0] - a[0] - t * dx, p[1] - a[1] - t * dy)


class Nodes(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.statuses, cls.plans, cls.cmds, cls.follow = [], [], [], []
        rospy.Subscriber("plan_status", PlanStatus, lambda m: cls.statuses.append(m))
        rospy.Subscriber("plan", Path, lambda m: cls.plans.append(m))
        rospy.Subscriber("cmd_vel", Twist, lambda m: cls.cmds.append((rospy.get_time(), m.linear.x, m.angular.z)))
        rospy.Subscriber("follow_status", FollowStatus, lambda m: cls.follow.append(m))
        cls.dgrid = []
        cls.pursuit = []
        cls.diag = []
        rospy.Subscriber("/diagnostics", DiagnosticArray, lambda m: cls.diag.append(m), queue_size=100)
        rospy.Subscriber("pursuit_markers", MarkerArray, lambda m: cls.pursuit.append(m))
        rospy.Subscriber("planner/distance_grid", OccupancyGrid, lambda m: cls.dgrid.append(m))
        cls.zone = []
        rospy.Subscriber("planner/inflated_zone", OccupancyGrid, lambda m: cls.zone.append(m))
        cls.map_pub = rospy.Publisher("map", OccupancyGrid, queue_size=1, latch=True)
        cls.goal_pub = rospy.Publisher("move_base_simple/goal", PoseStamped, queue_size=1)
        cls.plan_pub = rospy.Publisher("plan", Path, queue_size=1, latch=True)
        cls.tf = tf2_ros.TransformBroadcaster()
        cls.robot = None  # (x, y, yaw) broadcast by the tf timer while set
        cls.correction_lag = 0.0  # [s] map -> odom (identity) is stamped this much in the past
        rospy.Timer(rospy.Duration(0.05), cls.tick)
        rospy.wait_for_service("plan_path", 20.0)
        rospy.wait_for_service("make_plan", 20.0)
        cls.plan_path = rospy.ServiceProxy("plan_path", PlanPath)
        cls.make_plan = rospy.ServiceProxy("make_plan", GetPlan)
        # Before any map: both services answer with an empty plan and NO_MAP (checked in test_0).
        req = PlanPathRequest()
        req.start, req.goal = pose(0.5, 0.5), pose(2.5, 1.5)
        cls.before_map = cls.plan_path(req)
        rospy.sleep(0.5)
        cls.before_map_topic = cls.statuses[-1] if cls.statuses else None
        greq = GetPlanRequest()
        greq.start, greq.goal = pose(0.5, 0.5), pose(2.5, 1.5)
        cls.before_map_get_plan = cls.make_plan(greq)
        cls.map_pub.publish(make_map())
        rospy.sleep(1.0)

    @classmethod
    def tick(cls, _):
        if cls.robot is None:
            return
        # Like SLAM + odometry: map -> odom (identity, possibly lagging) and a fresh odom -> base_link.
        now = rospy.Time.now()
        c = TransformStamped()
        c.header.stamp = now - rospy.Duration(cls.correction_lag)
        c.header.frame_id, c.child_frame_id = "map", "odom"
        c.transform.rotation.w = 1.0
        t = TransformStamped()
        t.header.stamp = now
        t.header.frame_id, t.child_frame_id = "odom", "base_link"
        t.transform.translation.x, t.transform.translation.y = cls.robot[0], cls.robot[1]
        t.transform.rotation = quaternion_msg_from_yaw(cls.robot[2])
        cls.tf.sendTransform([c, t])

    def call(self, start, goal, tol=0.0):
        """plan_path: the plan and the status, which must also be published on plan_status."""
        n = len(self.statuses)
        req = PlanPathRequest()
        req.start, req.goal, req.tolerance = start, goal, tol
        res = self.plan_path(req)
        end = rospy.Time.now() + rospy.Duration(3.0)
        while len(self.statuses) == n and rospy.Time.now() < end:
            rospy.sleep(0.02)
        st = self.statuses[-1] if len(self.statuses) > n else None
        self.assertIsNotNone(st, "no plan_status after plan_path")
        self.assertEqual(without_seq(st), without_seq(res.status))  # roscpp numbers published headers
        self.assertEqual(st.source, "service")
        self.assertEqual(st.found, len(res.plan.poses) > 0)
        self.assertEqual(st.found, st.error == PlanStatus.NONE)
        self.assertEqual(res.plan.header.frame_id, "map")
        return res.plan, st

    def test_0_before_the_map_no_map(self):
        res = self.before_map
        self.assertEqual(len(res.plan.poses), 0)
        self.assertFalse(res.status.found)
        self.assertEqual(res.status.error, PlanStatus.NO_MAP)
        self.assertEqual(res.status.error_name, "NoMap")
        self.assertEqual(res.status.source, "service")
        self.assertIsNotNone(self.before_map_topic, "no plan_status before the map")
        self.assertEqual(self.before_map_topic.error, PlanStatus.NO_MAP)
        self.assertEqual(len(self.before_map_get_plan.plan.poses), 0)

    def test_1_configs_loaded_and_documented(self):
        readme = open(os.path.join(PKG, "README.md")).read()
        for node, cfg in (("planner", "planner_node.yaml"), ("motion_controller", "motion_controller_node.yaml")):
            values = yaml.safe_load(open(os.path.join(PKG, "config", cfg)))
            self.assertGreater(len(values), 5)
            for key, value in values.items():
                self.assertEqual(rospy.get_param("/%s/%s" % (node, key)), value, "%s: %s" % (cfg, key))
                self.assertIn("| `%s` |" % key, readme, "%s not documented in README.md" % key)

    def test_1b_distance_grid_for_rviz(self):
        self.assertTrue(self.dgrid, "no ~distance_grid")
        g = self.dgrid[-1]
        self.assertEqual((g.info.width, g.info.height, g.header.frame_id), (W, H, "map"))
        self.assertAlmostEqual(g.info.resolution, RES, places=6)
        self.assertEqual(g.data[0], 100)                      # a border wall cell
        display_max = rospy.get_param("/planner/distance_grid_display_max")
        # Cell (10, 20): 10 cells = 0.5 m from the west wall -> 100 (1 - 0.5 / display_max), floored at 0.
        expected = max(0, round(100 * (1 - 0.5 / display_max)))
        self.assertEqual(g.data[20 * W + 10], expected)
        self.assertEqual(g.data[20 * W + 2], round(100 * (1 - 0.1 / display_max)))
        # ~inflated_zone: 100 within robot_radius (0.1 m) of the west wall, 50 within the safety
        # margin (0.12 m), 0 beyond; unknown cells -1.
        self.assertTrue(self.zone, "no ~inflated_zone")
        z = self.zone[-1]
        self.assertEqual((z.info.width, z.info.height, z.header.frame_id), (W, H, "map"))
        self.assertEqual([z.data[20 * W + x] for x in range(5)], [100, 100, 50, 0, 0])
        m = make_map()
        for y in range(10, 15):
            for x in range(30, 40):
                m.data[y * W + x] = -1
        n = len(self.zone)
        self.map_pub.publish(m)
        end = rospy.Time.now() + rospy.Duration(3.0)
        while len(self.zone) == n and rospy.Time.now() < end:
            rospy.sleep(0.02)
        self.assertGreater(len(self.zone), n, "no ~inflated_zone after a map change")
        z = self.zone[-1]
        self.assertEqual(z.data[12 * W + 35], -1)
        self.assertEqual(z.data[20 * W + 35], 0)
        self.map_pub.publish(make_map())
        rospy.sleep(0.5)

    def test_2_bad_goals_are_typed_failures(self):
        ok_start = pose(0.5, 0.5)
        plan, st = self.call(ok_start, pose(2.5, 1.5))
        self.assertGreater(len(plan.poses), 1)
        self.assertTrue(st.found)
        self.assertEqual((st.error, st.error_name), (PlanStatus.NONE, ""))
        self.assertEqual(st.waypoints, len(plan.poses))
        self.assertGreater(st.length_m, math.hypot(2.0, 1.0) - 1e-6)
        self.assertGreaterEqual(st.min_clearance_m, 0.12 - 1e-6)
        self.assertGreater(st.expansions, 0)
        self.assertEqual((st.start.x, st.start.y, st.goal.x, st.goal.y), (0.5, 0.5, 2.5, 1.5))
        self.assertEqual(st.header.frame_id, "map")
        cases = [
            (ok_start, pose(float("nan"), 1.0), PlanStatus.GOAL_OUTSIDE_MAP, "GoalOutsideMap"),
            (ok_start, pose(5.0, 1.0), PlanStatus.GOAL_OUTSIDE_MAP, "GoalOutsideMap"),
            (pose(-1.0, 0.5), pose(2.5, 1.5), PlanStatus.START_OUTSIDE_MAP, "StartOutsideMap"),
            (ok_start, pose(0.025, 1.0), PlanStatus.GOAL_NOT_SAFE, "GoalNotSafe"),  # in the border wall
            (ok_start, pose(0.1, 1.0), PlanStatus.GOAL_NOT_SAFE, "GoalNotSafe"),    # inside the inflated zone
            (ok_start, pose(2.5, 1.5, "odom"), PlanStatus.WRONG_FRAME, "WrongFrame"),  # goal in another frame
            (pose(0.5, 0.5, "odom"), pose(2.5, 1.5), PlanStatus.WRONG_FRAME, "WrongFrame"),  # start
            (pose(0.5, 0.5, ""), pose(2.5, 1.5), PlanStatus.NO_ROBOT_POSE, "NoRobotPose"),  # no tf yet
        ]
        for start, goal, err, name in cases:
            plan, st = self.call(start, goal)
            self.assertEqual(len(plan.poses), 0, name)
            self.assertFalse(st.found, name)
            self.assertEqual((st.error, st.error_name), (err, name))
            self.assertTrue(st.message, name)
            for v in (st.start.x, st.start.y, st.goal.x, st.goal.y, st.length_m, st.min_clearance_m):
                self.assertTrue(math.isfinite(v), "%s: a non-finite value in the status" % name)
        # The diagnostics name the last failure and count them.
        v = self.wait_diagnostics("planner", DiagnosticStatus.WARN, "last plan failed: NoRobotPose")
        self.assertGreaterEqual(int(v["plans failed"]), len(cases))
        self.assertGreaterEqual(int(v["plans found"]), 1)
        # make_plan answers nav_msgs/GetPlan with the same planner (and publishes the status).
        greq = GetPlanRequest()
        greq.start = ok_start
        for goal, found, err in ((pose(2.5, 1.5), True, PlanStatus.NONE),
                                 (pose(0.025, 1.0), False, PlanStatus.GOAL_NOT_SAFE)):
            n = len(self.statuses)
            greq.goal = goal
            self.assertEqual(len(self.make_plan(greq).plan.poses) > 1, found)
            end = rospy.Time.now() + rospy.Duration(3.0)
            while len(self.statuses) == n and rospy.Time.now() < end:
                rospy.sleep(0.02)
            self.assertEqual(len(self.statuses), n + 1, "no plan_status after make_plan")
            self.assertEqual(self.statuses[-1].error, err)
        # The service's tolerance moves an unsafe goal to the nearest safe cell.
        plan, st = self.call(ok_start, pose(0.1, 1.0), tol=0.2)
        self.assertGreater(len(plan.poses), 1)
        self.assertTrue(st.goal_adjusted)
        self.assertGreaterEqual(plan.poses[-1].pose.position.x, 0.1 + 0.02 - 1e-6)
        self.assertAlmostEqual(st.goal.x, plan.poses[-1].pose.position.x, places=9)
        # A malformed map (data size != width * height) is ignored: planning still works.
        bad = make_map()
        bad.data = bad.data[:-5]
        self.map_pub.publish(bad)
        rospy.sleep(0.5)
        plan, st = self.call(ok_start, pose(2.5, 1.5))
        self.assertGreater(len(plan.poses), 1)
        self.map_pub.publish(make_map())
        rospy.sleep(0.5)

    def wait_diagnostics(self, task, level, text, timeout=3.0):
        """The values of the first diagnostics status of `task` whose level is `level` and whose
        message contains `text`, arriving within `timeout` s."""
        n = len(self.diag)
        end = rospy.Time.now() + rospy.Duration(timeout)
        while rospy.Time.now() < end:
            for a in self.diag[n:]:
                for st in a.status:
                    if st.name.endswith(": " + task) and st.level == level and text in st.message:
                        return {kv.key: kv.value for kv in st.values}
            rospy.sleep(0.05)
        got = [(st.level, st.message) for a in self.diag[n:] for st in a.status if st.name.endswith(task)]
        self.fail("no diagnostics %r %d %r: %s" % (task, level, text, got[-3:]))

    def check_pursuit_markers(self, robot, plan):
        """pursuit_markers while following: the lookahead point on the plan, at most the
        lookahead away, and the arc from the robot to it."""
        end = rospy.Time.now() + rospy.Duration(3.0)
        got = None
        while got is None and rospy.Time.now() < end:
            for a in reversed(self.pursuit):
                ns = {m.ns: m for m in a.markers}
                if "lookahead" in ns and "arc" in ns:
                    got = ns
                    break
            rospy.sleep(0.05)
        self.assertIsNotNone(got, "no pursuit_markers with a lookahead point and an arc")
        la, arc = got["lookahead"].pose.position, got["arc"].points
        self.assertEqual(got["arc"].header.frame_id, "map")
        self.assertLessEqual(math.hypot(la.x - robot[0], la.y - robot[1]), 0.4 + 1e-6)
        pts = [(p.pose.position.x, p.pose.position.y) for p in plan.poses]
        self.assertLess(min(segment_distance((la.x, la.y), a, b) for a, b in zip(pts, pts[1:])), 0.01)
        self.assertLess(math.hypot(arc[0].x - robot[0], arc[0].y - robot[1]), 0.01)
        self.assertLess(math.hypot(arc[-1].x - la.x, arc[-1].y - la.y), 1e-6)

    def test_3_replans_when_the_map_blocks_the_path(self):
        self.__class__.robot = (0.5, 1.0, 0.0)
        rospy.sleep(0.5)
        n = len(self.plans)
        self.goal_pub.publish(pose(2.5, 1.0))
        end = rospy.Time.now() + rospy.Duration(5.0)
        while len(self.plans) == n and rospy.Time.now() < end:
            rospy.sleep(0.02)
        self.assertGreater(len(self.plans), n)
        first = self.plans[-1]
        self.assertGreater(len(first.poses), 1)
        self.check_pursuit_markers((0.5, 1.0), first)
        # A wall at x = 1.5 m with a gap at the top rows 30..36 (y 1.5..1.85 m) cuts the straight path.
        n, n_s = len(self.plans), len(self.statuses)
        self.map_pub.publish(make_map(wall_x=30, gap=(30, 36)))
        end = rospy.Time.now() + rospy.Duration(5.0)
        while len(self.plans) == n and rospy.Time.now() < end:
            rospy.sleep(0.02)
        self.assertGreater(len(self.plans), n, "no replan after the map blocked the path")
        end = rospy.Time.now() + rospy.Duration(3.0)
        while len(self.statuses) == n_s and rospy.Time.now() < end:
            rospy.sleep(0.02)
        self.assertGreater(len(self.statuses), n_s)
        self.assertEqual(self.statuses[-1].source, "replan")
        self.assertTrue(self.statuses[-1].found)
        replanned = [(p.pose.position.x, p.pose.position.y) for p in self.plans[-1].poses]
        self.assertGreater(max(y for _, y in replanned), 1.5, "the new plan does not go through the gap")
        # An unchanged map does not replan.
        n, n_s = len(self.plans), len(self.statuses)
        self.map_pub.publish(make_map(wall_x=30, gap=(30, 36)))
        rospy.sleep(1.0)
        self.assertEqual(len(self.plans), n)
        self.map_pub.publish(make_map())
        rospy.sleep(0.5)
        self.__class__.robot = None

    def test_4_controller_rejects_bad_plans_and_stops(self):
        self.plan_pub.publish(Path())  # stop whatever earlier tests left
        self.__class__.robot = (0.5, 0.5, 0.0)
        rospy.sleep(1.5)
        self.assertEqual(self.follow[-1].state, FollowStatus.IDLE)
        self.assertEqual(self.follow[-1].state_name, "idle")
        self.assertEqual(self.follow[-1].distance_to_go, 0.0)
        for bad, why in ((path_msg([(0.5, 0.5), (float("nan"), 1.0)]), "not finite"),
                         (path_msg([(0.5, 0.5), (1.5, 0.5)], "odom"), "frame 'odom'")):
            n = len(self.cmds)
            self.plan_pub.publish(bad)
            rospy.sleep(0.5)
            self.assertTrue(all(v == 0.0 and w == 0.0 for _, v, w in self.cmds[n:]), "moved on a bad plan")
            self.assertNotEqual(self.follow[-1].state, FollowStatus.TRACKING)
            self.assertEqual(self.follow[-1].state, FollowStatus.IDLE)
            self.assertIn(why, self.follow[-1].message)
        # A good plan ahead: forward commands within the limits.
        self.plan_pub.publish(path_msg([(0.5, 0.5), (2.5, 0.5)]))
        rospy.sleep(1.0)
        self.assertEqual(self.follow[-1].state, FollowStatus.TRACKING)
        self.assertEqual(self.follow[-1].state_name, "tracking")
        self.assertEqual(self.follow[-1].message, "")
        self.assertGreater(self.follow[-1].distance_to_go, 0.0)
        self.assertLessEqual(self.follow[-1].distance_to_go, 2.0 + 1e-9)
        recent = [v for t, v, w in self.cmds if t > rospy.get_time() - 0.3]
        self.assertTrue(recent and max(recent) > 0.1, recent)
        self.assertLessEqual(max(recent), rospy.get_param("/motion_controller/max_linear") + 1e-9)
        # Stale pose: the tf stops; the commands decelerate to zero; follow_status says why.
        self.__class__.robot = None
        rospy.sleep(2.0)
        v_last = self.cmds[-1][1]
        self.assertEqual(v_last, 0.0, "still moving %.3f m/s on a stale pose" % v_last)
        self.assertEqual(self.follow[-1].state, FollowStatus.STALE_POSE)
        self.assertEqual(self.follow[-1].state_name, "stale_pose")
        self.assertIn("map -> base_link", self.follow[-1].message)
        v = self.wait_diagnostics("motion controller", DiagnosticStatus.WARN, "map -> base_link")
        self.assertEqual(v["state"], "stale_pose")
        self.assertEqual(float(v["command v m/s"]), 0.0)
        # Fresh pose again, then an empty plan stops it.
        self.__class__.robot = (0.5, 0.5, 0.0)
        rospy.sleep(1.0)
        self.assertGreater(self.cmds[-1][1], 0.0)
        self.assertIn(self.follow[-1].state, (FollowStatus.TRACKING, FollowStatus.TURNING))
        # A correction 0.4 s old (a scan period plus SLAM's processing; under pose_timeout): the pose
        # is that correction on the fresh odometry, not tf's map -> base_link at their latest common
        # time, 0.4 s behind the robot. The robot jumps to the plan's end: 0.2 s later it has arrived.
        self.__class__.correction_lag = 0.4
        rospy.sleep(1.0)
        self.__class__.robot = (2.5, 0.5, 0.0)
        rospy.sleep(0.2)
        self.assertEqual(self.follow[-1].state, FollowStatus.ARRIVED, "steering on a pose 0.4 s old")
        self.__class__.robot = (0.5, 0.5, 0.0)
        self.plan_pub.publish(path_msg([(0.5, 0.5), (2.5, 0.5)]))
        rospy.sleep(0.5)
        # SLAM's correction lags by 1 s (> pose_timeout 0.5, < correction_timeout 2): map -> base_link
        # is 1 s old, but the latest correction on the fresh odometry keeps it driving.
        self.__class__.correction_lag = 1.0
        rospy.sleep(1.5)
        self.assertGreater(self.cmds[-1][1], 0.0, "stopped on a lagging correction")
        self.assertIn(self.follow[-1].state, (FollowStatus.TRACKING, FollowStatus.TURNING))
        # A correction older than correction_timeout: stale.
        self.__class__.correction_lag = 4.0
        rospy.sleep(3.0)
        self.assertEqual(self.cmds[-1][1], 0.0, "still moving on a 4 s old correction")
        self.assertEqual(self.follow[-1].state, FollowStatus.STALE_POSE)
        self.__class__.correction_lag = 0.0
        rospy.sleep(1.0)
        self.assertGreater(self.cmds[-1][1], 0.0)
        self.plan_pub.publish(Path())
        rospy.sleep(1.5)
        self.assertEqual(self.cmds[-1][1], 0.0)
        self.assertEqual(self.follow[-1].state, FollowStatus.IDLE)
        self.__class__.robot = None

    def test_5_invalid_parameters_are_fatal(self):
        for i, (node, param) in enumerate((("planner_node", "_robot_radius:=-0.1"), ("planner_node", "_distance_cap:=0.05"),
                                           ("motion_controller_node", "_lookahead:=0.0"),
                                           ("motion_controller_node", "_turn_in_place_exit:=3.0"))):
            p = subprocess.run(["rosrun", "mbot_planner", node, "__name:=bad_%s_%d" % (node, i), param], timeout=20,
                               stdout=subprocess.PIPE, stderr=subprocess.STDOUT, universal_newlines=True)
            self.assertNotEqual(p.returncode, 0, node + " " + param)
            name = param[1:].split(":=")[0]
            self.assertIn(name, p.stdout, p.stdout)
            self.assertIn("FATAL", p.stdout)

    def test_6_astar_cli(self):
        cli = ["rosrun", "mbot_planner", "astar_cli"]
        maze = os.path.normpath(os.path.join(PKG, "..", "..", "bags", "maze_world.yaml"))
        cases = os.path.join(PKG, "test", "maze_cases.txt")
        p = subprocess.run(cli + ["--map", maze, "--robot-radius", "0.1", "--cases", cases], timeout=60,
                           stdout=subprocess.PIPE, universal_newlines=True)
        lines = p.stdout.strip().splitlines()
        self.assertEqual(lines[-1], "8 passed, 0 failed", p.stdout[-2000:])
        self.assertEqual(p.returncode, 0)
        results = [json.loads(l) for l in lines[:-1]]
        self.assertEqual([r["found"] for r in results], [True] * 6 + [False] * 2)
        self.assertEqual(results[6]["error"], "NoPath")
        self.assertEqual(results[7]["error"], "GoalNotSafe")
        for r in results[:6]:
            self.assertGreaterEqual(r["min_clearance_m"], 0.1)
        p = subprocess.run(cli + ["--map", maze, "--robot-radius", "0.1", "--start", "0", "0", "--goal", "2.4", "1.2",
                                  "--repeat", "3"], timeout=60, stdout=subprocess.PIPE, universal_newlines=True)
        self.assertEqual(p.returncode, 0)
        r = json.loads(p.stdout)
        for k in ("found", "path", "length_m", "min_clearance_m", "expansions", "time_us_mean", "error"):
            self.assertIn(k, r)
        self.assertEqual(r["path"][0], [0, 0])
        self.assertEqual(r["path"][-1], [2.4, 1.2])
        straight = math.hypot(2.4, 1.2)
        self.assertGreater(r["length_m"], straight)
        p = subprocess.run(cli + ["--map", maze, "--robot-radius", "0.1", "--start", "0", "0", "--goal", "-0.45", "0"],
                           timeout=60, stdout=subprocess.PIPE, universal_newlines=True)
        self.assertEqual(p.returncode, 3)
        self.assertEqual(json.loads(p.stdout)["error"], "NoPath")
        for bad in (["--map", "/nonexistent.yaml", "--robot-radius", "0.1", "--start", "0", "0", "--goal", "1", "1"],
                    ["--map", maze, "--robot-radius", "x", "--start", "0", "0", "--goal", "1", "1"],
                    ["--map", maze, "--robot-radius", "0.1", "--start", "0", "0"],
                    ["--map", maze, "--robot-radius", "0.1", "--cases", "/nonexistent.txt"]):
            p = subprocess.run(cli + bad, timeout=60, stdout=subprocess.PIPE, stderr=subprocess.PIPE)
            self.assertEqual(p.returncode, 2, bad)
        # BotLab .map: 40 x 30 cells at 0.05 m, a wall at column 20 with a narrow gap (2 cells:
        # 0.15 m between the wall cells' centres < 2 r) and, in a second map, a wide one (7 cells).
        with tempfile.TemporaryDirectory() as d:
            for gap, should in ((2, 0), (7, 1)):
                rows = []
                for y in range(30):
                    rows.append(" ".join("100" if (x == 20 and not (12 <= y < 12 + gap)) else "-50" for x in range(40)))
                mp = os.path.join(d, "gap%d.map" % gap)
                with open(mp, "w") as f:
                    f.write("0 0 40 30 0.05\n" + "\n".join(rows) + "\n")
                cf = os.path.join(d, "cases%d.txt" % gap)
                with open(cf, "w") as f:
                    f.write("1\n0.5 0.7 1.5 0.7 %d\n" % should)
                p = subprocess.run(cli + ["--map", mp, "--robot-radius", "0.1", "--cases", cf], timeout=60,
                                   stdout=subprocess.PIPE, universal_newlines=True)
                self.assertEqual(p.stdout.strip().splitlines()[-1], "1 passed, 0 failed", p.stdout)
                self.assertEqual(json.loads(p.stdout.splitlines()[0])["found"], bool(should))


if __name__ == "__main__":
    rospy.init_node("nodes_check")
    rostest.rosrun("mbot_planner", "nodes", Nodes, sys.argv)

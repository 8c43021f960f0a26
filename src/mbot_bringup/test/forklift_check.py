#!/usr/bin/env python3
"""rostest (and bench) of the forklift in the simulator: forklift_node + tag_detector_node on the
simulated camera, pallets in the simulator, ground-truth localization. The truth comes from
the simulator (`ground_truth/odom`, `ground_truth/pallets`, `ground_truth/collision`).

`~mode`:
  pick_place  PICK(`~tag_id`): succeeds; at the start of INSERT the forks are aligned with the
              pocket within `~max_lateral` [m] and `~max_yaw` [rad] (ground truth); the pallet is
              carried. Then PLACE at the pick-time pallet pose moved by `~place_offset`
              [dx, dy, dyaw] (map frame): succeeds, the pallet rests within `~max_place_error`
              [m] (and 5 degrees) of the place pose.
  approach    APPROACH(`~tag_id`): succeeds, the robot stops within `~max_standoff_error` [m] of
              the standoff distance (ground truth, along the pallet's normal) and on its axis.
  cancel      PICK, cancelled while the robot drives in APPROACH: PREEMPTED, `cmd_vel` zero and
              the robot (ground truth) stopped within `~max_stop_time` [s] of the cancel.
  tag_lost    PICK with the tags relayed to forklift_node (`tag_detections` -> `forklift_tags`)
              until the robot has driven 0.1 m in APPROACH, then none: ABORTED with
              "APPROACH: tag <id> lost", robot stopped.
  jam         PICK with the simulator's lift jammed: ABORTED with "lift fault: stall",
              forklift_state FAULT, the robot stopped, the lift motor off.
Every mode: no collision (walls or pallets) at any time. With `~result_file` the measurements
are written there as JSON (the bench reads them).
"""
import json
import math
import threading
import time
import unittest

import actionlib
import rospy
import rostest
from actionlib_msgs.msg import GoalStatus
from geometry_msgs.msg import PoseStamped, Twist
from mbot_msgs.msg import (AprilTagDetectionArray, ForkliftAction, ForkliftFeedback, ForkliftGoal, ForkliftState,
                           PalletArray)
from nav_msgs.msg import Odometry
from std_msgs.msg import Bool, Float32

from mbot_common.geometry import angle_diff, pose_from_msg, quaternion_msg_from_yaw, wrap_angle


wrap = wrap_angle


def pose2d(p):
    return tuple(pose_from_msg(p))


class Truth:
    """The simulator's ground truth and what the forklift publishes, with sim-time stamps."""

    def __init__(self, relay):
        self.lock = threading.Lock()
        self.robot = None          # (x, y, yaw)
        self.speed = 0.0
        self.pallets = None        # PalletArray
        self.collided = False
        self.lift_height = None
        self.state = None          # ForkliftState
        self.cmds = []             # (sim t, v, w)
        self.feedback = []         # (sim t, ForkliftFeedback)
        self.relay_on = True
        self.relay_pub = rospy.Publisher("forklift_tags", AprilTagDetectionArray, queue_size=5) if relay else None
        rospy.Subscriber("ground_truth/odom", Odometry, self.on_odom)
        rospy.Subscriber("ground_truth/pallets", PalletArray, self.on_pallets)
        rospy.Subscriber("ground_truth/collision", Bool, self.on_collision)
        rospy.Subscriber("ground_truth/lift_height", Float32, self.on_lift)
        rospy.Subscriber("forklift_state", ForkliftState, self.on_state)
        rospy.Subscriber("cmd_vel", Twist, self.on_cmd)
        if relay:
            rospy.Subscriber("tag_detections", AprilTagDetectionArray, self.on_tags)

    def on_odom(self, m):
        with self.lock:
            self.robot = pose2d(m.pose.pose)
            self.speed = math.hypot(m.twist.twist.linear.x, m.twist.twist.linear.y)

    def on_pallets(self, m):
        with self.lock:
            self.pallets = m

    def on_collision(self, m):
        if m.data:
            self.collided = True

    def on_lift(self, m):
        self.lift_height = m.data

    def on_state(self, m):
        with self.lock:
            self.state = m

    def on_cmd(self, m):
        with self.lock:
            self.cmds.append((rospy.get_time(), m.linear.x, m.angular.z))

    def on_tags(self, m):
        if self.relay_on:
            self.relay_pub.publish(m)

    def pallet(self, tag_id):
        with self.lock:
            if self.pallets is None:
                return None
            for p in self.pallets.pallets:
                if p.tag_id == tag_id:
                    return p
        return None


def sim_sleep(seconds):
    end = rospy.get_time() + seconds
    while rospy.get_time() < end and not rospy.is_shutdown():
        time.sleep(0.01)


class ForkliftSimCheck(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("forklift_check")
        cls.mode = rospy.get_param("~mode", "pick_place")
        cls.tag_id = rospy.get_param("~tag_id", 10)
        cls.result = {"mode": cls.mode, "tag_id": cls.tag_id}
        cls.truth = Truth(relay=cls.mode == "tag_lost")
        cls.client = actionlib.SimpleActionClient("forklift", ForkliftAction)
        assert cls.client.wait_for_server(rospy.Duration(60.0)), "no forklift action server"

    @classmethod
    def tearDownClass(cls):
        path = rospy.get_param("~result_file", "")
        if path:
            with open(path, "w") as f:
                json.dump(cls.result, f, indent=1)

    # -- helpers ------------------------------------------------------------------------------
    def wait_for(self, pred, wall_seconds, what):
        end = time.time() + wall_seconds
        while time.time() < end and not rospy.is_shutdown():
            if pred():
                return
            time.sleep(0.05)
        self.fail("timed out waiting for " + what)

    def wait_ready(self):
        t = self.truth
        self.wait_for(lambda: t.state is not None and t.state.reason == "" and t.state.state == ForkliftState.IDLE
                      and abs(t.state.height) < 2e-3, 60.0, "the lift to home (%s)" % t.state)
        self.wait_for(lambda: t.robot is not None and self.truth.pallet(self.tag_id) is not None, 30.0,
                      "ground truth of the robot and pallet with tag %d" % self.tag_id)

    def send(self, goal):
        self.truth.feedback = []
        self.client.send_goal(goal, feedback_cb=lambda f: self.truth.feedback.append((rospy.get_time(), f)))

    def wait_result(self, wall_seconds):
        self.assertTrue(self.client.wait_for_result(rospy.Duration(wall_seconds)), "no result in time")
        return self.client.get_state(), self.client.get_result()

    def phase_seen(self, phase):
        return any(f.phase == phase for _, f in self.truth.feedback)

    def alignment(self, pallet, robot):
        """Lateral offset of the robot from the pallet's pocket axis and its yaw error to facing the
        front face (ground truth)."""
        px, py, pyaw = pose2d(pallet.pose)
        nx, ny = math.cos(pyaw), math.sin(pyaw)
        dx, dy = robot[0] - px, robot[1] - py
        lateral = -dx * ny + dy * nx
        along = dx * nx + dy * ny  # distance of the robot's centre in front of the pallet's centre
        yaw = wrap(robot[2] - (pyaw + math.pi))
        return lateral, yaw, along

    def assert_stopped(self, within):
        sim_sleep(within)
        self.assertLess(self.truth.speed, 0.01, "the robot still moves")

    def tearDown(self):
        self.assertFalse(self.truth.collided, "a collision (ground_truth/collision)")

    # -- the test -----------------------------------------------------------------------------
    def test_forklift(self):
        self.wait_ready()
        getattr(self, "run_" + self.mode)()
        self.result["collided"] = self.truth.collided

    def run_pick_place(self):
        t = self.truth
        insert_pose = {}

        def on_fb(f):
            t.feedback.append((rospy.get_time(), f))
            if f.phase == ForkliftFeedback.INSERTING and not insert_pose:
                with t.lock:
                    insert_pose["robot"] = t.robot
                insert_pose["pallet"] = t.pallet(self.tag_id)

        start_pallet = t.pallet(self.tag_id)
        t0 = rospy.get_time()
        self.client.send_goal(ForkliftGoal(command=ForkliftGoal.PICK, tag_id=self.tag_id), feedback_cb=on_fb)
        state, res = self.wait_result(300.0)
        self.result["pick_success"] = state == GoalStatus.SUCCEEDED
        self.result["pick_reason"] = res.reason
        self.result["pick_time"] = rospy.get_time() - t0
        self.assertEqual(state, GoalStatus.SUCCEEDED, "PICK failed: " + res.reason)
        self.assertIn("robot", insert_pose, "no INSERTING feedback")
        lateral, yaw, along = self.alignment(insert_pose["pallet"], insert_pose["robot"])
        self.result.update(insert_lateral=lateral, insert_yaw_deg=math.degrees(yaw), insert_along=along)
        rospy.loginfo("forklift_check: at INSERT lateral %.4f m, yaw %.2f deg, %.3f m from the pallet centre",
                      lateral, math.degrees(yaw), along)
        self.assertLess(abs(lateral), rospy.get_param("~max_lateral", 0.015))
        self.assertLess(abs(yaw), rospy.get_param("~max_yaw", math.radians(2.0)))
        carried = t.pallet(self.tag_id)
        self.assertTrue(carried.carried, "the pallet is not on the forks")
        self.assertGreater(carried.lift, 0.005)

        dx, dy, dyaw = rospy.get_param("~place_offset", [0.0, 1.0, 0.0])
        sx, sy, syaw = pose2d(start_pallet.pose)
        place = (sx + dx, sy + dy, wrap(syaw + dyaw))
        goal = ForkliftGoal(command=ForkliftGoal.PLACE)
        goal.place_pose = PoseStamped()
        goal.place_pose.header.frame_id = "map"
        goal.place_pose.pose.position.x, goal.place_pose.pose.position.y = place[0], place[1]
        goal.place_pose.pose.orientation = quaternion_msg_from_yaw(place[2])
        t1 = rospy.get_time()
        self.send(goal)
        state, res = self.wait_result(300.0)
        self.result["place_success"] = state == GoalStatus.SUCCEEDED
        self.result["place_reason"] = res.reason
        self.result["place_time"] = rospy.get_time() - t1
        self.assertEqual(state, GoalStatus.SUCCEEDED, "PLACE failed: " + res.reason)
        sim_sleep(0.5)
        placed = t.pallet(self.tag_id)
        self.assertFalse(placed.carried, "still on the forks")
        self.assertLess(placed.lift, 1e-3)
        px, py, pyaw = pose2d(placed.pose)
        err = math.hypot(px - place[0], py - place[1])
        self.result.update(place_error=err, place_yaw_error_deg=math.degrees(angle_diff(pyaw, place[2])),
                           carried_distance=math.hypot(px - sx, py - sy))
        rospy.loginfo("forklift_check: placed %.4f m / %.2f deg from the place pose (carried %.2f m)", err,
                      math.degrees(angle_diff(pyaw, place[2])), math.hypot(px - sx, py - sy))
        self.assertLess(err, rospy.get_param("~max_place_error", 0.05))
        self.assertLess(abs(angle_diff(pyaw, place[2])), math.radians(5.0))

    def run_approach(self):
        t = self.truth
        self.send(ForkliftGoal(command=ForkliftGoal.APPROACH, tag_id=self.tag_id))
        state, res = self.wait_result(200.0)
        self.result["approach_success"] = state == GoalStatus.SUCCEEDED
        self.result["approach_reason"] = res.reason
        self.assertEqual(state, GoalStatus.SUCCEEDED, "APPROACH failed: " + res.reason)
        sim_sleep(0.3)
        p = t.pallet(self.tag_id)
        with t.lock:
            robot = t.robot
        lateral, yaw, along = self.alignment(p, robot)
        depth = rospy.get_param("~pallet_depth", 0.12)
        standoff_error = (along - 0.5 * depth) - rospy.get_param("~standoff", 0.25)
        self.result.update(standoff_error=standoff_error, approach_lateral=lateral, approach_yaw_deg=math.degrees(yaw))
        rospy.loginfo("forklift_check: APPROACH stopped %.4f m from the standoff, lateral %.4f m, yaw %.2f deg",
                      standoff_error, lateral, math.degrees(yaw))
        self.assertLess(abs(standoff_error), rospy.get_param("~max_standoff_error", 0.02))
        self.assertLess(abs(lateral), rospy.get_param("~max_lateral", 0.015))
        self.assertFalse(p.carried)

    def run_cancel(self):
        t = self.truth
        self.send(ForkliftGoal(command=ForkliftGoal.PICK, tag_id=self.tag_id))
        self.wait_for(lambda: self.phase_seen(ForkliftFeedback.APPROACHING) and t.speed > 0.03, 120.0,
                      "the robot driving in APPROACH")
        t_cancel = rospy.get_time()
        self.client.cancel_goal()
        state, res = self.wait_result(30.0)
        self.assertEqual(state, GoalStatus.PREEMPTED)
        self.assertEqual(res.reason, "cancelled in APPROACH")
        max_stop = rospy.get_param("~max_stop_time", 0.3)
        stopped_at = None
        end = time.time() + 10.0
        while time.time() < end and stopped_at is None:
            if t.speed < 0.005:
                stopped_at = rospy.get_time()
            time.sleep(0.002)
        self.assertIsNotNone(stopped_at, "the robot never stopped")
        with t.lock:
            after = [c for c in t.cmds if c[0] >= t_cancel - 1e-3]
        first_zero = next((i for i, c in enumerate(after) if c[1] == 0.0 and c[2] == 0.0), None)
        self.assertIsNotNone(first_zero, "no zero cmd_vel after the cancel")
        # A command already on its way when the cancel was sent may arrive after it; from the
        # first zero on (in arrival order), nothing moves the robot.
        self.assertLess(after[first_zero][0] - t_cancel, 0.05,
                        "the stop came %.3f s after the cancel" % (after[first_zero][0] - t_cancel))
        self.assertTrue(all(c[1] == 0.0 and c[2] == 0.0 for c in after[first_zero:]),
                        "moved after the stop (cancel at %.3f): %s" % (t_cancel, after[:12]))
        self.result["stop_time"] = stopped_at - t_cancel
        rospy.loginfo("forklift_check: stopped %.3f s (sim) after the cancel", stopped_at - t_cancel)
        self.assertLess(stopped_at - t_cancel, max_stop)
        self.assert_stopped(1.0)
        self.assertIn(t.state.state, (ForkliftState.IDLE, ForkliftState.HOLDING))

    def run_tag_lost(self):
        t = self.truth
        self.send(ForkliftGoal(command=ForkliftGoal.PICK, tag_id=self.tag_id))
        self.wait_for(lambda: self.phase_seen(ForkliftFeedback.APPROACHING), 120.0, "APPROACH")
        with t.lock:
            start = t.robot
        self.wait_for(lambda: math.hypot(t.robot[0] - start[0], t.robot[1] - start[1]) > 0.1, 60.0,
                      "0.1 m of APPROACH")
        t.relay_on = False
        t_off = rospy.get_time()
        state, res = self.wait_result(60.0)
        self.assertEqual(state, GoalStatus.ABORTED)
        self.assertIn("APPROACH: tag %d lost for" % self.tag_id, res.reason)
        self.result["lost_after"] = rospy.get_time() - t_off
        self.assert_stopped(0.5)

    def run_jam(self):
        t = self.truth
        self.send(ForkliftGoal(command=ForkliftGoal.PICK, tag_id=self.tag_id))
        state, res = self.wait_result(300.0)
        self.assertEqual(state, GoalStatus.ABORTED)
        self.assertIn("lift fault: stall", res.reason)
        self.wait_for(lambda: t.state.state == ForkliftState.FAULT and "stall" in t.state.reason, 5.0,
                      "forklift_state FAULT with the stall (%s)" % t.state)
        self.assert_stopped(0.5)
        h = t.lift_height
        sim_sleep(1.0)
        self.assertAlmostEqual(t.lift_height, h, delta=1e-4)


if __name__ == "__main__":
    rostest.rosrun("mbot_bringup", "forklift_check", ForkliftSimCheck)

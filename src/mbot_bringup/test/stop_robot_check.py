#!/usr/bin/env python3
"""rostest of stop_robot (std_srvs/Trigger on robot_control), without the simulator.

The test serves explore/stop and cancel_goal (recording the calls), runs a forklift action
server with a goal in progress, and plays a follower that keeps publishing cmd_vel until its
plan is cancelled. One stop_robot call must:
- publish a zero cmd_vel within 0.2 s of the call and keep the last command zero for hold_time;
- call explore/stop and cancel_goal once each;
- preempt the forklift goal (actionlib cancel-all);
- answer success with a message naming each step, and name `slow_stop` (a service that does
  not answer within service_timeout) as failed: then success is false.
With no services advertised (the second call) the answer says "not running" and succeeds.
robot_control's diagnostics (`<node>: stop_robot`) report the failed stop as WARN.
"""
import sys
import threading
import time
import unittest

import actionlib
import rospy
import rostest
from actionlib_msgs.msg import GoalStatus
from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus
from geometry_msgs.msg import Twist
from mbot_msgs.msg import ForkliftAction, ForkliftGoal
from std_srvs.srv import Trigger, TriggerResponse


class StopRobot(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.lock = threading.Lock()
        cls.cmds, cls.calls = [], []
        cls.driving = True
        rospy.Subscriber("cmd_vel", Twist, cls.on_cmd, queue_size=100)
        cls.diag = []
        rospy.Subscriber("/diagnostics", DiagnosticArray, lambda m: cls.diag.extend(
            s for s in m.status if s.name.endswith(": stop_robot")), queue_size=50)
        cls.cmd_pub = rospy.Publisher("cmd_vel", Twist, queue_size=10)
        cls.srvs = [rospy.Service(n, Trigger, cls.handler(n)) for n in ("explore/stop", "cancel_goal", "slow_stop")]
        cls.server = actionlib.SimpleActionServer("forklift", ForkliftAction, cls.execute, auto_start=False)
        cls.server.start()
        cls.client = actionlib.SimpleActionClient("forklift", ForkliftAction)
        assert cls.client.wait_for_server(rospy.Duration(10.0))
        rospy.Timer(rospy.Duration(0.05), cls.follower)
        rospy.wait_for_service("stop_robot", 20.0)
        cls.stop = rospy.ServiceProxy("stop_robot", Trigger)

    @classmethod
    def on_cmd(cls, m):
        with cls.lock:
            cls.cmds.append((time.time(), m.linear.x, m.angular.z))

    @classmethod
    def handler(cls, name):
        def h(_):
            with cls.lock:
                cls.calls.append(name)
            if name == "cancel_goal":
                cls.driving = False  # the planner clears the path: the follower stops
            if name == "slow_stop":
                time.sleep(2.0)
            return TriggerResponse(success=True, message="%s done" % name)
        return h

    @classmethod
    def follower(cls, _):
        if cls.driving:
            t = Twist()
            t.linear.x = 0.2
            t.angular.z = 0.3
            cls.cmd_pub.publish(t)

    @classmethod
    def execute(cls, _goal):
        end = time.time() + 30.0
        while time.time() < end and not rospy.is_shutdown():
            if cls.server.is_preempt_requested():
                cls.server.set_preempted(text="cancelled")
                return
            time.sleep(0.02)
        cls.server.set_aborted(text="not cancelled")

    def test_1_stop_stops_everything(self):
        self.client.send_goal(ForkliftGoal(command=ForkliftGoal.PICK, tag_id=3))
        end = time.time() + 5.0
        while self.client.get_state() != GoalStatus.ACTIVE and time.time() < end:
            time.sleep(0.02)
        self.assertEqual(self.client.get_state(), GoalStatus.ACTIVE)
        time.sleep(0.3)
        with self.lock:
            self.assertTrue(self.cmds and self.cmds[-1][1] > 0.0, "the follower is not driving")
        t0 = time.time()
        res = self.stop()
        t1 = time.time()
        self.assertFalse(res.success, "slow_stop did not answer but the stop says success: %s" % res.message)
        for part in ("forklift: every goal cancelled", "explore/stop: explore/stop done", "cancel_goal: cancel_goal done",
                     "slow_stop: no answer within 0.5 s", "cmd_vel: zero for 1.0 s"):
            self.assertIn(part, res.message)
        self.assertTrue(self.client.wait_for_result(rospy.Duration(3.0)))
        self.assertEqual(self.client.get_state(), GoalStatus.PREEMPTED)
        with self.lock:
            self.assertEqual(sorted(self.calls), ["cancel_goal", "explore/stop", "slow_stop"])
            after = [c for c in self.cmds if c[0] >= t0]
        zeros = [c for c in after if c[1] == 0.0 and c[2] == 0.0]
        self.assertTrue(zeros, "no zero cmd_vel")
        self.assertLess(zeros[0][0] - t0, 0.2, "the first zero command came late")
        # The hold: the last command before the answer is zero, and zeros span about hold_time.
        before_answer = [c for c in after if c[0] <= t1 + 0.05]
        self.assertEqual(before_answer[-1][1:], (0.0, 0.0))
        self.assertGreater(zeros[-1][0] - zeros[0][0], 0.8)
        self.assertGreater(t1 - t0, 1.0)  # 0.5 s timeout + 1.0 s hold
        # robot_control's diagnostics report the failed stop (WARN) within 2 s.
        end = time.time() + 3.0
        while time.time() < end and not (self.diag and self.diag[-1].message.startswith("last stop FAILED")):
            time.sleep(0.05)
        self.assertTrue(self.diag, "no robot_control diagnostics")
        self.assertEqual(self.diag[-1].level, DiagnosticStatus.WARN, self.diag[-1])
        self.assertIn("slow_stop: no answer", self.diag[-1].message)

    def test_2_nothing_running(self):
        for s in self.srvs:
            s.shutdown()
        time.sleep(0.5)
        res = self.stop()
        self.assertTrue(res.success, res.message)
        self.assertIn("explore/stop: not running", res.message)
        self.assertIn("cancel_goal: not running", res.message)


if __name__ == "__main__":
    rospy.init_node("stop_robot_check")
    rostest.rosrun("mbot_bringup", "stop_robot", StopRobot, sys.argv)

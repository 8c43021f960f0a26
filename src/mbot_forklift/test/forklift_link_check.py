#!/usr/bin/env python3
"""forklift_node on a scripted lift link (lift_plant.py), no simulator: homing, SET_HEIGHT
through the action, invalid goals, cancel stops the robot within 0.3 s, SEARCH times out with
its reason, a jammed lift faults and stops driving, a link that does not apply the duty (a
bridge in firmware mode) and a silent encoder are lift faults. The tests run in order."""
import math
import threading
import time
import unittest

import actionlib
import rospy
import rostest
from actionlib_msgs.msg import GoalStatus
from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus
from geometry_msgs.msg import Twist
from mbot_msgs.msg import ForkliftAction, ForkliftGoal, ForkliftState
from std_msgs.msg import Float32
from std_srvs.srv import Trigger

PLANT = "/lift_plant"


class Watch:
    def __init__(self):
        self.lock = threading.Lock()
        self.state = None
        self.height = None
        self.duty = None
        self.cmds = []  # (wall time, v, w)
        rospy.Subscriber("forklift_state", ForkliftState, self.on_state)
        rospy.Subscriber("lift_plant/height", Float32, self.on_height)
        rospy.Subscriber("forklift/lift_pwm", Float32, self.on_duty)
        rospy.Subscriber("cmd_vel", Twist, self.on_cmd)
        self.diag = []
        rospy.Subscriber("/diagnostics", DiagnosticArray, self.on_diag)

    def on_state(self, m):
        with self.lock:
            self.state = m

    def on_height(self, m):
        self.height = m.data

    def on_diag(self, m):
        self.diag.append(m)

    def on_duty(self, m):
        self.duty = m.data

    def on_cmd(self, m):
        with self.lock:
            self.cmds.append((time.time(), m.linear.x, m.angular.z))

    def wait(self, pred, timeout):
        end = time.time() + timeout
        while time.time() < end and not rospy.is_shutdown():
            with self.lock:
                if self.state is not None and pred(self.state):
                    return True
            time.sleep(0.02)
        return False


class ForkliftLinkCheck(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("forklift_link_check")
        cls.w = Watch()
        cls.client = actionlib.SimpleActionClient("forklift", ForkliftAction)
        assert cls.client.wait_for_server(rospy.Duration(30.0)), "no forklift action server"

    def goal(self, **kw):
        g = ForkliftGoal()
        for k, v in kw.items():
            setattr(g, k, v)
        return g

    def run_goal(self, goal, timeout):
        self.client.send_goal(goal)
        self.assertTrue(self.client.wait_for_result(rospy.Duration(timeout)), "no result within %.0f s" % timeout)
        return self.client.get_state(), self.client.get_result()

    def test_1_homes_then_sets_heights(self):
        # The plant starts at 3 cm: homing drives down to the bottom stop and calls it 0.
        self.assertTrue(self.w.wait(lambda s: s.state == ForkliftState.IDLE and s.reason == "" and abs(s.height) < 1e-3, 20.0),
                        "lift not homed: %s" % self.w.state)
        self.assertLess(self.w.height, 1e-3)
        for h in (0.05, 0.02):
            state, res = self.run_goal(self.goal(command=ForkliftGoal.SET_HEIGHT, height=h), 20.0)
            self.assertEqual(state, GoalStatus.SUCCEEDED, res.reason)
            time.sleep(0.3)
            self.assertAlmostEqual(self.w.height, h, delta=0.002)
            self.assertEqual(self.w.state.state, ForkliftState.HOLDING)
            self.assertAlmostEqual(self.w.state.height, h, delta=0.002)

    def test_2_invalid_goals_are_aborted_with_the_reason(self):
        state, res = self.run_goal(self.goal(command=ForkliftGoal.SET_HEIGHT, height=float("nan")), 5.0)
        self.assertEqual(state, GoalStatus.ABORTED)
        self.assertIn("height is not finite", res.reason)
        state, res = self.run_goal(self.goal(command=ForkliftGoal.PICK, tag_id=-2), 5.0)
        self.assertEqual(state, GoalStatus.ABORTED)
        self.assertIn("tag_id must be >= 0", res.reason)
        state, res = self.run_goal(self.goal(command=9), 5.0)
        self.assertEqual(state, GoalStatus.ABORTED)
        self.assertIn("unknown command 9", res.reason)

    def test_3_search_times_out_turning_in_place(self):
        t0 = time.time()
        state, res = self.run_goal(self.goal(command=ForkliftGoal.PICK, tag_id=5), 20.0)
        self.assertEqual(state, GoalStatus.ABORTED)
        self.assertEqual(res.reason, "SEARCH: tag 5 not seen within 3.0 s")
        # The stop goes out before the result, but on another topic: allow it 0.5 s to arrive.
        end = time.time() + 0.5
        while time.time() < end:
            with self.w.lock:
                last = self.w.cmds[-1]
            if (last[1], last[2]) == (0.0, 0.0):
                break
            time.sleep(0.02)
        with self.w.lock:
            turning = [c for c in self.w.cmds if c[0] > t0 and c[2] != 0.0]
            last = self.w.cmds[-1]
        self.assertTrue(turning, "SEARCH never turned")
        self.assertTrue(all(abs(c[1]) < 1e-9 and abs(c[2] - 0.5) < 1e-6 for c in turning), "SEARCH turns in place at 0.5 rad/s")
        self.assertEqual((last[1], last[2]), (0.0, 0.0), "stopped at the end")

    def test_4_cancel_stops_the_robot_within_0_3_s(self):
        self.client.send_goal(self.goal(command=ForkliftGoal.APPROACH, tag_id=5))
        time.sleep(1.0)
        with self.w.lock:
            self.assertTrue(self.w.cmds and self.w.cmds[-1][2] != 0.0, "not searching")
        t_cancel = time.time()
        self.client.cancel_goal()
        self.assertTrue(self.client.wait_for_result(rospy.Duration(5.0)))
        self.assertEqual(self.client.get_state(), GoalStatus.PREEMPTED)
        self.assertEqual(self.client.get_result().reason, "cancelled in SEARCH")
        time.sleep(0.5)
        with self.w.lock:
            after = [c for c in self.w.cmds if c[0] > t_cancel]
        self.assertTrue(after, "no command after the cancel")
        first_zero = next(c[0] for c in after if c[1] == 0.0 and c[2] == 0.0)
        self.assertLess(first_zero - t_cancel, 0.3)
        self.assertTrue(all(c[1] == 0.0 and c[2] == 0.0 for c in after if c[0] >= first_zero), "moved after the stop")

    def test_5_a_silent_encoder_is_a_fault_and_home_clears_it(self):
        rospy.set_param(PLANT + "/silent", True)
        self.assertTrue(self.w.wait(lambda s: s.state == ForkliftState.FAULT and "no forklift/lift_encoder" in s.reason, 3.0),
                        "no fault: %s" % self.w.state)
        # The diagnostics say so too (ERROR with the fault's reason).
        end = time.time() + 3.0
        fault = None
        while fault is None and time.time() < end:
            for a in list(self.w.diag):
                for st in a.status:
                    if st.name.endswith(": forklift") and st.level == DiagnosticStatus.ERROR and \
                            "no forklift/lift_encoder" in st.message:
                        fault = st
            time.sleep(0.1)
        self.assertIsNotNone(fault, "no ERROR diagnostics for the lift fault")
        rospy.set_param(PLANT + "/silent", False)
        time.sleep(0.3)
        home = rospy.ServiceProxy("forklift/home", Trigger)
        r = home()
        self.assertTrue(r.success, r.message)
        self.assertIn("clears the fault", r.message)
        self.assertTrue(self.w.wait(lambda s: s.state == ForkliftState.IDLE and s.reason == "" and abs(s.height) < 1e-3, 20.0),
                        "not homed again: %s" % self.w.state)
        self.assertLess(self.w.height, 1e-3)

    def test_6_a_jammed_lift_faults_and_stops_driving(self):
        rospy.set_param(PLANT + "/jam_height", 0.035)
        state, res = self.run_goal(self.goal(command=ForkliftGoal.SET_HEIGHT, height=0.07), 20.0)
        self.assertEqual(state, GoalStatus.ABORTED)
        self.assertIn("LIFT: lift fault: stall", res.reason)
        self.assertTrue(self.w.wait(lambda s: s.state == ForkliftState.FAULT and "stall" in s.reason, 3.0))
        time.sleep(0.3)
        self.assertEqual(self.w.duty, 0.0, "the motor keeps pushing")
        self.assertLess(self.w.height, 0.0351)
        # A fault stays until the lift is homed again; a new task fails at once with the reason.
        state, res = self.run_goal(self.goal(command=ForkliftGoal.SET_HEIGHT, height=0.01), 5.0)
        self.assertEqual(state, GoalStatus.ABORTED)
        self.assertIn("lift fault", res.reason)
        rospy.set_param(PLANT + "/jam_height", -1.0)


class ForkliftRefusedLinkCheck(unittest.TestCase):
    """The link never applies the duty (a bridge in control_mode firmware): homing must not take
    the standstill for the bottom stop."""

    def test_duty_not_applied_is_a_fault(self):
        rospy.init_node("forklift_refused_check")
        w = Watch()
        self.assertTrue(w.wait(lambda s: s.state == ForkliftState.FAULT, 10.0), "no fault: %s" % w.state)
        self.assertIn("lift duty not applied", w.state.reason)
        self.assertIn("control_mode:=host", w.state.reason)
        time.sleep(0.3)
        self.assertEqual(w.duty, 0.0)


if __name__ == "__main__":
    import sys
    if "--refused" in sys.argv:
        rostest.rosrun("mbot_forklift", "forklift_refused_check", ForkliftRefusedLinkCheck)
    else:
        rostest.rosrun("mbot_forklift", "forklift_link_check", ForkliftLinkCheck)

"""robot_control: the `stop_robot` service (std_srvs/Trigger), the rviz panel's big red button
and the command line's `rosservice call /stop_robot`.

A stop, in this order:
1. zero `cmd_vel` at once (before anything that may wait);
2. every goal of each action server in `stop_actions` cancelled (an empty actionlib GoalID on
   `<name>/cancel`: actionlib's "cancel all");
3. each std_srvs/Trigger service of `stop_services` called (explore/stop: exploration IDLE;
   cancel_goal: the planner forgets its goal and the follower gets an empty plan); one not
   advertised is skipped and named in the answer;
4. zero `cmd_vel` for `hold_time` at `hold_rate`, which outlasts a follower's last command.
The answer is success unless a service call failed (an exception or no answer within
`service_timeout`); its message says what each step did.
"""
import threading

import rospy
from actionlib_msgs.msg import GoalID
from geometry_msgs.msg import Twist
from std_srvs.srv import Trigger, TriggerResponse

from mbot_common.diagnostics import OK, WARN, StateReport, start_diagnostics

from mbot_bringup.params import ROBOT_CONTROL_PARAMS, read_private_params


class StopRobot:
    """The stop: publishers are made at start-up so that subscribers are connected before a call."""

    def __init__(self, params, trigger_proxy=None):
        self.p = params
        self.cmd_pub = rospy.Publisher("cmd_vel", Twist, queue_size=10)
        self.cancel_pubs = [(name, rospy.Publisher(name.rstrip("/") + "/cancel", GoalID, queue_size=10))
                            for name in params["stop_actions"]]
        self.proxy = trigger_proxy or self._call_trigger
        self.lock = threading.Lock()  # one stop at a time
        self.stops = 0
        self.state = StateReport("ready: no stop requested", stops=0)

    def _call_trigger(self, name):
        """(answered, success, message) of one Trigger call; not advertised -> (False, True, ...)."""
        try:
            rospy.wait_for_service(name, timeout=min(0.2, self.p["service_timeout"]))
        except rospy.ROSException:
            return False, True, "not running"
        holder = {}

        def call():
            try:
                holder["res"] = rospy.ServiceProxy(name, Trigger)()
            except (rospy.ServiceException, rospy.ROSException) as e:
                holder["err"] = str(e)

        t = threading.Thread(target=call, daemon=True)
        t.start()
        t.join(self.p["service_timeout"])
        if t.is_alive():
            return True, False, "no answer within %.1f s" % self.p["service_timeout"]
        if "err" in holder:
            return True, False, "call failed: %s" % holder["err"]
        r = holder["res"]
        return True, True, r.message if r.success else "refused: %s" % r.message

    def stop(self):
        with self.lock:
            self.stops += 1
            zero = Twist()
            self.cmd_pub.publish(zero)
            parts, ok = [], True
            for name, pub in self.cancel_pubs:
                pub.publish(GoalID())
                parts.append("%s: every goal cancelled" % name)
            for name in self.p["stop_services"]:
                _, success, message = self.proxy(name)
                ok = ok and success
                parts.append("%s: %s" % (name, message))
            self.cmd_pub.publish(zero)
            hold = self.p["hold_time"]
            if hold > 0.0:
                rate = rospy.Rate(self.p["hold_rate"])
                end = rospy.get_rostime() + rospy.Duration(hold)
                while not rospy.is_shutdown() and rospy.get_rostime() < end:
                    self.cmd_pub.publish(zero)
                    rate.sleep()
                parts.append("cmd_vel: zero for %.1f s" % hold)
            message = "; ".join(parts)
            (rospy.loginfo if ok else rospy.logwarn)("robot_control: stop_robot: %s", message)
            self.state.set("last stop %s: %s" % ("ok" if ok else "FAILED", message), OK if ok else WARN,
                           stops=self.stops)
            return ok, message

    def on_service(self, _req):
        ok, message = self.stop()
        return TriggerResponse(success=ok, message=message)


def check(p):
    """The parameters' ranges; '' when fine."""
    if p["hold_time"] < 0.0:
        return "~hold_time must be >= 0 (got %g)" % p["hold_time"]
    if p["hold_rate"] <= 0.0:
        return "~hold_rate must be > 0 (got %g)" % p["hold_rate"]
    if p["service_timeout"] <= 0.0:
        return "~service_timeout must be > 0 (got %g)" % p["service_timeout"]
    return ""


def main():
    rospy.init_node("robot_control")
    p = read_private_params(ROBOT_CONTROL_PARAMS, "robot_control")
    if p is None:
        return 2
    why = check(p)
    if why:
        rospy.logfatal("robot_control: %s", why)
        return 2
    stopper = StopRobot(p)
    rospy.Service("stop_robot", Trigger, stopper.on_service)
    diagnostics = start_diagnostics("stop_robot", stopper.state.fill)  # noqa: F841 (kept for the node's life)
    rospy.loginfo("robot_control: stop_robot ready (services %s, actions %s)",
                  ", ".join(p["stop_services"]) or "none", ", ".join(p["stop_actions"]) or "none")
    rospy.spin()
    return 0

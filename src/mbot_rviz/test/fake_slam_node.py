#!/usr/bin/env python3
"""Test helper for panel_widgets.test, run as slam_node: save_map answers with the ~save_path it
reads when called (so the caller must have set it before), set_slam_mode records the request in
~last_mode, ~last_map_file, ~last_initial_pose, publishes slam_mode (latched) and, in
localization_only, localization_status (LOCALIZED, fit 0.91) at 5 Hz; a map file under
/nonexistent is refused with "cannot read <file>"."""
import rospy
from mbot_msgs.msg import LocalizationStatus
from mbot_msgs.srv import SetSlamMode, SetSlamModeResponse
from std_msgs.msg import String
from std_srvs.srv import Trigger, TriggerResponse


def main():
    rospy.init_node("slam_node")
    mode_pub = rospy.Publisher("slam_mode", String, queue_size=1, latch=True)
    status_pub = rospy.Publisher("localization_status", LocalizationStatus, queue_size=1, latch=True)
    state = {"mode": None}

    def save(_req):
        path = rospy.get_param("~save_path", "")
        if not path:
            return TriggerResponse(False, "~save_path is not set")
        return TriggerResponse(True, "saved " + path)

    def set_mode(req):
        rospy.set_param("~last_mode", req.mode)
        rospy.set_param("~last_map_file", req.map_file)
        rospy.set_param("~last_initial_pose", req.initial_pose)
        if req.map_file.startswith("/nonexistent"):
            return SetSlamModeResponse(False, "cannot read " + req.map_file)
        if req.mode not in ("full", "localization_only"):
            return SetSlamModeResponse(False, "unknown mode '%s'" % req.mode)
        state["mode"] = req.mode
        mode_pub.publish(String(req.mode))
        return SetSlamModeResponse(True, "switched to " + req.mode)

    rospy.Service("save_map", Trigger, save)
    rospy.Service("set_slam_mode", SetSlamMode, set_mode)
    rate = rospy.Rate(5.0)
    while not rospy.is_shutdown():
        if state["mode"] == "localization_only":
            status_pub.publish(LocalizationStatus(state=LocalizationStatus.LOCALIZED, state_name="localized",
                                                  fit=0.91, particles=0))
        try:
            rate.sleep()
        except rospy.ROSInterruptException:
            break


if __name__ == "__main__":
    main()

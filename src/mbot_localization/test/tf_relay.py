#!/usr/bin/env python3
"""Test helper: forwards a bag's /tf (played on ~input) to /tf without the transforms whose child
is in ~drop_children (the bag's own map -> odom, which the node under test must provide).
With ~kidnap_after > 0, every odom -> base_link stamped more than that many seconds after the
first one is composed with the offset (~kidnap_x, ~kidnap_y, ~kidnap_a) in the odom frame: the
odometry jumps while the robot does not move, which to the localization is a kidnapping."""
import math

import rospy
from mbot_common import quaternion_from_yaw, yaw_from_quaternion
from mbot_common.tf_relay import run_relay


def make_hook():
    after = rospy.get_param("~kidnap_after", 0.0)
    kx, ky, ka = rospy.get_param("~kidnap_x", 0.0), rospy.get_param("~kidnap_y", 0.0), rospy.get_param("~kidnap_a", 0.0)
    state = {"t0": None, "announced": False}

    def kidnap(t):
        x, y = t.transform.translation.x, t.transform.translation.y
        yaw = yaw_from_quaternion(t.transform.rotation)
        c, s = math.cos(ka), math.sin(ka)
        t.transform.translation.x = kx + c * x - s * y
        t.transform.translation.y = ky + s * x + c * y
        r = t.transform.rotation
        r.x, r.y, r.z, r.w = quaternion_from_yaw(yaw + ka)

    def hook(t):
        if after > 0 and t.child_frame_id.lstrip("/") == "base_link" and t.header.frame_id.lstrip("/") == "odom":
            st = t.header.stamp.to_sec()
            if state["t0"] is None:
                state["t0"] = st
            if st - state["t0"] > after:
                if not state["announced"]:
                    rospy.loginfo("tf_relay: kidnapping at %.3f", st)
                    rospy.set_param("/kidnap_stamp", st)
                    state["announced"] = True
                kidnap(t)

    return hook


def main():
    run_relay("tf_relay", make_hook)


if __name__ == "__main__":
    main()

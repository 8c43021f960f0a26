#!/usr/bin/env python3
"""Test helper: forwards a bag's /tf (played on ~input) to /tf without the transforms whose child
is in ~drop_children (the bag's own map -> odom, which the node under test must provide).
With ~kidnap_after > 0, every odom -> base_link stamped more than that many seconds after the
first one is composed with the offset (~kidnap_x, ~kidnap_y, ~kidnap_a) in the odom frame: the
odometry jumps while the robot does not move, which to the localization is a kidnapping."""
import math

import rospy
from mbot_common import quaternion_from_yaw, yaw_from_quaternion
from tf2_msgs.msg import TFMessage


def main():
    rospy.init_node("tf_relay")
    drop = set(rospy.get_param("~drop_children", ["odom"]))
    after = rospy.get_param("~kidnap_after", 0.0)
    kx, ky, ka = rospy.get_param("~kidnap_x", 0.0), rospy.get_param("~kidnap_y", 0.0), rospy.get_param("~kidnap_a", 0.0)
    pub = rospy.Publisher("/tf", TFMessage, queue_size=500)
    state = {"t0": None, "announced": False}

    def kidnap(t):
        x, y = t.transform.translation.x, t.transform.translation.y
        yaw = yaw_from_quaternion(t.transform.rotation)
        c, s = math.cos(ka), math.sin(ka)
        t.transform.translation.x = kx + c * x - s * y
        t.transform.translation.y = ky + s * x + c * y
        r = t.transform.rotation
        r.x, r.y, r.z, r.w = quaternion_from_yaw(yaw + ka)

    def cb(msg):
        keep = []
        for t in msg.transforms:
            child = t.child_frame_id.lstrip("/")
            if child in drop:
                continue
            if after > 0 and child == "base_link" and t.header.frame_id.lstrip("/") == "odom":
                st = t.header.stamp.to_sec()
                if state["t0"] is None:
                    state["t0"] = st
                if st - state["t0"] > after:
                    if not state["announced"]:
                        rospy.loginfo("tf_relay: kidnapping at %.3f", st)
                        rospy.set_param("/kidnap_stamp", st)
                        state["announced"] = True
                    kidnap(t)
            keep.append(t)
        if keep:
            pub.publish(TFMessage(transforms=keep))

    rospy.Subscriber(rospy.get_param("~input", "/tf_bag"), TFMessage, cb, queue_size=500)
    rospy.spin()


if __name__ == "__main__":
    main()

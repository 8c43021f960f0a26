"""Relaying a recorded /tf without some of its transforms (no rospy at import).

A bag recorded with localization running holds that localization's own `map -> odom`; played
back into a SLAM or MCL node under test, it would fight the transform the node publishes. The
bag's /tf is therefore played on another topic (`rosbag play ... /tf:=/tf_bag`) and relayed to
/tf without the transforms whose child frame is dropped (scripts/tf_relay, `~drop_children`).
"""


def strip_frame(frame):
    return frame.lstrip("/")


def keep_transforms(transforms, drop_children, hook=None):
    """The transforms whose child frame is not in `drop_children` (names without a leading
    slash), each passed through `hook(t)` when one is given (a test's hook may change `t`)."""
    keep = []
    for t in transforms:
        if strip_frame(t.child_frame_id) in drop_children:
            continue
        if hook is not None:
            hook(t)
        keep.append(t)
    return keep


def run_relay(node_name="tf_relay", make_hook=None):
    """The relay node: ~input (/tf_bag) -> /tf without ~drop_children ([odom]). Blocks.
    `make_hook()`, called once the node exists (so it can read private parameters), returns
    the hook given to keep_transforms."""
    import rospy
    from tf2_msgs.msg import TFMessage

    rospy.init_node(node_name)
    hook = make_hook() if make_hook is not None else None
    drop = {strip_frame(str(c)) for c in rospy.get_param("~drop_children", ["odom"])}
    pub = rospy.Publisher("/tf", TFMessage, queue_size=500)

    def cb(msg):
        keep = keep_transforms(msg.transforms, drop, hook)
        if keep:
            pub.publish(TFMessage(transforms=keep))

    rospy.Subscriber(rospy.get_param("~input", "/tf_bag"), TFMessage, cb, queue_size=500)
    rospy.loginfo("%s: %s -> /tf without the transforms to %s", node_name, rospy.get_param("~input", "/tf_bag"),
                  ", ".join(sorted(drop)) or "(nothing)")
    rospy.spin()

"""The tf helper of the Python nodes (the Python side of mbot_common/ros/tf_lookup.h).

`TfLookup(buffer).lookup(target, source, stamp)` returns the transform (geometry_msgs/
TransformStamped) that maps `source` coordinates into `target`, or None after a throttled
warning naming both frames, the time and tf's reason; callers skip their message. Nothing
is raised. `matrix(transform)` turns one into a rotation matrix and a translation (numpy).
"""
import math

import numpy as np


def rotation_from_quaternion(x, y, z, w):
    """3x3 rotation matrix of a quaternion (normalised first); None for a zero or non-finite one."""
    n = math.sqrt(x * x + y * y + z * z + w * w)
    if not math.isfinite(n) or n < 1e-12:
        return None
    x, y, z, w = x / n, y / n, z / n, w / n
    return np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
                     [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
                     [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)]])


def matrix(transform):
    """(R 3x3, t 3) of a geometry_msgs/TransformStamped or Transform; None when its rotation is
    degenerate or a value is not finite."""
    tr = getattr(transform, "transform", transform)
    q, p = tr.rotation, tr.translation
    R = rotation_from_quaternion(q.x, q.y, q.z, q.w)
    t = np.array([p.x, p.y, p.z], dtype=float)
    if R is None or not np.all(np.isfinite(t)):
        return None
    return R, t


class TfLookup:
    """Transform lookups that fail softly (see the module docstring).

    `warn(period, fmt, *args)` logs the failure; the default is rospy.logwarn_throttle with a
    `period` of 5 s, so a node that loses tf logs once every few seconds, not per message."""

    def __init__(self, buffer, timeout=0.1, node_name="", warn=None, period=5.0):
        self.buffer = buffer
        self.timeout = float(timeout)
        self.node_name = node_name
        self.period = period
        if warn is None:
            import rospy

            warn = rospy.logwarn_throttle
        self.warn = warn

    def lookup(self, target, source, stamp, timeout=None):
        import rospy
        import tf2_ros

        wait = self.timeout if timeout is None else timeout
        try:
            if wait <= 0.0:  # no waiting (and no clock needed)
                return self.buffer.lookup_transform(target, source, stamp)
            return self.buffer.lookup_transform(target, source, stamp, rospy.Duration(wait))
        except (tf2_ros.LookupException, tf2_ros.ConnectivityException, tf2_ros.ExtrapolationException,
                tf2_ros.TransformException) as e:
            when = stamp.to_sec() if hasattr(stamp, "to_sec") else stamp
            self.warn(self.period, "%s: no transform %s <- %s at t=%.3f: %s", self.node_name or "tf", target,
                      source, when, str(e).strip().splitlines()[0] if str(e).strip() else type(e).__name__)
            return None

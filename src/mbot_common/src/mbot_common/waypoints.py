"""Waypoint lists from parameters: [[x, y], ...] or [[x, y, theta], ...]."""

import math


def parse_waypoints(value, dims=2, name="waypoints"):
    """A non-empty list of [x, y] (dims=2) or [x, y, theta] (dims=3) numbers -> list of tuples.

    Raises ValueError naming the parameter and the bad element: not a list, wrong length,
    non-numeric or non-finite coordinate.
    """
    shape = "[x, y]" if dims == 2 else "[x, y, theta]"
    if not isinstance(value, (list, tuple)) or not value:
        raise ValueError("%s must be a non-empty list of %s" % (name, shape))
    out = []
    for i, p in enumerate(value):
        if not isinstance(p, (list, tuple)) or len(p) != dims:
            raise ValueError("%s[%d] must be %s, got %r" % (name, i, shape, p))
        try:
            q = tuple(float(c) for c in p)
        except (TypeError, ValueError):
            raise ValueError("%s[%d] has a non-numeric coordinate: %r" % (name, i, p)) from None
        if not all(math.isfinite(c) for c in q):
            raise ValueError("%s[%d] is not finite: %r" % (name, i, p))
        out.append(q)
    return out


def square_waypoints(side, laps, clockwise=False, x0=0.0, y0=0.0):
    """The corners of a `side` x `side` square from (x0, y0) back to it, `laps` times (the start
    itself not included). Counter-clockwise (forward, then left) unless `clockwise`."""
    s = -side if clockwise else side
    lap = [(x0 + side, y0), (x0 + side, y0 + s), (x0, y0 + s), (x0, y0)]
    return lap * laps


def path_headings(points):
    """Heading [rad] of each point of a polyline: towards the next point (the last one keeps
    the previous segment's heading; a repeated point keeps the heading before it)."""
    out = []
    for i, (x, y) in enumerate(points):
        j = min(i + 1, len(points) - 1)
        nx, ny = points[j]
        if (nx, ny) != (x, y):
            out.append(math.atan2(ny - y, nx - x))
        else:
            out.append(out[-1] if out else 0.0)
    return out


def path_message(points, frame, stamp=None):
    """A nav_msgs/Path through `points` ([(x, y), ...]) in `frame`, each pose facing the next
    point (path_headings). Imports the message types only when called."""
    from geometry_msgs.msg import PoseStamped
    from nav_msgs.msg import Path

    from mbot_common.geometry import quaternion_msg_from_yaw

    msg = Path()
    msg.header.frame_id = frame
    if stamp is not None:
        msg.header.stamp = stamp
    for (x, y), yaw in zip(points, path_headings(points)):
        p = PoseStamped()
        p.header = msg.header
        p.pose.position.x = x
        p.pose.position.y = y
        p.pose.orientation = quaternion_msg_from_yaw(yaw)
        msg.poses.append(p)
    return msg

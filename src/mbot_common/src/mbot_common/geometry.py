"""2D poses (x, y, theta) and angles; quaternion <-> yaw.

The rules are those of the C++ base layer (mbot_common/pose2d.h, mbot_common/ros/msg_conversion.h):
angles are wrapped to (-pi, pi]; the yaw of a zero or non-finite quaternion is NaN.
"""

import math


def wrap_angle(a):
    """Wraps an angle to (-pi, pi]; NaN and +-Inf give NaN."""
    if -math.pi < a <= math.pi:
        return a
    if not math.isfinite(a):
        return float("nan")
    a = math.fmod(a + math.pi, 2.0 * math.pi)
    if a <= 0.0:
        a += 2.0 * math.pi
    return a - math.pi


def angle_diff(a, b):
    """The signed smallest rotation from b to a, in (-pi, pi]."""
    return wrap_angle(a - b)


def _components(q):
    if hasattr(q, "w"):
        return float(q.x), float(q.y), float(q.z), float(q.w)
    x, y, z, w = q
    return float(x), float(y), float(z), float(w)


def yaw_from_quaternion(q):
    """Yaw [rad] of a quaternion (a message with x, y, z, w or a tuple (x, y, z, w)).

    The quaternion is normalised first; a zero-norm or non-finite one has no yaw: NaN.
    """
    x, y, z, w = _components(q)
    n2 = x * x + y * y + z * z + w * w
    if not (n2 > 1e-12) or not math.isfinite(n2):
        return float("nan")
    return math.atan2(2.0 * (w * z + x * y), n2 - 2.0 * (y * y + z * z))


def quaternion_from_yaw(yaw):
    """(x, y, z, w) of the rotation by yaw about z."""
    return (0.0, 0.0, math.sin(0.5 * yaw), math.cos(0.5 * yaw))


def quaternion_msg_from_yaw(yaw):
    """A geometry_msgs/Quaternion of the rotation by yaw about z (imports geometry_msgs)."""
    from geometry_msgs.msg import Quaternion  # a ROS dependency only for this helper
    x, y, z, w = quaternion_from_yaw(yaw)
    return Quaternion(x=x, y=y, z=z, w=w)


def pose_from_msg(msg):
    """(x, y, yaw) of a geometry_msgs Pose, PoseStamped, Odometry or Transform(Stamped)."""
    if hasattr(msg, "pose") and not hasattr(msg, "position"):
        msg = msg.pose
        if hasattr(msg, "pose"):  # PoseWithCovariance inside Odometry
            msg = msg.pose
    if hasattr(msg, "transform"):
        msg = msg.transform
    if hasattr(msg, "translation"):
        return (float(msg.translation.x), float(msg.translation.y), yaw_from_quaternion(msg.rotation))
    return (float(msg.position.x), float(msg.position.y), yaw_from_quaternion(msg.orientation))


def compose(a, b):
    """a * b for 2D poses (x, y, theta): b given in a's frame, expressed in a's parent."""
    ax, ay, at = a
    bx, by, bt = b
    c, s = math.cos(at), math.sin(at)
    return (ax + c * bx - s * by, ay + s * bx + c * by, wrap_angle(at + bt))


def inverse(a):
    """The inverse transform: compose(a, inverse(a)) is the identity."""
    x, y, t = a
    c, s = math.cos(t), math.sin(t)
    return (-c * x - s * y, s * x - c * y, wrap_angle(-t))


def between(a, b):
    """b expressed in the frame of a: inverse(a) * b."""
    return compose(inverse(a), b)


def interpolate(a, b, s):
    """Linear in x and y, along the shorter arc in theta; s = 0 gives a, s = 1 gives b."""
    dth = wrap_angle(b[2] - a[2])
    return (a[0] + s * (b[0] - a[0]), a[1] + s * (b[1] - a[1]), wrap_angle(a[2] + s * dth))


def start_aligned_error(est_start, est_end, gt_start, gt_end):
    """End error of an estimate (odometry, a replayed track) against ground truth after aligning
    their start poses: the estimate's motion from `est_start` to `est_end`, applied at
    `gt_start`, against `gt_end`. Poses are (x, y, theta).

    Returns (position error [m], heading error [rad], signed: estimate minus truth).
    """
    aligned = compose(gt_start, compose(inverse(est_start), est_end))
    dx, dy = aligned[0] - gt_end[0], aligned[1] - gt_end[1]
    return math.hypot(dx, dy), wrap_angle(aligned[2] - gt_end[2])

"""mbot_common: the base layer of the MBot workspace, Python side.

2D poses and angles, quaternion <-> yaw with one rule for degenerate input, and waypoint
parsing, for every script and test of the workspace. Nothing here imports rospy: messages are
duck-typed (anything with .x .y .z .w, or .position / .orientation).
"""

from mbot_common.geometry import (  # noqa: F401
    angle_diff,
    between,
    compose,
    interpolate,
    inverse,
    pose_from_msg,
    quaternion_from_yaw,
    quaternion_msg_from_yaw,
    start_aligned_error,
    wrap_angle,
    yaw_from_quaternion,
)
from mbot_common.waiting import wait_until_quiet  # noqa: F401
from mbot_common.waypoints import parse_waypoints, path_headings, path_message, square_waypoints  # noqa: F401

"""The private parameters of the bringup nodes: one table per node.

Each row is mbot_common.params.Param(name, default, type, unit, meaning): the parameter's name
is the key the node reads (`~name`), its default lives only here, and config/<node>.yaml states
the same defaults (test/test_params.py checks that, and that every name is a row of the
README's parameter tables). A default of None means "unset" (optional). The nodes read their
parameters with mbot_common.params.read_private_params(table, node_name).
"""
from mbot_common.params import Param, ParamError, check_type, read_params, read_private_params, unknown_params  # noqa: F401

DRIVE_PARAMS = (
    Param("waypoints", None, "list", "m",
          "`[[x, y], ...]` to drive instead of the square (each lap); unset: the square"),
    Param("final_heading", 0.0, "double", "rad", "heading to turn to after the last point"),
    Param("side", 1.0, "double", "m", "side of the square, > 0"),
    Param("laps", 4, "int", "", "laps of the square or of `waypoints`, >= 1; counter-clockwise unless `clockwise`"),
    Param("clockwise", False, "bool", "", "drive forward-right instead of forward-left"),
    Param("speed", 0.25, "double", "m/s", "cruise speed, > 0"),
    Param("turn_rate", 1.5, "double", "rad/s", "maximum turn rate, > 0"),
    Param("rate", 50.0, "double", "Hz", "command rate, > 0"),
    Param("pose_topic", "odom", "string", "", "the odometry the drive follows (nav_msgs/Odometry)"),
    Param("compare_topics", ["odom"], "string list", "", "odometries whose final error is reported"),
    Param("ground_truth_topic", "ground_truth/odom", "string", "", "reference pose (nav_msgs/Odometry)"),
    Param("timeout", 600.0, "double", "s", "give up after this long (sim time)"),
    Param("linger", 2.0, "double", "s", "keep the result latched this long before exiting"),
)

GROUND_TRUTH_LOCALIZATION_PARAMS = (
    Param("map_frame", "map", "string", "", "parent of the published transform"),
    Param("odom_frame", "odom", "string", "", "child of the published transform"),
    Param("base_frame", "base_link", "string", "", "the robot frame odometry moves"),
)

STATIC_TF_PARAMS = (
    Param("transforms", [], "list", "m, rad",
          "list of `{parent, child, x, y, z, yaw}` (x, y, z, yaw default 0); must not be empty"),
)

# node -> table; config/<node>.yaml belongs to each (drive_waypoints is drive_square's node
# under another name and shares its table and config file).
TABLES = {
    "drive_square": DRIVE_PARAMS,
    "ground_truth_localization": GROUND_TRUTH_LOCALIZATION_PARAMS,
    "static_tf": STATIC_TF_PARAMS,
}

"""The private parameters of the bringup nodes: one table per node, read in one place.

Each row is Param(name, default, type, unit, meaning). The parameter's name is the key the
node reads (`~name`), its default lives only here, and config/<node>.yaml states the same
defaults (test/test_params.py checks that, and that every name is a row of the README's
parameter tables). A default of None means "unset": the parameter is optional and has no
value on the parameter server unless given (the parameter server cannot hold a null).

`read_params(table, get)` has no ROS dependency (get(name, default) -> value); the nodes call
`read_private_params(table, node_name)`, which feeds it `rospy.get_param("~" + name, default)`
and turns a wrong type into a logfatal naming the parameter.
"""
import copy
from collections import namedtuple

Param = namedtuple("Param", "name default type unit meaning")

# type -> (what the error message calls it, check(value) -> bool)
_TYPES = {
    "double": ("a number", lambda v: isinstance(v, (int, float)) and not isinstance(v, bool)),
    "int": ("an integer", lambda v: isinstance(v, int) and not isinstance(v, bool)),
    "bool": ("true or false", lambda v: isinstance(v, bool)),
    "string": ("a string", lambda v: isinstance(v, str)),
    "string list": ("a list of strings", lambda v: isinstance(v, list) and all(isinstance(s, str) for s in v)),
    "list": ("a list", lambda v: isinstance(v, list)),
}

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


class ParamError(ValueError):
    """A parameter with a value of the wrong type; the message names it."""


def check_type(param, value):
    """Returns `value` (a double given as an integer becomes a float); ParamError if its type
    is not the parameter's. None (unset) passes for an optional parameter."""
    if value is None and param.default is None:
        return None
    what, ok = _TYPES[param.type]
    if not ok(value):
        unit = " [%s]" % param.unit if param.unit else ""
        raise ParamError("~%s must be %s%s, got %r (%s)" % (param.name, what, unit, value, type(value).__name__))
    if param.type == "double":
        return float(value)
    return value


def read_params(table, get):
    """{name: value} for every row of `table`, each from get(name, default) and type-checked."""
    return {p.name: check_type(p, get(p.name, copy.deepcopy(p.default))) for p in table}


def unknown_params(table, names):
    """The names in `names` (relative to the private namespace) that are not in `table`."""
    known = {p.name for p in table}
    return sorted(n for n in names if n.split("/")[0] not in known)


def read_private_params(table, node_name):
    """The node's private parameters through `table`; None (after a logfatal naming the
    parameter) when one has the wrong type. Warns about private parameters not in the table."""
    import rospy

    try:
        values = read_params(table, lambda name, default: rospy.get_param("~" + name, default))
    except ParamError as e:
        rospy.logfatal("%s: %s", node_name, e)
        return None
    prefix = rospy.get_name().rstrip("/") + "/"
    try:
        private = [n[len(prefix):] for n in rospy.get_param_names() if n.startswith(prefix)]
    except Exception:  # noqa: BLE001 (the warning is a courtesy; never fail the node for it)
        private = []
    for name in unknown_params(table, private):
        rospy.logwarn("%s: unknown private parameter ~%s ignored", node_name, name)
    return values

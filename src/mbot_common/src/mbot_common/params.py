"""Parameter tables of the Python nodes: one table per node, read in one place.

The Python side of mbot_common/params.h. Each row is Param(name, default, type, unit,
meaning); the parameter's name is the key the node reads (`~name`), its default lives only in
the table, and config/<node>.yaml states the same defaults (config_problems() checks that, and
that every name is a row of the package README's parameter tables). A default of None means
"unset": the parameter is optional and has no value on the parameter server unless given.

`read_params(table, get)` has no ROS dependency (get(name, default) -> value); a node calls
`read_private_params(table, node_name)`, which feeds it `rospy.get_param("~" + name, default)`
and turns a wrong type into a logfatal naming the parameter.
"""
import copy
import re
from collections import namedtuple

Param = namedtuple("Param", "name default type unit meaning")

# type -> (what the error message calls it, check(value) -> bool)
TYPES = {
    "double": ("a number", lambda v: isinstance(v, (int, float)) and not isinstance(v, bool)),
    "int": ("an integer", lambda v: isinstance(v, int) and not isinstance(v, bool)),
    "bool": ("true or false", lambda v: isinstance(v, bool)),
    "string": ("a string", lambda v: isinstance(v, str)),
    "string list": ("a list of strings", lambda v: isinstance(v, list) and all(isinstance(s, str) for s in v)),
    "list": ("a list", lambda v: isinstance(v, list)),
}


class ParamError(ValueError):
    """A parameter with a value of the wrong type; the message names it."""


def check_type(param, value):
    """Returns `value` (a double given as an integer becomes a float); ParamError if its type
    is not the parameter's. None (unset) passes for an optional parameter."""
    if value is None and param.default is None:
        return None
    what, ok = TYPES[param.type]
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


def readme_cell(value):
    """A default as the README parameter tables write it."""
    if value is None:
        return "unset"
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, (int, float)):
        return repr(value)
    if isinstance(value, str):
        return "`%s`" % value
    import yaml
    return "`%s`" % yaml.safe_dump(value, default_flow_style=True).strip()


def config_problems(table, config, config_text, readme):
    """What is wrong between a node's table, its shipped config and the README, as messages
    (empty: all agree). `config`: the parsed YAML (a dict), `config_text`: its text (optional
    parameters are documented there as a comment "# name: ..."), `readme`: the README text,
    whose rows read "| `name` | type | default | unit | meaning |" (a name that several nodes
    share has several rows: one of them must agree)."""
    problems = []
    names = [p.name for p in table]
    if len(names) != len(set(names)):
        problems.append("the table names a parameter twice")
    required = [p for p in table if p.default is not None]
    config = config or {}
    for key in sorted(set(config) - {p.name for p in required}):
        problems.append("config: unknown key %s" % key)
    for p in required:
        if p.name not in config:
            problems.append("config: %s is missing" % p.name)
            continue
        value = config[p.name]
        if value != p.default or type(value) is not type(p.default):
            problems.append("config: %s is %r, the code default is %r" % (p.name, value, p.default))
    for p in table:
        if not p.meaning:
            problems.append("table: %s has no meaning" % p.name)
        if p.default is not None:
            try:
                check_type(p, p.default)
            except ParamError as e:
                problems.append("table: default of %s: %s" % (p.name, e))
        elif not re.search(r"^# %s:" % re.escape(p.name), config_text, re.M):
            problems.append("config: optional %s is not documented as a comment" % p.name)
        row = "| `%s` |" % p.name
        lines = [l for l in readme.splitlines() if l.startswith(row)]
        if not lines:
            problems.append("README: %s is not a row of the parameter tables" % p.name)
            continue
        # Several nodes of a package may have a parameter of the same name (each in its own
        # table of the README): one of the rows must state this table's type, default and unit.
        rows = [[c.strip() for c in l.strip().strip("|").split(" | ")][1:4] for l in lines]
        want = [p.type, readme_cell(p.default), p.unit or "—"]
        if want not in rows:
            problems.append("README: row of %s says %s, the table %s" % (p.name, rows[0], want))
    return problems

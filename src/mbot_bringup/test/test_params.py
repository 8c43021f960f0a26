"""The nodes' parameter tables (mbot_bringup.params), without ROS: each shipped
config/<node>.yaml states exactly the table's parameters with the table's defaults, every
parameter is a row of the README, the nodes read parameters only through the tables, every
launch file that starts a bringup node gives it only parameters of its table, and a wrong type
is an error naming the parameter."""
import glob
import math
import os
import re
import xml.etree.ElementTree as ET

import pytest
import yaml

from mbot_bringup.params import (DRIVE_PARAMS, TABLES, Param, ParamError, check_type, read_params,
                                 unknown_params)

HERE = os.path.dirname(os.path.abspath(__file__))
PKG = os.path.normpath(os.path.join(HERE, ".."))
CONFIG = os.path.join(PKG, "config")
README = open(os.path.join(PKG, "README.md")).read()
# node executable -> table (drive_waypoints is drive_square under another name)
NODE_TABLE = dict(TABLES, drive_waypoints=TABLES["drive_square"])


def load(node):
    path = os.path.join(CONFIG, node + ".yaml")
    return yaml.safe_load(open(path)), open(path).read()


@pytest.mark.parametrize("node", sorted(TABLES))
def test_config_has_every_key_no_unknown_key_and_the_defaults(node):
    cfg, text = load(node)
    table = TABLES[node]
    required = [p for p in table if p.default is not None]
    assert sorted(cfg) == sorted(p.name for p in required), "config/%s.yaml keys differ from the table" % node
    for p in required:
        value = cfg[p.name]
        assert value == p.default and type(value) is type(p.default), \
            "config/%s.yaml: %s is %r, the code default is %r" % (node, p.name, value, p.default)
        assert check_type(p, value) == p.default
    for p in table:
        if p.default is None:  # optional: the parameter server has no null; documented as a comment
            assert re.search(r"^# %s:" % re.escape(p.name), text, re.M), \
                "config/%s.yaml: optional %s is not documented as a comment" % (node, p.name)


def readme_cell(value):
    """A default as the README's tables write it."""
    if value is None:
        return "unset"
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, (int, float)):
        return repr(value)
    if isinstance(value, str):
        return "`%s`" % value
    return "`%s`" % yaml.safe_dump(value, default_flow_style=True).strip()


@pytest.mark.parametrize("node", sorted(TABLES))
def test_every_parameter_is_a_readme_row_with_its_type_default_and_unit(node):
    for p in TABLES[node]:
        row = "| `%s` |" % p.name
        assert row in README, "%s: %s is not a row of README.md's parameter tables" % (node, p.name)
        line = next(l for l in README.splitlines() if l.startswith(row))
        cells = [c.strip() for c in line.strip().strip("|").split(" | ")]
        assert cells[1:4] == [p.type, readme_cell(p.default), p.unit or "—"], \
            "README.md row of %s: %s, the table says %s" % (p.name, cells[1:4], [p.type, readme_cell(p.default), p.unit])


def test_every_shipped_config_belongs_to_a_table():
    assert sorted(os.listdir(CONFIG)) == sorted(n + ".yaml" for n in TABLES)


def test_tables_are_well_formed():
    for node, table in TABLES.items():
        names = [p.name for p in table]
        assert len(names) == len(set(names)), node
        for p in table:
            assert p.meaning, (node, p.name)
            if p.default is not None:
                check_type(p, p.default)


@pytest.mark.parametrize("script", ["src/mbot_bringup/drive_node.py", "scripts/drive_square",
                                    "scripts/drive_waypoints", "scripts/ground_truth_localization",
                                    "scripts/static_tf"])
def test_nodes_read_parameters_only_through_the_tables(script):
    src = open(os.path.join(PKG, script)).read()
    assert "get_param" not in src, script


def launch_nodes():
    """(launch file, node type, {parameter names}) for every bringup node started by a launch
    or rostest file of the workspace."""
    src = os.path.dirname(PKG)
    files = glob.glob(os.path.join(src, "*", "launch", "*.launch")) + glob.glob(os.path.join(src, "*", "test", "*.test"))
    out = []
    for f in sorted(files):
        for node in ET.parse(f).getroot().iter("node"):
            if node.get("pkg") != "mbot_bringup":
                continue
            names = set()
            for child in node:
                if child.tag == "param":
                    names.add(child.get("name"))
                elif child.tag == "rosparam" and child.get("command", "load") == "load" and child.get("param"):
                    names.add(child.get("param"))
                elif child.tag == "rosparam" and child.get("file"):
                    path = child.get("file").replace("$(find mbot_bringup)", PKG)
                    names.update(yaml.safe_load(open(path)))
            out.append((os.path.relpath(f, src), node.get("type"), names))
    return out


def test_launch_files_give_bringup_nodes_only_table_parameters():
    found = launch_nodes()
    assert {t for _, t, _ in found} >= {"drive_square", "drive_waypoints", "static_tf", "ground_truth_localization"}
    for f, node_type, names in found:
        assert node_type in NODE_TABLE, (f, node_type)
        assert unknown_params(NODE_TABLE[node_type], names) == [], (f, node_type)


def test_read_params_gives_the_defaults_and_copies_them():
    values = read_params(DRIVE_PARAMS, lambda name, default: default)
    assert values == {p.name: p.default for p in DRIVE_PARAMS}
    values["compare_topics"].append("x")
    assert read_params(DRIVE_PARAMS, lambda name, default: default)["compare_topics"] == ["odom"]


def test_read_params_takes_the_given_values():
    given = {"speed": 0.35, "laps": 1, "waypoints": [[0.0, 1.0]], "compare_topics": ["a", "b"]}
    values = read_params(DRIVE_PARAMS, lambda name, default: given.get(name, default))
    assert values["speed"] == 0.35 and values["laps"] == 1
    assert values["waypoints"] == [[0.0, 1.0]] and values["compare_topics"] == ["a", "b"]
    assert values["side"] == 1.0


def test_an_integer_is_a_double():
    value = check_type(Param("speed", 0.25, "double", "m/s", "cruise speed"), 1)
    assert value == 1.0 and isinstance(value, float)
    assert math.isnan(check_type(Param("x", 0.0, "double", "", "x"), float("nan")))  # ranges are the node's job


@pytest.mark.parametrize("kind,default,bad", [
    ("double", 0.25, "fast"), ("double", 0.25, True), ("double", 0.25, [1.0]),
    ("int", 4, 4.0), ("int", 4, "4"), ("int", 4, False),
    ("bool", False, 1), ("bool", False, "true"),
    ("string", "odom", 3), ("string", "odom", ["odom"]),
    ("string list", ["odom"], "odom"), ("string list", ["odom"], ["odom", 3]),
    ("list", [], {"parent": "map"}), ("list", [], "[]"),
])
def test_a_wrong_type_is_an_error_naming_the_parameter(kind, default, bad):
    p = Param("some_name", default, kind, "m/s", "meaning")
    with pytest.raises(ParamError, match=r"^~some_name must be "):
        check_type(p, bad)
    with pytest.raises(ParamError, match="~some_name"):
        read_params((p,), lambda name, d: bad)


def test_optional_parameter_may_be_unset_but_not_of_the_wrong_type():
    p = Param("waypoints", None, "list", "m", "points")
    assert check_type(p, None) is None
    assert read_params((p,), lambda name, d: d) == {"waypoints": None}
    with pytest.raises(ParamError, match="~waypoints must be a list"):
        check_type(p, "1,2")


def test_required_parameter_may_not_be_null():
    with pytest.raises(ParamError):
        check_type(Param("side", 1.0, "double", "m", "side"), None)


def test_unknown_params():
    assert unknown_params(DRIVE_PARAMS, ["speed", "laps", "sped", "side/x"]) == ["sped"]
    assert unknown_params(DRIVE_PARAMS, ["extra/sub", "speed"]) == ["extra/sub"]

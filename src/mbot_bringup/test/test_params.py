"""The nodes' parameter tables (mbot_bringup.params), without ROS: each shipped
config/<node>.yaml states exactly the table's parameters with the table's defaults, every
parameter is a row of the README, the nodes read parameters only through the tables, every
launch file that starts a bringup node gives it only parameters of its table, and a wrong type
is an error naming the parameter (the generic checks are tested in mbot_common)."""
import glob
import os
import xml.etree.ElementTree as ET

import pytest
import yaml

from mbot_bringup.params import DRIVE_PARAMS, TABLES
from mbot_common.params import config_problems, read_params, unknown_params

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
def test_config_and_readme_agree_with_the_table(node):
    """config/<node>.yaml has exactly the table's keys with its defaults (optional ones as a
    comment); every parameter is a README row with its type, default and unit."""
    cfg, text = load(node)
    assert config_problems(TABLES[node], cfg, text, README) == []


def test_every_shipped_config_belongs_to_a_table():
    assert sorted(os.listdir(CONFIG)) == sorted(n + ".yaml" for n in TABLES)


@pytest.mark.parametrize("script", ["src/mbot_bringup/drive_node.py", "scripts/drive_square",
                                    "scripts/drive_waypoints", "scripts/ground_truth_localization",
                                    "scripts/static_tf", "scripts/teleop_keyboard",
                                    "src/mbot_bringup/replay_node.py", "scripts/replay_report"])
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
        if node_type in ("lidar_driver", "rviz_xvfb"):
            continue  # they exec another program (the lidar driver, rviz): the parameters are its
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

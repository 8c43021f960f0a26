"""The nodes' parameter tables (mbot_vision.params), without ROS: each shipped
config/<node>.yaml states exactly the table's parameters with the table's defaults, every
parameter is a README row, the node modules read parameters only through the tables, and the
launch files give the nodes only parameters of their tables."""
import glob
import os
import re
import xml.etree.ElementTree as ET

import pytest
import yaml

from mbot_common.params import config_problems, unknown_params
from mbot_vision.params import TABLES

HERE = os.path.dirname(os.path.abspath(__file__))
PKG = os.path.normpath(os.path.join(HERE, ".."))
README = open(os.path.join(PKG, "README.md")).read()


@pytest.mark.parametrize("node", sorted(TABLES))
def test_config_and_readme_agree_with_the_table(node):
    path = os.path.join(PKG, "config", node + ".yaml")
    assert TABLES[node], "%s has an empty parameter table" % node
    assert config_problems(TABLES[node], yaml.safe_load(open(path)), open(path).read(), README) == []


@pytest.mark.parametrize("path", sorted(glob.glob(os.path.join(PKG, "src", "mbot_vision", "*.py")) +
                                        glob.glob(os.path.join(PKG, "scripts", "*"))))
def test_code_reads_parameters_only_through_the_tables(path):
    assert "get_param(" not in open(path).read(), path


def launch_file_params(path):
    """(node type, {parameter names}) of every mbot_vision node a launch file starts: its
    <param>s and the keys of its <rosparam file>s ($(arg x) resolved to the arg's default)."""
    root = ET.parse(path).getroot()
    args = {a.get("name"): a.get("default", "") for a in root.iter("arg")}

    def resolve(text):
        text = re.sub(r"\$\(arg ([^)]+)\)", lambda m: args[m.group(1)], text)
        return text.replace("$(find mbot_vision)", PKG)

    out = []
    for node in root.iter("node"):
        if node.get("pkg") != "mbot_vision":
            continue
        names = set()
        for child in node:
            if child.tag == "param":
                names.add(child.get("name"))
            elif child.tag == "rosparam" and child.get("file"):
                names.update(yaml.safe_load(open(resolve(child.get("file")))) or {})
        out.append((node.get("type"), names))
    return out


@pytest.mark.parametrize("path", sorted(glob.glob(os.path.join(PKG, "launch", "*.launch"))))
def test_launch_files_give_nodes_only_table_parameters(path):
    found = launch_file_params(path)
    assert found, "%s starts no mbot_vision node" % path
    for node_type, names in found:
        assert node_type in TABLES, (path, node_type)
        assert unknown_params(TABLES[node_type], names) == [], (path, node_type)

"""The nodes' parameter tables (mbot_vision.params), without ROS: each shipped
config/<node>.yaml states exactly the table's parameters with the table's defaults, every
parameter is a README row, and the node modules read parameters only through the tables."""
import glob
import os

import pytest
import yaml

from mbot_common.params import config_problems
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

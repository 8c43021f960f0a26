"""scripts/drive_path's parameter table (no roscore): config/drive_path.yaml states exactly the
table's parameters with its defaults, the README documents each one, the script reads its
parameters only through the table, and every launch / rostest file gives it only table keys."""
import glob
import importlib.machinery
import importlib.util
import os
import xml.etree.ElementTree as ET

import yaml

from mbot_common.params import config_problems, unknown_params

PKG = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
SCRIPT = os.path.join(PKG, "scripts", "drive_path")


def load_script():
    loader = importlib.machinery.SourceFileLoader("drive_path_script", SCRIPT)
    spec = importlib.util.spec_from_loader(loader.name, loader)
    module = importlib.util.module_from_spec(spec)
    loader.exec_module(module)
    return module


def test_config_and_readme_agree_with_the_table():
    table = load_script().DRIVE_PATH_PARAMS
    path = os.path.join(PKG, "config", "drive_path.yaml")
    text = open(path).read()
    readme = open(os.path.join(PKG, "README.md")).read()
    assert config_problems(table, yaml.safe_load(text), text, readme) == []


def test_reads_parameters_only_through_the_table():
    assert "get_param" not in open(SCRIPT).read()


def test_launch_files_give_only_table_parameters():
    table = load_script().DRIVE_PATH_PARAMS
    src = os.path.dirname(PKG)
    found = 0
    for f in glob.glob(os.path.join(src, "*", "launch", "*.launch")) + glob.glob(os.path.join(src, "*", "test", "*.test")):
        for node in ET.parse(f).getroot().iter("node"):
            if node.get("pkg") == "mbot_planner" and node.get("type") == "drive_path":
                found += 1
                names = [c.get("name") or c.get("param") for c in node if c.tag in ("param", "rosparam")]
                assert unknown_params(table, [n for n in names if n]) == [], f
    assert found >= 1

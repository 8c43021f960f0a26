"""mbot_common.params: the Python nodes' parameter tables (no roscore)."""

import math
import os
import sys

import pytest

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "src"))

from mbot_common.params import (Param, ParamError, check_type, config_problems, read_params,  # noqa: E402
                                unknown_params)

TABLE = (
    Param("speed", 0.25, "double", "m/s", "cruise speed"),
    Param("laps", 4, "int", "", "laps"),
    Param("topics", ["odom"], "string list", "", "topics"),
    Param("waypoints", None, "list", "m", "optional points"),
)
README = """| name | type | default | unit | meaning |
|---|---|---|---|---|
| `speed` | double | 0.25 | m/s | cruise speed |
| `laps` | int | 4 | — | laps |
| `topics` | string list | `[odom]` | — | topics |
| `waypoints` | list | unset | m | optional points |
"""
CONFIG_TEXT = "speed: 0.25\nlaps: 4\ntopics: [odom]\n# waypoints: [[x, y], ...]\n"


def test_defaults_copied_and_values_taken():
    values = read_params(TABLE, lambda name, default: default)
    assert values == {"speed": 0.25, "laps": 4, "topics": ["odom"], "waypoints": None}
    values["topics"].append("x")
    assert read_params(TABLE, lambda name, default: default)["topics"] == ["odom"]
    given = {"speed": 1, "waypoints": [[0, 1]]}
    values = read_params(TABLE, lambda name, default: given.get(name, default))
    assert values["speed"] == 1.0 and isinstance(values["speed"], float)
    assert values["waypoints"] == [[0, 1]]
    assert math.isnan(check_type(TABLE[0], float("nan")))  # ranges are the node's job


@pytest.mark.parametrize("kind,default,bad", [
    ("double", 0.25, "fast"), ("double", 0.25, True), ("int", 4, 4.0), ("int", 4, False),
    ("bool", False, 1), ("string", "odom", 3), ("string list", ["odom"], ["odom", 3]), ("list", [], "[]"),
])
def test_a_wrong_type_names_the_parameter(kind, default, bad):
    p = Param("some_name", default, kind, "m/s", "meaning")
    with pytest.raises(ParamError, match=r"^~some_name must be "):
        check_type(p, bad)
    with pytest.raises(ParamError):
        check_type(Param("side", 1.0, "double", "m", "side"), None)  # required: never null


def test_unknown_params():
    assert unknown_params(TABLE, ["speed", "sped", "laps/x", "extra/sub"]) == ["extra/sub", "sped"]


def test_config_problems_agree_and_disagree():
    import yaml
    good = yaml.safe_load(CONFIG_TEXT)
    assert config_problems(TABLE, good, CONFIG_TEXT, README) == []
    bad = dict(good, speed=0.3, sped=1)
    problems = config_problems(TABLE, bad, CONFIG_TEXT, README)
    assert any("speed is 0.3" in p for p in problems)
    assert any("unknown key sped" in p for p in problems)
    assert any("laps is missing" in p for p in config_problems(TABLE, {"speed": 0.25, "topics": ["odom"]},
                                                                 CONFIG_TEXT, README))
    assert any("optional waypoints" in p for p in config_problems(TABLE, good, "speed: 0.25\n", README))
    assert any("README: laps" in p for p in config_problems(TABLE, good, CONFIG_TEXT, README.replace("`laps`", "`lap`")))
    assert any("row of speed" in p for p in config_problems(TABLE, good, CONFIG_TEXT, README.replace("0.25 | m/s", "0.3 | m/s")))
    assert any("laps is 4.0" in p for p in config_problems(TABLE, dict(good, laps=4.0), CONFIG_TEXT, README))
    # a name two nodes share: one of its rows must agree, either one
    other_node = "| `speed` | double | 0.5 | m/s | another node's speed |\n"
    assert config_problems(TABLE, good, CONFIG_TEXT, other_node + README) == []
    assert config_problems(TABLE, good, CONFIG_TEXT, README + other_node) == []
    assert any("row of speed" in p for p in config_problems(TABLE, good, CONFIG_TEXT,
                                                            other_node + README.replace("0.25 | m/s", "0.3 | m/s")))

"""The robot description: the URDF parses, has every frame the architecture names, and puts
them where the simulator and drivers expect them."""
import os
import subprocess
import xml.etree.ElementTree as ET

import pytest

HERE = os.path.dirname(os.path.abspath(__file__))
URDF = os.path.join(HERE, "..", "urdf", "mbot_classic.urdf")


def joints():
    root = ET.parse(URDF).getroot()
    out = {}
    for j in root.findall("joint"):
        origin = j.find("origin")
        xyz = [float(v) for v in (origin.get("xyz", "0 0 0") if origin is not None else "0 0 0").split()]
        out[j.find("child").get("link")] = (j.find("parent").get("link"), xyz, j.get("type"))
    return out


def test_check_urdf_accepts_it():
    proc = subprocess.run(["check_urdf", URDF], capture_output=True, text=True)
    assert proc.returncode == 0, proc.stdout + proc.stderr
    assert "root Link: base_link" in proc.stdout


@pytest.mark.parametrize("frame", ["laser", "imu_link", "camera_link", "camera_optical", "fork_link",
                                   "left_wheel", "right_wheel"])
def test_frame_present(frame):
    assert frame in joints()


def test_geometry_matches_the_robot_constants():
    j = joints()
    # Wheel centres at +-track/2 and at wheel-radius height: base_link is on the floor plane.
    assert j["left_wheel"][1] == pytest.approx([0.0, 0.07786, 0.04185])
    assert j["right_wheel"][1] == pytest.approx([0.0, -0.07786, 0.04185])
    # The lidar above the axle centre, as the simulator and the mapping assume.
    assert j["laser"][1] == pytest.approx([0.0, 0.0, 0.172])
    assert j["camera_optical"][0] == "camera_link"


def test_urdf_sensor_poses_match_the_simulator_defaults():
    """The simulator's lidar mount must be the URDF's, or every scan would be misplaced."""
    import yaml
    sim_yaml = os.path.join(HERE, "..", "..", "mbot_sim", "config", "sim.yaml")
    if not os.path.exists(sim_yaml):
        pytest.skip("mbot_sim is not in this workspace")
    cfg = yaml.safe_load(open(sim_yaml))
    lidar = cfg.get("lidar", {})
    assert float(lidar.get("x", 0.0)) == pytest.approx(joints()["laser"][1][0])
    assert float(lidar.get("y", 0.0)) == pytest.approx(joints()["laser"][1][1])


CONFIG = os.path.join(HERE, "..", "config")


@pytest.mark.parametrize("name", sorted(os.listdir(CONFIG)))
def test_every_shipped_config_parses_and_is_documented(name):
    """Each config yaml parses, and each of its keys is a row of the README's parameter tables.
    (That each yaml states its node's real defaults is test_params.py's job, from the tables.)"""
    import yaml
    cfg = yaml.safe_load(open(os.path.join(CONFIG, name)))
    assert isinstance(cfg, dict) and cfg, name
    readme = open(os.path.join(HERE, "..", "README.md")).read()
    for key in cfg:
        assert "| `%s` |" % key in readme, "%s: %s is not a row of README.md's parameter tables" % (name, key)

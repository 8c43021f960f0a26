"""scripts/record_bag.sh: the one recorder of the project's bags, and launch/record_sim_bag.launch
behind it. Without ROS: an unknown or missing bag name is refused with the usage (exit 2) before
anything is started or deleted, `all` records exactly the bags the script knows, every bag it
knows is a row of bags/README.md with its command, and every file in bags/ is named there. With
the workspace's ROS environment (else skipped): record_sim_bag.launch with the arguments of the
new bags (a start pose, laps, the camera's rate and noise, recording uncompressed, drive:=explore
on a generated maze) gives the simulator, the drive or explorer and rosbag record those values."""
import os
import re
import subprocess
import sys

import pytest

HERE = os.path.dirname(os.path.abspath(__file__))
SCRIPT = os.path.join(HERE, "..", "scripts", "record_bag.sh")
LAUNCH = os.path.join(HERE, "..", "launch", "record_sim_bag.launch")
BAGS = os.path.join(HERE, "..", "..", "..", "bags")
BAGS_README = os.path.join(BAGS, "README.md")
NAMES = ["camera_tour", "corridor_loop", "explore", "global_loc", "large_floor", "maze_turns", "square"]


def run(*args, out_dir):
    return subprocess.run(["bash", SCRIPT, *args, str(out_dir)], capture_output=True, text=True, timeout=30)


def test_unknown_or_missing_name_is_refused_and_touches_nothing(tmp_path):
    keep = tmp_path / "bogus.bag"
    keep.write_text("x")
    for args in (("bogus",), ("",), ("al",)):
        r = run(*args, out_dir=tmp_path)
        assert r.returncode == 2
        assert "usage:" in r.stderr
        assert "maze_turns|corridor_loop|large_floor|square|global_loc|explore|camera_tour|all" in r.stderr
    assert keep.read_text() == "x"
    assert sorted(os.listdir(tmp_path)) == ["bogus.bag"]


def recorded_names():
    """The NAMEs of the script's first `case`, the one that picks each bag's arguments."""
    text = open(SCRIPT).read()
    block = text[text.index('case "$name" in'):]
    block = block[:block.index("\nesac")]
    return [n for n in re.findall(r"^  (\w+)\)", block, re.M)]


def test_all_records_every_known_bag():
    text = open(SCRIPT).read()
    assert sorted(recorded_names()) == NAMES
    listed = re.search(r'^names="([^"]*)"', text, re.M).group(1).split()
    assert sorted(listed) == NAMES and len(listed) == len(set(listed))


def test_every_recorded_bag_is_documented():
    names = recorded_names()
    readme = open(BAGS_README).read()
    for n in names:
        assert "| `%s.bag`" % n in readme, n
        assert "record_bag.sh %s`" % n in readme, n
    assert "record_bag.sh all" in readme
    # Every file of bags/ (bags, world maps, tag sizes) is named in the README.
    for f in sorted(os.listdir(BAGS)):
        if f != "README.md":
            stem = f.rsplit(".", 1)[0]
            assert "`%s" % f in readme or "`%s.yaml` + `.pgm`" % stem in readme, f


def load(args):
    roslaunch = pytest.importorskip("roslaunch")
    rospkg = pytest.importorskip("rospkg")
    import roslaunch.config
    try:
        for pkg in ("mbot_bringup", "mbot_sim", "mbot_localization", "mbot_explore"):
            rospkg.RosPack().get_path(pkg)
    except rospkg.ResourceNotFound as e:
        pytest.skip("workspace not sourced (%s)" % e)
    saved = sys.argv
    sys.argv = ["roslaunch"] + list(args)
    try:
        cfg = roslaunch.config.load_config_default([LAUNCH], 11311, verbose=False)
    finally:
        sys.argv = saved
    return cfg, {k: v.value for k, v in cfg.params.items()}, {n.name: n for n in cfg.nodes}


def test_launch_defaults_record_the_maze_drive_compressed():
    _, p, nodes = load([])
    assert p["/mbot_sim/world"] == "maze" and p["/mbot_sim/seed"] == 1 and p["/drive/laps"] == 1
    assert (p["/mbot_sim/start_x"], p["/mbot_sim/start_y"], p["/mbot_sim/start_yaw"]) == (0.0, 0.0, 0.0)  # sim.yaml's
    assert p["/mbot_sim/camera_rate"] == 10.0  # sim.yaml's
    assert nodes["record"].args.startswith("--bz2 -O mbot_sim.bag /scan /tf /tf_static /odom")
    types = {n.type for n in nodes.values()}
    assert {"ground_truth_localization", "drive_waypoints"} <= types and "explore_node" not in types


def test_launch_start_laps_and_camera():
    _, p, nodes = load(["start_x:=2.4", "start_y:=-1.2", "start_yaw:=1.5708", "laps:=4", "camera_rate:=4.0",
                        "camera_noise_sigma:=0.0", "bz2:=false", "bag:=/tmp/x.bag", "topics:=/scan /camera/image_raw"])
    assert (p["/mbot_sim/start_x"], p["/mbot_sim/start_y"], p["/mbot_sim/start_yaw"]) == (2.4, -1.2, 1.5708)
    assert p["/drive/laps"] == 4 and p["/drive/pose_topic"] == "ground_truth/odom"
    assert p["/mbot_sim/camera_rate"] == 4.0 and p["/mbot_sim/camera_noise_sigma"] == 0.0
    assert nodes["record"].args.split() == ["-O", "/tmp/x.bag", "/scan", "/camera/image_raw"]


def test_launch_explore():
    _, p, nodes = load(["drive:=explore", "world:=maze_gen", "maze_seed:=3", "maze_cells:=4", "speedup:=4.0",
                        "output:=/tmp/run", "timeout:=600.0"])
    assert p["/mbot_sim/world"] == "maze_gen" and p["/mbot_sim/maze_cells"] == 4 and p["/mbot_sim/maze_seed"] == 3
    assert p["/mbot_sim/speedup"] == 4.0 and p["/exploration_report/output_dir"] == "/tmp/run"
    assert p["/exploration_report/run_timeout"] == 600.0
    types = {n.type for n in nodes.values()}
    assert {"explore_node", "slam_node", "planner_node", "exploration_report", "record"} <= types, types
    assert "drive_waypoints" not in types and "ground_truth_localization" not in types


def test_launch_rejects_an_unknown_drive():
    with pytest.raises(Exception):
        load(["drive:=bogus"])

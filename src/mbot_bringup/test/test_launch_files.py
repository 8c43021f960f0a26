"""The exploration launch files beyond roslaunch-check (CMakeLists.txt runs it on every launch
file): each file loads with its defaults and with the headless interface's arguments, every
node's package and executable exist, and explore_sim.launch passes the maze and start
arguments through to the simulator and the report writer. Needs the workspace's ROS
environment (devel/setup.bash); skipped without it."""
import os
import sys

import pytest

roslaunch = pytest.importorskip("roslaunch")
rospkg = pytest.importorskip("rospkg")
import roslaunch.config  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
LAUNCH = os.path.join(HERE, "..", "launch")


def need_workspace():
    try:
        for pkg in ("mbot_bringup", "mbot_sim", "mbot_localization", "mbot_planner", "mbot_explore"):
            rospkg.RosPack().get_path(pkg)
    except rospkg.ResourceNotFound as e:
        pytest.skip("workspace not sourced (%s)" % e)


def load(name, args=()):
    """The launch configuration with `args` (name:=value), which roslaunch reads from sys.argv."""
    need_workspace()
    saved = sys.argv
    sys.argv = ["roslaunch"] + list(args)
    try:
        return roslaunch.config.load_config_default([os.path.join(LAUNCH, name)], 11311, verbose=False)
    finally:
        sys.argv = saved


def check_nodes(cfg):
    import roslib.packages
    for node in cfg.nodes:
        assert roslib.packages.find_node(node.package, node.type), "%s/%s not found" % (node.package, node.type)


@pytest.mark.parametrize("name", ["explore_stack.launch", "explore_sim.launch", "explore.launch"])
def test_loads_and_every_node_exists(name):
    cfg = load(name)
    check_nodes(cfg)
    types = {n.type for n in cfg.nodes}
    assert {"slam_node", "planner_node", "motion_controller_node", "explore_node"} <= types, types


def test_explore_sim_headless_interface():
    cfg = load("explore_sim.launch", ["world:=maze_gen", "speedup:=5", "seed:=7", "output:=/tmp/x", "rviz:=false",
                                      "start:=0.5 -0.25 1.5", "maze_cells:=4", "maze_cell_size:=0.6",
                                      "maze_seed:=3", "maze_boxed_start:=true"])
    p = {k: v.value for k, v in cfg.params.items()}
    assert p["/mbot_sim/world"] == "maze_gen" and p["/mbot_sim/speedup"] == 5.0 and p["/mbot_sim/seed"] == 7
    assert p["/mbot_sim/maze_cells"] == 4 and p["/mbot_sim/maze_cell_size"] == 0.6 and p["/mbot_sim/maze_seed"] == 3
    assert p["/mbot_sim/maze_boxed_start"] is True
    assert (p["/mbot_sim/start_x"], p["/mbot_sim/start_y"], p["/mbot_sim/start_yaw"]) == (0.5, -0.25, 1.5)
    assert (p["/exploration_report/start_x"], p["/exploration_report/start_y"],
            p["/exploration_report/start_yaw"]) == (0.5, -0.25, 1.5)
    assert p["/exploration_report/output_dir"] == "/tmp/x"
    assert p["/explore/autostart"] is False
    assert p["/planner/safety_margin"] == 0.10 and p["/explore/safety_margin"] == 0.10
    assert p["/slam_node/tf_timeout"] == 0.5
    assert not any(n.type == "rviz" for n in cfg.nodes)
    report = [n for n in cfg.nodes if n.type == "exploration_report"][0]
    assert report.required
    # the default world and start: the built-in maze from the origin; sim.yaml keeps the maze options
    p = {k: v.value for k, v in load("explore_sim.launch").params.items()}
    assert p["/mbot_sim/world"] == "maze" and p["/mbot_sim/start_x"] == 0.0 and p["/exploration_report/start_yaw"] == 0.0
    assert p["/mbot_sim/maze_cells"] == 6  # sim.yaml's


def test_explore_sim_rviz_and_no_exit():
    cfg = load("explore_sim.launch", ["rviz:=true", "exit_when_done:=false"])
    rviz = [n for n in cfg.nodes if n.type == "rviz"]
    assert rviz and "explore.rviz" in rviz[0].args
    assert not [n for n in cfg.nodes if n.type == "exploration_report"][0].required

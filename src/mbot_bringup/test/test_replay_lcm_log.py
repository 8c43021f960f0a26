"""The course-log path end to end (needs the built workspace, devel/setup.bash; skipped
without it): an MBot LCM log written from bags/maze_turns.bag with the lcm-gen types
(bag_to_lcm_for_test: LIDAR, MBOT_ODOMETRY, GROUND_TRUTH_POSE, MBOT_IMU, utimes since the epoch),
converted by `lcm_to_bag`, then replayed through `replay.launch mode:=slam output:=DIR` on a
master of its own: the converted bag has scan, odometry tf and ground truth, SLAM runs on it and
the report's RMS error against the log's ground truth is below 3 cm with a saved map."""
import json
import os
import shutil
import socket
import subprocess

import pytest

rospkg = pytest.importorskip("rospkg")

HERE = os.path.dirname(os.path.abspath(__file__))
BAG = os.path.normpath(os.path.join(HERE, "..", "..", "..", "bags", "maze_turns.bag"))


def find(executable):
    r = subprocess.run(["catkin_find", "mbot_bringup", executable], capture_output=True, text=True)
    paths = [p for p in r.stdout.split() if os.access(p, os.X_OK)]
    if not paths:
        pytest.skip("%s not built (catkin_find: %s)" % (executable, r.stderr.strip()))
    return paths[0]


def free_port():
    s = socket.socket()
    s.bind(("", 0))
    port = s.getsockname()[1]
    s.close()
    return port


def test_a_converted_lcm_log_replays_through_slam(tmp_path):
    try:
        rospkg.RosPack().get_path("mbot_bringup")
    except rospkg.ResourceNotFound:
        pytest.skip("workspace not sourced")
    if shutil.which("roslaunch") is None:
        pytest.skip("no roslaunch")
    log, bag, out = tmp_path / "course.log", tmp_path / "course.bag", tmp_path / "replay"
    r = subprocess.run([find("bag_to_lcm_for_test"), BAG, str(log)], capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, r.stderr
    r = subprocess.run([find("lcm_to_bag"), str(log), str(bag), "--no-progress"], capture_output=True, text=True,
                       timeout=120)
    assert r.returncode == 0, r.stderr
    assert "LIDAR" in r.stdout + r.stderr  # the summary lists the channels it converted
    port = free_port()
    env = dict(os.environ, ROS_MASTER_URI="http://localhost:%d" % port)
    r = subprocess.run(["roslaunch", "-p", str(port), "mbot_bringup", "replay.launch", "bag:=%s" % bag,
                        "mode:=slam", "rate:=5", "output:=%s" % out], capture_output=True, text=True, timeout=300,
                       env=env)
    report = out / "report.json"
    assert report.exists(), r.stdout[-3000:] + r.stderr[-2000:]
    rep = json.load(open(report))
    assert rep["mode"] == "slam" and rep["ground_truth"], rep
    assert rep["samples"] > 300, rep
    assert rep["rms_m"] < 0.03, rep
    assert rep["map_saved"] and (out / "map.yaml").exists()

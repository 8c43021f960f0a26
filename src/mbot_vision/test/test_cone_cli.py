"""detect_cones, the offline cone detector: JSON with positions when intrinsics are given,
without them colour and shape only, exit code 2 with a message on a bad image or bad flags."""
import json
import os
import subprocess

import cv2

from cone_scene import blank, draw_cone
from test_cones import mount

HERE = os.path.dirname(os.path.abspath(__file__))
SCRIPT = os.path.join(HERE, "..", "scripts", "detect_cones")
ENV = dict(os.environ, PYTHONPATH=os.pathsep.join([os.path.join(HERE, "..", "src"),
                                                    os.path.join(HERE, "..", "..", "mbot_common", "src"),
                                                    os.environ.get("PYTHONPATH", "")]))
INTRINSICS = ["--fx", "500", "--fy", "500", "--cx", "319.5", "--cy", "239.5"]


def run(*args):
    return subprocess.run(["/usr/bin/python3", SCRIPT] + list(args), env=ENV, capture_output=True, text=True,
                          timeout=60)


def test_positions_with_intrinsics_and_shapes_without(tmp_path):
    m = mount()
    img = draw_cone(draw_cone(blank(), m, 1.2, -0.2, "violet"), m, 0.6, 0.1, "orange")
    path = str(tmp_path / "cones.png")
    cv2.imwrite(path, img)
    r = run("--image", path, *INTRINSICS)
    assert r.returncode == 0, r.stderr
    out = json.loads(r.stdout)
    assert out["geometry"] is True
    got = {d["colour"]: d["position"] for d in out["detections"]}
    assert sorted(got) == ["orange", "violet"]
    assert abs(got["orange"][0] - 0.6) < 0.03 and abs(got["violet"][1] + 0.2) < 0.03
    r = run("--image", path)
    assert r.returncode == 0, r.stderr
    out = json.loads(r.stdout)
    assert out["geometry"] is False and sorted(d["colour"] for d in out["detections"]) == ["orange", "violet"]
    assert "position" not in out["detections"][0]


def test_bad_input_exits_2_with_a_message(tmp_path):
    bad = tmp_path / "bad.png"
    bad.write_bytes(b"\x89PNG\r\n\x1a\n not really")
    r = run("--image", str(bad))
    assert r.returncode == 2 and "cannot read image" in r.stderr and r.stdout == ""
    r = run("--image", str(tmp_path / "missing.png"))
    assert r.returncode == 2 and "No such file" in r.stderr
    good = str(tmp_path / "blank.png")
    cv2.imwrite(good, blank())
    r = run("--image", good, "--fx", "500")
    assert r.returncode == 2 and "all of --fx --fy --cx --cy" in r.stderr
    r = run("--image", good, "--fx", "0", "--fy", "500", "--cx", "1", "--cy", "1")
    assert r.returncode == 2 and "bad intrinsics" in r.stderr
    colours = tmp_path / "colours.yaml"
    colours.write_text("pink: [[[0, 0, 0], [10, 255, 255]]]\n")
    r = run("--image", good, "--colours", str(colours))
    assert r.returncode == 2 and "pink" in r.stderr

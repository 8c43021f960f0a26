"""detect_tags as a subprocess (/usr/bin/python3): JSON on a rendered image, exit 2 on a corrupt
or missing file."""
import json
import os
import subprocess

import cv2
import numpy as np

from mbot_vision.camera import PinholeCamera
from mbot_vision.tag_render import look_at, render_scene

HERE = os.path.dirname(os.path.abspath(__file__))
SCRIPT = os.path.join(HERE, "..", "scripts", "detect_tags")
ENV = dict(os.environ, PYTHONPATH=os.pathsep.join([os.path.join(HERE, "..", "src"),
                                                   os.path.join(HERE, "..", "..", "mbot_common", "src"),
                                                   os.environ.get("PYTHONPATH", "")]))


def run(*args):
    return subprocess.run(["/usr/bin/python3", SCRIPT] + list(args), capture_output=True, text=True, env=ENV,
                          timeout=60)


def test_json_on_a_rendered_image(tmp_path):
    cam = PinholeCamera.from_intrinsics(500, 500, 319.5, 239.5, 640, 480)
    t = np.array([0.1, 0.05, 0.9])
    img, truth = render_scene(cam, [(3, 0.12, look_at(t, roll=0.5), t)], background=120.0)
    path = str(tmp_path / "tag.png")
    cv2.imwrite(path, img)
    r = run("--image", path, "--fx", "500", "--fy", "500", "--cx", "319.5", "--cy", "239.5", "--tag-size", "0.12")
    assert r.returncode == 0, r.stderr
    out = json.loads(r.stdout)
    (d,) = out["detections"]
    assert d["id"] == 3 and d["family"] == "tag36h11" and d["margin"] > 30
    assert np.abs(np.array(d["corners"]) - truth[0].corners).max() < 0.3
    assert np.linalg.norm(np.array(d["pose"]["position"]) - t) < 0.01
    assert len(d["pose"]["orientation"]) == 4 and len(d["pose"]["covariance"]) == 36
    assert 0 <= d["pose"]["ambiguity"] <= 1 and d["pose"]["reprojection_error"] < 0.5
    r = run("--image", path)  # no intrinsics: detections without pose
    assert r.returncode == 0 and json.loads(r.stdout)["detections"][0]["pose"] is None


def test_corrupt_or_missing_image_exits_2(tmp_path):
    bad = tmp_path / "bad.png"
    bad.write_bytes(b"\x89PNG\r\n\x1a\n" + os.urandom(200))
    r = run("--image", str(bad))
    assert r.returncode == 2 and "corrupt" in r.stderr and r.stdout == ""
    r = run("--image", str(tmp_path / "missing.png"))
    assert r.returncode == 2 and "cannot read image" in r.stderr
    r = run("--image", str(bad), "--fx", "500")
    assert r.returncode == 2

"""Tag detection and pose with the node's default parameters on the 26 real photographs of
../shared/datasets/apriltag_dt (skipped when the dataset is absent; MBOT_DATASETS overrides
its place). Expected ids: test/apriltag_dt_truth.py."""
import math
import os
import sys

import numpy as np
import pytest

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import apriltag_dt_truth as truth  # noqa: E402

from mbot_vision.camera import PinholeCamera  # noqa: E402
from mbot_vision.tag_cli import DEFAULTS, options_from_params  # noqa: E402
from mbot_vision.tag_pipeline import TagPipeline, TagSizes  # noqa: E402
from mbot_vision.tags import edge_fit_corners  # noqa: E402

DATA = truth.dataset_dir()
pytestmark = pytest.mark.skipif(DATA is None, reason="apriltag_dt dataset not found (set MBOT_DATASETS)")


@pytest.fixture(scope="module")
def results():
    import cv2

    groups = truth.image_groups(DATA)
    pipeline = TagPipeline(options_from_params(DEFAULTS), TagSizes(0.065), DEFAULTS["corner_sigma"])
    out = {}
    for f in sorted(truth.EXPECTED):
        g = groups[f]
        cam = PinholeCamera(g["K"], (), g["width"], g["height"])
        gray = cv2.imread(os.path.join(DATA, f), cv2.IMREAD_GRAYSCALE)
        assert gray is not None, f
        out[f] = (gray, pipeline.process(gray, cam))
    return out


@pytest.mark.parametrize("name", sorted(truth.EXPECTED))
def test_every_expected_tag_found_and_no_false_tag(results, name):
    found = [e.detection.id for e in results[name][1]]
    assert truth.EXPECTED[name] <= set(found), "missed %s" % sorted(truth.EXPECTED[name] - set(found))
    false = set(found) - truth.EXPECTED[name] - truth.ALLOWED[name]
    assert not false, "false tags %s" % sorted(false)
    assert len(found) == len(set(found)), "an id twice: %s" % found
    for e in results[name][1]:
        assert e.pose is not None, "tag %d has no pose: %s" % (e.detection.id, e.pose_problem)


def test_corners_are_subpixel_against_an_independent_edge_fit(results):
    # edge_fit_corners: lines fitted to the four outer edges; it shares no code with the
    # library. Measured: median 0.23 px, 90 % 0.61 px, mean (0.01, 0.03) px; the library's raw
    # corners (half-pixel convention) would be off by (-0.5, -0.5).
    diffs = []
    for gray, estimates in results.values():
        for e in estimates:
            ref = edge_fit_corners(gray, e.detection.corners)
            assert ref is not None, "no edge fit for tag %d" % e.detection.id
            diffs.append(ref - e.detection.corners)
    d = np.array(diffs).reshape(-1, 2)
    dist = np.hypot(d[:, 0], d[:, 1])
    assert len(d) >= 4 * 71
    assert np.median(dist) < 0.35
    assert np.percentile(dist, 90) < 0.8
    assert np.all(np.abs(d.mean(axis=0)) < 0.1), d.mean(axis=0)


def test_rotation_series_pose_follows_the_turntable(results):
    import cv2

    poses = {a: results["test_image_rotation_%d.png" % a][1][0].pose for a in truth.ROTATIONS}
    R0 = poses[0].R
    axes = []
    for a, p in poses.items():
        rv = cv2.Rodrigues(p.R @ R0.T)[0].ravel()
        angle = math.degrees(np.linalg.norm(rv))
        assert abs(angle - abs(a)) < 4.0, "image %d: turned %.1f deg from the 0 image" % (a, angle)
        if abs(a) >= 20:
            axes.append(np.sign(a) * rv / np.linalg.norm(rv))
        # the tag is where the nominal position says, in direction (its distance: see below)
        direction = p.t / np.linalg.norm(p.t)
        off = math.degrees(math.acos(min(1.0, float(direction @ truth.NOMINAL_DIRECTION))))
        assert off < 4.5, "image %d: tag %.1f deg off the nominal direction" % (a, off)
        elevation = math.degrees(math.atan2(-p.t[1], p.t[2]))
        assert abs(elevation - math.degrees(math.atan2(0.05, 0.30))) < 0.5, elevation
    axes = np.array(axes)
    mean_axis = axes.mean(axis=0) / np.linalg.norm(axes.mean(axis=0))
    assert np.all(np.degrees(np.arccos(np.clip(axes @ mean_axis, -1, 1))) < 6.0), axes
    # one fixed turntable axis: the tag's vertical, the camera's y tilted by ~16 degrees
    assert abs(mean_axis[1]) > 0.9
    # The distance is consistent over the series (within 5 %); with the dataset's 0.065 m it is
    # 0.21 m, not the nominal 0.30 m: the print is larger than stated (README "Real images").
    d = np.array([np.linalg.norm(p.t) for p in poses.values()])
    assert np.all(np.abs(d / np.median(d) - 1) < 0.05), d

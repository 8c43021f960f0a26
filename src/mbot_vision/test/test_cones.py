"""Cone detection (mbot_vision.cones) on synthetic images drawn from the exact projection of
cones and distractors: colour, position in base_link, the shape and range checks, the lidar
cross-check and the colour table's validation."""
import math
import os

import numpy as np
import pytest
import yaml

from cone_scene import BGR, blank, draw_cone, draw_floor_mark, draw_wall_patch, draw_wall_triangle
from mbot_common.params import read_params
from mbot_vision import cones
from mbot_vision.camera import CameraModelError, PinholeCamera
from mbot_vision.params import CONE_DETECTOR_PARAMS

HERE = os.path.dirname(os.path.abspath(__file__))
COLOURS_FILE = os.path.join(HERE, "..", "config", "cone_colours.yaml")
DEFAULTS = read_params(CONE_DETECTOR_PARAMS, lambda name, default: default)


def detector(**over):
    p = dict(DEFAULTS, **over)
    return cones.ConeDetector(cones.options_from_params(p, yaml.safe_load(open(COLOURS_FILE))))


def mount(pitch=0.0):
    """The MBot's camera (500 px focal length, 640x480), pitched down by `pitch` [rad]."""
    base = np.array(cones.DEFAULT_MOUNT_ROTATION)
    c, s = math.cos(pitch), math.sin(pitch)
    pitch_down = np.array([[c, 0, s], [0, 1, 0], [-s, 0, c]])  # about base y: forward axis tips down
    return cones.CameraMount(PinholeCamera.from_intrinsics(500.0, 500.0, 319.5, 239.5, 640, 480), pitch_down @ base,
                             cones.DEFAULT_MOUNT_TRANSLATION)


@pytest.mark.parametrize("colour", cones.COLOURS)
@pytest.mark.parametrize("x,y", [(0.5, 0.0), (0.9, 0.25), (1.4, -0.3)])
def test_each_colour_is_found_at_its_position(colour, x, y):
    m = mount()
    img = draw_cone(blank(), m, x, y, colour)
    dets = detector().detect(img, m)
    assert [d.colour for d in dets] == [colour]
    d = dets[0]
    # Synthetic images are exact up to pixel quantisation: a few cm at 1.5 m.
    assert math.hypot(d.position[0] - x, d.position[1] - y) < 0.02 + 0.02 * math.hypot(x, y), d
    assert abs(d.range_height - d.range_floor) / d.range < 0.1
    assert 0.3 < d.confidence <= 1.0


def test_several_cones_in_one_image():
    m = mount()
    truth = {"red": (0.6, 0.2), "green": (0.8, -0.1), "violet": (1.1, -0.35)}
    img = blank()
    for c, (x, y) in sorted(truth.items(), key=lambda kv: -kv[1][0]):
        draw_cone(img, m, x, y, c)
    dets = {d.colour: d for d in detector().detect(img, m)}
    assert sorted(dets) == sorted(truth)
    for c, (x, y) in truth.items():
        assert math.hypot(dets[c].position[0] - x, dets[c].position[1] - y) < 0.04


def test_a_pitched_camera_still_gives_the_right_position():
    m = mount(pitch=math.radians(8))
    img = draw_cone(blank(), m, 0.8, 0.1, "blue")
    (d,) = detector().detect(img, m)
    assert math.hypot(d.position[0] - 0.8, d.position[1] - 0.1) < 0.04


def test_a_larger_cone_needs_its_height_configured():
    m = mount()
    img = draw_cone(blank(), m, 1.0, 0.0, "orange", height=0.30, radius=0.08)
    # With the default 0.15 m cone, the two ranges of a 0.30 m cone disagree: not a cone.
    assert detector().detect(img, m) == []
    (d,) = detector(cone_height=0.30, cone_radius=0.08).detect(img, m)
    assert abs(d.position[0] - 1.0) < 0.05


def test_distractors_are_not_cones():
    """A red patch on a wall, a yellow mark on the floor, a green box standing on the floor and a
    blue disc-like blob in the air: right colours, wrong shape or geometry."""
    m = mount()
    img = blank()
    draw_wall_patch(img, m, 1.2, 0.3, 0.12, math.pi, 0.15, 0.10, BGR["red"])
    draw_wall_patch(img, m, 1.0, -0.2, 0.20, math.pi, 0.06, 0.12, BGR["orange"])  # a tall patch in the air
    draw_floor_mark(img, m, 0.7, -0.1, 0.12, BGR["yellow"])
    draw_wall_patch(img, m, 0.9, 0.0, 0.075, math.pi, 0.10, 0.15, BGR["green"])  # a box face on the floor
    assert detector().detect(img, m) == []


@pytest.mark.parametrize("z_bottom,x", [(0.05, 1.0), (0.12, 1.5), (0.0, 1.2)])
def test_a_cone_shaped_picture_on_a_wall_fails_the_range_check(z_bottom, x):
    """A triangle with a cone's silhouette passes the shape checks; painted above the floor (or
    on the floor line but twice a cone's size) its two ranges disagree."""
    m = mount()
    height = 0.15 if z_bottom > 0 else 0.30
    img = draw_wall_triangle(blank(), m, x, 0.1, z_bottom, 0.10 * height / 0.15, height, BGR["red"])
    blob = detector().masks(img)["red"] > 0
    ys, xs = np.nonzero(blob)
    crop = blob[ys.min():ys.max() + 1, xs.min():xs.max() + 1]
    assert cones.shape_score(crop, detector().o)[0] > 0  # it looks like a cone
    assert detector().detect(img, m) == []  # but is not where a cone would be


@pytest.mark.parametrize("cover", ["right side", "tip"])
def test_a_partly_hidden_cone_is_not_measured(cover):
    """A cone behind a wall edge (one side cut straight) or with its tip behind a poster: the
    silhouette's geometry would give a wrong position, so it is dropped (another frame sees it
    whole)."""
    m = mount()
    img = draw_cone(blank(), m, 1.0, 0.0, "violet")
    (whole,) = detector().detect(img, m)
    x, y, w, h = whole.bbox
    if cover == "right side":
        img[:, x + int(0.5 * w):] = (150, 150, 150)
    else:
        img[: y + int(0.3 * h)] = (190, 190, 190)
    assert detector().detect(img, m) == []


def test_a_cone_cut_by_the_image_border_is_dropped():
    m = mount()
    # Bearing at the edge of the 65 degree field of view.
    img = draw_cone(blank(), m, 0.5, 0.5 * math.tan(math.radians(32.6)), "red")
    assert detector().detect(img, m) == []


def test_an_empty_image_and_a_grey_one_give_nothing():
    m = mount()
    assert detector().detect(blank(), m) == []
    assert detector().detect(np.zeros((480, 640, 3), np.uint8), m) == []


def test_wrong_image_types_are_an_error():
    with pytest.raises(ValueError):
        detector().detect(np.zeros((480, 640), np.uint8), mount())
    with pytest.raises(ValueError):
        detector().detect(np.zeros((480, 640, 3), np.float32), mount())


def test_range_functions_agree_with_the_projection():
    m = mount()
    for d in (0.3, 0.7, 1.5, 2.5):
        cam = m.t
        near = m.project((cam[0] + d - 0.05, cam[1], 0.0))
        apex = m.project((cam[0] + d, cam[1], 0.15))
        assert cones.range_from_floor(m, near[0], near[1], 0.05) == pytest.approx(d, abs=1e-6)
        r = cones.range_from_height(m, (1.0, 0.0), apex[1], near[1], 0.15, 0.05, 5.0)
        assert r == pytest.approx(d, abs=1e-4)
    # Above the horizon there is no floor.
    assert cones.range_from_floor(m, 320, 100, 0.05) is None


def test_bad_colour_tables_name_the_entry():
    good = yaml.safe_load(open(COLOURS_FILE))
    assert sorted(cones.parse_colour_table(good)) == sorted(cones.COLOURS)
    for bad, words in [({"pink": [[[0, 0, 0], [10, 255, 255]]]}, "pink"),
                       ({"red": []}, "red"),
                       ({"red": [[[0, 0, 0], [190, 255, 255]]]}, "range 0"),
                       ({"blue": [[[50, 0, 0], [10, 255, 255]]]}, "blue"),
                       ({"green": [[1, 2, 3]]}, "green"),
                       ([], "mapping")]:
        with pytest.raises(cones.ConeConfigError, match=words):
            cones.parse_colour_table(bad)


def test_bad_options_are_rejected():
    with pytest.raises(cones.ConeConfigError, match="cone_height"):
        detector(cone_height=0.0)
    with pytest.raises(cones.ConeConfigError, match="fill"):
        detector(fill_min=0.9, fill_max=0.5)
    with pytest.raises(CameraModelError):
        cones.CameraMount(PinholeCamera.from_intrinsics(0.0, 500, 320, 240))
    with pytest.raises(cones.ConeConfigError, match="rotation"):
        cones.CameraMount(PinholeCamera.from_intrinsics(500, 500, 320, 240), rotation=np.ones((3, 3)))


def scan_with(ranges_by_angle, n=360):
    inc = 2 * math.pi / n
    r = [math.inf] * n
    for a, rng in ranges_by_angle:
        k = int(round((a + math.pi) / inc)) % n
        for j in (k - 1, k, k + 1):
            r[j % n] = rng
    return r, -math.pi, inc


def test_the_lidar_drops_a_cone_behind_a_wall_and_keeps_one_it_cannot_see():
    o = detector().o
    m = mount()
    (d,) = detector().detect(draw_cone(blank(), m, 1.0, 0.0, "red"), m)
    laser = (0.0, 0.0, 0.0)
    # A wall 0.5 m ahead: the cone, 1 m ahead, would be hidden.
    r, amin, inc = scan_with([(0.0, 0.5)])
    assert cones.check_with_scan(d, laser, 0.172, r, amin, inc, 0.05, 12.0, o) == (None, "occluded")
    # The laser (0.172 m) passes over the 0.15 m cone and sees a wall behind it: kept.
    r, amin, inc = scan_with([(0.0, 2.0)])
    kept, why = cones.check_with_scan(d, laser, 0.172, r, amin, inc, 0.05, 12.0, o)
    assert why == "kept" and kept.position == d.position
    # No usable return (NaN, inf) at that bearing: kept.
    r, amin, inc = scan_with([(0.0, float("nan"))])
    assert cones.check_with_scan(d, laser, 0.172, r, amin, inc, 0.05, 12.0, o)[1] == "no beam"


def test_the_lidar_range_replaces_the_camera_range_on_a_tall_cone():
    o = detector(cone_height=0.30, cone_radius=0.08).o
    m = mount()
    (d,) = detector(cone_height=0.30, cone_radius=0.08).detect(
        draw_cone(blank(), m, 1.0, 0.0, "green", height=0.30, radius=0.08), m)
    # The laser at 0.172 m cuts the cone where its radius is 0.08 * (1 - 0.172/0.3) = 0.034 m.
    true_surface = 1.0 - 0.08 * (1 - 0.172 / 0.30)
    r, amin, inc = scan_with([(0.0, true_surface)], n=1440)
    fused, why = cones.check_with_scan(d, (0.0, 0.0, 0.0), 0.172, r, amin, inc, 0.05, 12.0, o)
    assert why == "fused"
    assert fused.position[0] == pytest.approx(1.0, abs=0.005)

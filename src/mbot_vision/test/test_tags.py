"""TagDetector on images rendered at known poses (tag_render), the image conversions and the
filters; no ROS."""
import numpy as np
import pytest

from mbot_vision.camera import PinholeCamera
from mbot_vision.tag_cli import DEFAULTS, options_from_params
from mbot_vision.tag_pipeline import TagPipeline, TagSizes, TagSizesError
from mbot_vision.tag_pose import rotation_angle
from mbot_vision.tag_render import look_at, random_pattern, random_scene, render_scene, rotation_xyz, tag_code
from mbot_vision.tags import (ImageError, TagDetector, TagDetectorOptions, TagOptionsError, gray_from_buffer,
                              gray_from_image, quad_problem)

CAM = PinholeCamera.from_intrinsics(500.0, 500.0, 319.5, 239.5, 640, 480)


@pytest.fixture(scope="module")
def detector():
    return TagDetector(options_from_params(DEFAULTS))


def test_rendered_tags_decode_to_their_id_with_corners_where_drawn(detector):
    for tag_id in (0, 1, 76, 318, 586):
        t = np.array([0.05, -0.03, 0.8])
        R = look_at(t, roll=0.3)
        img, truth = render_scene(CAM, [(tag_id, 0.1, R, t)], background=128.0)
        found = detector.detect(img)
        assert [d.id for d in found] == [tag_id]
        assert np.abs(found[0].corners - truth[0].corners).max() < 0.3
    # the library's corner 0 is the bottom-left of the upright texture
    img, truth = render_scene(CAM, [(5, 0.1, look_at([0, 0, 0.8]), [0, 0, 0.8])])
    c = detector.detect(img)[0].corners
    assert c[0][0] < c[1][0] and c[0][1] > c[3][1]
    assert tag_code(5).shape == (8, 8)


def test_pose_of_rendered_tags_at_one_metre_within_2cm_and_2deg(detector):
    pipeline = TagPipeline(options_from_params(DEFAULTS), TagSizes(0.1))
    rng = np.random.default_rng(4)
    worst_pos = worst_ang = 0.0
    for k in range(12):
        t = np.array([rng.uniform(-0.3, 0.3), rng.uniform(-0.2, 0.2), 1.0])
        R = look_at(t, roll=rng.uniform(-np.pi, np.pi)) @ rotation_xyz(*rng.uniform(-0.7, 0.7, 2), 0.0)
        img, _ = render_scene(CAM, [(k, 0.1, R, t)], background=150.0, blur_sigma=0.6, noise_sigma=2.0, seed=k)
        (e,) = pipeline.process(img, CAM)
        assert e.detection.id == k
        worst_pos = max(worst_pos, np.linalg.norm(e.pose.t - t))
        worst_ang = max(worst_ang, np.degrees(rotation_angle(e.pose.R, R)))
    assert worst_pos < 0.02 and worst_ang < 2.0, (worst_pos, worst_ang)


def test_cluttered_scenes_all_tags_found_and_none_false(detector):
    rng = np.random.default_rng(21)
    found = total = false = 0
    for _ in range(12):
        img, tags = random_scene(CAM, rng, distance=(0.4, 1.5), negatives=2, supersample=2)
        ids = {d.id for d in detector.detect(img)}
        truth = {t.id for t in tags}
        total += len(truth)
        found += len(ids & truth)
        false += len(ids - truth)
    assert false == 0
    assert found >= total - 1, (found, total)


def test_non_code_patterns_and_one_bit_off_codes_give_no_tag(detector):
    rng = np.random.default_rng(5)
    patterns = []
    for k in range(6):
        tex = random_pattern(rng) if k % 2 else np.pad(tag_code(100 + k), 1, constant_values=255)
        if k % 2 == 0:
            i, j = rng.integers(2, 8, 2)
            tex[i, j] = 255 - tex[i, j]  # one data bit flipped: hamming distance 1 from a code
        t = np.array([-0.45 + 0.18 * k, 0.0, 1.0])
        patterns.append((tex, 0.1, look_at(t), t))
    img, _ = render_scene(CAM, patterns=patterns, background=140.0)
    assert detector.detect(img) == []
    loose = TagDetector(TagDetectorOptions(max_hamming=1, min_margin=0.0))
    assert len(loose.detect(img)) == 3  # with hamming 1 accepted, the three flipped codes are "tags"


def test_image_conversions():
    bgr = np.zeros((4, 5, 3), np.uint8)
    bgr[..., 2] = 200  # red
    assert gray_from_image(bgr, "bgr8")[0, 0] == pytest.approx(0.299 * 200, abs=1)
    assert gray_from_image(bgr, "rgb8")[0, 0] == pytest.approx(0.114 * 200, abs=1)
    mono16 = np.full((4, 5), 0x1234, np.uint16)
    assert gray_from_buffer("mono16", 5, 4, 10, mono16.astype("<u2").tobytes())[0, 0] == 0x12
    assert gray_from_buffer("mono16", 5, 4, 10, mono16.astype(">u2").tobytes(), is_bigendian=True)[0, 0] == 0x12
    padded = np.zeros((4, 8), np.uint8)
    padded[:, :5] = 7
    g = gray_from_buffer("mono8", 5, 4, 8, padded.tobytes())
    assert g.shape == (4, 5) and np.all(g == 7)
    with pytest.raises(ImageError, match="truncated"):
        gray_from_buffer("bgr8", 640, 480, 1920, b"\0" * 1000)
    with pytest.raises(ImageError, match="unsupported encoding"):
        gray_from_buffer("yuv422", 4, 4, 8, b"\0" * 32)
    with pytest.raises(ImageError, match="step"):
        gray_from_buffer("rgb8", 4, 4, 4, b"\0" * 16)
    with pytest.raises(ImageError):
        TagDetector().detect(np.zeros((4, 4), np.float32))


def test_quad_sanity():
    square = np.array([[0, 10], [10, 10], [10, 0], [0, 0]], float)  # lb rb rt lt in an image
    assert quad_problem(square) is None
    assert "winding" in quad_problem(square[::-1])
    assert "shortest side" in quad_problem(square, min_side_px=12)
    sliver = np.array([[0, 1], [40, 1], [40, 0], [0, 0]], float)
    assert "ratio" in quad_problem(sliver, min_edge_ratio=0.15)
    bowtie = np.array([[0, 10], [10, 0], [10, 10], [0, 0]], float)
    assert quad_problem(bowtie) is not None


def test_options_are_validated():
    assert TagDetectorOptions().problems() == []
    bad = TagDetectorOptions(families=["tag36h11", "nope"], decimate=0.5, threads=0, max_hamming=3, blur=-1)
    msgs = " ".join(bad.problems())
    for word in ("nope", "decimate", "threads", "max_hamming", "blur"):
        assert word in msgs
    with pytest.raises(TagOptionsError):
        TagDetector(bad)
    with pytest.raises(TagOptionsError, match="one family"):
        TagDetector(TagDetectorOptions(families=["tag36h11", "tag25h9"], blur=0.8))


def test_two_families_detect_each_their_own(detector):
    both = TagDetector(TagDetectorOptions(families=["tag25h9", "tag36h11"]))
    img, _ = render_scene(CAM, [(9, 0.1, look_at([0, 0, 0.7]), [0, 0, 0.7])])
    assert [(d.family, d.id) for d in both.detect(img)] == [("tag36h11", 9)]


def test_tag_sizes():
    s = TagSizes.from_dict({"default": 0.2, "sizes": {3: 0.05, "7": 0.1}}, 0.065)
    assert (s(3), s(7), s(99)) == (0.05, 0.1, 0.2)
    assert TagSizes.from_dict(None, 0.065)(1) == 0.065
    for bad in ({"sizes": {1: -1}}, {"sizes": {"x": 0.1}}, {"size": {}}, [1, 2], {"default": "big"}):
        with pytest.raises(TagSizesError):
            TagSizes.from_dict(bad, 0.065)
    with pytest.raises(TagSizesError, match="cannot read"):
        TagSizes.from_yaml("/nonexistent/tag_sizes.yaml", 0.065)

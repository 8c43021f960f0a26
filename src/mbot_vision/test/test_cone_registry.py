"""The cone registry (mbot_vision.cone_registry): robust weighted means per colour, outlier
rejection, one cone per colour, rainbow order."""
import math

import numpy as np
import pytest

from mbot_vision.cone_registry import ConeRegistry


def test_the_position_is_a_confidence_and_range_weighted_mean():
    reg = ConeRegistry(min_sightings=1)
    reg.add("red", 1.00, 2.00, 1.0, 0.5)
    reg.add("red", 1.06, 2.00, 1.0, 2.0)  # far away: noisier, so less weight
    e = reg.entry("red")
    w_near, w_far = 1 / (0.02 + 0.04 * 0.5) ** 2, 1 / (0.02 + 0.04 * 2.0) ** 2
    assert e.x == pytest.approx((1.00 * w_near + 1.06 * w_far) / (w_near + w_far))
    assert e.sightings == 2 and e.confidence == 1.0


def test_noisy_sightings_converge_and_one_confident_outlier_does_not_move_the_cone():
    rng = np.random.default_rng(3)
    reg = ConeRegistry()
    for _ in range(40):
        reg.add("green", 0.5 + rng.normal(0, 0.03), -1.0 + rng.normal(0, 0.03), 0.7, 1.0)
    reg.add("green", 0.68, -1.0, 1.0, 0.3)  # inside the merge radius, far outside the gate
    e = reg.entry("green")
    assert math.hypot(e.x - 0.5, e.y + 1.0) < 0.02


def test_a_lone_wrong_sighting_neither_replaces_nor_creates_a_cone():
    reg = ConeRegistry(min_sightings=2)
    reg.add("blue", 3.0, 3.0, 1.0, 0.5)
    assert reg.entry("blue") is None  # one sighting is not enough
    for _ in range(5):
        reg.add("blue", 1.0, 1.0, 0.6, 1.0)
    e = reg.entry("blue")
    assert (round(e.x, 3), round(e.y, 3)) == (1.0, 1.0)
    assert reg.entry("yellow") is None


def test_the_heavier_cluster_wins():
    reg = ConeRegistry()
    for _ in range(3):
        reg.add("orange", 0.0, 0.0, 0.5, 1.5)
    for _ in range(6):
        reg.add("orange", 2.0, 0.0, 0.9, 0.5)
    assert reg.entry("orange").x == pytest.approx(2.0)


def test_entries_come_in_rainbow_order_and_save_as_yaml():
    reg = ConeRegistry(min_sightings=1)
    for i, c in enumerate(["violet", "green", "red", "yellow", "blue", "orange"]):
        reg.add(c, float(i), 0.0, 0.8, 1.0)
    assert [e.colour for e in reg.entries()] == ["red", "orange", "yellow", "green", "blue", "violet"]
    d = reg.to_yaml_dict()
    assert d["frame_id"] == "map"
    assert [c["colour"] for c in d["cones"]] == ["red", "orange", "yellow", "green", "blue", "violet"]
    assert d["cones"][0] == {"colour": "red", "x": 2.0, "y": 0.0, "confidence": 0.8, "sightings": 1}


def test_bad_sightings_are_ignored():
    reg = ConeRegistry(min_sightings=1)
    assert not reg.add("pink", 0, 0, 1, 1)
    assert not reg.add("red", float("nan"), 0, 1, 1)
    assert not reg.add("red", 0, 0, 0.0, 1)
    assert not reg.add("red", 0, 0, 1, float("inf"))
    assert reg.entries() == []


def test_invalid_settings_are_rejected():
    with pytest.raises(ValueError):
        ConeRegistry(merge_radius=0)
    with pytest.raises(ValueError):
        ConeRegistry(min_sightings=0)

"""mbot_bringup.event2 without ROS: rainbow order, stopping points, the random start, scoring."""
import math

import pytest

from mbot_bringup import event2 as ev


def test_rainbow_order():
    cones = [("blue", 1, 1), ("red", 2, 2), ("pink", 0, 0), ("violet", 3, 3), ("orange", 4, 4)]
    assert [c[0] for c in ev.rainbow_order(cones)] == ["red", "orange", "blue", "violet", "pink"]


def test_standoff_goals_circle_the_cone_nearest_first():
    g = ev.standoff_goals((1.0, 0.0), (0.0, 0.0), 0.2, count=8)
    assert len(g) == 8
    for x, y in g:
        assert math.hypot(x - 1.0, y) == pytest.approx(0.2)
    assert g[0] == pytest.approx((0.8, 0.0))  # the side facing the robot


def test_start_candidates_are_far_from_home_and_seeded():
    cells = [(x * 0.1, 0.0) for x in range(30)]
    a = ev.start_candidates(cells, (0.0, 0.0), ev.make_rng(1), min_distance_from_home=0.6, count=5)
    b = ev.start_candidates(cells, (0.0, 0.0), ev.make_rng(1), min_distance_from_home=0.6, count=5)
    assert a == b and len(a) == 5
    assert all(math.hypot(*c) >= 0.6 for c in a)
    assert ev.start_candidates(cells[:3], (0.0, 0.0), ev.make_rng(1)) == []


def test_to_map_frame_and_match_truth():
    # SLAM's map frame is the true start pose (1, 2, 90 deg): a cone 1 m ahead of the start
    assert ev.to_map_frame((1.0, 2.0, math.pi / 2), (1.0, 3.0)) == pytest.approx((1.0, 0.0))
    truth = [("red", 0.0, 0.0), ("red", 5.0, 0.0), ("blue", 1.0, 1.0)]
    xy, d = ev.match_truth("red", (4.9, 0.1), truth)
    assert xy == (5.0, 0.0) and d == pytest.approx(math.hypot(0.1, 0.1))
    assert ev.match_truth("green", (0, 0), truth) == (None, None)


def test_score_visit_distance_facing_and_radius():
    v = ev.Visit("red", (1.02, 0.0))
    ev.score_visit(v, (0.8, 0.0, 0.0), [("red", 1.0, 0.0)])
    assert v.distance_to_cone_m == pytest.approx(0.2) and v.facing_error_rad == pytest.approx(0.0) and v.within
    w = ev.Visit("red", (1.0, 0.0))
    ev.score_visit(w, (0.6, 0.0, math.pi / 2), [("red", 1.0, 0.0)])
    assert not w.within and w.facing_error_rad == pytest.approx(math.pi / 2)


def test_report_and_summary():
    v = ev.Visit("red", (1.0, 0.0))
    v.completed, v.time_s, v.distance_to_cone_m, v.facing_error_rad, v.within = True, 10.0, 0.2, 0.05, True
    r = ev.assemble("COMPLETE", "", {"status": "COMPLETE", "time_s": 100.0}, [{"colour": "red", "x": 1.0, "y": 0.0,
                    "error_m": 0.01}], [v], (0.5, 0.5, 0.0), 0.02, 3.0, 0, 1)
    assert r["visits_within_radius"] == 1 and r["cones_found"] == 1 and r["return_error_m"] == 0.02
    text = ev.summary(r)
    assert "red" in text and "0.200 m" in text and "yes" in text
    with pytest.raises(ValueError):
        ev.assemble("OK", "", {}, [], [], None, None, None, 0, 0)

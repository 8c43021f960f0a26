"""mbot_bringup.event1 without ROS: the lap, the final errors in the map frame, the report."""
import math

import pytest

from mbot_bringup import event1 as ev
from mbot_bringup.params import EVENT1_PARAMS


def test_lap_starts_and_ends_at_the_origin():
    assert ev.lap_points([[1, 0], [1, 1]]) == [(0.0, 0.0), (1, 0), (1, 1), (0.0, 0.0)]
    assert ev.lap_points([[1, 0], [0, 0]]) == [(0.0, 0.0), (1, 0), (0, 0)]  # already closed
    with pytest.raises(ValueError):
        ev.lap_points([[0.0, 0.0]])
    with pytest.raises(ValueError):
        ev.lap_points([[0.01, 0.0]])


def test_default_path_is_the_convex_path_and_is_6_3_m():
    default = [p for p in EVENT1_PARAMS if p.name == "waypoints"][0].default
    assert default == ev.CONVEX_PATH
    from mbot_bringup.exploration_report import path_length
    assert path_length(ev.lap_points(default)) == pytest.approx(1.5 + 1.5 + 1.5 + math.hypot(0.5, 1.0) + math.hypot(0.5, 0.5))


def test_final_errors_bring_the_truth_into_the_map_frame():
    start = (2.0, 1.0, math.pi / 2)  # the robot started here in the world
    # it ends 3 cm short of the origin along its start heading: world (2, 0.97)
    final, est = ev.final_errors(start, (2.0, 0.97, math.pi / 2), (-0.03, 0.01, 0.0))
    assert final == pytest.approx(0.03)
    assert est == pytest.approx(0.01)  # map frame truth (-0.03, 0)
    assert ev.final_errors(None, (0, 0, 0), None) == (None, None)
    assert ev.final_errors(start, start, None) == (pytest.approx(0.0, abs=1e-12), None)


def lap(phase, i, t, final, rows=()):
    l = ev.Lap(phase, i)
    l.time_s, l.completed, l.final_error_m, l.estimate_error_m = t, True, final, 0.01
    l.rows = list(rows)
    return l


def test_report_and_target():
    rows = [(0.0, 0.0, 0.0, 0.0, 0.0, 0.02, 0.0)]  # 2 cm off in y
    laps = [lap("mapping", 1, 40.0, 0.02, rows), lap("fast", 1, 20.0, 0.03), lap("fast", 2, 19.0, 0.04)]
    r = ev.assemble(laps, (0.0, 0.0, 0.0), 0, True, 6.6, "COMPLETE")
    assert r["mapping_lap_time_s"] == 40.0 and r["fast_lap_time_s"] == 19.0 and r["fast_total_time_s"] == 39.0
    assert r["final_error_m"] == 0.04 and r["target_met"]
    assert r["laps"][0]["localization_rms_m"] == pytest.approx(0.02)
    assert r["laps"][1]["localization_rms_m"] is None  # no rows
    laps[-1].final_error_m = 0.06
    assert not ev.assemble(laps, (0, 0, 0), 0, True, 6.6, "COMPLETE")["target_met"]
    text = ev.summary(r)
    assert "fast" in text and "19.0 s" in text and "met" in text


def test_failed_lap_and_bad_status():
    l = ev.Lap("mapping", 1)
    l.reason = "did not arrive within 120 s"
    r = ev.assemble([l], None, 1, False, 6.6, "FAILED", l.reason)
    assert r["status"] == "FAILED" and r["final_error_m"] is None and not r["target_met"]
    assert r["collisions"] == 1 and r["laps"][0]["time_s"] is None
    assert "FAILED" in ev.summary(r)
    with pytest.raises(ValueError):
        ev.assemble([], None, 0, False, 1.0, "DONE")

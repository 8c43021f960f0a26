"""mbot_bringup.replay without ROS: the ground-truth alignment, the error statistics, the report
and the end-of-bag rule."""
import math

import pytest

from mbot_bringup import replay


def rows_from(estimates, truths, t0=0.0):
    return [(t0 + i * 0.1,) + tuple(e) + tuple(g) for i, (e, g) in enumerate(zip(estimates, truths))]


def test_alignment_start_brings_a_shifted_rotated_truth_onto_the_estimate():
    # The estimate is in a map frame whose origin is the true pose (2, 1, 90 deg): the same
    # motion seen from there. Aligned, the error is zero everywhere.
    start = (2.0, 1.0, math.pi / 2)
    est = [(0.0, 0.0, 0.0), (1.0, 0.0, 0.0), (1.0, 1.0, math.pi / 2)]
    truth = [(2.0, 1.0, math.pi / 2), (2.0, 2.0, math.pi / 2), (1.0, 2.0, math.pi)]
    rows = rows_from(est, truth)
    a = replay.alignment(rows, "start")
    assert a == pytest.approx(start, abs=1e-9)
    assert max(replay.position_errors(rows, a)) == pytest.approx(0.0, abs=1e-9)
    # without alignment the same rows are metres off
    assert min(replay.position_errors(rows, replay.alignment(rows, "none"))) > 0.9


def test_alignment_start_uses_the_first_estimate_not_the_origin():
    # the estimate does not start at 0 (SLAM started before the bag's first sample)
    est = [(0.5, 0.2, 0.1), (1.5, 0.3, 0.1)]
    truth = [(0.0, 0.0, 0.0), (1.0 * math.cos(-0.0), 0.1, 0.0)]
    rows = rows_from(est, truth)
    e = replay.position_errors(rows, replay.alignment(rows, "start"))
    assert e[0] == pytest.approx(0.0, abs=1e-9)
    assert e[1] < 0.15


def test_bad_align_and_mode_are_refused():
    with pytest.raises(ValueError, match="align"):
        replay.alignment([], "best")
    with pytest.raises(ValueError, match="mode"):
        replay.assemble("teleop", "b.bag", "none", [], 1.0, 1.0, False)


def test_error_stats_and_report():
    est = [(i * 0.1, 0.0, 0.0) for i in range(101)]
    truth = [(i * 0.1, 0.01 * (i % 3), 0.0) for i in range(101)]  # errors 0, 1, 2 cm repeating
    rows = rows_from(est, truth)
    s = replay.error_stats(rows, replay.alignment(rows, "none"))
    assert s["max_m"] == pytest.approx(0.02)
    assert s["median_m"] == pytest.approx(0.01)
    assert s["rms_m"] == pytest.approx(math.sqrt((0 + 1e-4 + 4e-4) / 3), rel=0.02)
    assert s["final_m"] == pytest.approx(0.01)  # row 100: 100 % 3 = 1
    r = replay.assemble("localization", "/b.bag", "none", rows, 10.0, 4.0, True, ["a note"])
    assert r["samples"] == 101 and r["ground_truth"] and r["map_saved"]
    assert r["real_time_factor"] == 2.5
    assert r["max_m"] == 0.02 and r["notes"] == ["a note"]
    text = replay.summary(r)
    assert "localization" in text and "0.020" in text and "a note" in text


def test_report_without_ground_truth_has_nulls():
    r = replay.assemble("slam", "/b.bag", "start", [], 10.0, None, False)
    assert r["samples"] == 0 and not r["ground_truth"]
    assert r["rms_m"] is None and r["real_time_factor"] is None
    assert "n/a" in replay.summary(r)


def test_percentile():
    assert replay.percentile([], 50) is None
    assert replay.percentile([3.0, 1.0, 2.0], 50) == 2.0
    assert replay.percentile([0.0, 10.0], 95) == pytest.approx(9.5)


def test_end_of_bag_at_its_end_time_or_when_the_clock_stalls():
    e = replay.EndOfBag(bag_end=100.0, stall_time=5.0)
    assert not e.update(0.0, 0.0)  # no clock yet: waits however long
    assert not e.update(0.0, 50.0)
    assert not e.update(10.0, 51.0)
    assert not e.update(50.0, 55.0)
    assert e.update(99.97, 56.0)  # reached the end (within the margin)
    s = replay.EndOfBag(bag_end=100.0, stall_time=5.0)
    assert not s.update(10.0, 0.0)
    assert not s.update(10.0, 4.9)  # the clock stopped, not yet long enough
    assert s.update(10.0, 5.1)

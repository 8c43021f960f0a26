"""The Python side of mbot_common: angles, quaternions, poses and waypoints (no roscore)."""

import math
import os
import sys
from types import SimpleNamespace as NS

import pytest

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "src"))

from mbot_common import (  # noqa: E402
    angle_diff, between, compose, inverse, parse_waypoints, pose_from_msg, quaternion_from_yaw, start_aligned_error,
    wrap_angle, yaw_from_quaternion)


def test_wrap_angle_half_open():
    assert wrap_angle(math.pi) == math.pi
    assert wrap_angle(-math.pi) == pytest.approx(math.pi)
    assert wrap_angle(2 * math.pi + 0.1) == pytest.approx(0.1)
    assert wrap_angle(-7.0) == pytest.approx(math.atan2(math.sin(-7.0), math.cos(-7.0)))
    assert math.isnan(wrap_angle(float("inf")))
    assert angle_diff(math.pi - 0.1, -math.pi + 0.1) == pytest.approx(-0.2)


def test_quaternion_rules_match_the_cpp_layer():
    for yaw in (0.0, 0.4, -2.9, math.pi):
        assert yaw_from_quaternion(quaternion_from_yaw(yaw)) == pytest.approx(yaw)
    x, y, z, w = quaternion_from_yaw(1.1)
    assert yaw_from_quaternion((2 * x, 2 * y, 2 * z, 2 * w)) == pytest.approx(1.1)  # not unit
    assert math.isnan(yaw_from_quaternion((0.0, 0.0, 0.0, 0.0)))
    assert math.isnan(yaw_from_quaternion((float("nan"), 0.0, 0.0, 1.0)))
    assert yaw_from_quaternion(NS(x=0.0, y=0.0, z=math.sin(0.25), w=math.cos(0.25))) == pytest.approx(0.5)


def test_pose_from_messages():
    q = NS(x=0.0, y=0.0, z=math.sin(0.5), w=math.cos(0.5))
    pose = NS(position=NS(x=1.0, y=2.0, z=0.0), orientation=q)
    assert pose_from_msg(pose) == pytest.approx((1.0, 2.0, 1.0))
    odom = NS(header=None, pose=NS(pose=pose, covariance=[]))
    assert pose_from_msg(odom) == pytest.approx((1.0, 2.0, 1.0))
    stamped = NS(header=None, pose=pose)
    assert pose_from_msg(stamped) == pytest.approx((1.0, 2.0, 1.0))
    tf = NS(header=None, transform=NS(translation=NS(x=3.0, y=4.0, z=0.0), rotation=q))
    assert pose_from_msg(tf) == pytest.approx((3.0, 4.0, 1.0))


def test_compose_inverse_between():
    a, b = (1.0, 2.0, 0.5), (-0.3, 0.7, -2.0)
    assert between(a, compose(a, b)) == pytest.approx(b)
    assert compose(a, inverse(a)) == pytest.approx((0.0, 0.0, 0.0), abs=1e-12)


def test_interpolate_takes_the_shorter_arc():
    from mbot_common import interpolate
    m = interpolate((0.0, 0.0, math.pi - 0.1), (2.0, -2.0, -math.pi + 0.1), 0.5)
    assert m[:2] == pytest.approx((1.0, -1.0))
    assert abs(m[2]) == pytest.approx(math.pi)
    assert interpolate((0, 0, 0), (1, 1, 1), 0.0) == (0, 0, 0)


def test_start_aligned_error():
    # Odometry starts at its own origin; ground truth starts elsewhere, rotated.
    gt_start = (2.0, 1.0, math.pi / 2)
    motion = (1.0, 0.0, math.pi / 2)
    gt_end = compose(gt_start, motion)
    pos, head = start_aligned_error((0.0, 0.0, 0.0), motion, gt_start, gt_end)
    assert pos == pytest.approx(0.0, abs=1e-12)
    assert head == pytest.approx(0.0, abs=1e-12)
    # A 0.1 rad heading error in odometry shows up as exactly that.
    pos, head = start_aligned_error((0.0, 0.0, 0.0), (1.0, 0.0, math.pi / 2 + 0.1), gt_start, gt_end)
    assert head == pytest.approx(0.1, abs=1e-12)
    assert pos == pytest.approx(0.0, abs=1e-12)
    # A position error at the end, in the ground truth's frame.
    pos, head = start_aligned_error((0.0, 0.0, 0.0), (1.0, 0.03, math.pi / 2), gt_start, gt_end)
    assert pos == pytest.approx(0.03, abs=1e-12)


def test_parse_waypoints():
    assert parse_waypoints([[0, 1], [2.5, "3"]]) == [(0.0, 1.0), (2.5, 3.0)]
    assert parse_waypoints([[0, 1, 0.5]], dims=3) == [(0.0, 1.0, 0.5)]
    for bad, what in (([], "non-empty"), ([[1]], "waypoints[0]"), ([[1, "x"]], "non-numeric"),
                      ([[1, float("nan")]], "not finite"), ("1 2", "non-empty"), ([[0, 0], [1, 2, 3]], "waypoints[1]")):
        with pytest.raises(ValueError, match=what.replace("[", r"\[").replace("]", r"\]")):
            parse_waypoints(bad)
    with pytest.raises(ValueError, match=r"~path\[0\]"):
        parse_waypoints([[1]], name="~path")


def test_square_waypoints():
    from mbot_common import square_waypoints
    assert square_waypoints(1.0, 1) == [(1.0, 0.0), (1.0, 1.0), (0.0, 1.0), (0.0, 0.0)]
    assert square_waypoints(2.0, 2, clockwise=True, x0=1.0, y0=1.0) == [(3.0, 1.0), (3.0, -1.0), (1.0, -1.0), (1.0, 1.0)] * 2


def test_path_headings_face_the_next_point():
    from mbot_common import path_headings
    h = path_headings([(0.0, 0.0), (1.0, 0.0), (1.0, 1.0), (1.0, 1.0), (0.0, 1.0)])
    assert h == pytest.approx([0.0, math.pi / 2, math.pi / 2, math.pi, math.pi])
    assert path_headings([(2.0, 3.0)]) == [0.0]


def test_path_message():
    pytest.importorskip("nav_msgs")
    from mbot_common import path_message, yaw_from_quaternion
    m = path_message([(0.0, 0.0), (0.0, 2.0)], "map")
    assert m.header.frame_id == "map" and len(m.poses) == 2
    assert m.poses[1].pose.position.y == 2.0 and m.poses[1].header.frame_id == "map"
    assert yaw_from_quaternion(m.poses[0].pose.orientation) == pytest.approx(math.pi / 2)


def test_wait_until_quiet():
    from mbot_common import wait_until_quiet
    counts = iter([0, 0, 3, 5, 5, 5, 5, 5, 5])
    state = {"n": 0}

    def count():
        state["n"] = next(counts, 5)
        return state["n"]
    assert wait_until_quiet(count, 0.02, 5.0, poll=0.01)
    assert state["n"] == 5
    # Nothing ever arrives: False after the wall limit; stop() ends it at once.
    assert not wait_until_quiet(lambda: 0, 0.01, 0.05, poll=0.01)
    assert not wait_until_quiet(lambda: 1, 10.0, 5.0, stop=lambda: True, poll=0.01)

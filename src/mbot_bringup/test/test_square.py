"""Square driver and odometry scoring, without ROS: driven on an ideal unicycle."""
import math

import pytest

from mbot_common import compose, inverse, parse_waypoints, square_waypoints, wrap_angle

from mbot_bringup.square import SquareDriver


def simulate(driver, dt=0.01, t_max=300.0, pose=(0.0, 0.0, 0.0), bias_w=0.0):
    x, y, th = pose
    t = 0.0
    path = []
    while t < t_max:
        v, w, done = driver.command(x, y, th, dt)
        if done:
            break
        assert abs(v) <= driver.speed + 1e-9 and abs(w) <= driver.turn_rate + 1e-9
        w += bias_w
        x += v * math.cos(th) * dt
        y += v * math.sin(th) * dt
        th = wrap_angle(th + w * dt)
        path.append((x, y))
        t += dt
    return (x, y, th), path, t


def test_waypoints_ccw_and_cw():
    assert square_waypoints(1.0, 1) == [(1.0, 0.0), (1.0, 1.0), (0.0, 1.0), (0.0, 0.0)]
    assert square_waypoints(2.0, 2, clockwise=True)[1] == (2.0, -2.0)
    assert len(square_waypoints(1.0, 4)) == 16


def test_drives_four_squares_back_to_start():
    d = SquareDriver(square_waypoints(1.0, 4))
    (x, y, th), path, t = simulate(d)
    assert d.done, "driver did not finish within the time limit"
    assert math.hypot(x, y) < 0.01
    assert abs(th) < 0.02
    # Every point stays close to the square's edges (no wide swings).
    for px, py in path:
        edge = min(abs(px), abs(px - 1.0), abs(py), abs(py - 1.0))
        assert edge < 0.03, (px, py)
    assert 60.0 < t < 150.0


def test_heading_disturbance_is_corrected():
    d = SquareDriver(square_waypoints(1.0, 1))
    (x, y, th), _, _ = simulate(d, bias_w=0.02)
    assert d.done
    assert math.hypot(x, y) < 0.02


def test_invalid_speed_rejected():
    with pytest.raises(ValueError):
        SquareDriver([(1, 0)], speed=0.0)


def test_compose_inverse_roundtrip():
    a = (0.3, -1.2, 2.5)
    b = (1.0, 0.5, -0.7)
    back = compose(inverse(a), compose(a, b))
    assert back == pytest.approx(b, abs=1e-12)


def test_parse_waypoints():
    assert parse_waypoints([[0, 1], [2.5, -1]]) == [(0.0, 1.0), (2.5, -1.0)]
    for bad in ([], [[1]], [[1, "a"]], [[float("nan"), 0]], "1,2", [[1, 2, 3]]):
        with pytest.raises(ValueError):
            parse_waypoints(bad)


def test_drives_arbitrary_waypoints():
    wps = [(0.5, 0.0), (0.5, 0.6), (1.5, 0.6), (1.5, -0.4)]
    d = SquareDriver(wps, final_heading=math.pi / 2)
    (x, y, th), path, _ = simulate(d)
    assert d.done
    assert math.hypot(x - 1.5, y + 0.4) < 0.01
    assert abs(wrap_angle(th - math.pi / 2)) < 0.02

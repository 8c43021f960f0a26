"""UMBmark fit (mbot_bringup.umbmark), without ROS.

The sign conventions are checked against a simulated differential-drive robot: true wheel radii
and track differ from the nominal ones, the wheels are commanded through the nominal
kinematics, the encoders count wheel angles (quantised), and an encoder odometry with the
nominal values is what mbot_bringup.square.SquareDriver follows around clockwise and
counter-clockwise squares. The fit must recover the true track and diameter ratio."""
import math
import os

import pytest
import yaml

from mbot_common import square_waypoints, wrap_angle

from mbot_bringup.square import SquareDriver
from mbot_bringup import umbmark

NOMINAL_R, NOMINAL_B, TICKS = 0.04185, 0.1557, 3744


class Robot:
    """True body + encoders + a nominal encoder odometry (exact arcs)."""

    def __init__(self, r_left, r_right, track):
        self.rl, self.rr, self.b = r_left, r_right, track
        self.true = [0.0, 0.0, 0.0]
        self.odom = [0.0, 0.0, 0.0]
        self.angle = [0.0, 0.0]     # wheel angles [rad]
        self.ticks = [0, 0]

    @staticmethod
    def _arc(p, d, dth):
        h = 0.5 * dth
        s = 1.0 - h * h / 6.0 if abs(h) < 1e-6 else math.sin(h) / h
        p[0] += d * s * math.cos(p[2] + h)
        p[1] += d * s * math.sin(p[2] + h)
        p[2] = wrap_angle(p[2] + dth)

    def step(self, v, w, dt):
        # The firmware turns (v, w) into wheel speeds with the nominal geometry.
        wl = (v - 0.5 * w * NOMINAL_B) / NOMINAL_R
        wr = (v + 0.5 * w * NOMINAL_B) / NOMINAL_R
        sl, sr = self.rl * wl * dt, self.rr * wr * dt
        self._arc(self.true, 0.5 * (sl + sr), (sr - sl) / self.b)
        self.angle[0] += wl * dt
        self.angle[1] += wr * dt
        new = [int(math.floor(a / (2.0 * math.pi) * TICKS)) for a in self.angle]
        dl, dr = new[0] - self.ticks[0], new[1] - self.ticks[1]
        self.ticks = new
        ol = 2.0 * math.pi * NOMINAL_R * dl / TICKS
        orr = 2.0 * math.pi * NOMINAL_R * dr / TICKS
        self._arc(self.odom, 0.5 * (ol + orr), (orr - ol) / NOMINAL_B)


def run_square(robot_args, clockwise, side=1.0, dt=0.004):
    robot = Robot(*robot_args)
    driver = SquareDriver(square_waypoints(side, 1, clockwise), speed=0.25, turn_rate=1.5)
    t = 0.0
    while not driver.done:
        v, w, _ = driver.command(*robot.odom, dt)
        robot.step(v, w, dt)
        t += dt
        assert t < 200.0, "the square did not finish"
    return umbmark.end_error((0.0, 0.0, 0.0), tuple(robot.odom), (0.0, 0.0, 0.0), tuple(robot.true))


def fit_robot(r_left, r_right, track, runs=1):
    args = (r_left, r_right, track)
    cw = [run_square(args, True) for _ in range(runs)]
    ccw = [run_square(args, False) for _ in range(runs)]
    return umbmark.fit(cw, ccw, 1.0, NOMINAL_B, NOMINAL_R), cw, ccw


def radii(e_d, mean=NOMINAL_R):
    left = 2.0 * mean / (e_d + 1.0)
    return left, e_d * left


# (track scale, diameter ratio): the simulator's (+3 %, 1.005), each error alone, and both
# with the other signs. Tolerances: track within 0.1 %, E_d within 0.0003 (the exact model; what
# is left is the controller's tolerances and the encoder quantisation); the paper's linear
# formulas within 0.2 % and 0.0005.
@pytest.mark.parametrize("scale,e_d", [(1.03, 1.005), (1.03, 1.0), (1.0, 1.005), (0.97, 0.995), (1.05, 1.01)])
def test_fit_recovers_track_and_diameter_ratio(scale, e_d):
    track = NOMINAL_B * scale
    res, cw, ccw = fit_robot(*radii(e_d), track)
    assert res.track == pytest.approx(track, rel=1e-3)
    assert res.e_d == pytest.approx(e_d, abs=3e-4)
    linear = umbmark.fit(cw, ccw, 1.0, NOMINAL_B, NOMINAL_R, exact=False)  # the paper's formulas
    assert linear.track == pytest.approx(track, rel=2e-3)
    assert linear.e_d == pytest.approx(e_d, abs=5e-4)
    left, right = res.wheel_radius
    assert right / left == pytest.approx(e_d, abs=5e-4)
    assert 0.5 * (left + right) == pytest.approx(NOMINAL_R, rel=1e-12)  # the mean is kept


def test_a_perfect_robot_has_no_correction():
    res, cw, ccw = fit_robot(NOMINAL_R, NOMINAL_R, NOMINAL_B)
    assert max(math.hypot(*e) for e in cw + ccw) < 0.01
    assert res.track == pytest.approx(NOMINAL_B, rel=1e-3)
    assert res.e_d == pytest.approx(1.0, abs=2e-4)


def test_signs_of_the_centres_of_gravity():
    """A wider track (type A, alpha > 0): the clockwise end error is at (-, -), the
    counter-clockwise one at (-, +); a larger right wheel (type B, beta > 0) moves the clockwise
    one to (-, -) and the counter-clockwise one to (+, -)."""
    a, cw, ccw = fit_robot(NOMINAL_R, NOMINAL_R, NOMINAL_B * 1.03)
    assert cw[0][0] < 0 and cw[0][1] < 0 and ccw[0][0] < 0 and ccw[0][1] > 0
    assert a.alpha > 0 and abs(a.beta) < 0.1 * a.alpha
    b, cw, ccw = fit_robot(*radii(1.01), NOMINAL_B)
    assert cw[0][0] < 0 and cw[0][1] < 0 and ccw[0][0] > 0 and ccw[0][1] < 0
    assert b.beta > 0 and abs(b.alpha) < 0.1 * b.beta


def test_fit_inverts_the_error_model():
    """The model's own end errors: the exact solution gives alpha and beta back; the paper's
    linear formulas to first order (each of x and y within 10 % of the larger error, their mean
    within 3 %)."""
    for alpha, beta in [(0.03, 0.0), (0.0, 0.02), (0.046, 0.005), (-0.02, -0.01)]:
        cw = [umbmark.predicted_end_error(alpha, beta, 1.0, True)]
        ccw = [umbmark.predicted_end_error(alpha, beta, 1.0, False)]
        res = umbmark.fit(cw, ccw, 1.0, NOMINAL_B, NOMINAL_R)
        assert res.alpha == pytest.approx(alpha, abs=1e-9) and res.beta == pytest.approx(beta, abs=1e-9)
        big = max(abs(alpha), abs(beta))
        for est, lin, true in ((res.alpha_xy, res.alpha_linear, alpha), (res.beta_xy, res.beta_linear, beta)):
            for v in est:
                assert v == pytest.approx(true, abs=0.1 * big)
            assert lin == pytest.approx(true, abs=0.03 * big)


def test_iterating_with_the_corrected_odometry_converges():
    """A second fit on runs driven with the first fit's values (the odometry's ratio and track
    corrected) leaves almost nothing to correct and keeps the corrected values."""
    first = umbmark.fit([umbmark.predicted_end_error(0.04, 0.01, 1.0, True)],
                        [umbmark.predicted_end_error(0.04, 0.01, 1.0, False)], 1.0, NOMINAL_B, NOMINAL_R)
    second = umbmark.fit([(0.0, 0.0)], [(0.0, 0.0)], 1.0, first.track, first.wheel_radius)
    assert second.track == pytest.approx(first.track)
    assert second.wheel_radius == pytest.approx(first.wheel_radius)


def test_end_error_is_in_the_start_frame():
    # The odometry says (1, 0) straight ahead; the robot is really 0.1 m to its left: e = (0, +0.1)
    # in the start frame, whatever the start heading.
    for yaw in (0.0, 1.0, -2.5):
        c, s = math.cos(yaw), math.sin(yaw)
        start = (2.0, -1.0, yaw)
        true_end = (2.0 + c * 1.0 - s * 0.1, -1.0 + s * 1.0 + c * 0.1, yaw)
        e = umbmark.end_error((0.0, 0.0, 0.0), (1.0, 0.0, 0.0), start, true_end)
        assert e == pytest.approx((0.0, 0.1), abs=1e-12)


def test_bad_input_is_rejected():
    with pytest.raises(ValueError):
        umbmark.fit([], [(0.0, 0.0)], 1.0, NOMINAL_B, NOMINAL_R)
    with pytest.raises(ValueError):
        umbmark.fit([(0.0, 0.0)], [(0.0, 0.0)], 0.0, NOMINAL_B, NOMINAL_R)
    with pytest.raises(ValueError):
        umbmark.fit([(float("nan"), 0.0)], [(0.0, 0.0)], 1.0, NOMINAL_B, NOMINAL_R)
    with pytest.raises(ValueError):  # centimetres instead of metres
        umbmark.fit([(-30.0, -30.0)], [(-30.0, 30.0)], 1.0, NOMINAL_B, NOMINAL_R)


def test_calibration_yaml_keeps_the_motor_keys(tmp_path):
    base = ("# my robot\nmotor_polarity: [1, -1]\nencoder_polarity: [1, -1]\nslope_pos: [0.07, 0.06]\n"
            "track: 0.2   # an old value\nwheel_radius: [0.04, 0.04]\n")
    res = umbmark.fit([umbmark.predicted_end_error(0.04, 0.01, 1.0, True)],
                      [umbmark.predicted_end_error(0.04, 0.01, 1.0, False)], 1.0, NOMINAL_B, NOMINAL_R)
    text = umbmark.calibration_yaml(res, base, "written by a test\nsecond line")
    data = yaml.safe_load(text)
    assert data["motor_polarity"] == [1, -1] and data["slope_pos"] == [0.07, 0.06]
    assert data["track"] == pytest.approx(res.track, abs=1e-6)
    assert data["wheel_radius"] == pytest.approx(list(res.wheel_radius), abs=1e-7)
    assert text.count("track:") == 1 and "# written by a test" in text and "# my robot" in text
    again = umbmark.calibration_yaml(res, text, "written by a test\nsecond line")  # rewriting replaces the section
    assert again == text


def test_read_errors_csv_and_yaml(tmp_path):
    c = tmp_path / "e.csv"
    c.write_text("# measured\ndirection,x,y\ncw,-0.05,-0.06\nccw,0.01,0.07\nCW,-0.04,-0.05\n")
    cw, ccw = umbmark.read_errors(str(c))
    assert cw == [(-0.05, -0.06), (-0.04, -0.05)] and ccw == [(0.01, 0.07)]
    y = tmp_path / "e.yaml"
    y.write_text("cw: [[-0.05, -0.06]]\nccw: [[0.01, 0.07], [0.02, 0.06]]\n")
    cw, ccw = umbmark.read_errors(str(y))
    assert cw == [(-0.05, -0.06)] and len(ccw) == 2
    bad = tmp_path / "bad.csv"
    bad.write_text("direction,x,y\nleft,0,0\n")
    with pytest.raises(ValueError):
        umbmark.read_errors(str(bad))


def test_shipped_sim_calibration_is_a_umbmark_result():
    """mbot_firmware_bridge's calibration_sim.yaml (written by scripts/umbmark) has the
    kinematic keys, close to the simulator's truth (effective values include the slip)."""
    path = os.path.join(os.path.dirname(__file__), "..", "..", "mbot_firmware_bridge", "config", "calibration_sim.yaml")
    if not os.path.exists(path):
        pytest.skip("mbot_firmware_bridge not beside mbot_bringup")
    data = yaml.safe_load(open(path))
    left, right = data["wheel_radius"]
    assert 1.0 < right / left < 1.01
    assert NOMINAL_B < data["track"] < NOMINAL_B * 1.15

"""UMBmark: the kinematic calibration of a differential-drive robot's odometry from square runs
(J. Borenstein and L. Feng, "Measurement and correction of systematic odometry errors in
mobile robots", IEEE Trans. Robotics and Automation 12(6), 1996).

The robot drives `n` squares of side L clockwise and `n` counter-clockwise, each following its
own (uncorrected) encoder odometry, so that the odometry believes it returned to the start. The
end errors e = true - odometry (in the start pose's frame) of each direction are averaged into
centres of gravity; two systematic errors explain them:

- type A, alpha [rad]: every 90 degree turn of the odometry is really pi/2 - alpha (the track is
  wider than the odometry assumes when alpha > 0);
- type B, beta [rad]: every straight leg of the odometry is really an arc that turns the robot
  by beta (counter-clockwise when the right wheel is the larger one).

Our frames (REP 103): x forward, y left, counter-clockwise positive; the counter-clockwise
square goes forward, then left. To first order in alpha and beta the end errors are

    counter-clockwise:  e_x = 2 L (beta - alpha),   e_y = -2 L (beta - alpha)
    clockwise:          e_x = -2 L (alpha + beta),  e_y = -2 L (alpha + beta)

(sum of the legs' lateral displacements L * (heading error at mid-leg)), so

    alpha = -(x_cw + x_ccw) / 4L = (y_ccw - y_cw) / 4L
    beta  = (x_ccw - x_cw) / 4L  = -(y_cw + y_ccw) / 4L

(the paper's x-formulas, with the y-formulas of our axes; both estimates are averaged). Then

    E_b = (pi/2) / (pi/2 - alpha)               the track scale: b_actual = E_b * b_used
    R   = L / beta                              the radius a straight leg really curves on
                                                (the paper's (L/2) / sin(beta/2) takes L as the chord)
    E_d = (R + b/2) / (R - b/2) = D_R / D_L     the wheel-diameter ratio (b: the corrected track)

and the corrected per-wheel radii keep the mean diameter:
r_L = 2 r / (E_d + 1), r_R = E_d * r_L. When the runs were driven with an already calibrated
odometry, E_b and E_d correct that odometry's track and radius ratio (the fit can be iterated).

Pure Python (no rospy): scripts/umbmark drives the runs in the simulator and scripts/umbmark_fit
fits end errors measured by hand on the real robot; test/test_umbmark.py checks the signs
against a simulated robot with a known track and diameter ratio.
"""
import csv
import math
from collections import namedtuple

import yaml

from mbot_common import compose, inverse, wrap_angle

# The keys of the kinematic calibration in a calibration file (mbot_firmware_bridge's
# KinematicCalibration): wheel_radius [left, right] [m], track [m].
KINEMATIC_KEYS = ("wheel_radius", "track")

UmbmarkResult = namedtuple("UmbmarkResult", [
    "side",            # L [m]
    "runs",            # (clockwise, counter-clockwise) run counts
    "cg_cw",           # centre of gravity of the clockwise end errors (x, y) [m]
    "cg_ccw",          # ... of the counter-clockwise ones [m]
    "alpha",           # type A error [rad] (exact model, or the linear estimate)
    "beta",            # type B error [rad]
    "alpha_linear",    # the paper's estimate: mean of the x and y formulas [rad]
    "beta_linear",     # [rad]
    "alpha_xy",        # (from x, from y) [rad]
    "beta_xy",         # (from x, from y) [rad]
    "e_b",             # track scale
    "e_d",             # diameter ratio D_R / D_L
    "track_used",      # the odometry's track during the runs [m]
    "radius_used",     # the odometry's (left, right) radii during the runs [m]
    "track",           # corrected track [m]
    "wheel_radius",    # corrected (left, right) radii [m]
    "r_max_before",    # largest distance of a centre of gravity from the start: Borenstein's E_max,syst [m]
])


def end_error(odom_start, odom_end, true_start, true_end):
    """The end error (true - odometry) of one run in the frame of the true start pose.

    Poses are (x, y, theta); the odometry is aligned to the truth at the start (as
    mbot_common.start_aligned_error). Returns (e_x, e_y) [m].
    """
    aligned = compose(true_start, compose(inverse(odom_start), odom_end))
    dx, dy = true_end[0] - aligned[0], true_end[1] - aligned[1]
    c, s = math.cos(true_start[2]), math.sin(true_start[2])
    return (c * dx + s * dy, -s * dx + c * dy)


def centre_of_gravity(errors):
    """Mean (x, y) of a list of (e_x, e_y); ValueError when empty."""
    errors = list(errors)
    if not errors:
        raise ValueError("no runs")
    for e in errors:
        if len(e) != 2 or not all(math.isfinite(v) for v in e):
            raise ValueError("an end error must be two finite numbers, got %r" % (e,))
    return (sum(e[0] for e in errors) / len(errors), sum(e[1] for e in errors) / len(errors))


def solve_error_model(cg_cw, cg_ccw, side, alpha, beta, iterations=20):
    """(alpha, beta) whose exact error model (predicted_end_error) best explains the centres of
    gravity in least squares (Gauss-Newton from the paper's linear estimate `alpha`, `beta`):
    removes the linearisation's second-order error (~5 % of alpha at alpha = 0.046 rad for one
    estimate alone; the x and y estimates err in opposite directions)."""
    target = (cg_cw[0], cg_cw[1], cg_ccw[0], cg_ccw[1])

    def residual(a, b):
        pcw = predicted_end_error(a, b, side, True)
        pccw = predicted_end_error(a, b, side, False)
        return [p - t for p, t in zip(pcw + pccw, target)]

    h = 1e-7
    for _ in range(iterations):
        r = residual(alpha, beta)
        ja = [(p - q) / h for p, q in zip(residual(alpha + h, beta), r)]
        jb = [(p - q) / h for p, q in zip(residual(alpha, beta + h), r)]
        # normal equations of the 2-parameter least squares
        aa = sum(v * v for v in ja)
        ab = sum(u * v for u, v in zip(ja, jb))
        bb = sum(v * v for v in jb)
        ga = sum(u * v for u, v in zip(ja, r))
        gb = sum(u * v for u, v in zip(jb, r))
        det = aa * bb - ab * ab
        if det <= 0.0:
            break
        da = -(bb * ga - ab * gb) / det
        db = -(aa * gb - ab * ga) / det
        alpha, beta = alpha + da, beta + db
        if abs(da) < 1e-12 and abs(db) < 1e-12:
            break
    return alpha, beta


def fit(cw_errors, ccw_errors, side, track, wheel_radius, exact=True):
    """UMBmark fit.

    `cw_errors`, `ccw_errors`: end errors (true - odometry, start frame, metres) of the
    clockwise and counter-clockwise runs; `side`: L [m]; `track`: the odometry's track during
    the runs [m]; `wheel_radius`: its radius, a number or (left, right) [m]. `exact`: alpha
    and beta from the exact error model (solve_error_model) instead of the paper's linear
    formulas (which stay in alpha_xy / beta_xy / alpha_linear / beta_linear).
    Returns an UmbmarkResult. ValueError on bad input or errors too large for the method
    (|alpha| or |beta| >= 0.5 rad: the robot did not drive a square).
    """
    if not (side > 0 and math.isfinite(side)):
        raise ValueError("side must be > 0 m, got %r" % (side,))
    if not (track > 0 and math.isfinite(track)):
        raise ValueError("track must be > 0 m, got %r" % (track,))
    if isinstance(wheel_radius, (int, float)):
        wheel_radius = (float(wheel_radius), float(wheel_radius))
    rl, rr = (float(v) for v in wheel_radius)
    if not (rl > 0 and rr > 0 and math.isfinite(rl) and math.isfinite(rr)):
        raise ValueError("wheel radii must be > 0 m, got %r" % (wheel_radius,))
    cw_errors, ccw_errors = list(cw_errors), list(ccw_errors)
    xcw, ycw = centre_of_gravity(cw_errors)
    xccw, yccw = centre_of_gravity(ccw_errors)
    four_l = 4.0 * side
    alpha_x, alpha_y = -(xcw + xccw) / four_l, (yccw - ycw) / four_l
    beta_x, beta_y = (xccw - xcw) / four_l, -(ycw + yccw) / four_l
    alpha_lin, beta_lin = 0.5 * (alpha_x + alpha_y), 0.5 * (beta_x + beta_y)
    if abs(alpha_lin) >= 0.5 or abs(beta_lin) >= 0.5:
        raise ValueError("alpha %.3f / beta %.3f rad: errors too large for UMBmark (did the robot drive the "
                         "squares? are the errors true - odometry in metres?)" % (alpha_lin, beta_lin))
    alpha, beta = alpha_lin, beta_lin
    if exact:
        alpha, beta = solve_error_model((xcw, ycw), (xccw, yccw), side, alpha_lin, beta_lin)
    e_b = (math.pi / 2.0) / (math.pi / 2.0 - alpha)
    track_new = e_b * track
    if abs(beta) < 1e-12:
        e_d = 1.0
    else:
        radius = side / beta  # the leg's arc (L is its length), signed: > 0 curves to the left
        e_d = (radius + track_new / 2.0) / (radius - track_new / 2.0)
    # The new ratio corrects the one used; the mean radius is kept.
    ratio = e_d * rr / rl
    mean = 0.5 * (rl + rr)
    new_l = 2.0 * mean / (ratio + 1.0)
    new_r = ratio * new_l
    return UmbmarkResult(
        side=side, runs=(len(cw_errors), len(ccw_errors)), cg_cw=(xcw, ycw), cg_ccw=(xccw, yccw),
        alpha=alpha, beta=beta, alpha_linear=alpha_lin, beta_linear=beta_lin, alpha_xy=(alpha_x, alpha_y), beta_xy=(beta_x, beta_y), e_b=e_b, e_d=e_d,
        track_used=track, radius_used=(rl, rr), track=track_new, wheel_radius=(new_l, new_r),
        r_max_before=max(math.hypot(xcw, ycw), math.hypot(xccw, yccw)))


def predicted_end_error(alpha, beta, side, clockwise):
    """The end error (true - odometry) of one UMBmark run of the error model (exact, not
    linearised): the odometry's perfect square, each leg an arc turning by beta, each corner
    pi/2 - alpha. For tests and for the residual of a fit."""
    x = y = th = 0.0
    turn = -(math.pi / 2.0 - alpha) if clockwise else (math.pi / 2.0 - alpha)
    for leg in range(4):
        # an arc of length `side` turning by beta (the chord along the mean heading)
        chord = side if abs(beta) < 1e-12 else side * math.sin(beta / 2.0) / (beta / 2.0)
        x += chord * math.cos(th + beta / 2.0)
        y += chord * math.sin(th + beta / 2.0)
        th += beta
        if leg < 3:
            th = wrap_angle(th + turn)
    return (x, y)


def table(result):
    """The fit as printable lines."""
    r = result
    return [
        "UMBmark: %d clockwise + %d counter-clockwise runs of a %.3f m square" % (r.runs[0], r.runs[1], r.side),
        "  centre of gravity  clockwise         (%+.4f, %+.4f) m" % r.cg_cw,
        "  centre of gravity  counter-clockwise (%+.4f, %+.4f) m" % r.cg_ccw,
        "  E_max,syst (before)                  %.4f m" % r.r_max_before,
        "  alpha (type A)  %+.5f rad  (linear: %+.5f; x: %+.5f, y: %+.5f)" % ((r.alpha, r.alpha_linear) + r.alpha_xy),
        "  beta  (type B)  %+.5f rad  (linear: %+.5f; x: %+.5f, y: %+.5f)" % ((r.beta, r.beta_linear) + r.beta_xy),
        "  E_b (track scale)      %.5f" % r.e_b,
        "  E_d (D_R / D_L)        %.5f" % r.e_d,
        "  %-22s %-10s %-10s" % ("", "used", "corrected"),
        "  %-22s %-10.6f %-10.6f" % ("track [m]", r.track_used, r.track),
        "  %-22s %-10.6f %-10.6f" % ("wheel_radius left [m]", r.radius_used[0], r.wheel_radius[0]),
        "  %-22s %-10.6f %-10.6f" % ("wheel_radius right [m]", r.radius_used[1], r.wheel_radius[1]),
    ]


KINEMATIC_MARKER = "# --- kinematic calibration (UMBmark) ---"


def calibration_yaml(result, base_text, comment):
    """A calibration file: `base_text` (an existing calibration YAML: its motor keys and lines
    are kept; an earlier kinematic section, from KINEMATIC_MARKER on, and any other wheel_radius
    / track line are dropped) with the corrected wheel_radius and track appended under
    KINEMATIC_MARKER and `comment` (lines, '# ' added)."""
    kept = []
    for line in base_text.splitlines():
        if line.strip() == KINEMATIC_MARKER:
            break
        key = line.split(":", 1)[0].strip() if ":" in line and not line.lstrip().startswith("#") else None
        if key in KINEMATIC_KEYS:
            continue
        kept.append(line)
    while kept and not kept[-1].strip():
        kept.pop()
    out = kept + ["", KINEMATIC_MARKER] + ["# " + c if c else "#" for c in comment.splitlines()]
    out.append("wheel_radius: [%.7f, %.7f]  # effective wheel radii [left, right] [m]" % result.wheel_radius)
    out.append("track: %.6f                  # effective track [m]" % result.track)
    text = "\n".join(out) + "\n"
    data = yaml.safe_load(text)  # the result must stay a valid YAML mapping
    if not isinstance(data, dict):
        raise ValueError("the base calibration is not a YAML mapping")
    return text


def read_errors(path):
    """Measured end errors for scripts/umbmark_fit, from a CSV or a YAML file.

    CSV: a header with `direction,x,y` (direction cw or ccw; x, y the end error true - odometry
    in metres in the start frame: x forward, y left), one row per run. YAML: `{cw: [[x, y], ...],
    ccw: [[x, y], ...]}`. Returns (cw list, ccw list).
    """
    cw, ccw = [], []
    if path.endswith((".yaml", ".yml")):
        with open(path) as f:
            data = yaml.safe_load(f)
        if not isinstance(data, dict) or set(data) - {"cw", "ccw", "side"}:
            raise ValueError("%s: expected the keys cw and ccw (and optionally side)" % path)
        for key, out in (("cw", cw), ("ccw", ccw)):
            for e in data.get(key) or []:
                if not isinstance(e, (list, tuple)) or len(e) != 2:
                    raise ValueError("%s: %s entries must be [x, y], got %r" % (path, key, e))
                out.append((float(e[0]), float(e[1])))
        return cw, ccw
    with open(path, newline="") as f:
        rows = list(csv.DictReader(row for row in f if row.strip() and not row.lstrip().startswith("#")))
    for i, row in enumerate(rows):
        try:
            d = row["direction"].strip().lower()
            e = (float(row["x"]), float(row["y"]))
        except (KeyError, AttributeError, TypeError, ValueError):
            raise ValueError("%s: row %d: expected columns direction,x,y, got %r" % (path, i + 2, row))
        if d not in ("cw", "ccw"):
            raise ValueError("%s: row %d: direction must be cw or ccw, got %r" % (path, i + 2, d))
        (cw if d == "cw" else ccw).append(e)
    return cw, ccw

"""The replay report: a bag played through SLAM or localization, scored against its ground truth.

Pure Python (no rospy) so it is tested without a roscore (test/test_replay.py); the ROS side is
mbot_bringup.replay_node (scripts/replay_report, started by launch/replay.launch output:=DIR).

Rows are exploration_report's path rows `t, x, y, theta, gt_x, gt_y, gt_theta`: the estimate
(tf map -> base_link) and the bag's ground truth at the same stamp.

Frames. With `align` "start" (SLAM: the map frame is where SLAM began, not the world) the ground
truth is brought into the map frame by the rigid transform that puts the first ground-truth pose
onto the first estimate; with "none" (localization on a map in the ground truth's frame, such
as a simulator world exported with export_sim_world) it is used as it is.
"""
import math

from mbot_common import compose, inverse

from mbot_bringup import exploration_report as er

ALIGN_MODES = ("start", "none")
MODES = ("slam", "localization")


def alignment(rows, align):
    """The `start` pose for exploration_report's to_start_frame / slam_rms / plot that brings
    the ground truth into the estimate's frame: identity for "none", else
    gt0 * inverse(est0) from the first row (so the first ground truth lands on the first
    estimate). ValueError for another `align`."""
    if align not in ALIGN_MODES:
        raise ValueError("align must be one of %s, got %r" % (", ".join(ALIGN_MODES), align))
    if align == "none" or not rows:
        return (0.0, 0.0, 0.0)
    r = rows[0]
    return compose((r[4], r[5], r[6]), inverse((r[1], r[2], r[3])))


def position_errors(rows, start):
    """Distance [m] between estimate and (aligned) ground truth, per row."""
    out = []
    for r in rows:
        gx, gy, _ = er.to_start_frame(start, (r[4], r[5], r[6]))
        out.append(math.hypot(r[1] - gx, r[2] - gy))
    return out


def percentile(values, q):
    """The q-th percentile (0..100) by linear interpolation; None for no values."""
    if not values:
        return None
    v = sorted(values)
    k = (len(v) - 1) * q / 100.0
    lo = int(math.floor(k))
    hi = min(lo + 1, len(v) - 1)
    return v[lo] + (v[hi] - v[lo]) * (k - lo)


def error_stats(rows, start):
    """rms_m, median_m, p95_m, max_m, final_m (None without rows)."""
    e = position_errors(rows, start)
    if not e:
        return dict(rms_m=None, median_m=None, p95_m=None, max_m=None, final_m=None)
    return dict(rms_m=er.slam_rms(rows, start), median_m=percentile(e, 50), p95_m=percentile(e, 95),
                max_m=max(e), final_m=e[-1])


def assemble(mode, bag, align, rows, bag_duration_s, wall_time_s, map_saved, notes=()):
    """The report.json dictionary. Floats rounded to 4 decimals, missing values null."""
    if mode not in MODES:
        raise ValueError("mode must be one of %s, got %r" % (", ".join(MODES), mode))
    start = alignment(rows, align)
    stats = error_stats(rows, start)
    out = dict(mode=mode, bag=bag, align=align, samples=len(rows), ground_truth=bool(rows),
               bag_duration_s=bag_duration_s, wall_time_s=wall_time_s,
               real_time_factor=(bag_duration_s / wall_time_s) if bag_duration_s and wall_time_s else None,
               map_saved=bool(map_saved), notes=list(notes))
    out.update(stats)
    for k, v in list(out.items()):
        if isinstance(v, float):
            out[k] = round(v, 4) if math.isfinite(v) else None
    return out


def summary(report):
    """The table the node prints at the end."""
    def num(key, fmt):
        v = report.get(key)
        return "n/a" if v is None else fmt % v
    rows = [
        ("mode", report["mode"]),
        ("bag", report["bag"]),
        ("played (bag / wall)", "%s s / %s s" % (num("bag_duration_s", "%.1f"), num("wall_time_s", "%.1f"))),
        ("samples with ground truth", "%d" % report["samples"]),
        ("position error RMS", num("rms_m", "%.3f m")),
        ("median / p95 / max", "%s / %s / %s" % (num("median_m", "%.3f"), num("p95_m", "%.3f"), num("max_m", "%.3f m"))),
        ("final error", num("final_m", "%.3f m")),
        ("map saved", "yes" if report["map_saved"] else "no"),
    ]
    width = max(len(k) for k, _ in rows)
    lines = ["  %-*s  %s" % (width, k, v) for k, v in rows]
    lines += ["  note: %s" % n for n in report.get("notes", [])]
    return "\n".join(lines)


class EndOfBag:
    """Decides when the replay is over: the clock has reached the bag's end (minus `margin`),
    or it has not advanced for `stall_time` seconds of wall time after it started (the player
    was stopped or died)."""

    def __init__(self, bag_end, stall_time, margin=0.05):
        self.bag_end = bag_end
        self.stall_time = stall_time
        self.margin = margin
        self.last_clock = None
        self.last_advance_wall = None

    def update(self, clock, wall):
        """True when the replay is over."""
        if clock > 0.0 and (self.last_clock is None or clock > self.last_clock):
            self.last_clock = clock
            self.last_advance_wall = wall
        if self.last_clock is None:
            return False
        if self.bag_end is not None and self.last_clock >= self.bag_end - self.margin:
            return True
        return wall - self.last_advance_wall > self.stall_time

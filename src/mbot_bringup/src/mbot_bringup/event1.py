"""Event 1 of the BotLab competition, without ROS: the lap, the phase records and the report.

(a) Mapping lap: follow the given waypoint path through the convex maze while SLAM maps it,
    and come back to the origin. (b) Fast laps: on the map saved after (a), with MCL
    localization, drive the same path `fast_laps` times at the fast speed. The report gives
    every lap's time and, against the ground truth, the final distance to the origin
    (target below 5 cm) and the localization error along the way.
"""
import math

from mbot_common import compose, inverse

from mbot_bringup import exploration_report as er

# The default path through mbot_sim's `convex` world (an octagonal room around (0.5, 0.5) with
# a triangle, a rectangle, a pentagon, a hexagon and a diamond): 6.3 m, at least 0.38 m from
# every obstacle (the pentagon at (1.5, 1.5)), back to the origin.
CONVEX_PATH = [[1.5, 0.0], [1.5, 1.5], [0.0, 1.5], [-0.5, 0.5], [0.0, 0.0]]

TARGET_FINAL_ERROR_M = 0.05


def lap_points(waypoints, origin=(0.0, 0.0)):
    """The lap as a polyline: origin, the waypoints, and the origin again when the waypoints do
    not already end there. ValueError for an empty path or a lap shorter than 0.1 m."""
    pts = [tuple(origin)] + [tuple(p) for p in waypoints]
    if math.hypot(pts[-1][0] - origin[0], pts[-1][1] - origin[1]) > 1e-6:
        pts.append(tuple(origin))
    if len(pts) < 3 or er.path_length(pts) < 0.1:
        raise ValueError("the lap needs waypoints away from the origin, got %r" % (waypoints,))
    return pts


def truth_in_map(start_truth, truth):
    """A ground-truth pose (world frame) in the mission's map frame, which SLAM anchored at the
    robot's start pose (the first ground truth)."""
    return compose(inverse(start_truth), truth)


class Lap:
    """One lap's record."""

    def __init__(self, phase, index):
        self.phase, self.index = phase, index
        self.time_s = None
        self.completed = False
        self.reason = ""
        self.final_error_m = None      # ground truth at the end vs the origin
        self.estimate_error_m = None   # estimate at the end vs ground truth
        self.rows = []                 # path rows sampled during the lap (exploration_report's)

    def as_dict(self, start_truth):
        start = start_truth or (0.0, 0.0, 0.0)
        return dict(phase=self.phase, lap=self.index, completed=self.completed, reason=self.reason,
                    time_s=_r(self.time_s), final_error_m=_r(self.final_error_m),
                    estimate_error_m=_r(self.estimate_error_m),
                    localization_rms_m=_r(er.slam_rms(self.rows, start)) if self.rows and start_truth else None,
                    samples=len(self.rows))


def _r(v):
    return round(v, 4) if isinstance(v, float) and math.isfinite(v) else (None if isinstance(v, float) else v)


def final_errors(start_truth, end_truth, end_estimate, origin=(0.0, 0.0)):
    """(ground-truth distance to the origin, estimate error) at the end of a lap; None where a
    pose is missing. The origin is in the map frame; the ground truth is brought into it."""
    if start_truth is None or end_truth is None:
        return None, None
    t = truth_in_map(start_truth, end_truth)
    final = math.hypot(t[0] - origin[0], t[1] - origin[1])
    est = None if end_estimate is None else math.hypot(end_estimate[0] - t[0], end_estimate[1] - t[1])
    return final, est


def assemble(laps, start_truth, collisions, map_saved, lap_length_m, status, reason=""):
    """report.json: status (COMPLETE / FAILED), reason, the lap length, every lap, and the
    summary numbers of the event: the mapping lap's time, the best and total fast-lap time, the
    final error after the last lap and whether it meets the 5 cm target."""
    if status not in ("COMPLETE", "FAILED"):
        raise ValueError("status must be COMPLETE or FAILED, got %r" % (status,))
    rows = [l.as_dict(start_truth) for l in laps]
    mapping = [l for l in laps if l.phase == "mapping" and l.completed]
    fast = [l for l in laps if l.phase == "fast" and l.completed]
    last = laps[-1] if laps else None
    final = last.final_error_m if last is not None and last.completed else None
    return dict(
        status=status, reason=reason, lap_length_m=_r(lap_length_m), laps=rows,
        mapping_lap_time_s=_r(mapping[0].time_s) if mapping else None,
        fast_lap_time_s=_r(min(l.time_s for l in fast)) if fast else None,
        fast_total_time_s=_r(sum(l.time_s for l in fast)) if fast else None,
        final_error_m=_r(final),
        target_final_error_m=TARGET_FINAL_ERROR_M,
        target_met=(final is not None and final < TARGET_FINAL_ERROR_M),
        collisions=int(collisions), map_saved=bool(map_saved))


def summary(report):
    """The table the node prints at the end."""
    def num(v, fmt):
        return "n/a" if v is None else fmt % v
    lines = ["  status: %s%s" % (report["status"], (" (%s)" % report["reason"]) if report["reason"] else ""),
             "  lap length %s" % num(report["lap_length_m"], "%.2f m"),
             "  %-8s %-4s %-9s %-12s %-14s %s" % ("phase", "lap", "time", "final error", "estimate error", "loc. RMS")]
    for l in report["laps"]:
        lines.append("  %-8s %-4d %-9s %-12s %-14s %s" % (
            l["phase"], l["lap"], num(l["time_s"], "%.1f s") if l["completed"] else "FAILED",
            num(l["final_error_m"], "%.3f m"), num(l["estimate_error_m"], "%.3f m"),
            num(l["localization_rms_m"], "%.3f m")))
    lines.append("  final error %s (target < %.2f m: %s), collisions %d" % (
        num(report["final_error_m"], "%.3f m"), report["target_final_error_m"],
        "met" if report["target_met"] else "not met", report["collisions"]))
    return "\n".join(lines)

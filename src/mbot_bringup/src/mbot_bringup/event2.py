"""Event 2 of the BotLab competition, without ROS: cone order, visit goals, the random start,
scoring against the truth and the report.

(a) Explore and map the maze while the cone detector registers cones; save the map and the
    cones in rainbow order. (b) From a random start in the mapped maze, localize globally (MCL
    on the saved map, no initial pose), visit each cone in rainbow order (stop within
    `visit_radius` of it, facing it) and return to the start. The report gives every visit's
    time and the robot's (true) distance to the true cone.
"""
import math
import random

RAINBOW = ("red", "orange", "yellow", "green", "blue", "violet")
VISIT_RADIUS_M = 0.3


def rainbow_order(cones):
    """`cones` ([(colour, x, y), ...]) sorted red -> violet; unknown colours last, in input order."""
    rank = {c: i for i, c in enumerate(RAINBOW)}
    return sorted(cones, key=lambda c: rank.get(c[0], len(RAINBOW)))


def standoff_goals(cone_xy, robot_xy, standoff, count=16):
    """Candidate stopping points on a circle of radius `standoff` around the cone, nearest to
    the robot first (the planner then picks the first one it can reach safely)."""
    cx, cy = cone_xy
    pts = [(cx + standoff * math.cos(2 * math.pi * k / count), cy + standoff * math.sin(2 * math.pi * k / count))
           for k in range(count)]
    return sorted(pts, key=lambda p: math.hypot(p[0] - robot_xy[0], p[1] - robot_xy[1]))


def heading_to(from_xy, to_xy):
    return math.atan2(to_xy[1] - from_xy[1], to_xy[0] - from_xy[0])


def start_candidates(free_cells, home_xy, rng, min_distance_from_home=0.6, count=30):
    """Up to `count` random picks from `free_cells` ([(x, y), ...]) at least
    `min_distance_from_home` from home, in random order (`rng`: a random.Random, seeded, so the
    same seed and map give the same start); the mission takes the first the planner reaches."""
    far = [c for c in free_cells if math.hypot(c[0] - home_xy[0], c[1] - home_xy[1]) >= min_distance_from_home]
    rng.shuffle(far)
    return far[:count]


def make_rng(seed):
    return random.Random(seed)


def match_truth(colour, xy, truth):
    """The true cone of that colour nearest to `xy` from `truth` ([(colour, x, y), ...]):
    ((x, y), distance) or (None, None)."""
    best = None
    for c, x, y in truth:
        if c != colour:
            continue
        d = math.hypot(x - xy[0], y - xy[1])
        if best is None or d < best[1]:
            best = ((x, y), d)
    return best if best is not None else (None, None)


def to_map_frame(start_truth, xy):
    """A world-frame point in the mission's map frame (SLAM anchored it at the true start pose
    `start_truth`)."""
    sx, sy, st = start_truth
    dx, dy = xy[0] - sx, xy[1] - sy
    c, s = math.cos(-st), math.sin(-st)
    return (c * dx - s * dy, s * dx + c * dy)


class Visit:
    def __init__(self, colour, cone_xy):
        self.colour = colour
        self.cone_xy = cone_xy          # the registered cone (map frame)
        self.completed = False
        self.reason = ""
        self.time_s = None              # sim s from the start of the visits phase
        self.leg_time_s = None
        self.distance_to_cone_m = None  # true robot position to the true cone
        self.facing_error_rad = None    # true heading vs the direction to the true cone
        self.within = False

    def as_dict(self):
        return dict(colour=self.colour, cone=[_r(v) for v in self.cone_xy], completed=self.completed,
                    reason=self.reason, time_s=_r(self.time_s), leg_time_s=_r(self.leg_time_s),
                    distance_to_cone_m=_r(self.distance_to_cone_m), facing_error_rad=_r(self.facing_error_rad),
                    within_visit_radius=self.within)


def _r(v):
    if isinstance(v, float):
        return round(v, 4) if math.isfinite(v) else None
    return v


def score_visit(visit, robot_truth_map, truth_cones_map, visit_radius=VISIT_RADIUS_M):
    """Fills the visit's distance and facing error from the robot's true pose and the true
    cones, both in the map frame."""
    true_xy, _ = match_truth(visit.colour, visit.cone_xy, truth_cones_map)
    if true_xy is None or robot_truth_map is None:
        return
    x, y, th = robot_truth_map
    visit.distance_to_cone_m = math.hypot(true_xy[0] - x, true_xy[1] - y)
    err = heading_to((x, y), true_xy) - th
    visit.facing_error_rad = abs(math.atan2(math.sin(err), math.cos(err)))
    visit.within = visit.distance_to_cone_m <= visit_radius


def cone_errors(found, truth_cones_map):
    """Per registered cone: colour, position, error to the nearest true cone of its colour."""
    out = []
    for colour, x, y in found:
        _, d = match_truth(colour, (x, y), truth_cones_map)
        out.append(dict(colour=colour, x=_r(x), y=_r(y), error_m=_r(d)))
    return out


def assemble(status, reason, exploration, cones, visits, start, return_error_m, localization_time_s,
             collisions, truth_count):
    """report.json: status, reason, the exploration outcome, the cones found (rainbow order, with
    their error), the random start, the global localization time, every visit, the return
    error, collisions and the summary (all cones found, every visit within the radius)."""
    if status not in ("COMPLETE", "FAILED"):
        raise ValueError("status must be COMPLETE or FAILED, got %r" % (status,))
    v = [x.as_dict() for x in visits]
    return dict(status=status, reason=reason, exploration=exploration, cones=cones,
                cones_found=len(cones), cones_in_world=truth_count,
                start=[_r(c) for c in start] if start else None,
                localization_time_s=_r(localization_time_s), visits=v,
                visits_within_radius=sum(1 for x in visits if x.within), visit_radius_m=VISIT_RADIUS_M,
                return_error_m=_r(return_error_m), collisions=int(collisions))


def summary(report):
    def num(v, fmt):
        return "n/a" if v is None else fmt % v
    lines = ["  status: %s%s" % (report["status"], (" (%s)" % report["reason"]) if report["reason"] else ""),
             "  exploration: %s, %s" % (report["exploration"].get("status", "n/a"),
                                        num(report["exploration"].get("time_s"), "%.1f s")),
             "  cones found: %d of %s: %s" % (report["cones_found"], report["cones_in_world"],
                                            ", ".join("%s %s" % (c["colour"], num(c["error_m"], "(%.3f m off)"))
                                                      for c in report["cones"])),
             "  random start %s, localized globally after %s" % (report["start"], num(report["localization_time_s"], "%.1f s")),
             "  %-8s %-9s %-12s %-10s %s" % ("cone", "time", "distance", "facing", "within 0.3 m")]
    for x in report["visits"]:
        lines.append("  %-8s %-9s %-12s %-10s %s" % (
            x["colour"], num(x["time_s"], "%.1f s") if x["completed"] else "FAILED",
            num(x["distance_to_cone_m"], "%.3f m"), num(x["facing_error_rad"], "%.2f rad"),
            "yes" if x["within_visit_radius"] else "no"))
    lines.append("  return to the start: %s; collisions %d" % (num(report["return_error_m"], "%.3f m"),
                                                                report["collisions"]))
    return "\n".join(lines)

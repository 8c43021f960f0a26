"""The exploration report: path samples, errors against ground truth, map files, report.json.

Pure Python (no rospy; numpy only for the PGM writer) so every piece is tested without a
roscore (test/test_exploration_report.py); the ROS node is scripts/exploration_report.

Frames. The SLAM map frame starts at the robot's first odometry pose, which is the simulator's
start pose; ground truth is in the world frame. So world -> SLAM map is the ground-truth start
pose, and `to_start_frame(start, pose)` turns a ground-truth pose into the SLAM map frame
(the identity when the robot starts at the world origin facing +x, the default).
"""
import json
import math
import os

from mbot_common import compose, inverse

PATH_COLUMNS = ("t", "x", "y", "theta", "gt_x", "gt_y", "gt_theta")
REPORT_KEYS = ("status", "reason", "sim_time_s", "wall_time_s", "distance_m", "home_error_m",
               "slam_rms_m", "min_wall_clearance_m", "collisions", "target_switches",
               "frontiers_blacklisted", "coverage")


def to_start_frame(start, pose):
    """`pose` (world frame) in the frame of `start` (world frame), i.e. in the SLAM map frame."""
    return compose(inverse(start), pose)


class PathRecorder:
    """path.csv rows `t, x, y, theta, gt_x, gt_y, gt_theta` sampled every `period` seconds.

    `offer(t, estimate, truth)` adds a row when at least `period` has passed since the last one
    (the first offer always adds one) and both poses are finite; returns True when it did.
    """

    def __init__(self, period):
        if not period > 0.0:
            raise ValueError("period must be > 0, got %r" % (period,))
        self.period = period
        self.rows = []

    def offer(self, t, estimate, truth):
        if self.rows and t < self.rows[-1][0] + self.period - 1e-9:
            return False
        values = (t,) + tuple(estimate) + tuple(truth)
        if len(values) != 7 or not all(math.isfinite(v) for v in values):
            return False
        self.rows.append(values)
        return True


class EdgeCounter:
    """Counts false -> true edges of a boolean signal (collisions); starts false."""

    def __init__(self):
        self.state = False
        self.count = 0

    def update(self, value):
        value = bool(value)
        if value and not self.state:
            self.count += 1
        self.state = value


class DistanceAccumulator:
    """Length of a 2D path fed point by point; non-finite points are skipped."""

    def __init__(self):
        self.last = None
        self.total = 0.0

    def add(self, x, y):
        if not (math.isfinite(x) and math.isfinite(y)):
            return
        if self.last is not None:
            self.total += math.hypot(x - self.last[0], y - self.last[1])
        self.last = (x, y)


def path_length(points):
    acc = DistanceAccumulator()
    for x, y in points:
        acc.add(x, y)
    return acc.total


def slam_rms(rows, start):
    """RMS [m] of the estimated position (SLAM map frame) against ground truth (world frame,
    brought into the map frame by the ground-truth `start` pose) over path rows; None when
    there is no row."""
    if not rows:
        return None
    total = 0.0
    for r in rows:
        gx, gy, _ = to_start_frame(start, (r[4], r[5], r[6]))
        total += (r[1] - gx) ** 2 + (r[2] - gy) ** 2
    return math.sqrt(total / len(rows))


def home_error(start, final):
    """Distance [m] between two ground-truth positions; None when either is missing."""
    if start is None or final is None:
        return None
    return math.hypot(final[0] - start[0], final[1] - start[1])


def write_path_csv(path, rows):
    with open(path, "w") as f:
        f.write(",".join(PATH_COLUMNS) + "\n")
        for r in rows:
            f.write("%.3f,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f\n" % tuple(r))


def read_path_csv(path):
    rows = []
    with open(path) as f:
        header = f.readline().strip().split(",")
        if tuple(header) != PATH_COLUMNS:
            raise ValueError("%s: header %r, expected %r" % (path, header, PATH_COLUMNS))
        for line in f:
            if line.strip():
                rows.append(tuple(float(v) for v in line.split(",")))
    return rows


def _clean(v):
    """JSON has no NaN or Inf: they become null."""
    if isinstance(v, float) and not math.isfinite(v):
        return None
    return v


def assemble_report(status, reason, sim_time_s, wall_time_s, distance_m, home_error_m, slam_rms_m,
                    min_wall_clearance_m, collisions, target_switches, frontiers_blacklisted, coverage,
                    **extra):
    """The report.json dictionary: every key of REPORT_KEYS (in that order), then `extra`.
    Floats are rounded to 4 decimals; NaN, Inf and missing values are null."""
    if status not in ("COMPLETE", "FAILED"):
        raise ValueError("status must be COMPLETE or FAILED, got %r" % (status,))
    values = dict(status=status, reason=str(reason), sim_time_s=sim_time_s, wall_time_s=wall_time_s,
                  distance_m=distance_m, home_error_m=home_error_m, slam_rms_m=slam_rms_m,
                  min_wall_clearance_m=min_wall_clearance_m, collisions=int(collisions),
                  target_switches=int(target_switches), frontiers_blacklisted=int(frontiers_blacklisted),
                  coverage=coverage)
    values.update(extra)
    out = {}
    for k, v in values.items():
        v = _clean(v)
        out[k] = round(v, 4) if isinstance(v, float) else v
    return out


def wait_for_report(path, timeout, poll=0.5):
    """The JSON report at `path` once it exists and parses (it is written by another process),
    or None after `timeout` seconds of wall time."""
    import time
    deadline = time.time() + timeout
    while True:
        if os.path.exists(path):
            try:
                with open(path) as f:
                    return json.load(f)
            except ValueError:
                pass  # being written
        if time.time() > deadline:
            return None
        time.sleep(poll)


def write_report(path, report):
    with open(path, "w") as f:
        json.dump(report, f, indent=2)
        f.write("\n")


# --- occupancy grids as map_server PGM + YAML ------------------------------------------------

def write_map_pgm_yaml(yaml_path, width, height, resolution, origin, data, occupied_threshold=50):
    """Writes an OccupancyGrid's content (row-major, row 0 at the bottom, values -1 unknown or
    0..100) as a trinary map_server map: PGM 254 free (value < occupied_threshold and >= 0),
    0 occupied, 205 unknown, top row = the highest y; YAML next to it with `image` relative.
    `origin` is (x, y, yaw). Raises ValueError when the sizes disagree."""
    import numpy as np

    if width <= 0 or height <= 0 or len(data) != width * height:
        raise ValueError("grid %d x %d needs %d values, got %d" % (width, height, width * height, len(data)))
    if not (resolution > 0.0 and math.isfinite(resolution)):
        raise ValueError("resolution must be > 0, got %r" % (resolution,))
    grid = np.asarray(data, dtype=np.int16).reshape(height, width)
    img = np.full(grid.shape, 205, dtype=np.uint8)
    img[(grid >= 0) & (grid < occupied_threshold)] = 254
    img[grid >= occupied_threshold] = 0
    img = img[::-1]
    base = os.path.splitext(yaml_path)[0]
    pgm = base + ".pgm"
    with open(pgm, "wb") as f:
        f.write(b"P5\n%d %d\n255\n" % (width, height))
        f.write(img.tobytes())
    with open(yaml_path, "w") as f:
        f.write("image: %s\nmode: trinary\nresolution: %.6g\norigin: [%.6f, %.6f, %.6f]\n"
                "negate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n"
                % (os.path.basename(pgm), resolution, origin[0], origin[1], origin[2]))
    return pgm


def read_map_pgm_yaml(yaml_path):
    """(image as a numpy array, top row first; resolution; origin [x, y, yaw]) of a map_server
    map written by write_map_pgm_yaml or map_saver (P5 PGM)."""
    import numpy as np
    import yaml

    meta = yaml.safe_load(open(yaml_path))
    pgm = meta["image"]
    if not os.path.isabs(pgm):
        pgm = os.path.join(os.path.dirname(os.path.abspath(yaml_path)), pgm)
    with open(pgm, "rb") as f:
        raw = f.read()
    # header: magic, width, height, maxval, separated by whitespace (comments skipped)
    fields, pos = [], 0
    while len(fields) < 4:
        while raw[pos:pos + 1].isspace():
            pos += 1
        if raw[pos:pos + 1] == b"#":
            pos = raw.index(b"\n", pos) + 1
            continue
        end = pos
        while not raw[end:end + 1].isspace():
            end += 1
        fields.append(raw[pos:end])
        pos = end
    if fields[0] != b"P5":
        raise ValueError("%s: not a binary PGM (P5)" % pgm)
    w, h = int(fields[1]), int(fields[2])
    img = np.frombuffer(raw[pos + 1:pos + 1 + w * h], dtype=np.uint8).reshape(h, w)
    return img, float(meta["resolution"]), [float(v) for v in meta["origin"]]


def coverage_command(world_yaml, map_yaml, start_xy, robot_radius):
    """The coverage tool's command line (mbot_explore's explore_eval)."""
    return ["rosrun", "mbot_explore", "explore_eval", "--world", world_yaml, "--map", map_yaml,
            "--start", "%.6f" % start_xy[0], "%.6f" % start_xy[1], "--robot-radius", "%g" % robot_radius]


def parse_coverage_output(stdout):
    """`coverage` from the tool's one JSON line (the last line that parses); ValueError when
    there is none or it lacks a finite `coverage`."""
    for line in reversed(stdout.strip().splitlines()):
        try:
            obj = json.loads(line)
        except ValueError:
            continue
        c = obj.get("coverage") if isinstance(obj, dict) else None
        if isinstance(c, (int, float)) and math.isfinite(c):
            return float(c), obj
        raise ValueError("coverage tool output has no finite 'coverage': %r" % line)
    raise ValueError("coverage tool printed no JSON line: %r" % stdout[-200:])


def summary_table(report):
    """The short table `make demo` prints."""
    def num(key, fmt, unit=""):
        v = report.get(key)
        return "n/a" if v is None else (fmt % v) + unit
    cov = report.get("coverage")
    rows = [
        ("status", report.get("status", "?") + (" (%s)" % report["reason"] if report.get("reason") else "")),
        ("time (sim / wall)", "%s / %s" % (num("sim_time_s", "%.1f", " s"), num("wall_time_s", "%.1f", " s"))),
        ("distance driven", num("distance_m", "%.2f", " m")),
        ("coverage", "n/a" if cov is None else "%.1f %%" % (100.0 * cov)),
        ("return-home error", num("home_error_m", "%.3f", " m")),
        ("SLAM error (RMS)", num("slam_rms_m", "%.3f", " m")),
        ("min wall clearance", num("min_wall_clearance_m", "%.3f", " m")),
        ("collisions", num("collisions", "%d")),
        ("target switches", num("target_switches", "%d")),
        ("frontiers blacklisted", num("frontiers_blacklisted", "%d")),
    ]
    width = max(len(k) for k, _ in rows)
    return "\n".join("  %-*s  %s" % (width, k, v) for k, v in rows)


def plot_map_and_paths(map_yaml, rows, start, png_path, title=""):
    """PNG of the final map with the estimated (map frame) and the ground-truth path (brought
    into the map frame by `start`)."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    img, res, origin = read_map_pgm_yaml(map_yaml)
    h, w = img.shape
    extent = [origin[0], origin[0] + w * res, origin[1], origin[1] + h * res]
    fig, ax = plt.subplots(figsize=(8, 8), dpi=110)
    ax.imshow(img, cmap="gray", vmin=0, vmax=255, extent=extent, interpolation="nearest")
    if rows:
        gt = [to_start_frame(start, (r[4], r[5], r[6])) for r in rows]
        ax.plot([p[0] for p in gt], [p[1] for p in gt], "-", color="tab:green", lw=1.5, label="ground truth")
        ax.plot([r[1] for r in rows], [r[2] for r in rows], "--", color="tab:orange", lw=1.2,
                label="estimated (SLAM)")
        ax.plot(rows[0][1], rows[0][2], "o", color="tab:blue", ms=7, label="start")
        ax.plot(rows[-1][1], rows[-1][2], "x", color="tab:red", ms=8, mew=2, label="end")
    # zoom to the known part of the map
    known = img != 205
    if known.any():
        ys, xs = known.nonzero()
        pad = 0.3
        ax.set_xlim(origin[0] + xs.min() * res - pad, origin[0] + (xs.max() + 1) * res + pad)
        ax.set_ylim(origin[1] + (h - ys.max() - 1) * res - pad, origin[1] + (h - ys.min()) * res + pad)
    ax.set_aspect("equal")
    ax.set_xlabel("x [m] (map)")
    ax.set_ylabel("y [m] (map)")
    ax.set_title(title)
    ax.legend(loc="upper right", fontsize=8)
    fig.tight_layout()
    fig.savefig(png_path)
    plt.close(fig)

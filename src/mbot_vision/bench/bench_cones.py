#!/usr/bin/env python3
"""Cone detection on images rendered by the simulator's camera (mbot_sim's render_camera), with
known cone positions: colour correctness, map position error by range, and false cones in
scenes with coloured distractors (a red wall patch, a yellow floor mark, an orange box, ...).

Each scene is a fresh 5 m x 5 m room with a few random inner walls, 1-4 cones of random colours
at random positions ahead of the robot (0.3-2.0 m), and distractors; the robot's pose in the
room is random too. The detector runs with the node's defaults (mbot_vision.params).

    bench_cones.py [--scenes N] [--seed S] [--render PATH] [--out DIR]

Prints a table; never fails on the numbers (a benchmark, not a test).
"""
import argparse
import math
import os
import shutil
import subprocess
import sys
import tempfile
import time

import cv2
import numpy as np
import yaml

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "src"))
sys.path.insert(0, os.path.join(HERE, "..", "..", "mbot_common", "src"))

from mbot_common.params import read_params  # noqa: E402
from mbot_vision import cones  # noqa: E402
from mbot_vision.camera import PinholeCamera  # noqa: E402
from mbot_vision.cone_cli import load_colours  # noqa: E402
from mbot_vision.params import CONE_DETECTOR_PARAMS  # noqa: E402

try:
    from tqdm import tqdm
except ImportError:  # a plain loop when tqdm is missing
    class tqdm:  # noqa: N801 (tqdm's interface)
        def __init__(self, x, **_):
            self.x = x

        def __iter__(self):
            return iter(self.x)

        @staticmethod
        def write(s):
            print(s)

ROOM, RES = 5.0, 0.05
DISTRACTOR_RGB = {"red": [200, 30, 30], "orange": [240, 120, 20], "yellow": [230, 210, 30], "green": [40, 160, 60],
                  "blue": [30, 70, 200], "violet": [130, 50, 170]}


def find_render(given):
    if given:
        return given
    ws = os.path.normpath(os.path.join(HERE, "..", "..", ".."))
    for p in (os.path.join(ws, "devel", "lib", "mbot_sim", "render_camera"), shutil.which("render_camera") or ""):
        if p and os.path.isfile(p):
            return p
    sys.exit("bench_cones: mbot_sim's render_camera not found (build the workspace first, or give --render)")


def write_world(d, rng, index):
    """A room PGM + YAML with random inner walls; returns (yaml path, occupancy grid, inner walls)."""
    n = int(ROOM / RES)
    grid = np.zeros((n, n), bool)
    grid[:2, :] = grid[-2:, :] = grid[:, :2] = grid[:, -2:] = True
    for _ in range(rng.integers(0, 3)):
        if rng.random() < 0.5:
            r, c0 = rng.integers(20, n - 20), rng.integers(5, n // 2)
            grid[r:r + 2, c0:c0 + rng.integers(10, 40)] = True
        else:
            c, r0 = rng.integers(20, n - 20), rng.integers(5, n // 2)
            grid[r0:r0 + rng.integers(10, 40), c:c + 2] = True
    img = np.where(grid, 0, 254).astype(np.uint8)[::-1]  # PGM row 0 is the top (highest y)
    pgm = os.path.join(d, "room%d.pgm" % index)
    cv2.imwrite(pgm, img)
    return pgm, grid


def free(grid, x, y, clearance):
    n = grid.shape[0]
    r = int(math.ceil(clearance / RES))
    cx, cy = int(x / RES), int(y / RES)
    if cx - r < 0 or cy - r < 0 or cx + r >= n or cy + r >= n:
        return False
    return not grid[cy - r:cy + r + 1, cx - r:cx + r + 1].any()


def visible(grid, x0, y0, x1, y1):
    """No wall cell on the segment (a coarse line of sight, so cones behind walls are not truth)."""
    steps = int(math.hypot(x1 - x0, y1 - y0) / (RES / 2)) + 1
    for k in range(steps + 1):
        s = k / float(steps)
        cx, cy = int((x0 + s * (x1 - x0)) / RES), int((y0 + s * (y1 - y0)) / RES)
        if grid[cy, cx]:
            return False
    return True


def make_scene(d, rng, index, with_cones):
    pgm, grid = write_world(d, rng, index)
    while True:
        rx, ry, rth = rng.uniform(0.6, ROOM - 0.6), rng.uniform(0.6, ROOM - 0.6), rng.uniform(-math.pi, math.pi)
        if free(grid, rx, ry, 0.3):
            break
    c, s = math.cos(rth), math.sin(rth)
    truth, placed, bearings = [], [], []
    if with_cones:
        for _ in range(rng.integers(1, 5)):
            for _try in range(50):
                rngm, bear = rng.uniform(0.3, 2.0), rng.uniform(-0.45, 0.45)
                bx, by = rngm * math.cos(bear), rngm * math.sin(bear)
                x, y = rx + c * bx - s * by, ry + s * bx + c * by
                # In view, not behind a wall, and not hiding behind (or hiding) another cone.
                half = math.atan2(0.07, rngm)
                if free(grid, x, y, 0.12) and visible(grid, rx, ry, x, y) and \
                        all(abs(bear - b) > half + h for b, h in bearings) and \
                        all(math.hypot(x - px, y - py) > 0.25 for px, py in placed):
                    bearings.append((bear, half))
                    colour = cones.COLOURS[rng.integers(0, 6)]
                    truth.append({"colour": colour, "x": float(x), "y": float(y)})
                    placed.append((x, y))
                    break
    patches, marks = [], []
    for _ in range(rng.integers(1, 4)):
        colour = DISTRACTOR_RGB[cones.COLOURS[rng.integers(0, 6)]]
        kind = rng.random()
        bear = rng.uniform(-0.5, 0.5)
        dist = rng.uniform(0.4, 2.0)
        x, y = rx + dist * math.cos(rth + bear), ry + dist * math.sin(rth + bear)
        if not (0.2 < x < ROOM - 0.2 and 0.2 < y < ROOM - 0.2) or any(math.hypot(x - px, y - py) < 0.3
                                                                        for px, py in placed):
            continue
        if kind < 0.5:
            # A patch on the wall the camera looks at, somewhere above the floor, or a box face.
            z = float(rng.choice([rng.uniform(0.05, 0.2), 0.06]))
            patches.append({"x": float(x), "y": float(y), "z": z, "yaw": float(rth + math.pi),
                            "width": float(rng.uniform(0.05, 0.2)), "height": float(rng.uniform(0.05, 0.15)),
                            "colour": colour})
        else:
            marks.append({"x": float(x), "y": float(y), "width": float(rng.uniform(0.05, 0.25)),
                          "length": float(rng.uniform(0.05, 0.25)), "yaw": float(rng.uniform(0, math.pi)),
                          "colour": colour})
        placed.append((x, y))
    world = {"image": os.path.basename(pgm), "resolution": RES, "origin": [0.0, 0.0, 0.0], "negate": 0,
             "occupied_thresh": 0.65, "free_thresh": 0.196, "cones": truth, "wall_patches": patches,
             "floor_marks": marks}
    path = os.path.join(d, "room%d.yaml" % index)
    with open(path, "w") as f:
        yaml.safe_dump(world, f)
    return path, (rx, ry, rth), truth


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--scenes", type=int, default=120)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--render", default="", help="path of mbot_sim's render_camera")
    ap.add_argument("--out", default="", help="keep the scenes and images here")
    ap.add_argument("--verbose", action="store_true", help="list the detections more than 5 cm off")
    args = ap.parse_args()
    render = find_render(args.render)
    rng = np.random.default_rng(args.seed)
    d = args.out or tempfile.mkdtemp(prefix="bench_cones_")
    os.makedirs(d, exist_ok=True)
    p = read_params(CONE_DETECTOR_PARAMS, lambda name, default: default)
    det = cones.ConeDetector(cones.options_from_params(p, load_colours("")))
    ws = os.path.normpath(os.path.join(HERE, "..", "..", ".."))
    info = os.path.join(ws, "src", "mbot_sim", "config", "camera_info.yaml")
    mount = cones.CameraMount(PinholeCamera.from_yaml(info))
    errors = {"0.3-1.0 m": [], "1.0-1.5 m": [], "1.5-2.0 m": []}
    n_true = n_found = n_colour_ok = n_false = n_false_distractor_only = n_cut = 0
    times = []
    for i in tqdm(range(args.scenes), desc="scenes"):
        with_cones = i % 4 != 3  # every fourth scene has distractors only
        world, (rx, ry, rth), truth = make_scene(d, rng, i, with_cones)
        img_path = os.path.join(d, "scene%d.ppm" % i)
        r = subprocess.run([render, "--world", world, "--pose", "%f %f %f" % (rx, ry, rth), "--out", img_path,
                            "--seed", str(i)], capture_output=True, text=True)
        if r.returncode != 0:
            sys.exit("bench_cones: render_camera failed: %s" % r.stderr.strip())
        img = cv2.imread(img_path, cv2.IMREAD_COLOR)
        t0 = time.perf_counter()
        found = det.detect(img, mount)
        times.append(time.perf_counter() - t0)
        c, s = math.cos(rth), math.sin(rth)
        # Cones cut by the image border are no truth (the detector drops them by design), and a
        # detection of one is not false either.
        for t in truth:
            bx, by = c * (t["x"] - rx) + s * (t["y"] - ry), -s * (t["x"] - rx) + c * (t["y"] - ry)
            pts = [(bx, by, p["cone_height"])] + [(bx + p["cone_radius"] * math.cos(a), by + p["cone_radius"] * math.sin(a), 0.0)
                                                  for a in np.linspace(0, 2 * math.pi, 16)]
            px = [mount.project(q) for q in pts]
            t["in_view"] = all(q is not None and 3 <= q[0] <= img.shape[1] - 4 and 3 <= q[1] <= img.shape[0] - 4
                               for q in px)
        used = set()
        for f in found:
            mx, my = rx + c * f.position[0] - s * f.position[1], ry + s * f.position[0] + c * f.position[1]
            best = min(range(len(truth)), key=lambda k: math.hypot(truth[k]["x"] - mx, truth[k]["y"] - my),
                       default=None)
            if best is None or best in used or math.hypot(truth[best]["x"] - mx, truth[best]["y"] - my) > 0.3:
                n_false += 1
                n_false_distractor_only += 0 if with_cones else 1
                continue
            used.add(best)
            t = truth[best]
            if not t["in_view"]:
                continue
            n_found += 1
            n_colour_ok += t["colour"] == f.colour
            rng_true = math.hypot(t["x"] - rx, t["y"] - ry)
            key = "0.3-1.0 m" if rng_true < 1.0 else "1.0-1.5 m" if rng_true < 1.5 else "1.5-2.0 m"
            errors[key].append(math.hypot(t["x"] - mx, t["y"] - my))
            if args.verbose and errors[key][-1] > 0.05:
                tqdm.write("scene %d: %s cone at %.2f m off by %.3f m (range from height %.3f, from floor %.3f)"
                           % (i, t["colour"], rng_true, errors[key][-1], f.range_height, f.range_floor))
        n_true += sum(t["in_view"] for t in truth)
        n_cut += sum(not t["in_view"] for t in truth)
    print("\nCone detection on %d rendered scenes (%d cones in full view, %d cut by the image border and not"
          " counted; %d scenes with distractors only), seed %d" % (args.scenes, n_true, n_cut, args.scenes // 4,
                                                                   args.seed))
    print("| metric | ours (colour segmentation + geometry) | target |")
    print("|---|---|---|")
    print("| cones found | %d / %d (%.1f %%) | |" % (n_found, n_true, 100.0 * n_found / max(1, n_true)))
    print("| colour correct | %.1f %% | >= 98 %% |" % (100.0 * n_colour_ok / max(1, n_found)))
    for k, e in errors.items():
        if e:
            print("| position error %s (median / max) | %.3f / %.3f m (%d) | <= 0.10 m up to 1.5 m |"
                  % (k, float(np.median(e)), float(np.max(e)), len(e)))
    print("| false cones | %d (%d in distractor-only scenes) | 0 |" % (n_false, n_false_distractor_only))
    print("| detection time per 640x480 image (median) | %.1f ms | |" % (1000 * float(np.median(times))))
    if not args.out:
        shutil.rmtree(d, ignore_errors=True)


if __name__ == "__main__":
    main()

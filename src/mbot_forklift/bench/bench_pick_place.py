#!/usr/bin/env python3
"""Success-rate benchmark of the forklift in the simulator (not a test: it never fails a build).

For each seed a pallet (tag 10) is put at a random pose ahead of the robot (the origin, facing
+x, in mbot_sim's `empty` arena): its tag face 0.8-1.5 m away, within +-30 degrees of bearing,
the face turned +-30 degrees from head-on. Each seed runs mbot_bringup's forklift rostests with
that scene (`rostest ... scene:=... seed:=... result_file:=...`):
  - pick_place: PICK, then PLACE 1 m away; success, the forks' alignment with the pocket at the
    start of INSERT (ground truth), the placed pallet's error to the place pose;
  - approach: APPROACH alone; the stop's error to the standoff distance (ground truth).
Prints one table per mode with the issue's targets beside the measured numbers.

Usage: bench_pick_place.py [--seeds N] [--first S] [--modes pick_place,approach] [--out DIR]
"""
import argparse
import json
import math
import os
import random
import subprocess
import sys
import tempfile
import time

try:
    from tqdm import tqdm
except ImportError:  # progress is optional
    tqdm = None

DEPTH = 0.12  # mbot_sim's default pallet depth [m]


def scene_for(seed):
    """The random pallet of a seed: (face distance, bearing, face yaw offset) and the scene text."""
    rng = random.Random(1000 + seed)
    dist = rng.uniform(0.8, 1.5)
    bearing = math.radians(rng.uniform(-30.0, 30.0))
    yaw_off = math.radians(rng.uniform(-30.0, 30.0))
    # The camera is 0.08 m ahead of base_link; the distance is the tag face's from base_link.
    fx, fy = dist * math.cos(bearing), dist * math.sin(bearing)
    face_yaw = bearing + math.pi + yaw_off  # the face's outward normal, towards the robot +- yaw_off
    cx, cy = fx - 0.5 * DEPTH * math.cos(face_yaw), fy - 0.5 * DEPTH * math.sin(face_yaw)
    text = ("# bench_pick_place seed %d: face %.3f m, bearing %.1f deg, yaw offset %.1f deg\n"
            "pallets:\n  - {tag_id: 10, x: %.4f, y: %.4f, yaw: %.4f}\n"
            % (seed, dist, math.degrees(bearing), math.degrees(yaw_off), cx, cy, face_yaw))
    return (dist, math.degrees(bearing), math.degrees(yaw_off)), text


def run(mode, seed, out_dir):
    info, text = scene_for(seed)
    scene = os.path.join(out_dir, "scene_%d.yaml" % seed)
    with open(scene, "w") as f:
        f.write(text)
    result_file = os.path.join(out_dir, "%s_%d.json" % (mode, seed))
    if os.path.exists(result_file):
        os.remove(result_file)
    test = {"pick_place": "forklift_pick_place.test", "approach": "forklift_approach.test"}[mode]
    t0 = time.time()
    log = os.path.join(out_dir, "%s_%d.log" % (mode, seed))
    with open(log, "w") as f:
        subprocess.call(["rostest", "mbot_bringup", test, "scene:=" + scene, "seed:=%d" % seed,
                         "result_file:=" + result_file], stdout=f, stderr=subprocess.STDOUT)
    r = {"mode": mode}
    if os.path.exists(result_file):
        with open(result_file) as f:
            r = json.load(f)
    r.update(seed=seed, face_distance=info[0], bearing_deg=info[1], yaw_offset_deg=info[2], wall_s=time.time() - t0)
    return r


def pct(values, q):
    v = sorted(values)
    if not v:
        return float("nan")
    k = min(len(v) - 1, max(0, int(math.ceil(q / 100.0 * len(v))) - 1))
    return v[k]


def report(mode, rows):
    n = len(rows)
    if mode == "pick_place":
        ok = [r for r in rows if r.get("pick_success") and r.get("place_success") and not r.get("collided")]
        picked = [r for r in rows if r.get("pick_success")]
        lat = [abs(r["insert_lateral"]) for r in picked if "insert_lateral" in r]
        yaw = [abs(r["insert_yaw_deg"]) for r in picked if "insert_yaw_deg" in r]
        place = [r["place_error"] for r in rows if "place_error" in r]
        aligned = [r for r in picked if abs(r.get("insert_lateral", 1)) <= 0.015 and abs(r.get("insert_yaw_deg", 99)) <= 2.0]
        placed = [r for r in rows if r.get("place_error", 1) <= 0.05]
        print("\n== mbot_forklift: pick, carry 1 m and place (%d seeds)" % n)
        print("| measure | ours | target |")
        print("|---|---|---|")
        print("| pick + place succeeded, no collision | %d / %d | >= 19 / 20 |" % (len(ok), n))
        print("| pick succeeded | %d / %d | |" % (len(picked), n))
        print("| insertion within 1.5 cm and 2 deg (ground truth) | %d / %d | all picks |" % (len(aligned), len(picked)))
        print("| insertion lateral error median / max | %.1f / %.1f mm | 15 mm |" % (1000 * pct(lat, 50), 1000 * pct(lat, 100)))
        print("| insertion yaw error median / max | %.2f / %.2f deg | 2 deg |" % (pct(yaw, 50), pct(yaw, 100)))
        print("| placed within 5 cm of the place pose | %d / %d | all |" % (len(placed), n))
        print("| place error median / max | %.1f / %.1f mm | 50 mm |" % (1000 * pct(place, 50), 1000 * pct(place, 100)))
        times = [r["pick_time"] + r["place_time"] for r in rows if "place_time" in r]
        if times:
            print("| pick + place time median (sim) | %.1f s | |" % pct(times, 50))
        failed = [r for r in rows if r not in ok]
        for r in failed:
            print("  seed %d (face %.2f m, bearing %.0f, yaw %.0f deg): %s" % (
                r["seed"], r["face_distance"], r["bearing_deg"], r["yaw_offset_deg"],
                r.get("pick_reason") or r.get("place_reason") or ("collision" if r.get("collided") else "no result")))
    else:
        ok = [r for r in rows if r.get("approach_success") and not r.get("collided")]
        err = [abs(r["standoff_error"]) for r in rows if "standoff_error" in r]
        within = [e for e in err if e <= 0.02]
        print("\n== mbot_forklift: the approach alone (%d seeds)" % n)
        print("| measure | ours | target |")
        print("|---|---|---|")
        print("| approach succeeded, no collision | %d / %d | |" % (len(ok), n))
        print("| stopped within 2 cm of the standoff | %d / %d | all |" % (len(within), n))
        print("| standoff error median / max | %.1f / %.1f mm | 20 mm |" % (1000 * pct(err, 50), 1000 * pct(err, 100)))
        lat = [abs(r["approach_lateral"]) for r in rows if "approach_lateral" in r]
        print("| lateral error median / max | %.1f / %.1f mm | |" % (1000 * pct(lat, 50), 1000 * pct(lat, 100)))


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--seeds", type=int, default=int(os.environ.get("FORKLIFT_SEEDS", "20")))
    ap.add_argument("--first", type=int, default=0)
    ap.add_argument("--modes", default="pick_place,approach")
    ap.add_argument("--out", default="")
    a = ap.parse_args()
    out = a.out or tempfile.mkdtemp(prefix="bench_forklift_")
    os.makedirs(out, exist_ok=True)
    print("bench_pick_place: %d seeds, results and logs in %s" % (a.seeds, out))
    for mode in a.modes.split(","):
        seeds = range(a.first, a.first + a.seeds)
        it = tqdm(seeds, desc=mode, unit="run") if tqdm else seeds
        rows = [run(mode, s, out) for s in it]
        with open(os.path.join(out, mode + ".json"), "w") as f:
            json.dump(rows, f, indent=1)
        report(mode, rows)
    return 0


if __name__ == "__main__":
    sys.exit(main())

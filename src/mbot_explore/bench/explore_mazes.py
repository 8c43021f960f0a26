#!/usr/bin/env python3
"""Exploration on generated mazes: ours against the report's algorithm, in the same run.

Runs `roslaunch mbot_bringup explore_sim.launch` (SLAM, planner, Pure Pursuit, explore_node, the
report writer) on `--mazes` generated mazes (mbot_sim's maze_gen, seeds 1..N) once per strategy
and reads each run's report.json:
  ours    explore_node's shipped configuration (path cost traded against information gain,
          commitment with replan_period + hysteresis);
  report  the BotLab report's algorithm as the report describes it: the nearest frontier by
          planned path cost, no gain term, a new target only when the current one is reached or
          after a time threshold, also when its frontier was seen on the way (gain_weight 0,
          hysteresis 0, replan_period = --report-threshold, keep_target_when_seen);
  nearest the report's choice with our commitment: a target whose frontier disappears is
          dropped at once (as report, keep_target_when_seen false): where ours' advantage comes
          from, the choice or the commitment.
Prints a table per maze and a summary (COMPLETE count, coverage, median time and distance, the
time ratio). A benchmark, not a test: it never fails on its numbers.
Usage: explore_mazes.py [--mazes 20] [--cells 6] [--speedup 5] [--report-threshold 10]
                        [--strategies ours,report,nearest] [--out DIR]
"""
import argparse
import json
import os
import socket
import statistics
import subprocess
import sys
import tempfile
import time

import yaml

try:
    from tqdm import tqdm
except ImportError:  # progress is a courtesy
    def tqdm(x, **_):
        return x


def free_port():
    s = socket.socket()
    s.bind(("127.0.0.1", 0))
    port = s.getsockname()[1]
    s.close()
    return port


def package_dir(name):
    return subprocess.run(["rospack", "find", name], capture_output=True, text=True, check=True).stdout.strip()


def strategy_configs(tmp, threshold, names):
    """{strategy: explore_node yaml}: the shipped one, the report's algorithm, the report's choice
    with our commitment; those in `names`, in that order."""
    shipped = os.path.join(package_dir("mbot_explore"), "config", "explore_node.yaml")
    configs = {"ours": shipped}
    for name, keep in (("report", True), ("nearest", False)):
        cfg = yaml.safe_load(open(shipped))
        cfg.update(gain_weight=0.0, hysteresis=0.0, replan_period=float(threshold), keep_target_when_seen=keep)
        path = os.path.join(tmp, "explore_%s.yaml" % name)
        with open(path, "w") as f:
            yaml.safe_dump(cfg, f)
        configs[name] = path
    unknown = [n for n in names if n not in configs]
    if unknown:
        raise SystemExit("explore_mazes.py: unknown strategy %s (ours, report, nearest)" % ", ".join(unknown))
    return {n: configs[n] for n in configs if n in names}


def run_one(world_args, config, out, speedup, timeout_wall):
    os.makedirs(out, exist_ok=True)
    port = free_port()
    env = dict(os.environ, ROS_MASTER_URI="http://localhost:%d" % port)
    cmd = ["roslaunch", "-p", str(port), "mbot_bringup", "explore_sim.launch", "output:=" + out, "rviz:=false",
           "speedup:=%g" % speedup, "explore_config:=" + config] + world_args
    t0 = time.time()
    with open(os.path.join(out, "launch.log"), "w") as log:
        proc = subprocess.Popen(cmd, stdout=log, stderr=subprocess.STDOUT, env=env, start_new_session=True)
        try:
            proc.wait(timeout=timeout_wall)
        except subprocess.TimeoutExpired:
            os.killpg(proc.pid, 2)
            proc.wait(timeout=30)
    path = os.path.join(out, "report.json")
    if not os.path.exists(path):
        return {"status": "NO_REPORT", "reason": "no report.json (see %s)" % os.path.join(out, "launch.log"),
                "wall": time.time() - t0}
    r = json.load(open(path))
    r["wall"] = time.time() - t0
    return r


def fmt(v, f):
    return "-" if v is None else f % v


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--mazes", type=int, default=int(os.environ.get("EXPLORE_MAZES", 20)))
    ap.add_argument("--cells", type=int, default=6)
    ap.add_argument("--cell-size", type=float, default=0.6)
    ap.add_argument("--speedup", type=float, default=5.0)
    ap.add_argument("--report-threshold", type=float, default=10.0, help="the report's time threshold [s]")
    ap.add_argument("--strategies", default="ours,report,nearest", help="comma-separated: ours, report, nearest")
    ap.add_argument("--out", default="")
    ap.add_argument("--timeout-wall", type=float, default=600.0)
    a = ap.parse_args()
    out = os.path.abspath(a.out) if a.out else tempfile.mkdtemp(prefix="explore_mazes_")
    os.makedirs(out, exist_ok=True)
    configs = strategy_configs(out, a.report_threshold, [n.strip() for n in a.strategies.split(",") if n.strip()])
    rows = []
    jobs = [(seed, s) for seed in range(1, a.mazes + 1) for s in configs]
    for seed, strategy in tqdm(jobs, desc="explore_mazes", unit="run", file=sys.stderr):
        world = ["world:=maze_gen", "maze_seed:=%d" % seed, "maze_cells:=%d" % a.cells, "maze_cell_size:=%g" % a.cell_size]
        r = run_one(world, configs[strategy], os.path.join(out, "%s_%02d" % (strategy, seed)), a.speedup, a.timeout_wall)
        rows.append((seed, strategy, r))

    print("== mbot_explore: exploration on %d generated %dx%d mazes (%.2f m cells), speed-up %g (%s)"
          % (a.mazes, a.cells, a.cells, a.cell_size, a.speedup, time.strftime("%Y-%m-%d")))
    print("%-5s %-7s %-9s %9s %9s %9s %9s %9s %8s %6s" % ("maze", "algo", "status", "time[s]", "dist[m]", "coverage",
                                                       "home[m]", "clear[m]", "switches", "coll"))
    for seed, strategy, r in rows:
        print("%-5d %-7s %-9s %9s %9s %9s %9s %9s %8s %6s" % (
            seed, strategy, r.get("status"), fmt(r.get("sim_time_s"), "%.1f"), fmt(r.get("distance_m"), "%.1f"),
            fmt(r.get("coverage"), "%.3f"), fmt(r.get("home_error_m"), "%.3f"), fmt(r.get("min_wall_clearance_m"), "%.3f"),
            fmt(r.get("target_switches"), "%d"), fmt(r.get("collisions"), "%d")))
    print()
    print("%-7s %9s %12s %12s %12s %12s" % ("algo", "COMPLETE", "cov min", "cov median", "time median", "dist median"))
    med = {}
    for strategy in configs:
        rs = [r for _, s, r in rows if s == strategy]
        done = [r for r in rs if r.get("status") == "COMPLETE"]
        cov = [r["coverage"] for r in rs if isinstance(r.get("coverage"), (int, float))]
        t = [r["sim_time_s"] for r in done if isinstance(r.get("sim_time_s"), (int, float))]
        d = [r["distance_m"] for r in done if isinstance(r.get("distance_m"), (int, float))]
        med[strategy] = statistics.median(t) if t else None
        print("%-7s %6d/%-2d %12s %12s %12s %12s" % (strategy, len(done), len(rs), fmt(min(cov) if cov else None, "%.3f"),
                                                     fmt(statistics.median(cov) if cov else None, "%.3f"),
                                                     fmt(med[strategy], "%.1f"), fmt(statistics.median(d) if d else None, "%.1f")))
    if med.get("ours") and med.get("report"):
        print("median time: ours %.1f s vs the report's %.1f s: %.0f %% shorter (target >= 20 %%)"
              % (med["ours"], med["report"], 100.0 * (1.0 - med["ours"] / med["report"])))
    if med.get("ours") and med.get("nearest"):
        print("median time: ours %.1f s vs nearest (the report's choice, our commitment) %.1f s: %.0f %% shorter"
              % (med["ours"], med["nearest"], 100.0 * (1.0 - med["ours"] / med["nearest"])))
    print("runs in %s" % out)
    return 0


if __name__ == "__main__":
    sys.exit(main())

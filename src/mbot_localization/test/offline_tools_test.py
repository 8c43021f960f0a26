#!/usr/bin/env python3
"""Offline tools on bags/maze_turns.bag (run under rostest for its environment; no node is tested).
 - mcl_offline from the known start, likelihood field, 1000 particles: RMS position error
   <= 2 cm and max <= 5 cm against /ground_truth/odom (measured 0.56 cm / 1.35 cm); the beam
   model with 300 particles too (measured about 0.5 cm RMS).
 - mcl_offline --global: localized, and from 10 s on RMS <= 2 cm (measured 0.55 cm).
 - slam_offline (full SLAM, default options): RMS <= 2 cm (measured 0.43 cm); its map is written;
   the report's design (no refinement) stays below 2 cm too (measured 0.36 cm).
 - slam_offline on bags/corridor_loop.bag (a 68 m loop of featureless 2 m corridors, default
   options): RMS <= 10 cm (measured 5.5 cm; 43 cm when the front end slid along a corridor,
   before frontend_odom_fusion), the health line printed and no doubt raised.
 - bags/large_floor.bag (a 50 m x 50 m office floor): slam_offline RMS <= 10 cm (measured 4.2 cm),
   no doubt raised, a map no wider than 70 m; then mcl_offline --global on that map from 60 s in,
   judged against SLAM's trajectory: within 0.5 m after at most 10 s, never localized farther off,
   99th percentile error below 0.3 m.
 - eval_relations against relations made from the ground truth at the scan stamps: the MCL
   trajectory's translational error is below 2 cm, all relations used; the PNG plots are written.
 - bad arguments: a clear error and exit code 1."""
import json
import math
import os
import re
import subprocess
import tempfile
import unittest

import rosbag
import rospkg
import rostest
from mbot_common import between, interpolate, yaw_from_quaternion

PKG = "mbot_localization"


def tool(*args, expect=0, timeout=240):
    out = subprocess.run(["rosrun", PKG] + [str(a) for a in args], stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                         timeout=timeout, universal_newlines=True)
    if out.returncode != expect:
        raise AssertionError("%s exited %d (expected %d): %s %s" % (" ".join(map(str, args)), out.returncode, expect,
                                                                  out.stdout[-1500:], out.stderr[-1500:]))
    return out.stdout, out.stderr


def last_json(text):
    return json.loads([l for l in text.splitlines() if l.startswith("{")][-1])


class OfflineToolsTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.bags = os.path.join(rospkg.RosPack().get_path(PKG), "..", "..", "bags")
        cls.bag = os.path.join(cls.bags, "maze_turns.bag")
        cls.world = os.path.join(cls.bags, "maze_world.yaml")
        cls.dir = tempfile.mkdtemp()

    def evaluate(self, poses, *extra):
        out, _ = tool("eval_trajectory", "--poses", poses, "--bag", self.bag, *extra)
        r = last_json(out)
        print(os.path.basename(poses), json.dumps(r))
        return r

    def test_mcl_known_start_likelihood(self):
        p = os.path.join(self.dir, "mcl.txt")
        out, _ = tool("mcl_offline", "--bag", self.bag, "--map", self.world, "--particles", 1000, "--init", 0, 0, 0,
                      "--out-poses", p)
        self.assertIn("final status localized", out)
        png = os.path.join(self.dir, "mcl.png")
        r = self.evaluate(p, "--plot", png)
        self.assertGreater(r["evaluated"], 600)
        self.assertLessEqual(r["rms_position"], 0.02)
        self.assertLessEqual(r["max_position"], 0.05)
        self.assertLessEqual(r["rms_heading"], math.radians(2.0))
        self.assertGreater(os.path.getsize(png), 10000)

    def test_mcl_known_start_beam(self):
        p = os.path.join(self.dir, "mcl_beam.txt")
        tool("mcl_offline", "--bag", self.bag, "--map", self.world, "--particles", 300, "--init", 0, 0, 0,
             "--model", "beam", "--out-poses", p)
        r = self.evaluate(p)
        self.assertLessEqual(r["rms_position"], 0.02)
        self.assertLessEqual(r["max_position"], 0.05)

    def test_mcl_global(self):
        p = os.path.join(self.dir, "mcl_global.txt")
        out, _ = tool("mcl_offline", "--bag", self.bag, "--map", self.world, "--particles", 1000, "--global",
                      "--out-poses", p)
        self.assertIn("global start", out)
        self.assertIn("final status localized", out)
        r = self.evaluate(p, "--skip-before", 10)
        self.assertLessEqual(r["rms_position"], 0.02)
        self.assertLessEqual(r["max_position"], 0.05)

    def test_slam_full_and_report_design(self):
        for name, extra in (("slam", []), ("slam_report", ["--report-design"])):
            p = os.path.join(self.dir, name + ".txt")
            m = os.path.join(self.dir, name + ".yaml")
            out, _ = tool("slam_offline", "--bag", self.bag, "--out-poses", p, "--out-map", m, *extra)
            self.assertIn("mode full", out)
            self.assertTrue(os.path.exists(m) and os.path.exists(m[:-5] + ".pgm"))
            r = self.evaluate(p)
            self.assertGreater(r["evaluated"], 600)
            self.assertLessEqual(r["rms_position"], 0.02, name)

    def test_slam_corridor_loop(self):
        bag = os.path.join(self.bags, "corridor_loop.bag")
        p = os.path.join(self.dir, "corridor.txt")
        out, _ = tool("slam_offline", "--bag", bag, "--out-poses", p)
        self.assertIn("health:", out)
        self.assertNotIn("WARNING", out)
        self.assertIn("max_range 12 m (derived)", out)
        eval_out, _ = tool("eval_trajectory", "--poses", p, "--bag", bag)
        r = last_json(eval_out)
        print("corridor_loop", json.dumps(r))
        self.assertGreater(r["evaluated"], 1300)
        self.assertLessEqual(r["rms_position"], 0.10)

    def test_slam_and_global_mcl_large_floor(self):
        # bags/large_floor.bag: a 50 m x 50 m office floor, 156 m driven (the 108 m loop, three
        # rooms). SLAM with the defaults, then MCL's global start on the map SLAM built, judged
        # against SLAM's own trajectory (same map frame).
        bag = os.path.join(self.bags, "large_floor.bag")
        p = os.path.join(self.dir, "floor.txt")
        m = os.path.join(self.dir, "floor.yaml")
        out, _ = tool("slam_offline", "--bag", bag, "--out-poses", p, "--out-map", m)
        self.assertNotIn("WARNING", out)
        size = re.search(r"map (\d+) x (\d+) at ([0-9.]+) m", out)
        self.assertIsNotNone(size, out)
        w, h, res = int(size.group(1)), int(size.group(2)), float(size.group(3))
        self.assertLess(max(w, h) * res, 70.0, "the map should cover the 50 m floor, not more")
        r = last_json(tool("eval_trajectory", "--poses", p, "--bag", bag)[0])
        print("large_floor slam", json.dumps(r))
        self.assertGreater(r["evaluated"], 2500)
        self.assertLessEqual(r["rms_position"], 0.10)  # measured 4.2 cm
        # Global localization 60 s into the drive (the robot on the loop's north corridor).
        g = os.path.join(self.dir, "floor_global.txt")
        out, _ = tool("mcl_offline", "--bag", bag, "--map", m, "--global", "--out-poses", g, "--reference", p,
                      "--start", 60, "--duration", 60)
        e = last_json(out)
        print("large_floor global", json.dumps(e))
        self.assertGreaterEqual(e["converged_after"], 0.0, "never localized within 0.5 m")
        self.assertLessEqual(e["converged_after"], 10.0)
        self.assertEqual(e["wrong_localized"], 0)
        self.assertLess(e["p99"], 0.3)

    def test_slam_mapping_only(self):
        p = os.path.join(self.dir, "mapping.txt")
        out, _ = tool("slam_offline", "--bag", self.bag, "--out-poses", p, "--mode", "mapping_only")
        self.assertIn("mode mapping_only", out)
        r = self.evaluate(p)
        self.assertLessEqual(r["max_position"], 0.005)  # the given poses come back

    def test_eval_relations(self):
        p = os.path.join(self.dir, "mcl_rel.txt")
        tool("mcl_offline", "--bag", self.bag, "--map", self.world, "--particles", 500, "--init", 0, 0, 0,
             "--out-poses", p)
        stamps = [float(l.split()[0]) for l in open(p)]
        # Ground-truth relations between scans 10 apart, as in the datasets' .relations files.
        gt = []
        with rosbag.Bag(self.bag) as b:
            for _, m, _ in b.read_messages(topics=["/ground_truth/odom"]):
                gt.append((m.header.stamp.to_sec(), m.pose.pose.position.x, m.pose.pose.position.y,
                           yaw_from_quaternion(m.pose.pose.orientation)))

        def at(t):
            for a, b in zip(gt, gt[1:]):
                if a[0] <= t <= b[0]:
                    s = (t - a[0]) / (b[0] - a[0]) if b[0] > a[0] else 0.0
                    return interpolate(a[1:], b[1:], s)
            return None

        rel = os.path.join(self.dir, "maze.relations")
        n = 0
        with open(rel, "w") as f:
            for i in range(0, len(stamps) - 10, 5):
                a, b = at(stamps[i]), at(stamps[i + 10])
                if a is None or b is None:
                    continue
                dx, dy, dth = between(a, b)
                f.write("%.9f %.9f %.6f %.6f 0 0 0 %.6f\n" % (stamps[i], stamps[i + 10], dx, dy, dth))
                n += 1
        png = os.path.join(self.dir, "rel.png")
        out, _ = tool("eval_relations", "--poses", p, "--relations", rel, "--plot", png)
        print(out)
        line = [l for l in out.splitlines() if l.startswith("translational:")][0]
        trans = float(line.split()[1])
        used, total = line.split("relations:")[1].strip().split("/")
        self.assertEqual(int(used), n)
        self.assertEqual(int(total), n)
        self.assertLess(trans, 0.02)
        self.assertGreater(os.path.getsize(png), 10000)

    def test_bad_arguments(self):
        _, err = tool("mcl_offline", "--bag", self.bag, "--map", self.world, "--out-poses", "/tmp/x.txt", expect=1)
        self.assertIn("exactly one of --init", err)
        _, err = tool("mcl_offline", "--bag", "/nonexistent.bag", "--map", self.world, "--global", "--out-poses",
                      "/tmp/x.txt", expect=1)
        self.assertIn("cannot open bag", err)
        _, err = tool("slam_offline", "--bag", self.bag, "--out-poses", "/tmp/x.txt", "--mode", "dance", expect=1)
        self.assertIn("--mode", err)
        bad = os.path.join(self.dir, "bad.yaml")
        with open(bad, "w") as f:
            f.write("num_partcles: 10\n")
        _, err = tool("slam_offline", "--bag", self.bag, "--out-poses", "/tmp/x.txt", "--params", bad, expect=1)
        self.assertIn("unknown parameter 'num_partcles'", err)
        _, err = tool("eval_relations", "--poses", "/nonexistent.txt", "--relations", "/nonexistent", expect=1)
        self.assertIn("cannot read", err)


if __name__ == "__main__":
    rostest.rosrun(PKG, "offline_tools", OfflineToolsTest)

#!/usr/bin/env python3
"""rostest: every shipped config loads, the node runs with it, every parameter is documented,
and invalid parameters stop the node with an error naming them."""
import math
import os
import subprocess
import time
import unittest

import rospkg
import rospy
import rostest
import yaml
from rosgraph_msgs.msg import Clock
from sensor_msgs.msg import LaserScan

NODE = "/mbot_sim"
LAUNCH_OVERRIDES = {"world", "seed", "speedup"}  # set by sim_core.launch arguments


def flatten(d, prefix=""):
    out = {}
    for k, v in d.items():
        key = prefix + k
        if isinstance(v, dict):
            out.update(flatten(v, key + "/"))
        else:
            out[key] = v
    return out


class ConfigTest(unittest.TestCase):
    def setUp(self):
        rp = rospkg.RosPack()
        self.pkg = rp.get_path("mbot_sim")
        self.bridge = rp.get_path("mbot_firmware_bridge")

    def test_every_config_parses_and_is_on_the_parameter_server(self):
        cfg_dir = os.path.join(self.pkg, "config")
        files = sorted(f for f in os.listdir(cfg_dir) if f.endswith(".yaml"))
        self.assertIn("sim.yaml", files)
        for f in files:
            with open(os.path.join(cfg_dir, f)) as fh:
                data = yaml.safe_load(fh)
            self.assertIsInstance(data, dict, f)
            self.assertTrue(data, f)
        with open(os.path.join(cfg_dir, "sim.yaml")) as fh:
            sim = flatten(yaml.safe_load(fh))
        for key, value in sim.items():
            if key in LAUNCH_OVERRIDES:
                continue
            got = rospy.get_param(NODE + "/" + key)
            if isinstance(value, float):
                self.assertAlmostEqual(got, value, places=9, msg=key)
            else:
                self.assertEqual(got, value, key)
        with open(os.path.join(self.bridge, "config", "calibration_default.yaml")) as fh:
            cal = yaml.safe_load(fh)
        for key, value in cal.items():
            self.assertEqual(rospy.get_param(NODE + "/calibration/" + key), value, key)

    def test_every_parameter_is_documented_in_the_readme(self):
        with open(os.path.join(self.pkg, "config", "sim.yaml")) as fh:
            sim = flatten(yaml.safe_load(fh))
        with open(os.path.join(self.pkg, "README.md")) as fh:
            readme = fh.read()
        for key in sim:
            self.assertIn("| `%s` |" % key, readme, "README's parameter table lacks ~%s" % key)
        with open(os.path.join(self.pkg, "config", "sim.yaml")) as fh:
            for line in fh:
                stripped = line.strip()
                if stripped and not stripped.startswith("#") and not stripped.endswith(":"):
                    self.assertIn("#", line, "sim.yaml line without a comment: " + line)

    def test_node_runs_with_the_shipped_config(self):
        scans = []
        clock = []
        rospy.Subscriber("scan", LaserScan, scans.append)
        rospy.Subscriber("/clock", Clock, lambda m: clock.append(m.clock.to_sec()))
        start = time.time()
        while len(scans) < 3 and time.time() - start < 30.0:
            time.sleep(0.05)
        self.assertGreaterEqual(len(scans), 3, "no scans with the shipped config")
        self.assertEqual(len(scans[-1].ranges), rospy.get_param(NODE + "/lidar/beams"))
        self.assertTrue(any(math.isfinite(r) for r in scans[-1].ranges))
        self.assertGreater(clock[-1], clock[0])

    def run_bad(self, *args):
        # A fresh node name each time: `_param:=` values stay on the parameter server.
        self.runs = getattr(self, "runs", 0) + 1
        name = "__name:=bad_sim_%d" % self.runs
        p = subprocess.run(["rosrun", "mbot_sim", "mbot_sim_node", name] + list(args),
                           stdout=subprocess.PIPE, stderr=subprocess.STDOUT, timeout=60)
        return p.returncode, p.stdout.decode("utf-8", "replace")

    def test_invalid_parameters_stop_the_node_naming_them(self):
        code, out = self.run_bad("_lidar/beams:=2")
        self.assertNotEqual(code, 0)
        self.assertIn("beams", out)
        code, out = self.run_bad("_speedup:=-3.0")
        self.assertNotEqual(code, 0)
        self.assertIn("~speedup", out)
        code, out = self.run_bad("_motor_truth/slope_pos:=[0.07]")
        self.assertNotEqual(code, 0)
        self.assertIn("motor_truth/slope_pos", out)
        code, out = self.run_bad("_world:=/nonexistent/map.yaml")
        self.assertNotEqual(code, 0)
        self.assertIn("/nonexistent/map.yaml", out)
        code, out = self.run_bad("_start_x:=2.5", "_world:=empty")  # on the east wall
        self.assertNotEqual(code, 0)
        self.assertIn("start pose", out)
        code, out = self.run_bad("_world:=maze_gen", "_maze_cells:=1")
        self.assertNotEqual(code, 0)
        self.assertIn("~maze_cells", out)
        code, out = self.run_bad("_world:=maze_gen", "_maze_start:=edge")
        self.assertNotEqual(code, 0)
        self.assertIn("~maze_start", out)
        code, out = self.run_bad("_world:=maze_gen", "_maze_cells:=2", "_maze_closed_rooms:=1", "_maze_rooms:=1")
        self.assertNotEqual(code, 0)
        self.assertIn("maze_rooms", out)
        code, out = self.run_bad("_world:=empty", "_scene_file:=/nonexistent/scene.yaml")
        self.assertNotEqual(code, 0)
        self.assertIn("~scene_file", out)
        self.assertIn("/nonexistent/scene.yaml", out)
        code, out = self.run_bad("_world:=empty", "_lift/wiring:=2")
        self.assertNotEqual(code, 0)
        self.assertIn("~lift/wiring", out)


if __name__ == "__main__":
    rospy.init_node("sim_config_check")
    rostest.rosrun("mbot_sim", "sim_configs", ConfigTest)

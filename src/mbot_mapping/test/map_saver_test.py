#!/usr/bin/env python3
"""rostest for map_saver: saving the served maze world as PGM+YAML reproduces every pixel's
class and the metadata, with the thresholds used written to the YAML; saving as BotLab .map
keeps occupied / free; a bad parameter, an unwritable path or a rotated map fails with a clear
error."""
import math
import os
import subprocess
import tempfile
import unittest

import rospkg
import rospy
import rostest
import yaml
from nav_msgs.msg import OccupancyGrid


def read_pgm(path):
    with open(path, "rb") as f:
        data = f.read()
    lines = [l for l in data.split(b"\n")[:4] if not l.startswith(b"#")]
    w, h = map(int, lines[1].split())
    return w, h, data[len(data) - w * h:]


COUNT = [0]


def saver(*params, timeout=30.0):
    # A fresh node name per run: private parameters given as _name:=value stay on the server.
    COUNT[0] += 1
    cmd = ["rosrun", "mbot_mapping", "map_saver", "__name:=saver%d" % COUNT[0], "map:=/map"] + list(params)
    return subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, timeout=timeout,
                          universal_newlines=True)


class MapSaverTest(unittest.TestCase):
    def setUp(self):
        self.bags = os.path.join(rospkg.RosPack().get_path("mbot_mapping"), "..", "..", "bags")
        self.dir = tempfile.mkdtemp()

    def test_saves_map_server_files(self):
        out_yaml = os.path.join(self.dir, "saved.yaml")
        res = saver("_file:=" + out_yaml, "_occupied_thresh:=0.7", "_free_thresh:=0.25", "_timeout:=20.0")
        self.assertEqual(res.returncode, 0, res.stdout)
        with open(out_yaml) as f:
            meta = yaml.safe_load(f)
        self.assertEqual(meta["image"], "saved.pgm")
        self.assertAlmostEqual(meta["resolution"], 0.01, places=6)
        self.assertAlmostEqual(meta["origin"][0], -0.505, places=6)
        self.assertAlmostEqual(meta["origin"][1], -1.705, places=6)
        self.assertEqual(meta["occupied_thresh"], 0.7)
        self.assertEqual(meta["free_thresh"], 0.25)
        self.assertEqual(meta["mode"], "trinary")
        w0, h0, orig = read_pgm(os.path.join(self.bags, "maze_world.pgm"))
        w1, h1, saved = read_pgm(os.path.join(self.dir, "saved.pgm"))
        self.assertEqual((w0, h0), (w1, h1))
        self.assertEqual([p == 0 for p in orig], [p == 0 for p in saved])  # occupied stays occupied
        self.assertTrue(all(p in (0, 254) for p in saved))  # the world has no unknown cells

    def test_saves_botlab_map(self):
        out = os.path.join(self.dir, "saved.map")
        res = saver("_file:=" + out, "_timeout:=20.0")
        self.assertEqual(res.returncode, 0, res.stdout)
        with open(out) as f:
            header = f.readline().split()
            rows = [list(map(int, l.split())) for l in f if l.strip()]
        self.assertEqual(header[2:4], ["342", "342"])
        self.assertEqual(len(rows), 342)
        _, _, orig = read_pgm(os.path.join(self.bags, "maze_world.pgm"))
        occupied = sum(1 for r in rows for v in r if v > 0)
        self.assertEqual(occupied, sum(1 for p in orig if p == 0))
        self.assertTrue(all(v != 0 for r in rows for v in r))

    def test_bad_parameters_and_paths(self):
        res = saver("_file:=" + os.path.join(self.dir, "x.yaml"), "_mode:=fancy", timeout=20.0)
        self.assertNotEqual(res.returncode, 0)
        self.assertIn("~mode must be trinary, scale or raw", res.stdout)
        res = saver("_file:=" + os.path.join(self.dir, "x.png"), timeout=20.0)
        self.assertNotEqual(res.returncode, 0)
        self.assertIn("~file must end in .yaml, .yml or .map", res.stdout)
        res = saver("_file:=/nonexistent_dir/x.yaml", "_timeout:=20.0")
        self.assertNotEqual(res.returncode, 0)
        self.assertIn("cannot write", res.stdout)
        # A rotated map message breaks the grid rules: not saved, exit code 3, the reason logged.
        rotated = OccupancyGrid()
        rotated.header.frame_id = "map"
        rotated.info.resolution = 0.05
        rotated.info.width = rotated.info.height = 2
        rotated.info.origin.orientation.z = math.sin(0.25)
        rotated.info.origin.orientation.w = math.cos(0.25)
        rotated.data = [0, 100, 0, -1]
        pub = rospy.Publisher("/rotated_map", OccupancyGrid, queue_size=1, latch=True)
        pub.publish(rotated)
        res = subprocess.run(["rosrun", "mbot_mapping", "map_saver", "__name:=saver_rotated", "map:=/rotated_map",
                              "_file:=" + os.path.join(self.dir, "r.yaml"), "_timeout:=20.0"],
                             stdout=subprocess.PIPE, stderr=subprocess.STDOUT, timeout=30.0, universal_newlines=True)
        self.assertEqual(res.returncode, 3, res.stdout)
        self.assertIn("rotated", res.stdout)
        self.assertFalse(os.path.exists(os.path.join(self.dir, "r.yaml")))
        res = subprocess.run(["rosrun", "mbot_mapping", "map_saver", "__name:=saver2", "map:=/nothing_here",
                              "_file:=" + os.path.join(self.dir, "y.yaml"), "_timeout:=1.0"],
                             stdout=subprocess.PIPE, stderr=subprocess.STDOUT, timeout=20.0, universal_newlines=True)
        self.assertNotEqual(res.returncode, 0)
        self.assertIn("no map received within ~timeout", res.stdout)


if __name__ == "__main__":
    rospy.init_node("map_saver_test")
    rostest.rosrun("mbot_mapping", "map_saver", MapSaverTest)

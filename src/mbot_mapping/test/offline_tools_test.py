#!/usr/bin/env python3
"""Offline tools on recorded data (run under rostest for its environment; no node is tested):
 - mrpt_crosscheck on bags/maze_turns.bag: our grid and MRPT's COccupancyGridMap2D from the
   same scans and the same per-beam (de-skewed) poses agree on >= 99 % of the cells both
   observed (measured 99.97 %), and still >= 93 % with one pose per scan, where the skewed
   scans leave near-ties on the walls (measured 95.0 %); our map's occupied-cell IoU against
   the simulator's world map is >= 0.7 at 0.05 m (measured 0.874), MRPT's de-skewed one too;
   de-skew raises our IoU by at least 0.08 (measured 0.713 -> 0.874).
 - map_from_bag with --pose-tf map gives the same map quality as with the pose topic.
 - the bag tools' mapping options are mapping_node's parameters: --params config/mapping_node.yaml
   and the same values as flags named as the parameters (--hit_odds, --deskew, ...) give the
   default map; --deskew false makes the walls less sharp; an unknown key in the file and an old
   flag name (--hit) are errors naming them.
 - rawlog_to_bag on MRPT's simul.rawlog + ground truth, then map_from_bag: with ground truth
   >= 90 % of all hits re-projected onto the final map land on occupied cells (sharp walls),
   with the dataset's noisy odometry at least 0.25 fewer.
 - convert_map round trips the world map .yaml -> .map -> .yaml with identical classes."""
import json
import os
import subprocess
import tempfile
import unittest

import rospkg
import rostest

RAWLOG_DIR = "/usr/share/mrpt/datasets/graphslam-engine-demos/action_observations_map"


def tool(*args, timeout=300):
    out = subprocess.run(["rosrun", "mbot_mapping"] + list(args), stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                         timeout=timeout, universal_newlines=True)
    if out.returncode != 0:
        raise AssertionError("%s failed (%d): %s" % (" ".join(args), out.returncode, out.stderr[-2000:]))
    return out.stdout


def tool_error(*args, timeout=120):
    out = subprocess.run(["rosrun", "mbot_mapping"] + list(args), stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                         timeout=timeout, universal_newlines=True)
    if out.returncode == 0:
        raise AssertionError("%s succeeded, expected an error" % " ".join(args))
    return out.stderr


def last_json(text):
    return json.loads([l for l in text.splitlines() if l.startswith("{")][-1])


class OfflineToolsTest(unittest.TestCase):
    def setUp(self):
        self.bags = os.path.join(rospkg.RosPack().get_path("mbot_mapping"), "..", "..", "bags")
        self.bag = os.path.join(self.bags, "maze_turns.bag")
        self.world = os.path.join(self.bags, "maze_world.yaml")
        self.dir = tempfile.mkdtemp()

    def test_mrpt_crosscheck(self):
        r = last_json(tool("mrpt_crosscheck", "--bag", self.bag, "--pose-topic", "/ground_truth/odom",
                           "--world", self.world))
        print("mrpt_crosscheck:", json.dumps(r))
        self.assertGreater(r["scans"], 600)
        self.assertGreaterEqual(r["ours_vs_mrpt_deskewed"]["class_agreement"], 0.99)
        self.assertGreaterEqual(r["ours_vs_mrpt_deskewed"]["occupied_iou"], 0.95)
        self.assertGreaterEqual(r["ours_vs_mrpt"]["class_agreement"], 0.93)
        self.assertGreaterEqual(r["mrpt_deskewed_vs_world"]["occupied_iou"], 0.7)
        self.assertGreaterEqual(r["ours_deskewed_vs_world"]["occupied_iou"], 0.7)
        self.assertGreaterEqual(r["ours_deskewed_vs_world"]["class_agreement"], 0.95)
        self.assertGreaterEqual(r["ours_deskewed_vs_world"]["occupied_iou"], r["ours_vs_world"]["occupied_iou"] + 0.08)

    def test_map_from_bag_tf_and_topic(self):
        for name, args in (("topic", ["--pose-topic", "/ground_truth/odom"]), ("tf", ["--pose-tf", "map"])):
            out = os.path.join(self.dir, name + ".yaml")
            s = last_json(tool("map_from_bag", "--bag", self.bag, "--out", out, *args))
            self.assertGreater(s["scans"], 600, name)
            self.assertGreater(s["hit_consistency"], 0.98, name)
            c = json.loads(tool("compare_maps", out, self.world))
            self.assertGreaterEqual(c["occupied_iou"], 0.7, name)
            self.assertGreaterEqual(c["class_agreement"], 0.95, name)

    def test_map_from_bag_params_and_flags(self):
        cfg = os.path.join(rospkg.RosPack().get_path("mbot_mapping"), "config", "mapping_node.yaml")
        out = os.path.join(self.dir, "p.yaml")
        base = last_json(tool("map_from_bag", "--bag", self.bag, "--out", out))
        self.assertEqual(last_json(tool("map_from_bag", "--bag", self.bag, "--out", out, "--params", cfg)), base)
        flags = ["--resolution", "0.05", "--max_range", "5.5", "--hit_odds", "3", "--miss_odds", "1",
                 "--ray_method", "bresenham", "--step_cells", "0.5", "--deskew", "true", "--inf_clears", "false"]
        self.assertEqual(last_json(tool("map_from_bag", "--bag", self.bag, "--out", out, *flags)), base)
        skewed = last_json(tool("map_from_bag", "--bag", self.bag, "--out", out, "--deskew", "false"))
        print("hit consistency: de-skew on %.4f, off %.4f" % (base["hit_consistency"], skewed["hit_consistency"]))
        self.assertLessEqual(skewed["hit_consistency"], base["hit_consistency"] - 0.03)  # measured 0.997 / 0.925
        bad = os.path.join(self.dir, "bad.yaml")
        with open(bad, "w") as f:
            f.write("hit_odds: 3\nhit: 3\n")
        self.assertIn("unknown parameter 'hit'", tool_error("map_from_bag", "--bag", self.bag, "--out", out,
                                                            "--params", bad))
        self.assertIn("unknown option --hit", tool_error("map_from_bag", "--bag", self.bag, "--out", out,
                                                         "--hit", "3"))
        self.assertIn("hit_odds must be in [1, 127]", tool_error("mrpt_crosscheck", "--bag", self.bag,
                                                                 "--hit_odds", "0"))
        self.assertIn("unknown parameter", tool_error("convert_map", self.world, out, "--params", bad))

    def test_rawlog_to_bag_and_map(self):
        bag = os.path.join(self.dir, "simul.bag")
        text = tool("rawlog_to_bag", os.path.join(RAWLOG_DIR, "simul.rawlog"), bag, "--ground-truth",
                    os.path.join(RAWLOG_DIR, "simul.rawlog.GT.txt"))
        self.assertIn("1733 scans", text)
        gt = last_json(tool("map_from_bag", "--bag", bag, "--out", os.path.join(self.dir, "gt.yaml"),
                            "--pose-topic", "/ground_truth/odom"))
        odo = last_json(tool("map_from_bag", "--bag", bag, "--out", os.path.join(self.dir, "odo.yaml"),
                             "--pose-topic", "/odom"))
        print("simul.rawlog hit consistency: ground truth %.4f, odometry %.4f" % (gt["hit_consistency"],
                                                                               odo["hit_consistency"]))
        self.assertEqual(gt["scans"], 1733)
        self.assertGreaterEqual(gt["hit_consistency"], 0.90)
        self.assertLessEqual(odo["hit_consistency"], gt["hit_consistency"] - 0.25)
        tf = last_json(tool("map_from_bag", "--bag", bag, "--out", os.path.join(self.dir, "tf.yaml"),
                            "--pose-tf", "odom"))
        self.assertAlmostEqual(tf["hit_consistency"], odo["hit_consistency"], delta=0.01)

    def test_convert_map_round_trip(self):
        m = os.path.join(self.dir, "world.map")
        y = os.path.join(self.dir, "back.yaml")
        tool("convert_map", self.world, m)
        tool("convert_map", m, y, "--params", os.path.join(rospkg.RosPack().get_path("mbot_mapping"), "config",
                                                              "map_saver.yaml"), "--occupied_thresh", "0.65")
        c = json.loads(tool("compare_maps", self.world, y))
        self.assertEqual(c["occupied_iou"], 1)
        self.assertEqual(c["class_agreement"], 1)
        self.assertEqual(c["resolution"], 0.01)


if __name__ == "__main__":
    rostest.rosrun("mbot_mapping", "offline_tools", OfflineToolsTest)

#!/usr/bin/env python3
"""rostest for map_server: the latched map, map_metadata and static_map match the served file
(the simulator's maze world, 342 x 342 at 0.01 m), and its diagnostics say so; a BotLab .map file is served with the right
values; corrupt files, a rotated map and a missing ~map_file stop the node with an error naming the
problem."""
import os
import subprocess
import tempfile
import unittest

import rospkg
import rospy
import rostest
from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus
from nav_msgs.msg import MapMetaData, OccupancyGrid
from nav_msgs.srv import GetMap


def read_pgm(path):
    with open(path, "rb") as f:
        data = f.read()
    parts = data.split(b"\n", 4)  # P5, comment, size, maxval, pixels (as written by our saver)
    w, h = map(int, parts[2].split())
    return w, h, data[len(data) - w * h:]


class MapServerTest(unittest.TestCase):
    def setUp(self):
        self.bags = os.path.join(rospkg.RosPack().get_path("mbot_mapping"), "..", "..", "bags")

    def test_latched_map_metadata_and_service(self):
        msg = rospy.wait_for_message("map", OccupancyGrid, timeout=20.0)
        meta = rospy.wait_for_message("map_metadata", MapMetaData, timeout=5.0)
        self.assertEqual(msg.header.frame_id, "map")
        self.assertEqual((msg.info.width, msg.info.height), (342, 342))
        self.assertAlmostEqual(msg.info.resolution, 0.01, places=6)
        self.assertAlmostEqual(msg.info.origin.position.x, -0.505, places=6)
        self.assertAlmostEqual(msg.info.origin.position.y, -1.705, places=6)
        self.assertEqual((meta.width, meta.height), (342, 342))
        w, h, px = read_pgm(os.path.join(self.bags, "maze_world.pgm"))
        # Pixel (row r from the top) -> data row h-1-r; black = 100, white = 0.
        black = sum(1 for b in px if b == 0)
        self.assertEqual(sum(1 for v in msg.data if v == 100), black)
        self.assertEqual(sum(1 for v in msg.data if v == 0), w * h - black)
        for r, c in ((0, 0), (20, 20), (171, 171), (341, 100)):
            expect = 100 if px[r * w + c] == 0 else 0
            self.assertEqual(msg.data[(h - 1 - r) * w + c], expect, (r, c))
        rospy.wait_for_service("static_map", timeout=5.0)
        res = rospy.ServiceProxy("static_map", GetMap)()
        self.assertEqual(res.map.data, msg.data)
        self.assertEqual(res.map.info.width, 342)
        # diagnostics: OK, serving the file, with the request counted.
        st = None
        end = rospy.Time.now() + rospy.Duration(5.0)
        while st is None and rospy.Time.now() < end:
            a = rospy.wait_for_message("/diagnostics", DiagnosticArray, timeout=5.0)
            st = next((x for x in a.status if x.name.endswith(": map")), None)
        self.assertIsNotNone(st, "no map_server diagnostics")
        self.assertEqual(st.level, DiagnosticStatus.OK)
        self.assertIn("maze_world.yaml", st.message)
        values = {kv.key: kv.value for kv in st.values}
        self.assertEqual(values["size cells"], "342 x 342")
        self.assertGreaterEqual(int(values["static_map requests"]), 1)

    def run_node(self, name, *params, timeout=20.0):
        cmd = ["rosrun", "mbot_mapping", "map_server", "__name:=" + name, "__ns:=/" + name] + list(params)
        return subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, timeout=timeout,
                              universal_newlines=True)

    def test_botlab_map_file(self):
        d = tempfile.mkdtemp()
        path = os.path.join(d, "small.map")
        with open(path, "w") as f:
            f.write("1.0 -2.0 3 2 0.1\n127 -5 0\n-128 1 -1\n")
        proc = subprocess.Popen(["rosrun", "mbot_mapping", "map_server", "__name:=botlab", "__ns:=/botlab",
                                 "_map_file:=" + path, "_frame_id:=world"])
        try:
            msg = rospy.wait_for_message("/botlab/map", OccupancyGrid, timeout=20.0)
        finally:
            proc.terminate()
            proc.wait(10)
        self.assertEqual(msg.header.frame_id, "world")
        self.assertEqual((msg.info.width, msg.info.height), (3, 2))
        self.assertAlmostEqual(msg.info.origin.position.x, 1.0)
        self.assertAlmostEqual(msg.info.origin.position.y, -2.0)
        self.assertEqual(list(msg.data), [100, 0, -1, 0, 100, 0])

    def test_corrupt_files_stop_the_node_with_a_clear_error(self):
        d = tempfile.mkdtemp()
        good = "image: m.pgm\nresolution: 0.05\norigin: [0, 0, 0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n"
        cases = {
            "missing_key.yaml": (good.replace("resolution: 0.05\n", ""), "missing required key 'resolution'"),
            "bad_number.yaml": (good.replace("0.196", "abc"), "key 'free_thresh'"),
            "no_image.yaml": (good.replace("m.pgm", "absent.pgm"), "cannot open the image"),
        }
        with open(os.path.join(d, "m.pgm"), "wb") as f:
            f.write(b"P5\n2 2\n255\n\x00\xfe\xfe\x00")
        # A rotated map is a valid map_server file but cannot be served as a grid (the grid's
        # cells would be in the wrong place): a clear error naming the file.
        cases["rotated.yaml"] = (good.replace("origin: [0, 0, 0]", "origin: [0, 0, 0.5]"), "rotated")
        for name, (text, expect) in cases.items():
            path = os.path.join(d, name)
            with open(path, "w") as f:
                f.write(text)
            out = self.run_node("bad_" + name.split(".")[0], "_map_file:=" + path)
            self.assertNotEqual(out.returncode, 0, name)
            self.assertIn(expect, out.stdout, name)
            self.assertIn(path, out.stdout, name)
        bad_map = os.path.join(d, "short.map")
        with open(bad_map, "w") as f:
            f.write("0 0 3 2 0.05\n1 2 3\n4 5\n")
        out = self.run_node("bad_botlab", "_map_file:=" + bad_map)
        self.assertNotEqual(out.returncode, 0)
        self.assertIn("expected width = 3 values, got 2", out.stdout)
        out = self.run_node("no_file")
        self.assertNotEqual(out.returncode, 0)
        self.assertIn("~map_file is required", out.stdout)


if __name__ == "__main__":
    rospy.init_node("map_server_test")
    rostest.rosrun("mbot_mapping", "map_server", MapServerTest)

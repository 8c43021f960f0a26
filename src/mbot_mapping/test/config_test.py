#!/usr/bin/env python3
"""rostest: every shipped config/*.yaml parses, every key in it is documented in the package
README's parameter tables, and the launch files put exactly the file's values on the
parameter server for the running mapping_node and map_server. (test/test_config.cpp, a gtest,
checks the files against the code defaults through the nodes' parameter tables.)"""
import os
import re
import unittest

import rospkg
import rospy
import rostest
import yaml
from nav_msgs.msg import OccupancyGrid

LAUNCH_OVERRIDES = {"mapping_node.yaml": {"pose_source", "pose_topic"}, "map_server.yaml": {"map_file", "frame_id"}}
NODES = {"mapping_node.yaml": "/mapping_out/mapping", "map_server.yaml": "/map_server"}


class ConfigTest(unittest.TestCase):
    def setUp(self):
        self.pkg = rospkg.RosPack().get_path("mbot_mapping")
        with open(os.path.join(self.pkg, "README.md")) as f:
            self.readme = f.read()

    def test_every_config_parses_is_documented_and_loaded(self):
        cfg = os.path.join(self.pkg, "config")
        files = sorted(f for f in os.listdir(cfg) if f.endswith(".yaml"))
        self.assertEqual(files, ["map_saver.yaml", "map_server.yaml", "mapping_node.yaml"])
        for name in files:
            with open(os.path.join(cfg, name)) as f:
                data = yaml.safe_load(f)
            self.assertIsInstance(data, dict, name)
            for key, value in data.items():
                self.assertRegex(self.readme, r"\|\s*`~?%s`\s*\|" % re.escape(key), "%s: %s undocumented" % (name, key))
                if name in NODES and key not in LAUNCH_OVERRIDES.get(name, ()):
                    got = rospy.get_param(NODES[name] + "/" + key)
                    if isinstance(value, float):
                        self.assertAlmostEqual(got, value, places=9, msg=key)
                    else:
                        self.assertEqual(got, value, "%s: %s" % (name, key))

    def test_nodes_run_with_the_shipped_configs(self):
        msg = rospy.wait_for_message("/map", OccupancyGrid, timeout=20.0)  # map_server
        self.assertEqual(msg.info.width, 342)
        msg = rospy.wait_for_message("/mapping_out/map", OccupancyGrid, timeout=20.0)  # mapping_node, no scans yet
        self.assertEqual((msg.info.width, msg.info.height), (200, 200))
        self.assertTrue(all(v == -1 for v in msg.data))


if __name__ == "__main__":
    rospy.init_node("config_test")
    rostest.rosrun("mbot_mapping", "configs", ConfigTest)

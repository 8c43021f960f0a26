#!/usr/bin/env python3
"""rostest for mapping_node on bags/maze_turns.bag (played with --clock): two mapping nodes,
one taking poses from tf (map -> odom -> base_link, map -> odom from ground truth) and one from
ground_truth/odom, must each build a map whose occupied cells match the simulator's world
(occupied-cell IoU >= 0.7 at 0.05 m, class agreement >= 0.95 over cells both observed); the
save_map service writes it; malformed scans and a NaN pose sent before the bag are dropped
without stopping the nodes; each node's diagnostics count the scans it inserted and the three
malformed ones it dropped, and end OK; an invalid parameter stops a node with an error naming it."""
import json
import os
import subprocess
import tempfile
import time
import unittest

import rosbag
import rospkg
import rospy
import rostest
from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus
from nav_msgs.msg import OccupancyGrid, Odometry
from rosgraph_msgs.msg import Clock
from sensor_msgs.msg import LaserScan
from std_srvs.srv import Trigger



def compare(a, b):
    out = subprocess.run(["rosrun", "mbot_mapping", "compare_maps", a, b], stdout=subprocess.PIPE, check=True,
                         universal_newlines=True, timeout=60)
    return json.loads(out.stdout)


class MappingNodeTest(unittest.TestCase):
    def setUp(self):
        bags = os.path.join(rospkg.RosPack().get_path("mbot_mapping"), "..", "..", "bags")
        self.world = os.path.join(bags, "maze_world.yaml")
        with rosbag.Bag(os.path.join(bags, "maze_turns.bag")) as b:
            self.bag_end = b.get_end_time()

    def test_maps_from_tf_and_from_topic(self):
        diag = []
        rospy.Subscriber("/diagnostics", DiagnosticArray, diag.append, queue_size=100)
        # Malformed scans before the bag starts: empty, NaN increment, NaN time increment.
        pub = rospy.Publisher("/scan", LaserScan, queue_size=10)
        deadline = time.time() + 10.0
        while pub.get_num_connections() < 2 and time.time() < deadline:
            time.sleep(0.1)
        for bad in (LaserScan(), LaserScan(angle_increment=float("nan"), ranges=[1.0] * 10),
                    LaserScan(angle_increment=0.1, time_increment=float("nan"), ranges=[1.0] * 10)):
            bad.header.frame_id = "laser"
            pub.publish(bad)
        # A NaN pose for the topic-mode node: ignored with a warning.
        odom_pub = rospy.Publisher("/ground_truth/odom", Odometry, queue_size=10)
        deadline = time.time() + 10.0
        while odom_pub.get_num_connections() < 1 and time.time() < deadline:
            time.sleep(0.1)
        nan = Odometry()
        nan.header.frame_id = "map"
        nan.pose.pose.position.x = float("nan")
        nan.pose.pose.orientation.w = 1.0
        odom_pub.publish(nan)
        # Wait until the bag has played to its end (sim time from the bag's /clock).
        last = 0.0
        deadline = time.time() + 150.0
        while time.time() < deadline:
            try:
                last = rospy.wait_for_message("/clock", Clock, timeout=5.0).clock.to_sec()
            except rospy.ROSException:
                if last > 0:
                    break  # the bag has ended
                continue
            if last >= self.bag_end - 0.5:
                break
        self.assertGreater(last, self.bag_end - 2.0, "the bag did not play to its end")
        time.sleep(1.5)  # wall time: the sim clock stops with the bag
        d = tempfile.mkdtemp()
        for ns in ("via_tf", "via_topic"):
            msg = rospy.wait_for_message("/%s/map" % ns, OccupancyGrid, timeout=30.0)
            self.assertEqual(msg.header.frame_id, "map")
            self.assertAlmostEqual(msg.info.resolution, 0.05, places=6)
            self.assertGreater(sum(1 for v in msg.data if v == 100), 500, ns)
            path = os.path.join(d, ns + ".yaml")
            rospy.set_param("/%s/mapping/save_path" % ns, path)
            rospy.wait_for_service("/%s/save_map" % ns, timeout=10.0)
            res = rospy.ServiceProxy("/%s/save_map" % ns, Trigger)()
            self.assertTrue(res.success, res.message)
            self.assertTrue(os.path.exists(path))
            m = compare(path, self.world)
            print("mapping_node (%s) vs world: %s" % (ns, json.dumps(m)))
            self.assertGreaterEqual(m["occupied_iou"], 0.7, ns)
            self.assertGreaterEqual(m["class_agreement"], 0.95, ns)
        time.sleep(1.5)  # one more diagnostics round after the bag
        for ns in ("via_tf", "via_topic"):
            sts = [x for a in diag for x in a.status if ns in x.name and x.name.endswith(": mapping")]
            self.assertTrue(sts, "no diagnostics of %s" % ns)
            v = {kv.key: kv.value for kv in sts[-1].values}
            print("%s diagnostics: %s %s %s" % (ns, sts[-1].level, sts[-1].message, v))
            self.assertEqual(sts[-1].level, DiagnosticStatus.OK, ns)
            self.assertGreater(int(v["scans inserted"]), 300, ns)
            self.assertEqual(int(v["scans dropped (unusable)"]), 3, ns)
        # Saving to an unwritable path fails cleanly and the node keeps serving.
        rospy.set_param("/via_tf/mapping/save_path", "/nonexistent_dir/x.yaml")
        res = rospy.ServiceProxy("/via_tf/save_map", Trigger)()
        self.assertFalse(res.success)
        self.assertIn("cannot write", res.message)
        rospy.wait_for_message("/via_tf/map", OccupancyGrid, timeout=10.0)

    def test_invalid_parameter_stops_the_node(self):
        for i, (param, expect) in enumerate((("_hit_odds:=0", "hit_odds must be in [1, 127]"),
                              ("_pose_source:=gps", "~pose_source must be tf or topic"),
                              ("_publish_rate:=-1", "~publish_rate must be in (0, 100]"))):
            # A fresh name per run: _name:=value parameters stay on the server.
            name = "bad%d" % i
            out = subprocess.run(["rosrun", "mbot_mapping", "mapping_node", "__name:=" + name, "__ns:=/" + name, param],
                                 stdout=subprocess.PIPE, stderr=subprocess.STDOUT, timeout=30,
                                 universal_newlines=True)
            self.assertNotEqual(out.returncode, 0, param)
            self.assertIn(expect, out.stdout, param)


if __name__ == "__main__":
    rospy.init_node("mapping_test")
    rostest.rosrun("mbot_mapping", "mapping_node", MappingNodeTest)

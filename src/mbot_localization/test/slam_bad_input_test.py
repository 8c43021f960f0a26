#!/usr/bin/env python3
"""slam_node with bad input; this test owns /clock (use_sim_time), tf and the scans (ray cast in
the 4 m x 3 m room of mcl_bad_input_test.py).
 - good scans: the latched map arrives with the room's walls, poses are finite and follow the
   robot (the map frame starts at the first odometry pose) within 5 cm;
 - NaN / +Inf / empty scans, 90 and 720 beams, non-finite angle fields: the node keeps running;
 - scans alternating between 180 and 181 beams over the front half (a real log's mix): the
   poses keep following the robot within 5 cm;
 - `diagnostics` reports the run's health (graph nodes, closures, weak matches) at level OK;
 - time going backwards by 30 s: map and filter are cleared (save_map reports the count of
   graph nodes in the map starting again from one or two) and SLAM continues."""
import math
import os
import re
import sys
import tempfile
import time
import unittest

import rospy
import rostest
from diagnostic_msgs.msg import DiagnosticArray
from geometry_msgs.msg import PoseWithCovarianceStamped
from nav_msgs.msg import OccupancyGrid
from std_srvs.srv import Trigger

# The room, the clock / tf / scan driver and the pose checks of mcl_bad_input_test.py (imported
# from the source directory: devel/lib only holds a relay script of that name).
sys.path.insert(0, os.path.dirname(os.path.realpath(__file__)))
import mcl_bad_input_test as room  # noqa: E402


class SlamBadInputTest(room.BadInputTest):
    def setUp(self):
        rospy.init_node("slam_bad_input_test")
        self.clock = rospy.Publisher("/clock", room.Clock, queue_size=10)
        self.tf = rospy.Publisher("/tf", room.TFMessage, queue_size=50)
        self.tf_static = rospy.Publisher("/tf_static", room.TFMessage, queue_size=1, latch=True)
        self.scan = rospy.Publisher("scan", room.LaserScan, queue_size=10)
        self.poses, self.maps = [], []
        rospy.Subscriber("pose", PoseWithCovarianceStamped, lambda m: self.poses.append(m), queue_size=100)
        rospy.Subscriber("map", OccupancyGrid, lambda m: self.maps.append(m), queue_size=5)
        self.diagnostics = []
        rospy.Subscriber("/diagnostics", DiagnosticArray, lambda m: self.diagnostics.append(m), queue_size=20)
        self.t = 100.0
        self.x0 = 1.0
        self.t_drive0 = 100.0

    def scans_in_map(self):
        path = os.path.join(tempfile.mkdtemp(), "m.yaml")
        rospy.set_param("/slam_node/save_path", path)
        res = rospy.ServiceProxy("save_map", Trigger)()
        self.assertTrue(res.success, res.message)
        self.assertTrue(os.path.exists(path))
        return int(re.search(r"map of (\d+) scans", res.message).group(1))

    def test_bad_input(self):
        static = room.TransformStamped()
        static.header.frame_id, static.child_frame_id = "base_link", "laser"
        static.transform.rotation.w = 1.0
        self.tf_static.publish(room.TFMessage(transforms=[static]))
        time.sleep(1.0)
        self.tick(60)
        time.sleep(0.5)
        self.assertTrue(self.maps, "no map")
        occupied = sum(1 for v in self.maps[-1].data if v > 50)
        self.assertGreater(occupied, 100)
        self.check_poses(100.5)
        for kind in ("nan", "inf", "empty", "beams90", "beams720", "mixed", "badangle"):
            since = self.t
            self.tick(8, kind)
            self.tick(8)
            self.check_poses(since)
        since = self.t
        self.tick(40, "sick180")
        self.check_poses(since + 0.2)
        # The health on /diagnostics (1 Hz of wall time): one report made after these scans.
        self.tick(24)
        n = len(self.diagnostics)
        end = time.time() + 3.0
        while time.time() < end and not any(st.name.endswith(": SLAM") for a in self.diagnostics[n:] for st in a.status):
            time.sleep(0.05)
        statuses = [st for a in self.diagnostics[n:] for st in a.status if st.name.endswith(": SLAM")]
        self.assertTrue(statuses, "no SLAM status on diagnostics")
        last = statuses[-1]
        values = {kv.key: kv.value for kv in last.values}
        rospy.loginfo("diagnostics: level %d '%s' %s", last.level, last.message, values)
        self.assertEqual(last.level, 0, last.message)
        self.assertGreaterEqual(int(values["graph nodes"]), 4)
        self.assertGreater(int(values["scored scans"]), 20)
        self.assertIn("beam_stride", values["sensor"])
        rospy.wait_for_service("save_map", 10.0)
        before = self.scans_in_map()
        # Graph SLAM puts one node per 0.2 m into the map: 0.86 m driven so far.
        self.assertGreaterEqual(before, 4)
        # Time goes back by 30 s and the robot is back at its start (a bag loop).
        n_poses = len(self.poses)
        self.t -= 30.0
        self.t_drive0 = self.t
        self.tick(12)
        time.sleep(0.5)
        after = self.scans_in_map()
        rospy.loginfo("scans in the map: %d before the time jump, %d after", before, after)
        self.assertLessEqual(after, 2)  # 0.06 m since the jump
        since = self.t
        self.tick(20)
        self.check_poses(since + 0.2, n_poses)


if __name__ == "__main__":
    rostest.rosrun("mbot_localization", "slam_bad_input", SlamBadInputTest)

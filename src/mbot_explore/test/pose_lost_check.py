#!/usr/bin/env python3
"""rostest: explore_node when its localization dies. The test itself publishes the robot pose
(tf map -> base_link, 20 Hz) and a map, starts the exploration, then stops publishing the pose
(as a crashed slam_node would): explore_node must stop the robot (zero cmd_vel) and end FAILED
"no robot pose" within pose_timeout + localization_grace (+1 s), not wait for stuck_timeout;
its diagnostics go from OK IN_PROGRESS to ERROR "FAILED: ... no robot pose ..."."""
import os
import sys
import threading
import time
import unittest

import rospy
import rostest
import tf2_ros
from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus
from geometry_msgs.msg import Twist
from mbot_msgs.msg import ExplorationStatus
from nav_msgs.msg import OccupancyGrid
from std_srvs.srv import Trigger

sys.path.insert(0, os.path.dirname(os.path.realpath(__file__)))  # the source dir (catkin relays exec it)
from nodes_check import robot_pose, room_map  # noqa: E402


class PoseLostCheck(unittest.TestCase):
    def test_localization_dies(self):
        st = {"status": None, "cmds": []}
        rospy.Subscriber("exploration_status", ExplorationStatus, lambda m: st.update(status=m))
        rospy.Subscriber("cmd_vel", Twist, lambda m: st["cmds"].append(m))
        diag = []
        rospy.Subscriber("/diagnostics", DiagnosticArray, diag.append)

        def exploration_diag(since):
            end = time.time() + 3.0
            while time.time() < end:
                sts = [x for a in diag[since:] for x in a.status if x.name.endswith(": exploration")]
                if sts:
                    return sts[-1]
                time.sleep(0.1)
            self.fail("no exploration diagnostics")
        map_pub = rospy.Publisher("map", OccupancyGrid, queue_size=1, latch=True)
        br = tf2_ros.TransformBroadcaster()
        alive = {"on": True}

        def publish_pose():
            r = rospy.Rate(20)
            while not rospy.is_shutdown() and alive["on"]:
                br.sendTransform(robot_pose())
                r.sleep()

        threading.Thread(target=publish_pose, daemon=True).start()
        rospy.wait_for_service("explore/start", 20.0)
        map_pub.publish(room_map())
        start = rospy.ServiceProxy("explore/start", Trigger)
        end = time.time() + 10.0
        r = start()
        while not r.success and time.time() < end:
            time.sleep(0.2)
            r = start()
        self.assertTrue(r.success, r.message)
        time.sleep(1.0)
        self.assertEqual(st["status"].state, ExplorationStatus.IN_PROGRESS)
        d = exploration_diag(len(diag))
        self.assertEqual((d.level, d.message), (DiagnosticStatus.OK, "IN_PROGRESS"))

        grace = rospy.get_param("explore/localization_grace")
        timeout = rospy.get_param("explore/pose_timeout")
        alive["on"] = False  # the localization dies
        t0 = time.time()
        end = t0 + timeout + grace + 3.0
        while time.time() < end and st["status"].state != ExplorationStatus.FAILED:
            time.sleep(0.05)
        took = time.time() - t0
        self.assertEqual(st["status"].state, ExplorationStatus.FAILED, "not FAILED %.1f s after the pose stopped" % took)
        self.assertIn("no robot pose", st["status"].reason)
        self.assertLess(took, timeout + grace + 1.0)
        self.assertGreater(took, grace)  # the grace was granted
        self.assertTrue(st["cmds"] and st["cmds"][-1].linear.x == 0.0 and st["cmds"][-1].angular.z == 0.0,
                        "the robot was not stopped")
        d = exploration_diag(len(diag))
        self.assertEqual(d.level, DiagnosticStatus.ERROR)
        self.assertIn("FAILED", d.message)
        self.assertIn("no robot pose", d.message)


if __name__ == "__main__":
    rospy.init_node("pose_lost_check")
    rostest.rosrun("mbot_explore", "pose_lost_check", PoseLostCheck, sys.argv)

#!/usr/bin/env python3
"""rostest for explore_node's interface without a simulator: IDLE with autostart off,
explore/start refused without a (valid) map, rotated / wrong-frame / wrong-size maps ignored,
start with a valid map -> IN_PROGRESS with frontiers and markers, a missing plan_path does not
blacklist the target, explore/stop -> IDLE with an empty plan and a zero cmd_vel. The robot
stands still at (0.5, 0.5) in `map`: this test publishes that transform itself."""
import sys
import time
import unittest

import rospy
import rostest
import tf2_ros
from geometry_msgs.msg import TransformStamped, Twist
from mbot_msgs.msg import ExplorationStatus
from nav_msgs.msg import OccupancyGrid, Path
from std_srvs.srv import Trigger
from visualization_msgs.msg import MarkerArray


def room_map(frame="map", rotated=False, wrong_size=False):
    """A 2 m x 2 m room at 0.05 m, known for x < 1 m, unknown beyond: one frontier at x = 1 m."""
    m = OccupancyGrid()
    m.header.frame_id = frame
    m.header.stamp = rospy.Time.now()
    m.info.resolution = 0.05
    m.info.width = m.info.height = 40
    m.info.origin.orientation.w = 1.0
    if rotated:
        m.info.origin.orientation.z = 0.7071
        m.info.origin.orientation.w = 0.7071
    data = []
    for y in range(40):
        for x in range(40):
            wall = x == 0 or y == 0 or x == 39 or y == 39
            data.append(100 if wall else (0 if x < 20 else -1))
    m.data = data[:-1] if wrong_size else data
    return m


def robot_pose():
    """tf map -> base_link with the robot at (0.5, 0.5) in the room of room_map(), stamped now."""
    t = TransformStamped()
    t.header.stamp = rospy.Time.now()
    t.header.frame_id = "map"
    t.child_frame_id = "base_link"
    t.transform.translation.x = t.transform.translation.y = 0.5
    t.transform.rotation.w = 1.0
    return t


class NodesCheck(unittest.TestCase):
    def wait(self, cond, timeout=5.0):
        end = time.time() + timeout
        while time.time() < end and not rospy.is_shutdown():
            if cond():
                return True
            time.sleep(0.05)
        return cond()

    def test_interface(self):
        tf_pub = tf2_ros.StaticTransformBroadcaster()
        tf_pub.sendTransform(robot_pose())
        st = {"status": None, "plans": [], "cmds": [], "markers": None}
        rospy.Subscriber("exploration_status", ExplorationStatus, lambda m: st.update(status=m))
        rospy.Subscriber("plan", Path, lambda m: st["plans"].append(m))
        rospy.Subscriber("cmd_vel", Twist, lambda m: st["cmds"].append(m))
        rospy.Subscriber("frontiers", MarkerArray, lambda m: st.update(markers=m))
        map_pub = rospy.Publisher("map", OccupancyGrid, queue_size=1, latch=True)
        rospy.wait_for_service("explore/start", 20.0)
        start = rospy.ServiceProxy("explore/start", Trigger)
        stop = rospy.ServiceProxy("explore/stop", Trigger)
        self.assertTrue(self.wait(lambda: st["status"] is not None, 10.0), "no exploration_status")
        self.assertEqual(st["status"].state, ExplorationStatus.IDLE)

        r = start()
        self.assertFalse(r.success)
        self.assertIn("no map", r.message)
        for bad in (room_map(rotated=True), room_map(frame="odom"), room_map(wrong_size=True)):
            map_pub.publish(bad)
            time.sleep(0.5)
            r = start()
            self.assertFalse(r.success, "a bad map was accepted")
            self.assertIn("no map", r.message)

        map_pub.publish(room_map())
        self.assertTrue(self.wait(lambda: st["status"].frontier_count > 0, 5.0), "no frontier counted")
        r = start()
        self.assertTrue(r.success, r.message)
        self.assertTrue(self.wait(lambda: st["status"].state == ExplorationStatus.IN_PROGRESS, 3.0))
        self.assertFalse(start().success)  # already running
        self.assertTrue(self.wait(lambda: st["markers"] is not None and any(
            m.ns == "frontier_cells" and len(m.points) > 0 for m in st["markers"].markers), 5.0), "no frontier markers")
        time.sleep(2.0)  # several decision cycles without planner_node
        self.assertEqual(st["status"].frontiers_blacklisted, 0, "a missing plan_path blacklisted the target")
        self.assertEqual(st["status"].state, ExplorationStatus.IN_PROGRESS)

        n_plans, n_cmds = len(st["plans"]), len(st["cmds"])
        r = stop()
        self.assertTrue(r.success)
        self.assertTrue(self.wait(lambda: st["status"].state == ExplorationStatus.IDLE, 0.5), "not IDLE within 0.5 s")
        self.assertTrue(self.wait(lambda: len(st["plans"]) > n_plans and len(st["plans"][-1].poses) == 0, 0.5),
                        "no empty plan on stop")
        self.assertTrue(self.wait(lambda: len(st["cmds"]) > n_cmds and st["cmds"][-1].linear.x == 0.0
                                  and st["cmds"][-1].angular.z == 0.0, 0.5), "no zero cmd_vel on stop")
        self.assertIn("stopped", st["status"].reason)


if __name__ == "__main__":
    rospy.init_node("nodes_check")
    rostest.rosrun("mbot_explore", "nodes_check", NodesCheck, sys.argv)

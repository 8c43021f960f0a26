#!/usr/bin/env python3
"""rostest checker for one launch mode (robot.launch / sim.launch mode:=...): every node in
~nodes is registered with the master and answers (rosnode ping), every topic in ~topics
delivers a message within ~timeout, every "parent child" pair in ~transforms is in tf, and,
with ~goal [x, y] (navigation), the goal sent on move_base_simple/goal is planned (`plan`) and
driven to: the ground truth ends within ~goal_tolerance of it. With ~status_topic and
~status_states, the topic (any message with a `state` field) must reach one of the states.
With ~emulator_port (robot.launch), mbot_firmware_bridge's pty firmware emulator plays the Pico
on that port first. With ~scan_world (a map_server YAML; robot.launch lidar:=none), this node
plays the lidar: a 360-beam `scan` in frame `laser` at 8 Hz, ray-cast once in that world from
~scan_pose [x, y, theta] (the lidar's view does not follow the emulated wheels), for the modes
that need scans."""
import math
import threading
import time
import unittest

import rosnode
import rospy
import rostest
import tf2_ros
from geometry_msgs.msg import PoseStamped
from nav_msgs.msg import Odometry, Path
from rospy.msg import AnyMsg
from sensor_msgs.msg import LaserScan

from mbot_common import pose_from_msg


def cast_scan(world_yaml, pose, beams=360, range_max=12.0):
    """Ranges [m] of `beams` rays from `pose` (x, y, theta) to the first occupied cell of a
    map_server map (steps of half a cell; inf when nothing is hit within range_max)."""
    from mbot_bringup.exploration_report import read_map_pgm_yaml
    img, res, origin = read_map_pgm_yaml(world_yaml)
    h, w = img.shape
    occupied = img < 128  # dark = occupied (negate 0)
    ranges = []
    for i in range(beams):
        a = pose[2] + 2.0 * math.pi * i / beams
        c, s = math.cos(a), math.sin(a)
        r, hit = 0.0, float("inf")
        while r < range_max:
            col = int(math.floor((pose[0] + r * c - origin[0]) / res))
            row = h - 1 - int(math.floor((pose[1] + r * s - origin[1]) / res))
            if not (0 <= col < w and 0 <= row < h):
                break
            if occupied[row, col]:
                hit = r
                break
            r += 0.5 * res
        ranges.append(hit)
    return ranges


def play_lidar(world_yaml, pose, stop):
    """Publishes the ray-cast scan on `scan` at 8 Hz until `stop` is set."""
    ranges = cast_scan(world_yaml, pose)
    pub = rospy.Publisher("scan", LaserScan, queue_size=2)
    while not stop.is_set() and not rospy.is_shutdown():
        m = LaserScan()
        m.header.stamp = rospy.Time.now()
        m.header.frame_id = "laser"
        m.angle_min, m.angle_increment = 0.0, 2.0 * math.pi / len(ranges)
        m.angle_max = m.angle_min + m.angle_increment * (len(ranges) - 1)
        m.scan_time = 0.125
        m.range_min, m.range_max = 0.15, 12.0
        m.ranges = ranges
        pub.publish(m)
        time.sleep(0.125)


def wait_for(pred, timeout, period=0.1):
    deadline = time.time() + timeout
    while time.time() < deadline and not rospy.is_shutdown():
        if pred():
            return True
        time.sleep(period)
    return pred()


class ModeCheck(unittest.TestCase):
    def test_mode(self):
        timeout = float(rospy.get_param("~timeout", 60.0))
        nodes = rospy.get_param("~nodes", [])
        topics = rospy.get_param("~topics", [])
        transforms = rospy.get_param("~transforms", [])
        goal = rospy.get_param("~goal", [])
        tol = float(rospy.get_param("~goal_tolerance", 0.15))
        status_topic = rospy.get_param("~status_topic", "")
        status_states = rospy.get_param("~status_states", [])
        if rospy.get_param("~emulator_port", ""):
            from mbot_firmware_emulator import FirmwareEmulator
            self.emu = FirmwareEmulator(rospy.get_param("~emulator_port"), rate=100.0)
            self.emu.start()
            self.addCleanup(self.emu.stop)
        if rospy.get_param("~scan_world", ""):
            stop = threading.Event()
            lidar = threading.Thread(target=play_lidar, daemon=True,
                                     args=(rospy.get_param("~scan_world"), rospy.get_param("~scan_pose", [0.0, 0.0, 0.0]), stop))
            lidar.start()
            self.addCleanup(stop.set)

        got = {t: 0 for t in topics}
        subs = [rospy.Subscriber(t, AnyMsg, lambda m, t=t: got.__setitem__(t, got[t] + 1), queue_size=5)
                for t in topics]  # noqa: F841
        for n in nodes:
            self.assertTrue(wait_for(lambda: rosnode.rosnode_ping(n, max_count=1, verbose=False), timeout, 0.5),
                            "node %s is not alive" % n)
        self.assertTrue(wait_for(lambda: all(got.values()), timeout),
                        "no message on %s" % [t for t, c in got.items() if not c])
        if transforms:
            buf = tf2_ros.Buffer()
            listener = tf2_ros.TransformListener(buf)  # noqa: F841

            def have(pair):
                parent, child = pair.split()
                return buf.can_transform(parent, child, rospy.Time(0))
            for pair in transforms:
                self.assertTrue(wait_for(lambda: have(pair), timeout), "no tf %s" % pair)
        if status_topic:
            import rostopic
            name = rospy.resolve_name(status_topic)
            self.assertTrue(wait_for(lambda: rostopic.get_topic_class(name)[0] is not None, timeout),
                            "nobody publishes %s" % name)
            cls = rostopic.get_topic_class(name)[0]
            seen = []

            def on_status(m):  # the topic may already be subscribed above as AnyMsg: decode it
                seen.append((cls().deserialize(m._buff) if isinstance(m, AnyMsg) else m).state)
            rospy.Subscriber(name, cls, on_status, queue_size=20)
            self.assertTrue(wait_for(lambda: any(s in status_states for s in seen), timeout),
                            "%s never reached %s (seen %s)" % (name, status_states, sorted(set(seen))))
        if goal:
            truth = []
            plans = []
            rospy.Subscriber("ground_truth/odom", Odometry, lambda m: truth.append(pose_from_msg(m)), queue_size=5)
            rospy.Subscriber("plan", Path, lambda m: plans.append(len(m.poses)), queue_size=5)
            pub = rospy.Publisher("move_base_simple/goal", PoseStamped, queue_size=1, latch=True)
            self.assertTrue(wait_for(lambda: bool(truth), timeout), "no ground truth")
            g = PoseStamped()
            g.header.frame_id = "map"
            g.header.stamp = rospy.Time.now()
            g.pose.position.x, g.pose.position.y = float(goal[0]), float(goal[1])
            g.pose.orientation.w = 1.0
            pub.publish(g)
            self.assertTrue(wait_for(lambda: any(n > 1 for n in plans), timeout), "no plan for the goal %s" % goal)

            def near():
                x, y, _ = truth[-1]
                return math.hypot(x - goal[0], y - goal[1]) < tol
            self.assertTrue(wait_for(near, timeout), "the robot ended at %s, not within %.2f m of %s"
                            % (truth[-1][:2], tol, goal))


if __name__ == "__main__":
    rospy.init_node("mode_check")
    rostest.rosrun("mbot_bringup", "mode_check", ModeCheck)

"""The ROS side shared by the competition missions (event1_node, ...): the nodes a mission
starts and stops between its phases, following a path with the Pure Pursuit controller, the
robot's pose from tf, the ground truth and collisions of the simulator.

A mission runs on a base that publishes `scan`, `odom` and tf `odom -> base_link`
(`sim.launch mode:=none` or `robot.launch mode:=none`); the localization of each phase (SLAM
while mapping, MCL on the saved map) and the controller with the phase's speed are nodes the
mission starts itself through roslaunch's script API, so one launch file runs every phase.
"""
import math
import time
from collections import deque

import os

import rospkg
import rosparam
import rospy
import tf2_ros
from mbot_msgs.msg import FollowStatus
from nav_msgs.msg import Odometry, Path
from std_msgs.msg import Bool
from std_srvs.srv import Trigger

from mbot_common import path_message, pose_from_msg


class MissionError(RuntimeError):
    """A phase that cannot go on; the message is the report's reason."""


def wait_for(pred, timeout, period=0.05):
    """Polls `pred` (wall time) until true or `timeout`; returns its last value."""
    deadline = time.time() + timeout
    while not rospy.is_shutdown():
        if pred():
            return True
        if time.time() > deadline:
            return False
        time.sleep(period)
    return False


def package_file(package, *parts):
    return os.path.join(rospkg.RosPack().get_path(package), *parts)


def call_trigger(service, timeout=2.0):
    """True when the std_srvs/Trigger `service` exists within `timeout` and succeeds."""
    try:
        rospy.wait_for_service(service, timeout=timeout)
        return rospy.ServiceProxy(service, Trigger)().success
    except (rospy.ROSException, rospy.ServiceException):
        return False


def save_map(path):
    rospy.set_param("/slam_node/save_path", path)
    try:
        rospy.wait_for_service("save_map", timeout=10.0)
        r = rospy.ServiceProxy("save_map", Trigger)()
    except (rospy.ROSException, rospy.ServiceException) as e:
        return "save_map unavailable: %s" % e
    if not r.success or not os.path.exists(path):
        return "save_map failed: %s" % r.message
    return ""


class NodeRunner:
    """Starts and stops nodes of the mission's phases (roslaunch.scriptapi): each gets its
    parameters uploaded (YAML files first, then single values) under its name before it starts."""

    def __init__(self, log_name):
        import roslaunch
        self.log_name = log_name
        self.launch = roslaunch.scriptapi.ROSLaunch()
        self.launch.start()
        self.procs = {}

    def start(self, package, executable, name, yaml_files=(), params=None, remaps=None):
        import roslaunch
        ns = "/" + name
        for f in yaml_files:
            for values, sub in rosparam.load_file(f, default_namespace=ns):
                rosparam.upload_params(sub, values)
        for k, v in (params or {}).items():
            rospy.set_param(ns + "/" + k, v)
        node = roslaunch.core.Node(package, executable, name=name, output="screen",
                                   remap_args=list((remaps or {}).items()))
        self.procs[name] = self.launch.launch(node)
        rospy.loginfo("%s: started %s (%s/%s)", self.log_name, name, package, executable)
        return self.procs[name]

    def alive(self, name):
        p = self.procs.get(name)
        return p is not None and p.is_alive()

    def stop(self, name, timeout=10.0):
        p = self.procs.pop(name, None)
        if p is None:
            return
        p.stop()
        wait_for(lambda: not p.is_alive(), timeout)
        rospy.loginfo("%s: stopped %s", self.log_name, name)

    def stop_all(self):
        """Stops every node it started and the launcher (once; later calls do nothing)."""
        for name in list(self.procs):
            self.stop(name)
        if self.launch is not None:
            self.launch.stop()
            self.launch = None


class Follower:
    """Sends a path as `plan` and waits for the motion controller to arrive at its end."""

    def __init__(self, frame="map"):
        self.frame = frame
        self.status = None
        self.pub = rospy.Publisher("plan", Path, queue_size=1, latch=True)
        rospy.Subscriber("follow_status", FollowStatus, self._on_status, queue_size=20)
        self.moving_seen = False

    def _on_status(self, msg):
        self.status = msg
        if msg.state in (FollowStatus.TURNING, FollowStatus.TRACKING):
            self.moving_seen = True

    def follow(self, points, timeout):
        """Drives `points` ([(x, y), ...], map frame); returns the sim seconds it took. Raises
        MissionError when the controller does not arrive within `timeout` (sim s) or reports a
        stale pose for longer than 5 s."""
        self.moving_seen = False
        self.pub.publish(path_message(points, self.frame, rospy.Time.now()))
        t0 = rospy.Time.now()
        stale_since = None
        while not rospy.is_shutdown():
            s = self.status
            if self.moving_seen and s is not None and s.state == FollowStatus.ARRIVED:
                return (rospy.Time.now() - t0).to_sec()
            if s is not None and s.state == FollowStatus.STALE_POSE:
                stale_since = stale_since or time.time()
                if time.time() - stale_since > 5.0:
                    raise MissionError("the controller has no robot pose (%s)" % s.message)
            else:
                stale_since = None
            if (rospy.Time.now() - t0).to_sec() > timeout:
                raise MissionError("did not arrive within %.0f s" % timeout)
            time.sleep(0.02)
        raise MissionError("interrupted")

    def stop(self):
        self.pub.publish(path_message([], self.frame, rospy.Time.now()))


class RobotPose:
    """The robot's pose in the map frame (tf map -> base_link), latest available."""

    def __init__(self, map_frame="map", base_frame="base_link"):
        self.buf = tf2_ros.Buffer(rospy.Duration(30.0))
        self.listener = tf2_ros.TransformListener(self.buf)
        self.map_frame, self.base_frame = map_frame, base_frame

    def get(self, stamp=None):
        """(x, y, theta) or None."""
        try:
            t = self.buf.lookup_transform(self.map_frame, self.base_frame, stamp or rospy.Time(0))
        except tf2_ros.TransformException:
            return None
        return pose_from_msg(t)


class GroundTruth:
    """The simulator's ground truth and collisions (absent on the robot: `latest` stays None)."""

    def __init__(self, topic="ground_truth/odom"):
        self.recent = deque(maxlen=100)  # (stamp, pose): the last 2 s at 50 Hz (report_node.sample reads it)
        self.latest = None
        self.stamp = None
        self.first = None
        self.collisions = 0
        self._colliding = False
        rospy.Subscriber(topic, Odometry, self._on_odom, queue_size=50)
        rospy.Subscriber("ground_truth/collision", Bool, self._on_collision, queue_size=10)

    def _on_odom(self, msg):
        pose = pose_from_msg(msg)
        if not all(math.isfinite(v) for v in pose):
            return
        self.latest, self.stamp = pose, msg.header.stamp
        self.recent.append((msg.header.stamp, pose))
        if self.first is None:
            self.first = pose

    def _on_collision(self, msg):
        if msg.data and not self._colliding:
            self.collisions += 1
            rospy.logwarn("mission: collision (ground_truth/collision)")
        self._colliding = bool(msg.data)

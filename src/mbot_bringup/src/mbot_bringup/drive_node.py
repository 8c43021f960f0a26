"""The drive node behind scripts/drive_square and scripts/drive_waypoints.

Drives the robot through waypoints (default: a 1 m square, four laps) following the pose on
~pose_topic (default `odom`), records the first and last pose of every topic in
~compare_topics and of ~ground_truth_topic, stops, prints a table of each odometry's final
error against ground truth, publishes it as JSON on `~result` (latched) and returns.
"""
import json
import math

import rospy
from geometry_msgs.msg import Twist
from nav_msgs.msg import Odometry
from std_msgs.msg import String

from mbot_bringup.square import SquareDriver, odometry_error, parse_waypoints, square_waypoints


def yaw_of(q):
    return math.atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z))


def pose_of(msg):
    p = msg.pose.pose
    return (p.position.x, p.position.y, yaw_of(p.orientation))


class Recorder:
    """First and latest pose of one odometry topic."""

    def __init__(self, topic):
        self.topic = topic
        self.first = None
        self.last = None
        self.sub = rospy.Subscriber(topic, Odometry, self.callback, queue_size=50)

    def callback(self, msg):
        pose = pose_of(msg)
        if not all(math.isfinite(v) for v in pose):
            rospy.logwarn_throttle(2.0, "drive_square: non-finite pose on %s ignored", self.topic)
            return
        if self.first is None:
            self.first = pose
        self.last = pose


def main(node_name="drive_square"):
    rospy.init_node(node_name)
    side = rospy.get_param("~side", 1.0)
    laps = rospy.get_param("~laps", 4)
    speed = rospy.get_param("~speed", 0.25)
    turn_rate = rospy.get_param("~turn_rate", 1.5)
    rate_hz = rospy.get_param("~rate", 50.0)
    clockwise = rospy.get_param("~clockwise", False)
    pose_topic = rospy.get_param("~pose_topic", "odom")
    compare = rospy.get_param("~compare_topics", ["odom"])
    gt_topic = rospy.get_param("~ground_truth_topic", "ground_truth/odom")
    timeout = rospy.get_param("~timeout", 600.0)
    if side <= 0 or laps < 1 or speed <= 0 or turn_rate <= 0 or rate_hz <= 0:
        rospy.logfatal("%s: ~side, ~speed, ~turn_rate, ~rate must be > 0 and ~laps >= 1", node_name)
        return 2

    waypoints_param = rospy.get_param("~waypoints", None)
    if waypoints_param is not None:
        try:
            waypoints = parse_waypoints(waypoints_param) * laps
        except ValueError as e:
            rospy.logfatal("%s: ~waypoints is invalid: %s", node_name, e)
            return 2
        description = "%d lap(s) of %d waypoints" % (laps, len(waypoints) // laps)
    else:
        waypoints = square_waypoints(side, laps, clockwise)
        description = "%d lap(s) of a %.2f m square" % (laps, side)
    driver = SquareDriver(waypoints, speed=speed, turn_rate=turn_rate,
                          final_heading=rospy.get_param("~final_heading", 0.0))
    cmd_pub = rospy.Publisher("cmd_vel", Twist, queue_size=1)
    result_pub = rospy.Publisher("~result", String, queue_size=1, latch=True)
    follow = Recorder(pose_topic)
    recorders = {t: (follow if t == pose_topic else Recorder(t)) for t in compare}
    gt = Recorder(gt_topic)

    rospy.loginfo("%s: waiting for %s and %s", node_name, pose_topic, gt_topic)
    while not rospy.is_shutdown() and (follow.last is None or gt.last is None):
        rospy.sleep(0.05)
    # Let every odometry get a first pose before the robot moves.
    rospy.sleep(0.5)
    start = rospy.Time.now()
    rospy.loginfo("%s: driving %s", node_name, description)
    rate = rospy.Rate(rate_hz)
    dt = 1.0 / rate_hz
    while not rospy.is_shutdown():
        if (rospy.Time.now() - start).to_sec() > timeout:
            rospy.logerr("%s: timed out after %.0f s", node_name, timeout)
            break
        v, w, done = driver.command(*follow.last, dt)
        cmd = Twist()
        cmd.linear.x, cmd.angular.z = v, w
        cmd_pub.publish(cmd)
        if done:
            break
        rate.sleep()
    for _ in range(10):
        cmd_pub.publish(Twist())
        rospy.sleep(0.05)
    rospy.sleep(1.0)  # let the robot come to rest and the last messages arrive

    result = {"laps": laps, "waypoints": [list(w) for w in waypoints], "completed": driver.done,
              "duration_s": (rospy.Time.now() - start).to_sec(), "odometry": {}}
    lines = ["", "Final odometry error against ground truth after %s:" % description,
             "  %-22s %12s %14s" % ("odometry topic", "position [m]", "heading [deg]")]
    for topic, rec in recorders.items():
        if rec.first is None:
            lines.append("  %-22s %27s" % (topic, "no messages"))
            continue
        pos, head = odometry_error(rec.first, rec.last, gt.first, gt.last)
        result["odometry"][topic] = {"position_error_m": pos, "heading_error_rad": head}
        lines.append("  %-22s %12.4f %14.2f" % (topic, pos, math.degrees(head)))
    print("\n".join(lines), flush=True)
    result_pub.publish(String(data=json.dumps(result)))
    rospy.sleep(rospy.get_param("~linger", 2.0))
    return 0 if driver.done else 1



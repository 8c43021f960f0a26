"""The drive node behind scripts/drive_square and scripts/drive_waypoints.

Drives the robot through waypoints (default: a 1 m square, four laps) following the pose on
~pose_topic (default `odom`), records the first and last pose of every topic in
~compare_topics and of ~ground_truth_topic, stops, prints a table of each odometry's final
error against ground truth, publishes it as mbot_msgs/DriveResult on `~result` (latched) and
returns.
"""
import math

import rospy
from geometry_msgs.msg import Point, Twist
from mbot_msgs.msg import DriveResult
from nav_msgs.msg import Odometry

from mbot_common import parse_waypoints, pose_from_msg

from mbot_bringup.params import DRIVE_PARAMS, read_private_params
from mbot_bringup.square import SquareDriver, odometry_error
from mbot_common import square_waypoints


class Recorder:
    """First and latest pose of one odometry topic."""

    def __init__(self, topic):
        self.topic = topic
        self.first = None
        self.last = None
        self.sub = rospy.Subscriber(topic, Odometry, self.callback, queue_size=50)

    def callback(self, msg):
        pose = pose_from_msg(msg)
        if not all(math.isfinite(v) for v in pose):
            rospy.logwarn_throttle(2.0, "drive_square: non-finite pose on %s ignored", self.topic)
            return
        if self.first is None:
            self.first = pose
        self.last = pose


def main(node_name="drive_square"):
    rospy.init_node(node_name)
    p = read_private_params(DRIVE_PARAMS, node_name)
    if p is None:
        return 2
    laps, rate_hz = p["laps"], p["rate"]
    if p["side"] <= 0 or laps < 1 or p["speed"] <= 0 or p["turn_rate"] <= 0 or rate_hz <= 0:
        rospy.logfatal("%s: ~side, ~speed, ~turn_rate, ~rate must be > 0 and ~laps >= 1", node_name)
        return 2

    if p["waypoints"] is not None:
        try:
            waypoints = parse_waypoints(p["waypoints"], name="~waypoints") * laps
        except ValueError as e:
            rospy.logfatal("%s: %s", node_name, e)
            return 2
        description = "%d lap(s) of %d waypoints" % (laps, len(waypoints) // laps)
    else:
        waypoints = square_waypoints(p["side"], laps, p["clockwise"])
        description = "%d lap(s) of a %.2f m square" % (laps, p["side"])
    driver = SquareDriver(waypoints, speed=p["speed"], turn_rate=p["turn_rate"],
                          final_heading=p["final_heading"])
    pose_topic, gt_topic, timeout = p["pose_topic"], p["ground_truth_topic"], p["timeout"]
    cmd_pub = rospy.Publisher("cmd_vel", Twist, queue_size=1)
    result_pub = rospy.Publisher("~result", DriveResult, queue_size=1, latch=True)
    follow = Recorder(pose_topic)
    recorders = {t: (follow if t == pose_topic else Recorder(t)) for t in p["compare_topics"]}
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

    result = DriveResult(completed=driver.done, duration_s=(rospy.Time.now() - start).to_sec(), laps=laps,
                         waypoints=[Point(x=x, y=y, z=0.0) for x, y in waypoints])
    result.header.stamp = rospy.Time.now()
    if gt.last is not None:
        ex, ey = waypoints[-1]
        result.has_ground_truth = True
        result.ground_truth_final = Point(x=gt.last[0], y=gt.last[1], z=0.0)
        result.ground_truth_error_m = math.hypot(gt.last[0] - ex, gt.last[1] - ey)
    lines = ["", "Final odometry error against ground truth after %s:" % description,
             "  %-22s %12s %14s" % ("odometry topic", "position [m]", "heading [deg]")]
    for topic, rec in recorders.items():
        if rec.first is None:
            lines.append("  %-22s %27s" % (topic, "no messages"))
            continue
        pos, head = odometry_error(rec.first, rec.last, gt.first, gt.last)
        result.odometry_topics.append(topic)
        result.position_error_m.append(pos)
        result.heading_error_rad.append(head)
        lines.append("  %-22s %12.4f %14.2f" % (topic, pos, math.degrees(head)))
    print("\n".join(lines), flush=True)
    result_pub.publish(result)
    rospy.sleep(p["linger"])
    return 0 if driver.done else 1



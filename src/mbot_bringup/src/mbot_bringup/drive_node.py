"""The drive nodes behind scripts/drive_square, scripts/drive_waypoints and scripts/umbmark.

drive_square: drives the robot through waypoints (default: a 1 m square, four laps) following
the pose on ~pose_topic (default `odom`), records the first and last pose of every topic in
~compare_topics and of ~ground_truth_topic, stops, prints a table of each odometry's final
error against ground truth, publishes it as mbot_msgs/DriveResult on `~result` (latched) and
returns.

umbmark (simulator): drives ~runs clockwise and ~runs counter-clockwise squares following an
encoder-only odometry (each from the start mark: ~return_home drives back to it on ground truth
in between), takes each run's true end from ~ground_truth_topic, fits UMBmark
(mbot_bringup.umbmark), prints the table and writes the calibration file ~output.
"""
import math
import os

import rospy
from geometry_msgs.msg import Point, Twist
from mbot_msgs.msg import DriveResult
from nav_msgs.msg import Odometry

from mbot_common import compose, parse_waypoints, pose_from_msg, square_waypoints, start_aligned_error
from mbot_common.diagnostics import ERROR, OK, StateReport, start_diagnostics

from mbot_bringup import umbmark
from mbot_bringup.params import DRIVE_PARAMS, UMBMARK_PARAMS, read_private_params
from mbot_bringup.square import SquareDriver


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


def drive(driver, follow, cmd_pub, rate_hz, timeout, node_name):
    """Runs `driver` on the pose of the Recorder `follow` until it is done (or `timeout` s of
    sim time), stops the robot and waits 1 s for it to come to rest. True when done."""
    start = last = rospy.Time.now()
    rate = rospy.Rate(rate_hz)
    while not rospy.is_shutdown():
        now = rospy.Time.now()
        if (now - start).to_sec() > timeout:
            rospy.logerr("%s: timed out after %.0f s", node_name, timeout)
            break
        # The speed ramps use the sim time that really passed (a loaded machine at a high
        # speed-up runs the loop late), bounded to [1, 5] periods.
        dt = min(max((now - last).to_sec(), 1.0 / rate_hz), 5.0 / rate_hz)
        last = now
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
    return driver.done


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

    state = StateReport("waiting for %s and %s" % (pose_topic, gt_topic))
    diagnostics = start_diagnostics("drive", state.fill)  # noqa: F841 (kept for the node's life)
    rospy.loginfo("%s: waiting for %s and %s", node_name, pose_topic, gt_topic)
    while not rospy.is_shutdown() and (follow.last is None or gt.last is None):
        rospy.sleep(0.05)
    # Let every odometry get a first pose (and estimate its gyro bias) before the robot moves.
    rospy.sleep(p["start_delay"])
    start = rospy.Time.now()
    rospy.loginfo("%s: driving %s", node_name, description)
    state.set("driving %s" % description)
    drive(driver, follow, cmd_pub, rate_hz, timeout, node_name)
    state.set("done" if driver.done else "timed out", OK if driver.done else ERROR)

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
        pos, head = start_aligned_error(rec.first, rec.last, gt.first, gt.last)
        result.odometry_topics.append(topic)
        result.position_error_m.append(pos)
        result.heading_error_rad.append(head)
        lines.append("  %-22s %12.4f %14.2f" % (topic, pos, math.degrees(head)))
    print("\n".join(lines), flush=True)
    result_pub.publish(result)
    rospy.sleep(p["linger"])
    return 0 if driver.done else 1


def umbmark_main(node_name="umbmark"):
    """UMBmark in the simulator (see the module docstring); 0 on success."""
    rospy.init_node(node_name)
    p = read_private_params(UMBMARK_PARAMS, node_name)
    if p is None:
        return 2
    if (p["side"] <= 0 or p["runs"] < 1 or p["speed"] <= 0 or p["turn_rate"] <= 0 or p["rate"] <= 0
            or p["track"] <= 0 or len(p["wheel_radius"]) != 2 or min(p["wheel_radius"]) <= 0 or not p["output"]):
        rospy.logfatal("%s: ~side, ~speed, ~turn_rate, ~rate, ~track, ~wheel_radius must be > 0, ~runs >= 1 "
                       "and ~output set", node_name)
        return 2
    base_text = ""
    if p["calibration"]:
        try:
            with open(p["calibration"]) as f:
                base_text = f.read()
        except OSError as e:
            rospy.logfatal("%s: ~calibration: %s", node_name, e)
            return 2
    cmd_pub = rospy.Publisher("cmd_vel", Twist, queue_size=1)
    follow = Recorder(p["odom_topic"])
    gt = Recorder(p["ground_truth_topic"])
    state = StateReport("waiting for %s and %s" % (p["odom_topic"], p["ground_truth_topic"]))
    diagnostics = start_diagnostics("umbmark", state.fill)  # noqa: F841 (kept for the node's life)
    rospy.loginfo("%s: waiting for %s and %s", node_name, p["odom_topic"], p["ground_truth_topic"])
    while not rospy.is_shutdown() and (follow.last is None or gt.last is None):
        rospy.sleep(0.05)
    rospy.sleep(p["start_delay"])
    home = gt.last
    errors = {True: [], False: []}
    lines = ["", "UMBmark runs (end error = true - odometry, start frame: x forward, y left):",
             "  %-4s %-18s %9s %9s" % ("run", "direction", "x [m]", "y [m]")]
    for i in range(2 * p["runs"]):
        if rospy.is_shutdown():
            return 1
        clockwise = (i % 2 == 0)
        if p["return_home"] and i > 0:
            # Back onto the start mark, as a person puts the robot back: following ground truth.
            x, y, _ = gt.last
            if math.hypot(home[0] - x, home[1] - y) > 0.01:
                back = SquareDriver([home[:2]], speed=p["speed"], turn_rate=p["turn_rate"], final_heading=home[2])
                back.segment_start = (x, y)
            else:
                back = SquareDriver([], turn_rate=p["turn_rate"], final_heading=home[2])
            if not drive(back, gt, cmd_pub, p["rate"], p["run_time_limit"], node_name):
                rospy.logerr("%s: the return to the start before run %d did not finish; nothing written", node_name, i + 1)
                return 1
            rospy.sleep(p["settle"])
        odom_start, gt_start = follow.last, gt.last
        # The square in the frame of this run's start pose (odometry), back to its heading.
        points = [compose(odom_start, (x, y, 0.0))[:2] for x, y in square_waypoints(p["side"], 1, clockwise)]
        driver = SquareDriver(points, speed=p["speed"], turn_rate=p["turn_rate"], final_heading=odom_start[2])
        driver.segment_start = odom_start[:2]
        state.set("run %d of %d" % (i + 1, 2 * p["runs"]))
        rospy.loginfo("%s: run %d of %d, %s", node_name, i + 1, 2 * p["runs"],
                      "clockwise" if clockwise else "counter-clockwise")
        if not drive(driver, follow, cmd_pub, p["rate"], p["run_time_limit"], node_name):
            rospy.logerr("%s: run %d did not finish; nothing written", node_name, i + 1)
            return 1
        rospy.sleep(p["settle"])
        e = umbmark.end_error(odom_start, follow.last, gt_start, gt.last)
        errors[clockwise].append(e)
        lines.append("  %-4d %-18s %+9.4f %+9.4f" % (i + 1, "clockwise" if clockwise else "counter-clockwise", e[0], e[1]))
    try:
        result = umbmark.fit(errors[True], errors[False], p["side"], p["track"], tuple(p["wheel_radius"]))
    except ValueError as e:
        rospy.logerr("%s: %s; nothing written", node_name, e)
        return 1
    lines += [""] + umbmark.table(result)
    print("\n".join(lines), flush=True)
    comment = ("Written by mbot_bringup's umbmark (roslaunch mbot_bringup umbmark.launch, simulator):\n"
               "%d + %d runs of a %.2f m square at %.2f m/s, "
               "turn_rate %.2f rad/s,\nfollowing encoder odometry with track %.6f m and wheel radii [%.6f, %.6f] m; "
               "E_b %.5f, E_d %.5f.\n%s"
               % (p["runs"], p["runs"], p["side"], p["speed"], p["turn_rate"], p["track"], p["wheel_radius"][0],
                  p["wheel_radius"][1], result.e_b, result.e_d, "Simulator seed %d." % p["seed"] if p["seed"] >= 0 else "Simulator seed not stated."))
    text = umbmark.calibration_yaml(result, base_text, comment)
    out = os.path.expanduser(p["output"])
    tmp = out + ".tmp"
    try:
        with open(tmp, "w") as f:
            f.write(text)
        os.replace(tmp, out)
    except OSError as e:
        rospy.logerr("%s: cannot write %s: %s", node_name, out, e)
        return 1
    rospy.loginfo("%s: wrote %s (track %.6f m, wheel radii [%.7f, %.7f] m)", node_name, out, result.track,
                  *result.wheel_radius)
    rospy.sleep(p["linger"])
    return 0

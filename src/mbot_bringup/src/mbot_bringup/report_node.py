"""The ROS side of scripts/exploration_report (simulation only).

Watches an exploration run (explore_sim.launch) until `exploration_status` reports COMPLETE or
FAILED (or `~timeout` of sim time passes: FAILED "timeout"), then writes into `~output_dir`:
map.yaml + .pgm (the final SLAM map, through slam_node's `save_map`), world.yaml + .pgm (the
simulator's `ground_truth/map`, in the SLAM map frame), path.csv and report.json, prints the
summary table and exits (the launch file marks it `required`, so the run ends). The
computations are mbot_bringup.exploration_report's.
"""
import math
import os
import subprocess
import time
from collections import deque

import rospy
import tf2_ros
from mbot_msgs.msg import ExplorationStatus
from nav_msgs.msg import OccupancyGrid, Odometry
from std_msgs.msg import Bool, Float32
from std_srvs.srv import Trigger

from mbot_common import pose_from_msg
from mbot_common.diagnostics import ERROR, OK, StateReport, start_diagnostics

from mbot_bringup import exploration_report as er
from mbot_bringup.params import EXPLORATION_REPORT_PARAMS, read_private_params

STATE_NAMES = {ExplorationStatus.IN_PROGRESS: "IN_PROGRESS", ExplorationStatus.RETURNING_HOME: "RETURNING_HOME",
               ExplorationStatus.COMPLETE: "COMPLETE", ExplorationStatus.FAILED: "FAILED",
               ExplorationStatus.IDLE: "IDLE"}
NODE = "exploration_report"


class Watcher:
    """Everything the report needs, filled by the callbacks."""

    def __init__(self, sample_period):
        self.truths = deque(maxlen=100)  # (stamp, pose): the last 2 s at 50 Hz
        self.start = None  # the simulator's start pose (world frame)
        self.distance = er.DistanceAccumulator()
        self.min_clearance = math.inf
        self.collisions = er.EdgeCounter()
        self.world_map = None
        self.map = None
        self.status = None
        self.started_at = None  # sim time of the first IN_PROGRESS
        self.started_wall = None
        self.path = er.PathRecorder(sample_period)

    def on_truth(self, msg):
        pose = pose_from_msg(msg)
        if not all(math.isfinite(v) for v in pose):
            rospy.logwarn_throttle(5.0, "%s: non-finite ground truth %s skipped", NODE, pose)
            return
        self.truths.append((msg.header.stamp, pose))
        self.distance.add(pose[0], pose[1])

    def on_clearance(self, msg):
        if math.isfinite(msg.data):
            self.min_clearance = min(self.min_clearance, float(msg.data))

    def on_collision(self, msg):
        if msg.data and not self.collisions.state:
            rospy.logwarn("%s: collision (ground_truth/collision)", NODE)
        self.collisions.update(msg.data)

    def on_status(self, msg):
        if self.status is None or msg.state != self.status.state:
            rospy.loginfo("%s: exploration %s%s", NODE, STATE_NAMES.get(msg.state, str(msg.state)),
                          (" (%s)" % msg.reason) if msg.reason else "")
        if msg.state == ExplorationStatus.IN_PROGRESS and self.started_at is None:
            self.started_at = rospy.Time.now()
            self.started_wall = time.time()
        self.status = msg


def sample(watcher, buf, map_frame, base_frame):
    """One path row: the newest ground truth whose stamp has tf map -> base_link."""
    for stamp, truth in list(reversed(watcher.truths))[:25:5]:
        try:
            t = buf.lookup_transform(map_frame, base_frame, stamp)
        except tf2_ros.TransformException:
            continue
        watcher.path.offer(stamp.to_sec(), pose_from_msg(t), truth)
        return True
    return False


def save_slam_map(p, watcher, map_yaml):
    """Through the SLAM node's service; else the last `map` message. Returns a note or ''."""
    if p["save_map_service"]:
        try:
            if p["save_path_param"]:
                rospy.set_param(p["save_path_param"], map_yaml)
            rospy.wait_for_service(p["save_map_service"], timeout=5.0)
            r = rospy.ServiceProxy(p["save_map_service"], Trigger)()
            if r.success and os.path.exists(map_yaml):
                return ""
            note = "%s failed: %s" % (p["save_map_service"], r.message)
        except (rospy.ROSException, rospy.ServiceException) as e:
            note = "%s unavailable: %s" % (p["save_map_service"], e)
        rospy.logwarn("%s: %s; writing the last `map` message instead", NODE, note)
    if watcher.map is None:
        return "no map received"
    m = watcher.map
    er.write_map_pgm_yaml(map_yaml, m.info.width, m.info.height, m.info.resolution,
                          (m.info.origin.position.x, m.info.origin.position.y, 0.0), m.data)
    return ""


def write_world(watcher, world_yaml):
    """ground_truth/map in the SLAM map frame (origin shifted by the start); False when the
    start is rotated (a rotated map_server origin is not supported) or there is no world."""
    m = watcher.world_map
    if m is None or watcher.start is None:
        return False
    sx, sy, sth = watcher.start
    if abs(sth) > 1e-6:
        return False
    er.write_map_pgm_yaml(world_yaml, m.info.width, m.info.height, m.info.resolution,
                          (m.info.origin.position.x - sx, m.info.origin.position.y - sy, 0.0), m.data)
    return True


def run_coverage(p, world_yaml, map_yaml):
    """(coverage or None, warning)."""
    cmd = er.coverage_command(world_yaml, map_yaml, (0.0, 0.0), p["robot_radius"])
    try:
        r = subprocess.run(cmd, capture_output=True, text=True, timeout=120)
    except (OSError, subprocess.TimeoutExpired) as e:
        return None, "coverage tool failed: %s" % e
    if r.returncode != 0:
        why = (r.stderr.strip() or r.stdout.strip())[-300:]
        return None, "coverage tool (%s) exit %d: %s" % (" ".join(cmd[:3]), r.returncode, why)
    try:
        return er.parse_coverage_output(r.stdout)[0], ""
    except ValueError as e:
        return None, str(e)


def call_start(service):
    """True when the explorer accepted the start (or is already running)."""
    try:
        rospy.wait_for_service(service, timeout=1.0)
        r = rospy.ServiceProxy(service, Trigger)()
    except (rospy.ROSException, rospy.ServiceException) as e:
        rospy.logwarn_throttle(10.0, "%s: %s not available yet (%s)", NODE, service, e)
        return False
    if r.success:
        rospy.loginfo("%s: %s: exploration started", NODE, service)
        return True
    rospy.loginfo_throttle(10.0, "%s: %s refused (%s); retrying", NODE, service, r.message)
    return False


def main():
    rospy.init_node(NODE)
    p = read_private_params(EXPLORATION_REPORT_PARAMS, NODE)
    if p is None:
        return 2
    bad = [n for n in ("run_timeout", "sample_rate", "robot_radius") if not p[n] > 0.0]
    if p["settle_time"] < 0.0:
        bad.append("settle_time")
    if bad:
        rospy.logfatal("%s: ~%s must be > 0 (settle_time >= 0)", NODE, ", ~".join(bad))
        return 2
    out = os.path.abspath(p["output_dir"])
    os.makedirs(out, exist_ok=True)
    for name in ("report.json", "path.csv", "map.yaml", "map.pgm"):
        if os.path.exists(os.path.join(out, name)):
            os.remove(os.path.join(out, name))
    wall0 = time.time()
    state = StateReport("waiting for the clock")
    diagnostics = start_diagnostics("exploration report", state.fill)  # noqa: F841 (kept for the node's life)
    w = Watcher(1.0 / p["sample_rate"])
    w.start = (p["start_x"], p["start_y"], p["start_yaw"])
    buf = tf2_ros.Buffer(rospy.Duration(10.0))
    listener = tf2_ros.TransformListener(buf)  # noqa: F841 (kept alive)
    rospy.Subscriber("ground_truth/odom", Odometry, w.on_truth, queue_size=100)
    rospy.Subscriber("ground_truth/clearance", Float32, w.on_clearance, queue_size=100)
    rospy.Subscriber("ground_truth/collision", Bool, w.on_collision, queue_size=10)
    rospy.Subscriber("ground_truth/map", OccupancyGrid, lambda m: setattr(w, "world_map", m), queue_size=1)
    rospy.Subscriber("map", OccupancyGrid, lambda m: setattr(w, "map", m), queue_size=1)
    rospy.Subscriber("exploration_status", ExplorationStatus, w.on_status, queue_size=10)

    while not rospy.is_shutdown() and rospy.Time.now().is_zero():
        time.sleep(0.05)
    t0 = rospy.Time.now()
    rospy.loginfo("%s: watching the exploration; output in %s, timeout %.0f s sim", NODE, out, p["run_timeout"])
    rate = rospy.Rate(p["sample_rate"])
    state.set("waiting for the exploration to start" if p["start_service"] else "watching the exploration",
              output_dir=out)
    status, reason = "FAILED", "interrupted"
    start_called = not p["start_service"]
    next_try = t0
    try:
        while not rospy.is_shutdown():
            have_pose = sample(w, buf, p["map_frame"], p["base_frame"])
            if not start_called and have_pose and rospy.Time.now() >= next_try:
                start_called = call_start(p["start_service"])
                next_try = rospy.Time.now() + rospy.Duration(1.0)
                if start_called:
                    state.set("watching the exploration")
            s = w.status
            if s is not None and s.state in (ExplorationStatus.COMPLETE, ExplorationStatus.FAILED):
                status, reason = STATE_NAMES[s.state], s.reason
                break
            if (rospy.Time.now() - (w.started_at or t0)).to_sec() > p["run_timeout"]:
                status, reason = "FAILED", "timeout"
                rospy.logerr("%s: no COMPLETE or FAILED after %.0f s (sim): FAILED timeout", NODE, p["run_timeout"])
                break
            rate.sleep()
        end = rospy.Time.now()
        wall_end = time.time()
        state.set("exploration %s: settling, then writing the report" % status)
        settle_until = end + rospy.Duration(p["settle_time"])
        while not rospy.is_shutdown() and rospy.Time.now() < settle_until:
            sample(w, buf, p["map_frame"], p["base_frame"])
            rate.sleep()
    except rospy.ROSInterruptException:
        end, wall_end = rospy.Time.now(), time.time()

    map_yaml, world_yaml = os.path.join(out, "map.yaml"), os.path.join(out, "world.yaml")
    notes = []
    note = save_slam_map(p, w, map_yaml)
    if note:
        notes.append(note)
    coverage = None
    if not os.path.exists(map_yaml):
        notes.append("no final map: coverage unknown")
    elif not write_world(w, world_yaml):
        notes.append("no world map in the SLAM frame (no ground_truth/map, or a rotated start): coverage unknown")
    elif p["coverage"]:
        coverage, note = run_coverage(p, world_yaml, map_yaml)
        if note:
            notes.append(note)
    for n in notes:
        rospy.logwarn("%s: %s", NODE, n)
    state.set("report written: exploration %s%s" % (status, ": " + reason if reason else ""),
              OK if status == "COMPLETE" else ERROR, warnings=len(notes))

    er.write_path_csv(os.path.join(out, "path.csv"), w.path.rows)
    final = w.truths[-1][1] if w.truths else None
    start_sim = w.started_at or t0
    st = w.status
    report = er.assemble_report(
        status=status, reason=reason,
        sim_time_s=(end - start_sim).to_sec(),
        wall_time_s=wall_end - (w.started_wall or wall0),
        distance_m=w.distance.total,
        home_error_m=er.home_error(w.start, final),
        slam_rms_m=er.slam_rms(w.path.rows, w.start) if w.start else None,
        min_wall_clearance_m=w.min_clearance,
        collisions=w.collisions.count,
        target_switches=st.target_switches if st else 0,
        frontiers_blacklisted=st.frontiers_blacklisted if st else 0,
        coverage=coverage,
        total_wall_time_s=time.time() - wall0,
        explorer_distance_m=st.distance_m if st else None,
        explorer_elapsed_s=st.elapsed_s if st else None,
        path_samples=len(w.path.rows),
        start=list(w.start) if w.start else None,
        warnings=notes)
    er.write_report(os.path.join(out, "report.json"), report)
    print("\nExploration report (%s):\n%s" % (os.path.join(out, "report.json"), er.summary_table(report)), flush=True)
    if not p["exit_when_done"]:
        rospy.spin()
    return 0

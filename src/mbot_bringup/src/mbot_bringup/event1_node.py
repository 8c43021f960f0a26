"""The ROS side of scripts/event1 (launch/event1_sim.launch, event1.launch): BotLab's Event 1.

Phase (a): starts slam_node (full SLAM) and the Pure Pursuit controller at `mapping_speed`,
follows the lap (origin -> waypoints -> origin) while mapping, saves the map (slam_node's
`save_map`) into `output_dir`. Phase (b): stops SLAM, starts mcl_node on the saved map from
SLAM's last pose and the controller at `fast_speed`, and drives the lap `fast_laps` times.
Then writes report.json (mbot_bringup.event1.assemble), path.csv and path.png into
`output_dir`, prints the table and exits (the launch marks it `required`).
"""
import math
import os
import threading
import time

import rospy

from mbot_common import parse_waypoints
from mbot_common.diagnostics import ERROR, OK, StateReport, start_diagnostics

from mbot_bringup import event1 as ev
from mbot_bringup import exploration_report as er
from mbot_bringup.mission import (Follower, GroundTruth, MissionError, NodeRunner, RobotPose, package_file, save_map,
                                  wait_for)
from mbot_bringup.params import EVENT1_PARAMS, read_private_params
from mbot_bringup.report_node import sample

NODE = "event1"


class Sampler:
    """Path rows (estimate, ground truth) at `rate` into the current lap, in a thread: the newest
    ground truth whose stamp tf map -> base_link covers (report_node.sample: SLAM's correction
    arrives a scan period late)."""

    def __init__(self, pose, truth, rate):
        self.pose, self.truths, self.period = pose, truth.recent, 1.0 / rate
        self.path = None  # the current lap's PathRecorder
        self.all_rows = []
        self.lock = threading.Lock()
        self.thread = threading.Thread(target=self._run, daemon=True)
        self.thread.start()

    def start_lap(self):
        with self.lock:
            self.path = er.PathRecorder(self.period)

    def end_lap(self):
        with self.lock:
            rows, self.path = (self.path.rows if self.path else []), None
        self.all_rows.extend(rows)
        return rows

    def _run(self):
        while not rospy.is_shutdown():
            time.sleep(self.period / 4.0)
            with self.lock:
                if self.path is not None:
                    sample(self, self.pose.buf, self.pose.map_frame, self.pose.base_frame)


def main():
    rospy.init_node(NODE)
    p = read_private_params(EVENT1_PARAMS, NODE)
    if p is None:
        return 2
    try:
        waypoints = parse_waypoints(p["waypoints"], dims=2, name="~waypoints")
        lap = ev.lap_points(waypoints)
        for name in ("mapping_speed", "fast_speed", "lap_timeout", "sample_rate"):
            if not p[name] > 0.0:
                raise ValueError("~%s must be > 0, got %r" % (name, p[name]))
        if p["fast_laps"] < 0:
            raise ValueError("~fast_laps must be >= 0, got %d" % p["fast_laps"])
    except ValueError as e:
        rospy.logfatal("%s: %s", NODE, e)
        return 2
    out = os.path.abspath(p["output_dir"])
    os.makedirs(out, exist_ok=True)
    for name in ("report.json", "path.csv", "path.png", "map.yaml", "map.pgm"):
        if os.path.exists(os.path.join(out, name)):
            os.remove(os.path.join(out, name))
    slam_config = p["slam_config"] or package_file("mbot_localization", "config", "slam_node.yaml")
    mcl_config = p["mcl_config"] or package_file("mbot_localization", "config", "mcl_node.yaml")
    ctrl_config = p["controller_config"] or package_file("mbot_planner", "config", "motion_controller_node.yaml")

    state = StateReport("waiting for the clock")
    diagnostics = start_diagnostics("event1 mission", state.fill)  # noqa: F841 (kept for the node's life)
    truth = GroundTruth(p["ground_truth_topic"])
    pose = RobotPose()
    follower = Follower()
    runner = NodeRunner(NODE)
    rospy.on_shutdown(runner.stop_all)
    sampler = Sampler(pose, truth, p["sample_rate"])
    laps, status, reason, map_yaml = [], "COMPLETE", "", os.path.join(out, "map.yaml")
    map_saved = False
    wait_for(lambda: not rospy.Time.now().is_zero(), 60.0)
    rospy.loginfo("%s: lap of %.2f m through %d waypoints; mapping at %.2f m/s, then %d fast lap(s) at %.2f m/s",
                  NODE, er.path_length(lap), len(waypoints), p["mapping_speed"], p["fast_laps"], p["fast_speed"])

    def drive(phase, index):
        lp = ev.Lap(phase, index)
        laps.append(lp)
        state.set("%s lap %d" % (phase, index), phase=phase, lap=index, laps_done=len(laps) - 1)
        sampler.start_lap()
        try:
            lp.time_s = follower.follow(lap, p["lap_timeout"])
            lp.completed = True
        except MissionError as e:
            lp.reason = str(e)
            raise
        finally:
            t_end = rospy.Time.now() + rospy.Duration(p["settle_time"])
            while not rospy.is_shutdown() and rospy.Time.now() < t_end:
                time.sleep(0.02)
            lp.final_error_m, lp.estimate_error_m = ev.final_errors(truth.first, truth.latest, pose.get())
            lp.rows = sampler.end_lap()
            rospy.loginfo("%s: %s lap %d: %s, %.1f s, final error %s", NODE, phase, index,
                          "done" if lp.completed else "FAILED (%s)" % lp.reason, lp.time_s or math.nan,
                          "n/a" if lp.final_error_m is None else "%.3f m" % lp.final_error_m)

    try:
        # (a) mapping lap with SLAM
        state.set("starting SLAM")
        runner.start("mbot_localization", "slam_node", "slam_node", [slam_config],
                     {"mode": "full", "tf_timeout": p["slam_tf_timeout"]})
        runner.start("mbot_planner", "motion_controller_node", "motion_controller", [ctrl_config],
                     {"max_linear": p["mapping_speed"]})
        if not wait_for(lambda: pose.get() is not None, 60.0):
            raise MissionError("no tf map -> base_link from slam_node")
        drive("mapping", 1)
        note = save_map(map_yaml)
        if note:
            raise MissionError(note)
        map_saved = True
        start = pose.get()
        runner.stop("motion_controller")
        runner.stop("slam_node")
        # (b) fast laps with MCL on the saved map, from SLAM's last pose
        if p["fast_laps"] > 0:
            state.set("localizing on the saved map")
            runner.start("mbot_localization", "mcl_node", "mcl_node", [mcl_config],
                         {"map_file": map_yaml, "use_initial_pose": True, "initial_pose_x": start[0],
                          "initial_pose_y": start[1], "initial_pose_a": start[2]})
            runner.start("mbot_planner", "motion_controller_node", "motion_controller", [ctrl_config],
                         {"max_linear": p["fast_speed"], "max_linear_accel": p["fast_linear_accel"]})
            t_loc = time.time()
            if not wait_for(lambda: pose.get() is not None and pose.buf.can_transform(
                    "map", "odom", rospy.Time.now() - rospy.Duration(0.5)), 60.0):
                raise MissionError("no tf map -> odom from mcl_node")
            rospy.loginfo("%s: localized on the saved map after %.1f s (wall)", NODE, time.time() - t_loc)
            for i in range(p["fast_laps"]):
                drive("fast", i + 1)
    except MissionError as e:
        status, reason = "FAILED", str(e)
        rospy.logerr("%s: FAILED: %s", NODE, e)
    finally:
        follower.stop()
    state.set("FAILED: %s" % reason if status == "FAILED" else "COMPLETE", ERROR if status == "FAILED" else OK,
              laps_done=sum(1 for lp in laps if lp.completed))

    report = ev.assemble(laps, truth.first, truth.collisions, map_saved, er.path_length(lap), status, reason)
    er.write_path_csv(os.path.join(out, "path.csv"), sampler.all_rows)
    if map_saved and sampler.all_rows and truth.first is not None:
        try:
            er.plot_map_and_paths(map_yaml, sampler.all_rows, truth.first, os.path.join(out, "path.png"),
                                  "Event 1: mapping lap + %d fast lap(s)" % p["fast_laps"])
        except (ImportError, ValueError, OSError) as e:
            rospy.logwarn("%s: no path.png (%s)", NODE, e)
    er.write_report(os.path.join(out, "report.json"), report)  # last: its presence means all is written
    print("\nEvent 1 report (%s):\n%s" % (os.path.join(out, "report.json"), ev.summary(report)), flush=True)
    if not p["exit_when_done"]:
        rospy.spin()
    runner.stop_all()
    return 0

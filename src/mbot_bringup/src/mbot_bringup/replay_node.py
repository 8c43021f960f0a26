"""The ROS side of scripts/replay_report (launch/replay.launch output:=DIR).

While a bag plays with its clock through SLAM or localization, samples the estimate (tf
map -> base_link) against the bag's ground truth; when the clock reaches the bag's end (or
stalls), waits `settle_time`, then writes into `~output_dir`: map.yaml + .pgm (SLAM: through
slam_node's `save_map`, else the last `map` message), path.csv, report.json and path.png (map
with both paths), prints the summary and exits (replay.launch marks it `required`, so the
replay ends). The computations are mbot_bringup.replay's and exploration_report's.
"""
import os
import time

import rospy
import tf2_ros
from nav_msgs.msg import OccupancyGrid, Odometry

from mbot_common.diagnostics import OK, WARN, StateReport, start_diagnostics

from mbot_bringup import exploration_report as er
from mbot_bringup import replay
from mbot_bringup.params import REPLAY_REPORT_PARAMS, read_private_params
from mbot_bringup.report_node import Watcher, sample, save_slam_map

NODE = "replay_report"


def bag_end_time(path):
    """(end time [s] of the bag, duration [s], has ground truth topic?) or raises."""
    import rosbag
    with rosbag.Bag(path) as bag:
        topics = bag.get_type_and_topic_info().topics
        return bag.get_end_time(), bag.get_end_time() - bag.get_start_time(), topics


def main():
    rospy.init_node(NODE)
    p = read_private_params(REPLAY_REPORT_PARAMS, NODE)
    if p is None:
        return 2
    problems = []
    if p["mode"] not in replay.MODES:
        problems.append("~mode must be one of %s, got %r" % (", ".join(replay.MODES), p["mode"]))
    align = p["align"] or ("start" if p["mode"] == "slam" else "none")
    if align not in replay.ALIGN_MODES:
        problems.append("~align must be empty or one of %s, got %r" % (", ".join(replay.ALIGN_MODES), align))
    if not p["sample_rate"] > 0.0 or not p["stall_time"] > 0.0 or p["settle_time"] < 0.0:
        problems.append("~sample_rate and ~stall_time must be > 0, ~settle_time >= 0")
    if not p["output_dir"]:
        problems.append("~output_dir is empty")
    try:
        bag_end, bag_duration, topics = bag_end_time(p["bag"])
    except Exception as e:  # rosbag raises several types (ROSBagException, IOError, ...)
        problems.append("cannot read the bag %r: %s" % (p["bag"], e))
        bag_end, bag_duration, topics = None, None, {}
    if problems:
        for m in problems:
            rospy.logfatal("%s: %s", NODE, m)
        return 2
    notes = []
    gt_topic = "/" + p["ground_truth_topic"].lstrip("/")
    if gt_topic not in topics:
        notes.append("the bag has no %s: no trajectory error" % gt_topic)
        rospy.logwarn("%s: %s", NODE, notes[-1])

    out = os.path.abspath(p["output_dir"])
    os.makedirs(out, exist_ok=True)
    for name in ("report.json", "path.csv", "map.yaml", "map.pgm", "path.png"):
        if os.path.exists(os.path.join(out, name)):
            os.remove(os.path.join(out, name))
    state = StateReport("replaying %s in mode %s" % (os.path.basename(p["bag"]), p["mode"]), bag_duration_s=bag_duration)
    diagnostics = start_diagnostics("replay report", state.fill)  # noqa: F841 (kept for the node's life)
    w = Watcher(1.0 / p["sample_rate"])
    buf = tf2_ros.Buffer(rospy.Duration(10.0))
    listener = tf2_ros.TransformListener(buf)  # noqa: F841 (kept alive)
    rospy.Subscriber(p["ground_truth_topic"], Odometry, w.on_truth, queue_size=100)
    rospy.Subscriber("map", OccupancyGrid, lambda m: setattr(w, "map", m), queue_size=1)
    rospy.loginfo("%s: replaying %s (%.1f s) in mode %s; output in %s", NODE, p["bag"], bag_duration, p["mode"], out)

    end = replay.EndOfBag(bag_end, p["stall_time"])
    wall0 = None
    period = 1.0 / p["sample_rate"]
    try:
        while not rospy.is_shutdown():
            now = rospy.Time.now().to_sec()
            if now > 0.0 and wall0 is None:
                wall0 = time.time()
            sample(w, buf, p["map_frame"], p["base_frame"])
            state.update(samples=len(w.path.rows))
            if end.update(now, time.time()):
                break
            time.sleep(period / 4.0)  # wall time: the clock may stop at the bag's end
        wall_end = time.time()
        settle_until = wall_end + p["settle_time"]
        while not rospy.is_shutdown() and time.time() < settle_until:
            sample(w, buf, p["map_frame"], p["base_frame"])
            time.sleep(0.05)
    except rospy.ROSInterruptException:
        wall_end = time.time()

    map_yaml = os.path.join(out, "map.yaml")
    note = save_slam_map(dict(save_map_service=p["save_map_service"] if p["mode"] == "slam" else "",
                              save_path_param=p["save_path_param"]), w, map_yaml)
    if note:
        notes.append(note)
        rospy.logwarn("%s: %s", NODE, note)
    rows = w.path.rows
    er.write_path_csv(os.path.join(out, "path.csv"), rows)
    report = replay.assemble(p["mode"], p["bag"], align, rows, bag_duration,
                             (wall_end - wall0) if wall0 is not None else None, os.path.exists(map_yaml), notes)
    if os.path.exists(map_yaml) and rows:
        try:
            er.plot_map_and_paths(map_yaml, rows, replay.alignment(rows, align), os.path.join(out, "path.png"),
                                  "%s: %s" % (p["mode"], os.path.basename(p["bag"])))
        except (ImportError, ValueError, OSError) as e:
            rospy.logwarn("%s: no path.png (%s)", NODE, e)
    er.write_report(os.path.join(out, "report.json"), report)  # last: its presence means all is written
    state.set("report written", WARN if notes else OK, samples=len(rows), notes=len(notes))
    print("\nReplay report (%s):\n%s" % (os.path.join(out, "report.json"), replay.summary(report)), flush=True)
    if not p["exit_when_done"]:
        rospy.spin()
    return 0

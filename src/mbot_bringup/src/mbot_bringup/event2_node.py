"""The ROS side of scripts/event2 (launch/event2_sim.launch): BotLab's Event 2.

Phase (a): starts slam_node, planner_node, the Pure Pursuit controller and explore_node, starts
the exploration and waits for COMPLETE (the robot is home); the cone detector (started by the
launch) registers the cones meanwhile. Saves the map (`save_map`) and the cones (`save_cones`,
rainbow order). Phase (b): drives (still on SLAM) to a random reachable start, then stops SLAM
and starts mcl_node on the saved map with no initial pose (global localization) and wanders on
the lidar until it reports LOCALIZED; visits each cone in rainbow order through the planner,
stopping `standoff` from it and turning to face it; drives back to the random start. Writes
report.json (mbot_bringup.event2.assemble) into `output_dir`, prints the table and exits.
"""
import math
import os
import time

import rospy
from geometry_msgs.msg import PoseStamped, Twist
from mbot_msgs.msg import ConeArray, ExplorationStatus, LocalizationStatus
from mbot_msgs.srv import PlanPath
from nav_msgs.msg import OccupancyGrid
from sensor_msgs.msg import LaserScan

from mbot_common import wrap_angle
from mbot_common.diagnostics import ERROR, OK, StateReport, start_diagnostics

from mbot_bringup import event2 as ev
from mbot_bringup import exploration_report as er
from mbot_bringup.event1 import truth_in_map
from mbot_bringup.mission import (Follower, GroundTruth, MissionError, NodeRunner, RobotPose, call_trigger,
                                  package_file, save_map, wait_for)
from mbot_bringup.params import EVENT2_PARAMS, read_private_params

NODE = "event2"


class Latest:
    """The latest message of a topic."""

    def __init__(self, topic, cls):
        self.msg = None
        rospy.Subscriber(topic, cls, lambda m: setattr(self, "msg", m), queue_size=2)


def plan_to(xy, tolerance=0.0):
    """The planner's path from the robot to `xy` as [(x, y), ...], or None."""
    try:
        rospy.wait_for_service("plan_path", timeout=10.0)
        req = PlanPath._request_class()
        req.goal = PoseStamped()
        req.goal.header.frame_id = "map"
        req.goal.pose.position.x, req.goal.pose.position.y = xy
        req.goal.pose.orientation.w = 1.0
        req.tolerance = tolerance
        res = rospy.ServiceProxy("plan_path", PlanPath)(req)
    except (rospy.ROSException, rospy.ServiceException) as e:
        rospy.logwarn_throttle(5.0, "%s: plan_path failed: %s", NODE, e)
        return None
    if len(res.plan.poses) < 2:
        return None
    return [(p.pose.position.x, p.pose.position.y) for p in res.plan.poses]


def free_cells(grid, stride=4):
    """Centres of free cells of an OccupancyGrid (every `stride`-th in x and y)."""
    info = grid.info
    out = []
    for r in range(0, info.height, stride):
        for c in range(0, info.width, stride):
            v = grid.data[r * info.width + c]
            if 0 <= v < 20:
                out.append((info.origin.position.x + (c + 0.5) * info.resolution,
                            info.origin.position.y + (r + 0.5) * info.resolution))
    return out


def turn_to(pose, cmd, target_yaw, tol, timeout, rate=20.0):
    """Turns in place until the heading is within `tol` of `target_yaw` (map frame)."""
    t_end = time.time() + timeout
    while not rospy.is_shutdown() and time.time() < t_end:
        p = pose.get()
        if p is None:
            time.sleep(0.05)
            continue
        err = wrap_angle(target_yaw - p[2])
        if abs(err) < tol:
            break
        t = Twist()
        t.angular.z = max(-1.5, min(1.5, 3.0 * err))
        if abs(t.angular.z) < 0.4:
            t.angular.z = math.copysign(0.4, err)
        cmd.publish(t)
        time.sleep(1.0 / rate)
    cmd.publish(Twist())


def wander_until_localized(scan, status, cmd, timeout, speed=0.12):
    """Drives on the lidar alone (towards the most open direction ahead, turning in place when
    the way ahead is closer than 0.3 m) until the localization reports LOCALIZED; True then."""
    t_end = time.time() + timeout
    while not rospy.is_shutdown() and time.time() < t_end:
        s = status.msg
        if s is not None and s.state == LocalizationStatus.LOCALIZED:
            cmd.publish(Twist())
            return True
        m = scan.msg
        if m is None:
            time.sleep(0.05)
            continue
        best, best_a, front = 0.0, 0.0, float("inf")
        for i, r in enumerate(m.ranges):
            if not (math.isfinite(r) and m.range_min <= r <= m.range_max):
                r = m.range_max if (math.isinf(r) and r > 0) else 0.0
            a = wrap_angle(m.angle_min + i * m.angle_increment)
            if abs(a) < 0.35:
                front = min(front, r if r > 0 else front)
            if abs(a) < 1.6 and r > best:
                best, best_a = r, a
        t = Twist()
        if front < 0.3:
            t.angular.z = 1.0 if best_a >= 0 else -1.0
        else:
            t.linear.x = speed
            t.angular.z = max(-1.0, min(1.0, 1.5 * best_a))
        cmd.publish(t)
        time.sleep(0.05)
    cmd.publish(Twist())
    return False


def main():
    rospy.init_node(NODE)
    p = read_private_params(EVENT2_PARAMS, NODE)
    if p is None:
        return 2
    for name in ("explore_timeout", "localize_timeout", "leg_timeout", "standoff"):
        if not p[name] > 0.0:
            rospy.logfatal("%s: ~%s must be > 0, got %r", NODE, name, p[name])
            return 2
    if not 0.0 < p["standoff"] < ev.VISIT_RADIUS_M:
        rospy.logfatal("%s: ~standoff must be in (0, %.2f) m, got %r", NODE, ev.VISIT_RADIUS_M, p["standoff"])
        return 2
    out = os.path.abspath(p["output_dir"])
    os.makedirs(out, exist_ok=True)
    for name in ("report.json", "map.yaml", "map.pgm"):
        if os.path.exists(os.path.join(out, name)):
            os.remove(os.path.join(out, name))
    cfg = lambda pkg, f, given: given or package_file(pkg, "config", f)  # noqa: E731
    slam_config = cfg("mbot_localization", "slam_node.yaml", p["slam_config"])
    mcl_config = cfg("mbot_localization", "mcl_node.yaml", p["mcl_config"])
    planner_config = cfg("mbot_planner", "planner_node.yaml", p["planner_config"])
    ctrl_config = cfg("mbot_planner", "motion_controller_node.yaml", p["controller_config"])
    explore_config = cfg("mbot_explore", "explore_node.yaml", p["explore_config"])

    state = StateReport("waiting for the clock")
    diagnostics = start_diagnostics("event2 mission", state.fill)  # noqa: F841 (kept for the node's life)
    truth = GroundTruth(p["ground_truth_topic"])
    pose = RobotPose()
    follower = Follower()
    runner = NodeRunner(NODE)
    rospy.on_shutdown(runner.stop_all)
    cmd = rospy.Publisher("cmd_vel", Twist, queue_size=1)
    explore_status = Latest("exploration_status", ExplorationStatus)
    loc_status = Latest("localization_status", LocalizationStatus)
    cones_msg = Latest("cones", ConeArray)
    truth_cones = Latest("ground_truth/cones", ConeArray)
    map_msg = Latest("map", OccupancyGrid)
    scan = Latest("scan", LaserScan)
    wait_for(lambda: not rospy.Time.now().is_zero(), 60.0)

    status, reason = "COMPLETE", ""
    exploration, cones, visits, start, loc_time, return_error = {}, [], [], None, None, None
    truth_map = []

    def truth_pose_map():
        if truth.first is None or truth.latest is None:
            return None
        return truth_in_map(truth.first, truth.latest)

    try:
        # (a) explore with SLAM while the cone detector registers cones
        state.set("exploring")
        runner.start("mbot_localization", "slam_node", "slam_node", [slam_config],
                     {"mode": "full", "tf_timeout": p["slam_tf_timeout"]})
        runner.start("mbot_planner", "planner_node", "planner", [planner_config],
                     {"safety_margin": p["safety_margin"]})
        runner.start("mbot_planner", "motion_controller_node", "motion_controller", [ctrl_config])
        runner.start("mbot_explore", "explore_node", "explore", [explore_config],
                     {"autostart": False, "safety_margin": p["safety_margin"]})
        if not wait_for(lambda: pose.get() is not None, 60.0):
            raise MissionError("no tf map -> base_link from slam_node")
        t0 = rospy.Time.now()
        if not wait_for(lambda: call_trigger("explore/start"), 60.0, 1.0):
            raise MissionError("explore/start refused")
        ok = wait_for(lambda: explore_status.msg is not None and explore_status.msg.state in
                      (ExplorationStatus.COMPLETE, ExplorationStatus.FAILED) and
                      (rospy.Time.now() - t0).to_sec() > 1.0, p["explore_timeout"], 0.2)
        e = explore_status.msg
        exploration = dict(status={ExplorationStatus.COMPLETE: "COMPLETE", ExplorationStatus.FAILED: "FAILED"}.get(
            e.state, "timeout") if (ok and e) else "timeout", reason=e.reason if e else "",
            time_s=(rospy.Time.now() - t0).to_sec(), distance_m=e.distance_m if e else None)
        rospy.loginfo("%s: exploration %s after %.1f s", NODE, exploration["status"], exploration["time_s"])
        if exploration["status"] != "COMPLETE":
            raise MissionError("exploration %s: %s" % (exploration["status"], exploration["reason"]))
        runner.stop("explore")
        map_yaml = os.path.join(out, "map.yaml")
        note = save_map(map_yaml)
        if note:
            raise MissionError(note)
        if not call_trigger("save_cones"):
            rospy.logwarn("%s: save_cones failed (cones.yaml not written)", NODE)
        found = ev.rainbow_order([(c.colour, c.position.x, c.position.y) for c in
                                  (cones_msg.msg.cones if cones_msg.msg else [])])
        if truth_cones.msg is not None and truth.first is not None:
            truth_map = [(c.colour, *ev.to_map_frame(truth.first, (c.position.x, c.position.y)))
                         for c in truth_cones.msg.cones]
        cones = ev.cone_errors(found, truth_map)
        rospy.loginfo("%s: %d cones: %s", NODE, len(found), ", ".join(c[0] for c in found))
        if not found:
            raise MissionError("no cone registered")

        # (b) a random start, reached on SLAM, then global localization on the saved map
        state.set("driving to a random start", cones_found=len(found))
        home = pose.get()
        rng = ev.make_rng(p["start_seed"])
        for cand in ev.start_candidates(free_cells(map_msg.msg), home[:2], rng):
            path = plan_to(cand)
            if path is not None:
                follower.follow(path, p["leg_timeout"])
                start = pose.get()
                break
        if start is None:
            raise MissionError("no reachable random start")
        rospy.loginfo("%s: random start (%.2f, %.2f, %.2f); global localization", NODE, *start)
        state.set("global localization")
        runner.stop("slam_node")
        runner.start("mbot_localization", "mcl_node", "mcl_node", [mcl_config],
                     {"map_file": map_yaml, "use_initial_pose": False})
        t_loc = rospy.Time.now()
        wait_for(lambda: loc_status.msg is not None, 30.0)
        if not wander_until_localized(scan, loc_status, cmd, p["localize_timeout"]):
            raise MissionError("not localized within %.0f s" % p["localize_timeout"])
        loc_time = (rospy.Time.now() - t_loc).to_sec()
        est, tp = pose.get(), truth_pose_map()
        if est is not None and tp is not None:
            rospy.loginfo("%s: localized after %.1f s, %.3f m from the truth", NODE, loc_time,
                          math.hypot(est[0] - tp[0], est[1] - tp[1]))

        # the cones in rainbow order, then back to the start
        t_visits = rospy.Time.now()
        for colour, cx, cy in found:
            v = ev.Visit(colour, (cx, cy))
            visits.append(v)
            state.set("visiting the %s cone" % colour, cones_visited=sum(1 for x in visits if x.completed))
            t_leg = rospy.Time.now()
            here = pose.get() or start
            path = None
            for g in ev.standoff_goals((cx, cy), here[:2], p["standoff"]):
                path = plan_to(g)
                if path is not None:
                    break
            if path is None:
                v.reason = "no path to the %s cone" % colour
                rospy.logwarn("%s: %s", NODE, v.reason)
                continue
            try:
                follower.follow(path, p["leg_timeout"])
            except MissionError as e:
                v.reason = str(e)
                continue
            here = pose.get()
            turn_to(pose, cmd, ev.heading_to(here[:2], (cx, cy)), 0.1, 10.0)
            time.sleep(0.5)
            v.completed = True
            v.leg_time_s = (rospy.Time.now() - t_leg).to_sec()
            v.time_s = (rospy.Time.now() - t_visits).to_sec()
            ev.score_visit(v, truth_pose_map(), truth_map)
            rospy.loginfo("%s: %s cone visited after %.1f s: %s m from it", NODE, colour, v.time_s,
                          "n/a" if v.distance_to_cone_m is None else "%.3f" % v.distance_to_cone_m)
        state.set("returning to the start", cones_visited=sum(1 for x in visits if x.completed))
        path = plan_to(start[:2], 0.1)
        if path is None:
            raise MissionError("no path back to the start")
        follower.follow(path, p["leg_timeout"])
        time.sleep(1.0)
        if truth.latest is not None and start is not None:
            tp = truth_pose_map()
            return_error = math.hypot(tp[0] - start[0], tp[1] - start[1]) if tp else None
        if any(not v.completed for v in visits):
            status, reason = "FAILED", "; ".join(v.reason for v in visits if not v.completed)
    except MissionError as e:
        status, reason = "FAILED", str(e)
        rospy.logerr("%s: FAILED: %s", NODE, e)
    finally:
        follower.stop()
        cmd.publish(Twist())
    state.set("FAILED: %s" % reason if status == "FAILED" else "COMPLETE", ERROR if status == "FAILED" else OK)

    report = ev.assemble(status, reason, exploration, cones, visits, start, return_error, loc_time,
                         truth.collisions, len(truth_cones.msg.cones) if truth_cones.msg else None)
    er.write_report(os.path.join(out, "report.json"), report)
    print("\nEvent 2 report (%s):\n%s" % (os.path.join(out, "report.json"), ev.summary(report)), flush=True)
    if not p["exit_when_done"]:
        rospy.spin()
    runner.stop_all()
    return 0


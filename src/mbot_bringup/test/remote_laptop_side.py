#!/usr/bin/env python3
"""The laptop side of test_remote_two_machines.py, run in the laptop's network namespace with
the environment that mbot_env.sh gives it: sees the robot's map, tf and scans, sends a 2D Nav
Goal on move_base_simple/goal, and follows ground_truth/odom until the robot is within
--tolerance of it. Prints one JSON line: map size, tf / scan rates [Hz wall], reached,
final distance [m], wall seconds to reach."""
import argparse
import json
import math
import threading
import time

import rospy
from geometry_msgs.msg import PoseStamped
from nav_msgs.msg import OccupancyGrid, Odometry
from sensor_msgs.msg import LaserScan
from tf2_msgs.msg import TFMessage


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--map-topic", default="ground_truth/map")
    ap.add_argument("--goal", type=float, nargs=2, default=[1.2, 0.0])
    ap.add_argument("--tolerance", type=float, default=0.15)
    ap.add_argument("--rate-window", type=float, default=3.0, help="[s wall] for the tf and scan rates")
    ap.add_argument("--timeout", type=float, default=60.0, help="[s wall] to reach the goal")
    a = ap.parse_args(rospy.myargv()[1:])
    rospy.init_node("laptop_side")
    lock = threading.Lock()
    st = {"map": None, "tf": [], "scan": [], "pose": None}

    def on_tf(m):
        with lock:
            if any(t.header.frame_id.lstrip("/") == "odom" and t.child_frame_id.lstrip("/") == "base_link"
                   for t in m.transforms):
                st["tf"].append(time.time())

    rospy.Subscriber(a.map_topic, OccupancyGrid, lambda m: st.update(map=m), queue_size=1)
    rospy.Subscriber("/tf", TFMessage, on_tf, queue_size=200)
    rospy.Subscriber("scan", LaserScan, lambda m: st["scan"].append(time.time()), queue_size=50)
    rospy.Subscriber("ground_truth/odom", Odometry, lambda m: st.update(pose=m.pose.pose.position), queue_size=5)
    goal_pub = rospy.Publisher("move_base_simple/goal", PoseStamped, queue_size=1, latch=True)
    out = {"map_cells": 0, "tf_rate": 0.0, "scan_rate": 0.0, "reached": False, "final_distance": None,
           "reach_time": None}
    t0 = time.time()
    while time.time() - t0 < 30.0 and (st["map"] is None or st["pose"] is None or len(st["tf"]) < 5):
        time.sleep(0.1)
    if st["map"] is not None:
        out["map_cells"] = st["map"].info.width * st["map"].info.height
    start = time.time()
    time.sleep(a.rate_window)
    with lock:
        out["tf_rate"] = sum(1 for t in st["tf"] if t >= start) / a.rate_window
    out["scan_rate"] = sum(1 for t in st["scan"] if t >= start) / a.rate_window
    goal = PoseStamped()
    goal.header.frame_id = "map"
    goal.header.stamp = rospy.Time(0)
    goal.pose.position.x, goal.pose.position.y = a.goal
    goal.pose.orientation.w = 1.0
    time.sleep(1.0)  # the planner's subscription (a latched publisher delivers it anyway)
    goal_pub.publish(goal)
    sent = time.time()
    while time.time() - sent < a.timeout and not rospy.is_shutdown():
        p = st["pose"]
        if p is not None:
            out["final_distance"] = math.hypot(p.x - a.goal[0], p.y - a.goal[1])
            if out["final_distance"] < a.tolerance:
                out["reached"] = True
                out["reach_time"] = time.time() - sent
                break
        time.sleep(0.1)
    print(json.dumps(out))


if __name__ == "__main__":
    main()

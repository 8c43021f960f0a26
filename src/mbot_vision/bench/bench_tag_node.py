#!/usr/bin/env python3
"""tag_detector_node end to end through ROS: the node pinned to one core (CPU 0), fed rendered
640x480 mono8 scenes (1-4 tags) with a camera_info from this script on the other core, at
several input rates; counts the `tag_detections` messages per second that come back and the
latency from the image stamp. Starts its own roscore on a free port; needs a built workspace
(devel/setup.bash sourced, for mbot_msgs and the node).

    bench_tag_node.py [--seconds S] [--rates 30,60]

Prints a table; never fails on the numbers (a benchmark, not a test).
"""
import argparse
import os
import socket
import subprocess
import sys
import time

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "src"))
sys.path.insert(0, os.path.join(HERE, "..", "..", "mbot_common", "src"))

from mbot_vision.camera import PinholeCamera  # noqa: E402
from mbot_vision.tag_render import random_scene  # noqa: E402


def free_port():
    with socket.socket() as s:
        s.bind(("localhost", 0))
        return s.getsockname()[1]


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--seconds", type=float, default=12.0, help="per input rate")
    ap.add_argument("--rates", default="30,60", help="input image rates [Hz]")
    args, _ = ap.parse_known_args()
    try:
        import rospy
        from mbot_msgs.msg import AprilTagDetectionArray
        from sensor_msgs.msg import CameraInfo, Image
    except ImportError as e:
        print("bench_tag_node: needs ROS and a built workspace (source devel/setup.bash): %s" % e)
        return 0
    port = free_port()
    env = dict(os.environ, ROS_MASTER_URI="http://localhost:%d" % port)
    os.environ["ROS_MASTER_URI"] = env["ROS_MASTER_URI"]
    procs = [subprocess.Popen(["roscore", "-p", str(port)], env=env, stdout=subprocess.DEVNULL,
                              stderr=subprocess.DEVNULL)]
    try:
        time.sleep(3.0)
        cores = sorted(os.sched_getaffinity(0) | set(range(os.cpu_count() or 1)))
        node_core, own = cores[0], (set(cores[1:]) or {cores[0]})
        procs.append(subprocess.Popen(["taskset", "-c", str(node_core), "rosrun", "mbot_vision", "tag_detector_node",
                                       "__name:=tag_detector", "_tag_size:=0.1", "_publish_tf:=true"], env=env,
                                      stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL))
        try:
            os.sched_setaffinity(0, own)
        except OSError:
            pass
        rospy.init_node("bench_tag_node", disable_signals=True)
        cam = PinholeCamera.from_intrinsics(500.0, 500.0, 319.5, 239.5, 640, 480)
        rng = np.random.default_rng(5)
        frames = [random_scene(cam, rng)[0].tobytes() for _ in range(20)]
        pub = rospy.Publisher("camera/image_raw", Image, queue_size=1)
        ipub = rospy.Publisher("camera/camera_info", CameraInfo, queue_size=1, latch=True)
        got = []
        rospy.Subscriber("tag_detections", AprilTagDetectionArray,
                         lambda m: got.append((time.time(), m.header.stamp.to_sec(), len(m.detections))))
        info = CameraInfo(width=640, height=480, K=[500, 0, 319.5, 0, 500, 239.5, 0, 0, 1], D=[0.0] * 5,
                          P=[500, 0, 319.5, 0, 0, 500, 239.5, 0, 0, 0, 1, 0], distortion_model="plumb_bob")
        info.header.frame_id = "camera_optical"
        deadline = time.time() + 20
        while pub.get_num_connections() == 0 and time.time() < deadline:
            time.sleep(0.1)
        ipub.publish(info)
        time.sleep(1.0)
        rows = []
        for rate in [float(r) for r in args.rates.split(",")]:
            del got[:]
            sent, t0, period = 0, time.time(), 1.0 / rate
            while time.time() < t0 + args.seconds:
                m = Image(height=480, width=640, encoding="mono8", step=640, data=frames[sent % len(frames)])
                m.header.stamp = rospy.Time.from_sec(time.time())
                m.header.frame_id = "camera_optical"
                pub.publish(m)
                sent += 1
                time.sleep(max(0.0, t0 + sent * period - time.time()))
            time.sleep(0.5)
            if len(got) < 2:
                rows.append((rate, sent, 0.0, float("nan"), float("nan")))
                continue
            span = got[-1][0] - got[0][0]
            lat = np.array([w - s for w, s, _ in got])
            rows.append((rate, sent, (len(got) - 1) / span, 1e3 * float(np.median(lat)), 1e3 * float(np.percentile(lat, 95))))
        print("tag_detector_node end to end through ROS (node on CPU %d, publisher on the other core; 640x480 "
              "mono8, 1-4 tags)" % node_core)
        print("| input rate | images sent | tag_detections per second | latency median / p95 | target |")
        print("|---|---|---|---|---|")
        for rate, sent, out_rate, lmed, lp95 in rows:
            print("| %.0f Hz | %d | %.1f | %.0f / %.0f ms | >= 30 fps |" % (rate, sent, out_rate, lmed, lp95))
    finally:
        for p in reversed(procs):
            p.terminate()
        for p in procs:
            try:
                p.wait(10)
            except subprocess.TimeoutExpired:
                p.kill()
    return 0


if __name__ == "__main__":
    sys.exit(main())

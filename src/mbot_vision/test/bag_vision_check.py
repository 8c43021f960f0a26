#!/usr/bin/env python3
"""rostest checker of camera_tour_bag.test: tag_detector_node and cone_detector_node on a bag
recorded in the simulator (bags/camera_tour.bag, played with its clock; its tf carries map ->
odom from ground truth, so map -> camera_optical at an image stamp is the true camera pose).
The truth is the world file's tags and cones (`~world`: bags/camera_tour_world.yaml).

Tags: every tag of the world is detected in at least `~min_tag_frames` images; every detection
has an id of the world and a position that tf puts within `~near_tag_tolerance` [m] of the
truth when the tag is at most `~near_range` [m] from the camera, else `~tag_tolerance`; its face
normal within `~tag_angle_tolerance` [rad] for near tags; for the far ones the median normal
error within `~far_median_angle_tolerance` [rad] (a small oblique tag's pose has planar PnP's
tilt ambiguity: single frames were measured 29 deg off at 1.3 m with 4.5 deg of covariance). Cones: once the bag has played, `cones` (the registry) holds
exactly the world's colours, each within `~cone_tolerance` [m] of its true position."""
import math
import sys
import threading
import unittest

import numpy as np
import rospy
import rostest
import tf2_ros
import yaml
from mbot_msgs.msg import AprilTagDetectionArray, ConeArray
from nav_msgs.msg import Odometry

from mbot_common import wait_until_quiet
from mbot_common.tf_lookup import TfLookup, matrix, rotation_from_quaternion


class BagVisionCheck(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("bag_vision_check")
        cls.world = yaml.safe_load(open(rospy.get_param("~world")))
        cls.lock = threading.Lock()
        cls.tag_msgs, cls.cones, cls.gt_stamps = [], None, []
        cls.buffer = tf2_ros.Buffer(rospy.Duration(120.0))
        cls.listener = tf2_ros.TransformListener(cls.buffer)
        cls.tf = TfLookup(cls.buffer, 0.5, "bag_vision_check")
        rospy.Subscriber("tag_detections", AprilTagDetectionArray, cls.on_tags, queue_size=50)
        rospy.Subscriber("cones", ConeArray, lambda m: setattr(cls, "cones", m))
        rospy.Subscriber("ground_truth/odom", Odometry, lambda m: cls.gt_stamps.append(m.header.stamp.to_sec()),
                         queue_size=100)

    @classmethod
    def on_tags(cls, msg):
        # The camera pose is looked up here, while the bag's tf around the stamp is in the buffer.
        out = []
        for d in msg.detections:
            tr = cls.tf.lookup("map", d.pose.header.frame_id, d.pose.header.stamp)
            if tr is None:
                continue
            R, t = matrix(tr)
            p, q = d.pose.pose.pose.position, d.pose.pose.pose.orientation
            pos = R @ np.array([p.x, p.y, p.z]) + t
            normal = R @ rotation_from_quaternion(q.x, q.y, q.z, q.w)[:, 2]  # the tag's z axis
            cov = np.array(d.pose.pose.covariance).reshape(6, 6)
            sigma_rot = math.sqrt(max(0.0, float(np.linalg.eigvalsh(cov[3:, 3:]).max())))
            out.append((d.id, pos, normal, sigma_rot, t))
        with cls.lock:
            cls.tag_msgs.append(out)

    def wait_for_bag_end(self):
        """Until ground truth has come and then stopped for `~quiet` wall seconds."""
        return wait_until_quiet(lambda: len(self.gt_stamps), rospy.get_param("~quiet", 4.0),
                                rospy.get_param("~wall_limit", 120.0), rospy.is_shutdown)

    def test_tags_and_cones(self):
        self.assertTrue(self.wait_for_bag_end(), "the bag did not play (%d ground-truth messages)" % len(self.gt_stamps))
        with self.lock:
            frames = list(self.tag_msgs)
        self.check_tags(frames)
        self.check_cones()

    def check_tags(self, frames):
        tol, near_tol = rospy.get_param("~tag_tolerance", 0.05), rospy.get_param("~near_tag_tolerance", 0.02)
        near_range = rospy.get_param("~near_range", 1.05)
        ang_tol = rospy.get_param("~tag_angle_tolerance", math.radians(3.0))
        far_ang_tol = rospy.get_param("~far_median_angle_tolerance", math.radians(10.0))
        min_frames = rospy.get_param("~min_tag_frames", 10)
        truth = {t["id"]: t for t in self.world["tags"]}
        seen = {i: [] for i in truth}
        self.assertGreater(len(frames), 20, "too few tag_detections messages (%d)" % len(frames))
        for dets in frames:
            for tag_id, pos, normal, sigma_rot, cam in dets:
                self.assertIn(tag_id, truth, "tag %d is not in the world" % tag_id)
                seen[tag_id].append((pos, normal, sigma_rot, cam))
        rows = {}
        for tag_id, t in truth.items():
            true_pos = np.array([t["x"], t["y"], t["z"]])
            true_normal = np.array([math.cos(t["yaw"]), math.sin(t["yaw"]), 0.0])
            rows[tag_id] = []
            for pos, normal, sigma_rot, cam in seen[tag_id]:
                rng = float(np.linalg.norm(true_pos - cam))
                err = float(np.linalg.norm(pos - true_pos))
                ang = math.acos(max(-1.0, min(1.0, float(normal @ true_normal))))
                rows[tag_id].append((rng, err, ang, sigma_rot))
            r = rows[tag_id]
            near, far = [x for x in r if x[0] <= near_range], [x for x in r if x[0] > near_range]
            fmt = lambda v: "%.4f" % v if v == v else "-"  # noqa: E731
            rospy.loginfo("tag %d: %d frames (%d within %.2f m), ranges %s m; position error max: near %s m, far %s "
                          "m; normal error: near max %s deg, far median %s / max %s deg", tag_id, len(r), len(near),
                          near_range, "%.2f-%.2f" % (min(x[0] for x in r), max(x[0] for x in r)) if r else "-",
                          fmt(max((x[1] for x in near), default=float("nan"))),
                          fmt(max((x[1] for x in far), default=float("nan"))),
                          fmt(math.degrees(max((x[2] for x in near), default=float("nan")))),
                          fmt(math.degrees(float(np.median([x[2] for x in far]))) if far else float("nan")),
                          fmt(math.degrees(max((x[2] for x in far), default=float("nan")))))
        for tag_id, r in rows.items():
            self.assertGreaterEqual(len(r), min_frames, "tag %d detected in %d frames" % (tag_id, len(r)))
            for rng, err, ang, _ in r:
                self.assertLess(err, near_tol if rng <= near_range else tol,
                                "tag %d seen from %.2f m off by %.3f m" % (tag_id, rng, err))
                if rng <= near_range:
                    self.assertLess(ang, ang_tol, "tag %d seen from %.2f m: normal off by %.1f deg"
                                    % (tag_id, rng, math.degrees(ang)))
            # Far (small, oblique) tags: planar PnP's tilt ambiguity sometimes picks the mirrored
            # solution (tens of degrees off with a few degrees of covariance), so their normals
            # are held to the median only.
            far = [ang for rng, _, ang, _ in r if rng > near_range]
            if far:
                self.assertLess(float(np.median(far)), far_ang_tol, "tag %d: median normal error %.1f deg beyond %.2f m"
                                % (tag_id, math.degrees(float(np.median(far))), near_range))

    def check_cones(self):
        tol = rospy.get_param("~cone_tolerance", 0.10)
        want = {c["colour"]: c for c in self.world["cones"]}
        self.assertIsNotNone(self.cones, "no cones message")
        got = {c.colour: c for c in self.cones.cones}
        rospy.loginfo("cones: %s", ", ".join("%s off by %.3f m (%d sightings)" % (
            k, math.hypot(got[k].position.x - want[k]["x"], got[k].position.y - want[k]["y"]), got[k].sightings)
            for k in sorted(want) if k in got))
        self.assertEqual(sorted(got), sorted(want))
        for colour, c in want.items():
            err = math.hypot(got[colour].position.x - c["x"], got[colour].position.y - c["y"])
            self.assertLess(err, tol, "%s cone off by %.3f m" % (colour, err))


if __name__ == "__main__":
    rostest.rosrun("mbot_vision", "bag_vision_check", BagVisionCheck, sys.argv)

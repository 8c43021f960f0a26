#!/usr/bin/env python3
"""rostest of the camera path in the simulator (sim_vision.test, sim_vision_empty.test): the
simulated camera renders the world's tags and cones, tag_detector_node and cone_detector_node
see them. The truth is the world file's (`~world`); the robot stands at its start pose, with
map -> odom from ground truth.

With `~expect_empty` false: every tag of the world in view is published with its id and a pose
that tf puts within `~tag_tolerance` [m] (`~tag_angle_tolerance` [rad] for the face normal) of
the truth, nearer tags within `~near_tag_tolerance`; every cone in view appears in `cones` with
its colour within `~cone_tolerance` [m], and no other colour is reported (the world's patches
and floor marks are not cones). With `~expect_empty` true (the camera faces a bare wall):
`tag_detections` and `cone_detections` keep arriving, all empty, and `cones` stays empty.
"""
import math
import sys
import time
import unittest

import numpy as np
import rospy
import rostest
import tf2_ros
import yaml
from mbot_msgs.msg import AprilTagDetectionArray, ConeArray

from mbot_common.tf_lookup import TfLookup, matrix, rotation_from_quaternion


class SimVisionTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("sim_vision_check")
        cls.world = yaml.safe_load(open(rospy.get_param("~world")))
        cls.expect_empty = rospy.get_param("~expect_empty", False)
        cls.tags, cls.cone_frames, cls.cones = [], [], None
        cls.buffer = tf2_ros.Buffer(rospy.Duration(30.0))
        cls.listener = tf2_ros.TransformListener(cls.buffer)
        cls.tf = TfLookup(cls.buffer, 0.5, "sim_vision_check")
        rospy.Subscriber("tag_detections", AprilTagDetectionArray, cls.tags.append)
        rospy.Subscriber("cone_detections", ConeArray, cls.cone_frames.append)
        rospy.Subscriber("cones", ConeArray, lambda m: setattr(cls, "cones", m))

    def wait(self, seconds):
        end = time.time() + seconds
        while time.time() < end and not rospy.is_shutdown():
            time.sleep(0.1)

    def wait_for(self, what, seconds):
        end = time.time() + seconds
        while time.time() < end and not rospy.is_shutdown():
            if what():
                return True
            time.sleep(0.2)
        return False

    def test_camera_path(self):
        self.assertTrue(self.wait_for(lambda: len(self.tags) >= 10 and len(self.cone_frames) >= 10, 60),
                        "tag_detections / cone_detections do not arrive (%d / %d messages)"
                        % (len(self.tags), len(self.cone_frames)))
        if self.expect_empty:
            self.wait(3.0)
            self.assertTrue(all(len(m.detections) == 0 for m in self.tags), "tags seen facing a bare wall")
            self.assertTrue(all(len(m.cones) == 0 for m in self.cone_frames), "cones seen facing a bare wall")
            self.assertTrue(self.cones is None or len(self.cones.cones) == 0)
            return
        self.check_tags()
        self.check_cones()

    def check_tags(self):
        tol, near_tol = rospy.get_param("~tag_tolerance", 0.05), rospy.get_param("~near_tag_tolerance", 0.02)
        ang_tol = rospy.get_param("~tag_angle_tolerance", math.radians(3.0))
        errors = {t["id"]: [] for t in self.world["tags"]}
        for msg in list(self.tags)[-20:]:
            for d in msg.detections:
                self.assertIn(d.id, errors, "tag %d is not in the world" % d.id)
                tr = self.tf.lookup("map", d.pose.header.frame_id, d.pose.header.stamp)
                if tr is None:
                    continue
                R, t = matrix(tr)
                p = d.pose.pose.pose
                pos = R @ np.array([p.position.x, p.position.y, p.position.z]) + t
                q = p.orientation
                normal_cam = rotation_from_quaternion(q.x, q.y, q.z, q.w)[:, 2]  # the tag's z axis
                cov = np.array(d.pose.pose.covariance).reshape(6, 6)
                sigma_rot = math.sqrt(max(0.0, float(np.linalg.eigvalsh(cov[3:, 3:]).max())))
                errors[d.id].append((pos, R @ normal_cam, sigma_rot))
        for truth in self.world["tags"]:
            seen = errors[truth["id"]]
            self.assertGreaterEqual(len(seen), 5, "tag %d seen in %d of the last 20 frames" % (truth["id"], len(seen)))
            true_pos = np.array([truth["x"], truth["y"], truth["z"]])
            true_normal = np.array([math.cos(truth["yaw"]), math.sin(truth["yaw"]), 0.0])
            cam_range = math.hypot(truth["x"] - 0.08, truth["y"])  # the robot stands at the origin
            limit = near_tol if cam_range <= 1.05 else tol
            errs = [float(np.linalg.norm(pos - true_pos)) for pos, _, _ in seen]
            angs = [math.degrees(math.acos(max(-1.0, min(1.0, float(n @ true_normal))))) for _, n, _ in seen]
            rospy.loginfo("tag %d at %.2f m: %d sightings, position error max %.4f m, normal error max %.2f deg, "
                          "covariance rotation sigma %.2f deg", truth["id"], cam_range, len(seen), max(errs), max(angs),
                          math.degrees(max(s for _, _, s in seen)))
            for pos, normal, sigma_rot in seen:
                err = float(np.linalg.norm(pos - true_pos))
                ang = math.acos(max(-1.0, min(1.0, float(normal @ true_normal))))
                self.assertLess(err, limit, "tag %d at %.2f m off by %.3f m" % (truth["id"], cam_range, err))
                # Near tags: the bar. Far (small) tags: within 3 sigma of the published
                # covariance (the face normal of a 20 px tag is poorly determined, and the
                # covariance must say so).
                allowed = ang_tol if cam_range <= 1.05 else max(ang_tol, 3.0 * sigma_rot)
                self.assertLess(ang, allowed, "tag %d at %.2f m: normal off by %.1f deg (covariance: %.1f deg)"
                                % (truth["id"], cam_range, math.degrees(ang), math.degrees(sigma_rot)))

    def check_cones(self):
        tol = rospy.get_param("~cone_tolerance", 0.10)
        want = {c["colour"]: c for c in self.world["cones"]}
        ok = self.wait_for(lambda: self.cones is not None and len(self.cones.cones) >= len(want), 30)
        self.assertTrue(ok, "cones: %s" % (None if self.cones is None else [c.colour for c in self.cones.cones]))
        got = {c.colour: c for c in self.cones.cones}
        self.assertEqual(sorted(got), sorted(want))
        rospy.loginfo("cones: %s", ", ".join("%s off by %.3f m (%d sightings)" % (
            k, math.hypot(got[k].position.x - want[k]["x"], got[k].position.y - want[k]["y"]), got[k].sightings)
            for k in sorted(want)))
        for colour, c in want.items():
            err = math.hypot(got[colour].position.x - c["x"], got[colour].position.y - c["y"])
            self.assertLess(err, tol, "%s cone off by %.3f m" % (colour, err))


if __name__ == "__main__":
    rostest.rosrun("mbot_bringup", "sim_vision", SimVisionTest, sys.argv)

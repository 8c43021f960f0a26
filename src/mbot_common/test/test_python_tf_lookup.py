"""mbot_common.tf_lookup on a real tf2 buffer filled by hand (no roscore): a lookup that works,
one that fails softly with one warning naming the frames, and the matrix conversion."""
import math
import os
import sys

import numpy as np
import pytest

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "src"))

rospy = pytest.importorskip("rospy")
tf2_ros = pytest.importorskip("tf2_ros")
from geometry_msgs.msg import TransformStamped  # noqa: E402

from mbot_common.tf_lookup import TfLookup, matrix, rotation_from_quaternion  # noqa: E402


def transform(parent, child, x, y, yaw, stamp):
    t = TransformStamped()
    t.header.frame_id, t.child_frame_id, t.header.stamp = parent, child, rospy.Time(stamp)
    t.transform.translation.x, t.transform.translation.y = x, y
    t.transform.rotation.z, t.transform.rotation.w = math.sin(yaw / 2), math.cos(yaw / 2)
    return t


def test_lookup_and_soft_failure():
    buf = tf2_ros.Buffer(rospy.Duration(10), debug=False)  # debug=True would call the master
    buf.set_transform(transform("map", "base_link", 1.0, 2.0, math.pi / 2, 1.0), "test")
    buf.set_transform(transform("map", "base_link", 1.0, 2.0, math.pi / 2, 2.0), "test")
    warnings = []
    tf = TfLookup(buf, timeout=0.0, node_name="n", warn=lambda period, fmt, *a: warnings.append(fmt % a))
    got = tf.lookup("map", "base_link", rospy.Time(1.5))
    R, t = matrix(got)
    assert t == pytest.approx([1.0, 2.0, 0.0])
    assert R @ np.array([1.0, 0, 0]) == pytest.approx([0, 1.0, 0])
    assert warnings == []
    assert tf.lookup("map", "camera_optical", rospy.Time(1.5)) is None
    assert tf.lookup("map", "base_link", rospy.Time(5.0)) is None  # extrapolation into the future
    assert len(warnings) == 2 and "map <- camera_optical at t=1.500" in warnings[0]


def test_degenerate_rotations_have_no_matrix():
    assert rotation_from_quaternion(0, 0, 0, 0) is None
    assert rotation_from_quaternion(float("nan"), 0, 0, 1) is None
    assert rotation_from_quaternion(0, 0, 0, 2) == pytest.approx(np.eye(3))

"""tag_markers: axes along the tag's rotated frame, as long as its edge, colours x/y/z, the id
label, DELETEALL first, an empty detection list."""
import math

from mbot_msgs.msg import AprilTagDetection, AprilTagDetectionArray
from visualization_msgs.msg import Marker

from mbot_vision.tag_markers import rotate, tag_markers


def detection(tag_id, pos, q, size):
    d = AprilTagDetection()
    d.id, d.size = tag_id, size
    p = d.pose.pose.pose
    p.position.x, p.position.y, p.position.z = pos
    p.orientation.x, p.orientation.y, p.orientation.z, p.orientation.w = q
    return d


def test_rotate():
    s = math.sqrt(0.5)
    x, y, z = rotate((0.0, 0.0, s, s), (1.0, 0.0, 0.0))  # 90 deg about z
    assert abs(x) < 1e-12 and abs(y - 1.0) < 1e-12 and abs(z) < 1e-12


def test_axes_and_labels_follow_each_tag():
    arr = AprilTagDetectionArray()
    arr.header.frame_id = "camera_optical"
    s = math.sqrt(0.5)
    arr.detections = [detection(7, (0.1, 0.0, 1.0), (0.0, 0.0, 0.0, 1.0), 0.065),
                      detection(3, (0.0, 0.2, 2.0), (s, 0.0, 0.0, s), 0.1)]  # 90 deg about x
    m = tag_markers(arr).markers
    assert m[0].action == Marker.DELETEALL
    assert len(m) == 5
    axes, label = m[1], m[2]
    assert axes.type == Marker.LINE_LIST and axes.header.frame_id == "camera_optical"
    assert len(axes.points) == 6 and len(axes.colors) == 6
    tip_x = axes.points[1]
    assert abs(tip_x.x - 0.165) < 1e-9 and abs(tip_x.z - 1.0) < 1e-9
    assert axes.colors[0].r == 1.0 and axes.colors[2].g > 0.8 and axes.colors[4].b == 1.0
    assert label.type == Marker.TEXT_VIEW_FACING and label.text == "id 7"
    # The second tag is turned 90 degrees about x: its y axis points along the camera's +z.
    axes2 = m[3]
    o, tip_y = axes2.points[2], axes2.points[3]
    assert abs(tip_y.z - o.z - 0.1) < 1e-9 and abs(tip_y.y - o.y) < 1e-9
    assert m[4].text == "id 3" and m[3].id == m[4].id == 1


def test_no_detections_clears_the_view():
    m = tag_markers(AprilTagDetectionArray()).markers
    assert len(m) == 1 and m[0].action == Marker.DELETEALL

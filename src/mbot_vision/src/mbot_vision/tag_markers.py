"""rviz markers for AprilTag detections (tag_detector_node's `tag_markers`): each tag's pose as
three axis arrows (x red, y green, z blue, as long as the tag's edge) and its id as a label,
in the detections' frame (the camera's). The array starts with DELETEALL, so tags that left
the view disappear."""
from geometry_msgs.msg import Point
from visualization_msgs.msg import Marker, MarkerArray

AXES = ((1.0, 0.0, 0.0, (1.0, 0.1, 0.1)), (0.0, 1.0, 0.0, (0.1, 0.9, 0.1)), (0.0, 0.0, 1.0, (0.2, 0.3, 1.0)))


def rotate(q, v):
    """v rotated by the unit quaternion q = (x, y, z, w)."""
    x, y, z, w = q
    vx, vy, vz = v
    # t = 2 q_vec x v; v' = v + w t + q_vec x t
    tx, ty, tz = 2 * (y * vz - z * vy), 2 * (z * vx - x * vz), 2 * (x * vy - y * vx)
    return (vx + w * tx + (y * tz - z * ty), vy + w * ty + (z * tx - x * tz), vz + w * tz + (x * ty - y * tx))


def tag_markers(detections, lifetime=None):
    """MarkerArray for an mbot_msgs/AprilTagDetectionArray: per tag, namespace `tag_axes` (one
    LINE_LIST with the three axes, per-vertex colours) and `tag_ids` (TEXT_VIEW_FACING "id N"
    beside the tag), marker id = the detection's index."""
    out = MarkerArray()
    out.markers.append(Marker(action=Marker.DELETEALL))
    for i, d in enumerate(detections.detections):
        p = d.pose.pose.pose
        q = (p.orientation.x, p.orientation.y, p.orientation.z, p.orientation.w)
        o = (p.position.x, p.position.y, p.position.z)
        size = d.size if d.size > 0 else 0.05
        axes = Marker(type=Marker.LINE_LIST, action=Marker.ADD, ns="tag_axes", id=i)
        axes.header = detections.header
        axes.pose.orientation.w = 1.0
        axes.scale.x = max(0.002, 0.08 * size)  # line width
        for ax, ay, az, (r, g, b) in AXES:
            tip = rotate(q, (size * ax, size * ay, size * az))
            axes.points += [Point(*o), Point(o[0] + tip[0], o[1] + tip[1], o[2] + tip[2])]
            for _ in range(2):
                c = axes.color.__class__(r=r, g=g, b=b, a=1.0)
                axes.colors.append(c)
        axes.color.a = 1.0
        label = Marker(type=Marker.TEXT_VIEW_FACING, action=Marker.ADD, ns="tag_ids", id=i)
        label.header = detections.header
        label.pose.orientation.w = 1.0
        up = rotate(q, (0.0, -0.9 * size, 0.0))  # above the tag (its y points down in the image)
        label.pose.position.x, label.pose.position.y, label.pose.position.z = (o[k] + up[k] for k in range(3))
        label.scale.z = max(0.02, 0.6 * size)
        label.color.r = label.color.g = label.color.b = label.color.a = 1.0
        label.text = "id %d" % d.id
        if lifetime is not None:
            axes.lifetime = label.lifetime = lifetime
        out.markers += [axes, label]
    return out

"""Coloured-cone detection by colour segmentation and cone geometry, without ROS.

A cone is found in three steps:

1. **Segmentation.** The image is converted to HSV (OpenCV's scale: hue 0-179, saturation and
   value 0-255) and thresholded with the colour's ranges (a colour may have several, red wraps
   around hue 0), then cleaned by a morphological opening and closing.
2. **Shape.** Each connected blob must look like a cone standing on the floor: large enough, not
   cut by the image border, taller than wide within limits, narrowing towards the top (the
   width near the top is a fraction of the width near the bottom), symmetric (both edges slope
   alike: a cone cut by an occluding edge is not measured), filling about half of its
   bounding box (a triangle fills 0.5, a rectangle 1.0), and with its lowest row below the
   horizon, so that the ray through it meets the floor in front of the camera.
3. **Range.** Two independent ranges: from the *apparent height* (the apex at the known cone
   height above the floor and the near rim of the base on the floor: the distance at which
   they project as far apart as observed) and from the *floor contact* (the ray through the
   bottom of the silhouette meets the floor plane). A cone gives both the same; a coloured
   patch on a wall, a mark on the floor or a blob of the right colour in the air does not, so
   the two must agree within `range_agreement`. The range is their mean; the bearing comes from
   the blob's column through the intrinsics.

Geometry is done in the robot frame (`base_link`: x forward, y left, z up, the floor at z = 0)
with the camera's pose in it (`CameraMount`), so a tilted camera works too.
"""
import math
from collections import namedtuple

import cv2
import numpy as np

# The colour names mbot_msgs/Cone uses, in rainbow order (the order save_cones writes).
COLOURS = ("red", "orange", "yellow", "green", "blue", "violet")

# camera_optical -> base_link of the MBot's URDF: the camera 0.08 m ahead and 0.10 m above
# base_link, looking forward (optical z = base x, optical x = base -y, optical y = base -z).
DEFAULT_MOUNT_ROTATION = ((0.0, 0.0, 1.0), (-1.0, 0.0, 0.0), (0.0, -1.0, 0.0))
DEFAULT_MOUNT_TRANSLATION = (0.08, 0.0, 0.10)


class ConeConfigError(ValueError):
    """A colour table or option with a wrong value; the message names it."""


class CameraMount:
    """A camera (mbot_vision.camera.PinholeCamera) and its pose in base_link.

    `rotation` (3x3, row-major) turns camera_optical vectors into base_link vectors and
    `translation` is the optical centre in base_link [m]. The geometry works on ideal
    (undistorted) pixels: `ideal()` removes the lens distortion of an image point first."""

    def __init__(self, camera, rotation=DEFAULT_MOUNT_ROTATION, translation=DEFAULT_MOUNT_TRANSLATION):
        self.camera = camera
        self.fx, self.fy, self.cx, self.cy = camera.fx, camera.fy, camera.cx, camera.cy
        self.R = np.asarray(rotation, dtype=float).reshape(3, 3)
        self.t = np.asarray(translation, dtype=float).reshape(3)
        if not np.all(np.isfinite(self.R)) or not np.allclose(self.R @ self.R.T, np.eye(3), atol=1e-3) \
                or not np.all(np.isfinite(self.t)):
            raise ConeConfigError("the camera pose must be a finite rotation matrix and translation")

    def ideal(self, u, v):
        """The distortion-free pixel of image point (u, v)."""
        if not self.camera.has_distortion:
            return float(u), float(v)
        p = self.camera.undistort_pixels([[u, v]])[0]
        return float(p[0]), float(p[1])

    def ray(self, u, v):
        """Unit direction in base_link of the ray through ideal pixel (u, v)."""
        d = self.R @ np.array([(u - self.cx) / self.fx, (v - self.cy) / self.fy, 1.0])
        return d / np.linalg.norm(d)

    def project(self, p):
        """Ideal pixel (u, v) of the base_link point p, or None when it is behind the camera."""
        q = self.R.T @ (np.asarray(p, dtype=float) - self.t)
        if q[2] <= 1e-9:
            return None
        return self.fx * q[0] / q[2] + self.cx, self.fy * q[1] / q[2] + self.cy


ConeOptions = namedtuple("ConeOptions", [
    "colours",          # {name: [((h_lo, s_lo, v_lo), (h_hi, s_hi, v_hi)), ...]} (OpenCV HSV)
    "cone_height",      # [m] apex above the floor
    "cone_radius",      # [m] base radius
    "min_area",         # [px] smallest blob
    "min_height_px",    # [px] smallest blob height
    "aspect_min",       # height / width of the bounding box, lower limit
    "aspect_max",       # upper limit
    "taper_max",        # width at 25 % from the top / width at 80 % from the top, upper limit
    "symmetry_min",     # smaller / larger slope of the left and right edges, lower limit
    "fill_min",         # blob area / bounding-box area, lower limit
    "fill_max",         # upper limit
    "range_agreement",  # |height range - floor range| / their mean, upper limit
    "max_range",        # [m] detections further away are dropped
    "morph_kernel",     # [px] side of the square structuring element (0: no morphology)
    "border_margin",    # [px] blobs this close to the image border are truncated: dropped
])


def options_from_params(p, colours):
    """ConeOptions from a parameter dict (mbot_vision.params.CONE_DETECTOR_PARAMS names) and a
    colour table (see parse_colour_table)."""
    return ConeOptions(colours=colours, **{f: p[f] for f in ConeOptions._fields if f != "colours"})


def parse_colour_table(table):
    """Checks a colour table (a dict parsed from the colours YAML) and returns it as
    {name: [((h, s, v), (h, s, v)), ...]}; ConeConfigError names the first bad entry."""
    if not isinstance(table, dict) or not table:
        raise ConeConfigError("the colour table must be a non-empty mapping colour -> list of [[h,s,v],[h,s,v]]")
    out = {}
    for name, ranges in table.items():
        if name not in COLOURS:
            raise ConeConfigError("unknown colour %r (expected one of %s)" % (name, ", ".join(COLOURS)))
        if not isinstance(ranges, list) or not ranges:
            raise ConeConfigError("colour %s: expected a non-empty list of [[h,s,v],[h,s,v]] ranges" % name)
        parsed = []
        for i, r in enumerate(ranges):
            try:
                lo, hi = (tuple(int(c) for c in r[0]), tuple(int(c) for c in r[1]))
                ok = len(r) == 2 and len(lo) == 3 and len(hi) == 3
            except (TypeError, ValueError, IndexError):
                ok = False
            if not ok:
                raise ConeConfigError("colour %s, range %d: expected [[h, s, v], [h, s, v]], got %r" % (name, i, r))
            limits = (179, 255, 255)
            if any(not (0 <= a <= b <= m) for a, b, m in zip(lo, hi, limits)):
                raise ConeConfigError("colour %s, range %d: need 0 <= low <= high <= (179, 255, 255), got %r"
                                      % (name, i, r))
            parsed.append((lo, hi))
        out[name] = parsed
    return out


def check_options(o):
    """ConeConfigError naming the first option out of its range."""
    positive = ("cone_height", "cone_radius", "max_range", "aspect_min", "aspect_max", "range_agreement")
    for name in positive:
        v = getattr(o, name)
        if not (isinstance(v, (int, float)) and math.isfinite(v) and v > 0):
            raise ConeConfigError("%s must be > 0, got %r" % (name, v))
    if o.aspect_min >= o.aspect_max:
        raise ConeConfigError("aspect_min must be < aspect_max")
    if not (0 < o.fill_min < o.fill_max <= 1):
        raise ConeConfigError("need 0 < fill_min < fill_max <= 1")
    if not (0 < o.taper_max <= 1):
        raise ConeConfigError("taper_max must be in (0, 1]")
    if not (0 <= o.symmetry_min <= 1):
        raise ConeConfigError("symmetry_min must be in [0, 1]")
    for name in ("min_area", "min_height_px", "morph_kernel", "border_margin"):
        if int(getattr(o, name)) < 0:
            raise ConeConfigError("%s must be >= 0" % name)


ConeDetection = namedtuple("ConeDetection", [
    "colour",        # colour name
    "bbox",          # (x, y, w, h) [px]
    "base_px",       # (u, v) bottom centre of the silhouette [px]
    "apex_px",       # (u, v) top of the silhouette [px]
    "area",          # [px]
    "confidence",    # [0, 1] from the shape and range checks
    "bearing",       # [rad] in base_link, counter-clockwise from x
    "range",         # [m] horizontal distance from base_link's origin to the cone axis
    "range_height",  # [m] the same from the apparent height
    "range_floor",   # [m] the same from the floor contact
    "position",      # (x, y) of the cone axis in base_link [m]
])


def colour_mask(hsv, ranges, kernel):
    """Binary mask (uint8 0/255) of the pixels in any of the HSV ranges, opened and closed."""
    mask = np.zeros(hsv.shape[:2], np.uint8)
    for lo, hi in ranges:
        mask |= cv2.inRange(hsv, np.array(lo, np.uint8), np.array(hi, np.uint8))
    if kernel > 0:
        k = np.ones((kernel, kernel), np.uint8)
        mask = cv2.morphologyEx(mask, cv2.MORPH_OPEN, k)
        mask = cv2.morphologyEx(mask, cv2.MORPH_CLOSE, k)
    return mask


def row_extents(blob):
    """(left, right, filled) per row of a blob mask: the first and last set column (0 where a row
    is empty) and whether the row has any; one vectorised pass the shape checks and the apex
    fit share."""
    filled = blob.any(axis=1)
    left = np.argmax(blob, axis=1)
    right = blob.shape[1] - 1 - np.argmax(blob[:, ::-1], axis=1)
    return np.where(filled, left, 0), np.where(filled, right, 0), filled


def _middle_rows(h):
    """The rows 15-75 % of a blob's height, where a cone's sides are straight lines."""
    return np.arange(int(0.15 * h), int(0.75 * h) + 1)


def symmetry(blob):
    """How alike the slopes of the left and right edges of a blob are (rows 15-75 % of its
    height): 1 for a cone seen from anywhere (a level camera keeps its axis vertical), near 0
    when one side is cut straight by an occluding edge."""
    left, right, filled = row_extents(blob)
    rr = _middle_rows(blob.shape[0])
    rr = rr[filled[rr]]
    lefts, rights = left[rr], right[rr]
    if len(rr) < 4:
        return 1.0  # too small to tell; the other checks decide
    sl = -np.polyfit(rr, lefts, 1)[0]  # the left edge moves left going down
    sr = np.polyfit(rr, rights, 1)[0]
    if sl <= 0 or sr <= 0:
        return 0.0
    return float(min(sl, sr) / max(sl, sr))


def shape_score(blob, o):
    """(score in [0, 1], why) for one blob's mask cropped to its bounding box; score 0 is a
    rejection and `why` names the failed check."""
    h, w = blob.shape
    area = int(np.count_nonzero(blob))
    if area < o.min_area or h < o.min_height_px:
        return 0.0, "small"
    aspect = h / float(w)
    if not (o.aspect_min <= aspect <= o.aspect_max):
        return 0.0, "aspect %.2f" % aspect
    fill = area / float(h * w)
    if not (o.fill_min <= fill <= o.fill_max):
        return 0.0, "fill %.2f" % fill
    left, right, filled = row_extents(blob)
    width = np.where(filled, right - left + 1, 0)
    top = max(int(width[min(h - 1, int(round(0.25 * h)))]), 1)
    bottom = max(int(width[min(h - 1, int(round(0.80 * h)))]), 1)
    taper = top / float(bottom)
    if taper > o.taper_max:
        return 0.0, "taper %.2f" % taper
    sym = symmetry(blob)
    if sym < o.symmetry_min:
        return 0.0, "symmetry %.2f" % sym
    # Soft scores: a cone's silhouette fills ~0.55 of its box and tapers to ~0.3 at 25 %.
    s_fill = 1.0 - min(1.0, abs(fill - 0.55) / 0.3)
    s_taper = 1.0 - taper / o.taper_max * 0.5
    return max(0.05, 0.5 * s_fill + 0.5 * s_taper), "ok"


def range_from_height(mount, bearing_dir, apex_v, base_v, cone_height, cone_radius, max_range):
    """Horizontal distance d [m] from the camera to the cone axis along `bearing_dir` (unit
    vector in the floor plane) at which the apex (height `cone_height` on the axis) and the near
    rim of the base (floor, d - radius) project `base_v - apex_v` pixels apart. None when no
    distance in (radius, max_range] fits."""
    target = base_v - apex_v
    cam = mount.t

    def spread(d):
        near = mount.project((cam[0] + (d - cone_radius) * bearing_dir[0], cam[1] + (d - cone_radius) * bearing_dir[1], 0.0))
        apex = mount.project((cam[0] + d * bearing_dir[0], cam[1] + d * bearing_dir[1], cone_height))
        if near is None or apex is None:
            return None
        return near[1] - apex[1]

    lo, hi = cone_radius * 1.5, max_range
    s_lo, s_hi = spread(lo), spread(hi)
    if s_lo is None or s_hi is None or not (s_hi <= target <= s_lo):
        return None
    for _ in range(50):  # the spread falls monotonically with the distance
        mid = 0.5 * (lo + hi)
        s = spread(mid)
        if s is None:
            return None
        if s > target:
            lo = mid
        else:
            hi = mid
    return 0.5 * (lo + hi)


def range_from_floor(mount, u, v, cone_radius):
    """Horizontal distance [m] from the camera to the cone axis from the floor point seen at
    pixel (u, v) (the near rim of the base) and the base radius; None when the ray does not
    meet the floor in front of the camera."""
    d = mount.ray(u, v)
    if d[2] >= -1e-6:
        return None  # at or above the horizon
    s = -mount.t[2] / d[2]
    return math.hypot(s * d[0], s * d[1]) + cone_radius


class ConeDetector:
    """Finds cones of the configured colours in BGR images (see the module docstring)."""

    def __init__(self, options):
        check_options(options)
        self.o = options._replace(colours=parse_colour_table(options.colours))

    def masks(self, bgr):
        """{colour: mask} of the segmentation step (for debugging and the overlay image)."""
        hsv = cv2.cvtColor(bgr, cv2.COLOR_BGR2HSV)
        return {name: colour_mask(hsv, ranges, self.o.morph_kernel) for name, ranges in self.o.colours.items()}

    def candidates(self, bgr):
        """(colour, bbox, area, blob mask, shape score) of every blob that passes the colour and
        shape checks (no geometry yet: this part needs no intrinsics)."""
        if bgr is None or bgr.ndim != 3 or bgr.shape[2] != 3 or bgr.dtype != np.uint8:
            raise ValueError("expected an HxWx3 uint8 BGR image")
        H, W = bgr.shape[:2]
        m = self.o.border_margin
        for name, mask in self.masks(bgr).items():
            n, labels, stats, _ = cv2.connectedComponentsWithStats(mask, connectivity=8)
            for i in range(1, n):
                x, y, w, h, area = (int(v) for v in stats[i])
                if x <= m or y <= m or x + w >= W - m or y + h >= H - m:
                    continue  # truncated by the image border: its geometry would be wrong
                blob = labels[y:y + h, x:x + w] == i
                score, _ = shape_score(blob, self.o)
                if score > 0.0:
                    yield name, (x, y, w, h), area, blob, score

    def detect(self, bgr, mount):
        """[ConeDetection] for one BGR uint8 image; `mount` is the CameraMount."""
        out = []
        for name, bbox, area, blob, score in self.candidates(bgr):
            det = self._locate(name, blob, bbox, area, score, mount)
            if det is not None:
                out.append(det)
        return out

    def _locate(self, name, blob, bbox, area, score, mount):
        x, y, w, h = bbox
        # The bottom centre: the middle of the lowest rows' extent; the apex: the top row.
        # Pixel centres are at integer coordinates: row r covers [r - 0.5, r + 0.5].
        cols = np.flatnonzero(blob[max(0, h - 3):].any(axis=0))
        base = (x + 0.5 * (cols[0] + cols[-1]), y + h - 0.5)  # the lower edge of the lowest row
        apex = apex_of(blob, x, y)
        if (y - 0.5) - apex[1] > 3.0 + 0.2 * h:
            # The sides meet far above the blob's top: the tip is hidden (behind something in
            # front, or above the image), so the apparent height would be wrong.
            return None
        return locate_cone(self.o, mount, name, bbox, area, score, base, apex)


def apex_of(blob, x, y):
    """The apex (u, v) of a cone silhouette (mask cropped at (x, y)): where the straight line
    fitted to the row widths of its middle part reaches width zero. The mask's top row would put
    it too low: the tip, narrower than the opening's structuring element and anti-aliased, is
    lost in segmentation (at 1.5 m a 0.15 m cone loses ~10 % of its height, and the range from
    the apparent height as much)."""
    h = blob.shape[0]
    left, right, filled = row_extents(blob)
    fallback = (x + 0.5 * (left[0] + right[0]), y - 0.5)  # the upper edge of the top row
    rows = _middle_rows(h)
    if rows.size < 4:
        return fallback
    widths = np.where(filled[rows], right[rows] - left[rows] + 1.0, 0.0)
    centres = np.where(filled[rows], 0.5 * (left[rows] + right[rows]), 0.0)
    slope, intercept = np.polyfit(rows, widths, 1)
    if not slope > 0:
        return fallback
    v_top = -intercept / slope  # rows below the crop's top edge (negative: above it)
    if v_top > 0.25 * h:
        return fallback  # not a cone's width profile; the caller's checks decide
    c_slope, c_int = np.polyfit(rows, centres, 1)
    return x + c_int + c_slope * v_top, y + v_top


def locate_cone(o, mount, colour, bbox, area, score, base, apex):
    """A ConeDetection from a silhouette's bottom centre `base` and top `apex` (pixels), or None
    when the two ranges (apparent height, floor contact) disagree by more than
    `o.range_agreement` or the cone is beyond `o.max_range`. Used for segmented blobs and for the
    learned detector's boxes alike. Pixels are of the image as given (distorted)."""
    base_i, apex_i = mount.ideal(*base), mount.ideal(*apex)
    ray = mount.ray(base_i[0], base_i[1])
    horiz = math.hypot(ray[0], ray[1])
    if horiz < 1e-9:
        return None
    bdir = (ray[0] / horiz, ray[1] / horiz)
    r_floor = range_from_floor(mount, base_i[0], base_i[1], o.cone_radius)
    r_height = range_from_height(mount, bdir, apex_i[1], base_i[1], o.cone_height, o.cone_radius, o.max_range * 1.5)
    if r_floor is None or r_height is None:
        return None
    mean = 0.5 * (r_floor + r_height)
    disagreement = abs(r_floor - r_height) / mean
    if disagreement > o.range_agreement or mean > o.max_range:
        return None
    px = mount.t[0] + mean * bdir[0]
    py = mount.t[1] + mean * bdir[1]
    confidence = score * (1.0 - 0.5 * disagreement / o.range_agreement)
    return ConeDetection(colour=colour, bbox=tuple(bbox), base_px=tuple(base), apex_px=tuple(apex), area=area,
                         confidence=float(min(1.0, max(0.0, confidence))), bearing=math.atan2(py, px),
                         range=math.hypot(px, py), range_height=r_height, range_floor=r_floor, position=(px, py))


def check_with_scan(det, laser_xy_yaw, laser_height, ranges, angle_min, angle_increment, range_min, range_max, o,
                    occlusion_margin=0.15, fuse_tolerance=0.15):
    """Cross-checks a detection with a laser scan taken near the image's time.

    `laser_xy_yaw`: the laser's (x, y, yaw) in base_link; `laser_height`: its height above the
    floor [m]. Returns (detection or None, what): None ("occluded") when the scan sees an obstacle
    clearly closer than the cone at its bearing (the camera's estimate cannot be right: the cone
    would be hidden); when the laser plane cuts the cone (cone taller than the laser), a return at
    the cone's surface moves the range to the lidar's ("fused"); otherwise the detection is kept
    ("kept", or "no beam" without a usable beam)."""
    lx, ly, lyaw = laser_xy_yaw
    cx, cy = det.position
    dx, dy = cx - lx, cy - ly
    dist = math.hypot(dx, dy)
    bearing = math.atan2(dy, dx) - lyaw
    half = math.atan2(o.cone_radius, max(dist, 1e-6))
    n = len(ranges)
    if n == 0 or not (angle_increment != 0 and math.isfinite(angle_increment)):
        return det, "no beam"
    best = None
    for k in range(n):
        a = angle_min + k * angle_increment
        diff = math.atan2(math.sin(a - bearing), math.cos(a - bearing))
        if abs(diff) > half:
            continue
        r = ranges[k]
        if not (math.isfinite(r) and range_min <= r <= range_max):
            continue
        best = r if best is None else min(best, r)
    if best is None:
        return det, "no beam"
    # Where the laser plane would touch the cone (its radius at the laser's height).
    r_at_laser = o.cone_radius * (1.0 - laser_height / o.cone_height) if laser_height < o.cone_height else None
    if r_at_laser is not None and abs(best - (dist - r_at_laser)) <= fuse_tolerance:
        new_dist = best + r_at_laser
        nx, ny = lx + new_dist * dx / dist, ly + new_dist * dy / dist
        return det._replace(position=(nx, ny), range=math.hypot(nx, ny), bearing=math.atan2(ny, nx)), "fused"
    if best < dist - o.cone_radius - occlusion_margin:
        return None, "occluded"
    return det, "kept"

"""AprilTag detection on grey images, without ROS.

`TagDetector(TagDetectorOptions(...)).detect(gray)` runs one AprilTag 3 detector (Debian's
libapriltag through ctypes, `mbot_vision.apriltag_lib`: python3-apriltag's detections without
its hold on the GIL) per family on a grey uint8 image and returns the `TagDetection`s that pass
the filters below, each with the library's corner order (left-bottom, right-bottom, right-top,
left-top of the tag as printed: counter-clockwise in the image) in pixel coordinates of the
image as given (the library's decimation is undone by the library itself).

Filters (every one measured on the 26 real images of apriltag_dt and on rendered negatives,
README "Tuning"):

- `max_hamming` (0): corrected bits accepted. 0 rejects almost every false decode of a
  random quad (587 codes x 4 rotations in 2^36 patterns); the real tags all decode with 0.
- `min_margin`: decision margin, the mean distance of the data-bit samples from the
  threshold. False decodes have low margins.
- `min_side_px`: the shortest edge of the quad; below it the code bits are < 1.5 px and a
  decode is a guess.
- corner sanity: the quad must be convex, counter-clockwise in the image (a tag seen from
  the front; a mirrored decode is a false one), and its shortest edge at least
  `min_edge_ratio` times its longest (a sliver is a line, not a tag).

A defect of AprilTag 3.3 (the C library, so python3-apriltag has it too): the `blur` of one
detector leaks into every detector of the process, and adds up (created with blur 0.8, then 0.4, then 0.8, the last detector finds 36 of
the 51 real tags of test_image_multiple_*; a fresh process with 0.8 finds 46, with 0 all 51).
`TagDetector` therefore allows one library detector with blur > 0 per process and no detector
after it (TagOptionsError): a blur > 0 works with one family only. The default blur is 0.

python3-apriltag's binding adds a defect of its own, gone with ctypes: when a call finds no tag
and errno happens to hold EAGAIN (in a worker thread of a rospy node it does), it raises
RuntimeError("Unable to create N threads for detector") instead of returning no tags.

Pixel convention: the corners and centres are in the convention of OpenCV and of ROS camera
calibration (the centre of the top-left pixel is (0, 0)), the one the camera_info's K is in.
The AprilTag 3.3 library returns coordinates in which that pixel centre is (0.5, 0.5) (its quad
fit adds half a pixel); `detect` subtracts `LIBRARY_PIXEL_OFFSET` = 0.5 (measured on rendered
tags: library corners - true corners = +0.498 / +0.498 px mean in x / y over 80 corners, RMS
of the rest 0.05 px; and on the real images against cv2.cornerSubPix, README "Tuning").
`detect_raw` returns the library's numbers untouched.

`gray_from_image` / `gray_from_buffer` turn BGR/RGB/BGRA/RGBA/mono8/mono16 images (or a
sensor_msgs/Image's fields) into the grey uint8 image the detector wants; an image whose data
does not match its size or whose encoding is not one of these raises `ImageError`.
"""
import collections
import math

import numpy as np

DEFAULT_FAMILY = "tag36h11"
FAMILIES = ("tag36h11", "tag25h9", "tag16h5", "tagCircle21h7", "tagCircle49h12",
            "tagStandard41h12", "tagStandard52h13", "tagCustom48h12")


LIBRARY_PIXEL_OFFSET = 0.5


class ImageError(ValueError):
    """An image that cannot be turned into grey pixels (bad size, data or encoding)."""


class TagOptionsError(ValueError):
    """An option outside its allowed range; the message names it."""


TagDetection = collections.namedtuple("TagDetection", "id family corners margin hamming center")
TagDetection.__doc__ = """One decoded tag: id (int), family (str), corners (4x2 float, library order
lb, rb, rt, lt, image pixels), margin (decision margin), hamming (corrected bits), center (2,),
the library's: where the diagonals cross)."""


class TagDetectorOptions:
    """The detector's options; defaults are the node's defaults (mbot_vision.params)."""

    def __init__(self, families=(DEFAULT_FAMILY,), decimate=1.0, threads=1, blur=0.0, refine_edges=True,
                 max_hamming=0, min_margin=30.0, min_side_px=10.0, min_edge_ratio=0.15):
        self.families = [families] if isinstance(families, str) else list(families)
        self.decimate = float(decimate)
        self.threads = int(threads)
        self.blur = float(blur)
        self.refine_edges = bool(refine_edges)
        self.max_hamming = int(max_hamming)
        self.min_margin = float(min_margin)
        self.min_side_px = float(min_side_px)
        self.min_edge_ratio = float(min_edge_ratio)

    def problems(self):
        """What is out of range, as messages naming the option (empty: all valid)."""
        p = []
        if not self.families:
            p.append("families must name at least one family")
        for f in self.families:
            if f not in FAMILIES:
                p.append("families: unknown family %r (known: %s)" % (f, ", ".join(FAMILIES)))
        if len(set(self.families)) != len(self.families):
            p.append("families names a family twice")
        if not self.decimate >= 1.0:
            p.append("decimate must be >= 1.0, got %g" % self.decimate)
        if self.threads < 1:
            p.append("threads must be >= 1, got %d" % self.threads)
        if not self.blur >= 0.0:
            p.append("blur must be >= 0 (sigma in px; the library's negative 'sharpen' is not offered), got %g" % self.blur)
        if not 0 <= self.max_hamming <= 2:
            p.append("max_hamming must be 0, 1 or 2, got %d" % self.max_hamming)
        if not self.min_margin >= 0.0:
            p.append("min_margin must be >= 0, got %g" % self.min_margin)
        if not self.min_side_px >= 0.0:
            p.append("min_side_px must be >= 0, got %g" % self.min_side_px)
        if not 0.0 <= self.min_edge_ratio <= 1.0:
            p.append("min_edge_ratio must be in [0, 1], got %g" % self.min_edge_ratio)
        return p

    def as_dict(self):
        return dict(vars(self))


def quad_problem(corners, min_side_px=0.0, min_edge_ratio=0.0):
    """Why a 4x2 corner quad (library order) cannot be a tag seen from the front, or None."""
    c = [(float(x), float(y)) for x, y in np.asarray(corners, dtype=np.float64).reshape(4, 2)]
    if not all(math.isfinite(v) for p in c for v in p):
        return "non-finite corner"
    # Plain floats: four points are cheaper in Python than in numpy (this runs per tag).
    e = [(c[(i + 1) % 4][0] - c[i][0], c[(i + 1) % 4][1] - c[i][1]) for i in range(4)]
    sides = [math.hypot(ex, ey) for ex, ey in e]
    # z of e_i x e_{i+1}: the library's order lb, rb, rt, lt turns counter-clockwise on the
    # printed tag, which in an image (y down) is a negative cross product at every corner.
    if not all(e[i][0] * e[(i + 1) % 4][1] - e[i][1] * e[(i + 1) % 4][0] < 0 for i in range(4)):
        return "not a convex quad in the library's winding (mirrored or folded)"
    shortest, longest = min(sides), max(sides)
    if shortest < min_side_px:
        return "shortest side %.1f px < %.1f px" % (shortest, min_side_px)
    if shortest < min_edge_ratio * longest:
        return "side ratio %.2f < %.2f" % (shortest / longest, min_edge_ratio)
    return None


_blurred_detector_made = False  # see the module doc: python3-apriltag shares blur


class TagDetector:
    """One AprilTag 3 detector per family, the filters of the module doc on top."""

    def __init__(self, options=None):
        from mbot_vision.apriltag_lib import CApriltagDetector

        global _blurred_detector_made
        self.options = options or TagDetectorOptions()
        problems = self.options.problems()
        if problems:
            raise TagOptionsError("; ".join(problems))
        o = self.options
        if _blurred_detector_made:
            raise TagOptionsError("a detector with blur > 0 exists in this process; AprilTag 3.3 "
                                  "would apply its blur to this one too (run it in its own process)")
        if o.blur > 0 and len(o.families) > 1:
            raise TagOptionsError("blur > 0 works with one family only (AprilTag 3.3 applies the "
                                  "blur of each family's detector to all of them)")
        if o.blur > 0:
            _blurred_detector_made = True
        # The C library through ctypes (mbot_vision.apriltag_lib): the same detections as
        # python3-apriltag, without holding the GIL for the 20 ms of a detection.
        self._detectors = [(f, CApriltagDetector(f, threads=o.threads, maxhamming=o.max_hamming,
                                                 decimate=o.decimate, blur=o.blur,
                                                 refine_edges=o.refine_edges))
                           for f in o.families]
        self.rejected = collections.Counter()  # reason -> count, for tuning and diagnostics

    def detect_raw(self, gray):
        """The library's detections (family, dict) with no filter: what the benchmark compares."""
        gray = _as_gray_u8(gray)
        out = []
        for f, det in self._detectors:
            out.extend((f, d) for d in det.detect(gray))
        return out

    def detect(self, gray):
        """The tags in a grey uint8 image (HxW; a 3-channel image is taken as BGR)."""
        o = self.options
        out = []
        for family, d in self.detect_raw(gray):
            if d["hamming"] > o.max_hamming:
                self.rejected["hamming"] += 1
                continue
            if d["margin"] < o.min_margin:
                self.rejected["margin"] += 1
                continue
            corners = np.asarray(d["lb-rb-rt-lt"], dtype=np.float64).reshape(4, 2) - LIBRARY_PIXEL_OFFSET
            why = quad_problem(corners, o.min_side_px, o.min_edge_ratio)
            if why is not None:
                self.rejected["quad"] += 1
                continue
            out.append(TagDetection(int(d["id"]), family, corners, float(d["margin"]), int(d["hamming"]),
                                    np.asarray(d["center"], dtype=np.float64).reshape(2) - LIBRARY_PIXEL_OFFSET))
        return out


def _as_gray_u8(image):
    image = np.asarray(image)
    if image.ndim == 3 and image.shape[2] == 1:
        image = image[:, :, 0]
    if image.ndim == 3:
        return gray_from_image(image, "bgr8")
    if image.ndim != 2:
        raise ImageError("expected a HxW grey image, got shape %s" % (image.shape,))
    if image.dtype != np.uint8:
        raise ImageError("expected a uint8 image, got %s" % image.dtype)
    return np.ascontiguousarray(image)


# encoding -> (channels, numpy dtype, cv2 conversion to grey or None)
ENCODINGS = {
    "mono8": (1, np.uint8, None),
    "8UC1": (1, np.uint8, None),
    "mono16": (1, np.uint16, None),
    "16UC1": (1, np.uint16, None),
    "bgr8": (3, np.uint8, "COLOR_BGR2GRAY"),
    "rgb8": (3, np.uint8, "COLOR_RGB2GRAY"),
    "8UC3": (3, np.uint8, "COLOR_BGR2GRAY"),
    "bgra8": (4, np.uint8, "COLOR_BGRA2GRAY"),
    "rgba8": (4, np.uint8, "COLOR_RGBA2GRAY"),
    "8UC4": (4, np.uint8, "COLOR_BGRA2GRAY"),
}


def gray_from_image(image, encoding):
    """A grey uint8 HxW image from an array in `encoding` (a key of ENCODINGS)."""
    import cv2

    if encoding not in ENCODINGS:
        raise ImageError("unsupported encoding %r (supported: %s)" % (encoding, ", ".join(sorted(ENCODINGS))))
    channels, dtype, conversion = ENCODINGS[encoding]
    image = np.asarray(image)
    if channels == 1:
        if image.ndim == 3 and image.shape[2] == 1:
            image = image[:, :, 0]
        if image.ndim != 2:
            raise ImageError("%s image must be HxW, got shape %s" % (encoding, image.shape))
    elif image.ndim != 3 or image.shape[2] != channels:
        raise ImageError("%s image must be HxWx%d, got shape %s" % (encoding, channels, image.shape))
    if image.dtype != dtype:
        raise ImageError("%s image must be %s, got %s" % (encoding, np.dtype(dtype).name, image.dtype))
    if dtype == np.uint16:
        return np.ascontiguousarray((image >> 8).astype(np.uint8))
    if conversion is None:
        return np.ascontiguousarray(image)
    return cv2.cvtColor(image, getattr(cv2, conversion))


def gray_from_buffer(encoding, width, height, step, data, is_bigendian=False):
    """A grey uint8 image from the fields of a sensor_msgs/Image; ImageError when the data does
    not hold height rows of `step` bytes, the step is too short for the width, or the encoding
    is not supported."""
    if encoding not in ENCODINGS:
        raise ImageError("unsupported encoding %r (supported: %s)" % (encoding, ", ".join(sorted(ENCODINGS))))
    channels, dtype, _ = ENCODINGS[encoding]
    itemsize = np.dtype(dtype).itemsize
    width, height, step = int(width), int(height), int(step)
    if width <= 0 or height <= 0:
        raise ImageError("empty image (%dx%d)" % (width, height))
    row = width * channels * itemsize
    if step < row:
        raise ImageError("step %d < width %d x %d bytes per pixel" % (step, width, channels * itemsize))
    buf = data if isinstance(data, (bytes, bytearray, memoryview)) else bytes(data)
    if len(buf) < step * height:
        raise ImageError("%d data bytes for %d rows of %d bytes (%dx%d %s): truncated or corrupt"
                         % (len(buf), height, step, width, height, encoding))
    raw = np.frombuffer(buf, dtype=np.uint8, count=step * height).reshape(height, step)[:, :row]
    pixels = raw.view((">" if is_bigendian else "<") + ("u2" if itemsize == 2 else "u1"))
    pixels = pixels.reshape((height, width) if channels == 1 else (height, width, channels))
    if itemsize == 2:
        pixels = pixels.astype(np.uint16)
    return gray_from_image(pixels, encoding)


def edge_fit_corners(gray, corners, samples_per_px=1.0):
    """Corners re-estimated from the tag's four outer edges, independently of the library:
    along each edge (its middle 70 %, away from the corners), the sub-pixel position of the
    steepest grey-level step across the edge (parabola through the derivative's peak) on a
    profile along the edge normal of +-0.9 cells (inside the black border, outside into the
    white one); a total-least-squares line through those points per edge; each corner the
    intersection of its two edges' lines. Returns 4x2 (same order) or None when an edge has
    too few clear steps. Used to check that the detector's corners are sub-pixel on real
    images (test_tags_real.py) with an estimate that shares no code with it."""
    import cv2

    g = np.asarray(gray, dtype=np.float32)
    c = np.asarray(corners, dtype=np.float64).reshape(4, 2)
    centre = c.mean(axis=0)
    lines = []
    for i in range(4):
        a, b = c[i], c[(i + 1) % 4]
        d = b - a
        length = float(np.hypot(*d))
        if length < 4:
            return None
        d /= length
        n = np.array([-d[1], d[0]])
        if np.dot(n, 0.5 * (a + b) - centre) < 0:
            n = -n  # outward
        reach = min(3.0, 0.9 * length / 8.0)
        if reach < 0.6:
            return None
        offs = np.arange(-reach, reach + 1e-9, 0.1)
        fr = np.linspace(0.15, 0.85, max(5, int(0.7 * length * samples_per_px)))
        pts = a[None, :] + fr[:, None] * (b - a)[None, :]
        xs = (pts[:, None, 0] + offs[None, :] * n[0]).astype(np.float32)
        ys = (pts[:, None, 1] + offs[None, :] * n[1]).astype(np.float32)
        prof = cv2.remap(g, xs, ys, cv2.INTER_LINEAR, borderMode=cv2.BORDER_REPLICATE)
        der = np.diff(prof, axis=1)  # dark inside -> bright outside: positive step
        found = []
        for k in range(len(fr)):
            j = int(np.argmax(der[k]))
            if der[k, j] <= 0 or j == 0 or j == der.shape[1] - 1:
                continue
            y0, y1, y2 = der[k, j - 1], der[k, j], der[k, j + 1]
            den = y0 - 2 * y1 + y2
            sub = 0.5 * (y0 - y2) / den if den < 0 else 0.0
            s = offs[0] + 0.1 * (j + 0.5 + sub)
            found.append(pts[k] + s * n)
        if len(found) < 4:
            return None
        P = np.array(found)
        m = P.mean(axis=0)
        _, _, vt = np.linalg.svd(P - m)
        lines.append((m, vt[0]))
    out = np.zeros((4, 2))
    for i in range(4):
        (p1, d1), (p2, d2) = lines[(i - 1) % 4], lines[i]
        A = np.column_stack((d1, -d2))
        if abs(np.linalg.det(A)) < 1e-9:
            return None
        s = np.linalg.solve(A, p2 - p1)
        out[i] = p1 + s[0] * d1
    return out

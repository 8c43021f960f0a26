"""A pinhole camera with lens distortion, without ROS.

`PinholeCamera` holds the intrinsic matrix K (3x3), the distortion coefficients D (OpenCV's
plumb_bob / rational_polynomial order k1 k2 p1 p2 [k3 [k4 k5 k6]], empty = none) and the image
size. Build one from

- a sensor_msgs/CameraInfo or anything shaped like it: `PinholeCamera.from_camera_info(msg)`
  reads `.K`/`.k`, `.D`/`.d`, `.width`, `.height` (duck-typed: no rospy import);
- a ROS camera_calibration YAML (`camera_matrix`, `distortion_coefficients`, `image_width`,
  `image_height`): `PinholeCamera.from_yaml(path)`;
- four numbers: `PinholeCamera.from_intrinsics(fx, fy, cx, cy, width, height)`.

Points are in the optical frame (z forward, x right, y down, metres) and pixels are (u, v) with
the origin at the top-left corner of the top-left pixel's centre, as OpenCV has it. Methods:
`project` (3D -> distorted pixels), `undistort_pixels` (distorted pixels -> ideal pixels of the
same K), `normalized` (pixels -> undistorted normalized coordinates x/z, y/z), `rays`
(pixels -> unit bearing vectors). A camera whose K is zero or not finite is rejected with a
`CameraModelError` naming the problem: a camera_info of a driver that has no calibration.
"""
import math

import numpy as np


class CameraModelError(ValueError):
    """The intrinsics cannot describe a camera (zero or non-finite K, bad shapes)."""


def _field(obj, *names):
    for n in names:
        if hasattr(obj, n):
            return getattr(obj, n)
    raise CameraModelError("camera info has none of the fields %s" % ", ".join(names))


class PinholeCamera:
    """A calibrated pinhole camera: K, D, width, height (see the module doc)."""

    def __init__(self, K, D=(), width=0, height=0):
        K = np.asarray(K, dtype=np.float64)
        if K.size != 9:
            raise CameraModelError("K must have 9 elements, got %d" % K.size)
        K = K.reshape(3, 3)
        if not np.all(np.isfinite(K)):
            raise CameraModelError("K is not finite: %s" % K.ravel().tolist())
        fx, fy = K[0, 0], K[1, 1]
        if fx <= 0 or fy <= 0 or abs(K[2, 2] - 1.0) > 1e-9:
            raise CameraModelError("K has no focal length (fx=%g, fy=%g, K[2][2]=%g): an uncalibrated camera?"
                                   % (fx, fy, K[2, 2]))
        D = np.asarray(D if D is not None else (), dtype=np.float64).ravel()
        if not np.all(np.isfinite(D)):
            raise CameraModelError("D is not finite: %s" % D.tolist())
        if D.size not in (0, 4, 5, 8, 12, 14):
            raise CameraModelError("D must have 0, 4, 5, 8, 12 or 14 elements, got %d" % D.size)
        self.K = K
        self.D = D if np.any(D != 0) else np.zeros(0)
        self.width = int(width)
        self.height = int(height)

    # -- constructors ----------------------------------------------------------------------
    @classmethod
    def from_intrinsics(cls, fx, fy, cx, cy, width=0, height=0, D=()):
        return cls([[fx, 0.0, cx], [0.0, fy, cy], [0.0, 0.0, 1.0]], D, width, height)

    @classmethod
    def from_camera_info(cls, info):
        """From a sensor_msgs/CameraInfo (ROS 1 `.K`/`.D` or ROS 2 `.k`/`.d`) or a look-alike."""
        K = _field(info, "K", "k")
        try:
            D = _field(info, "D", "d")
        except CameraModelError:
            D = ()
        return cls(list(K), list(D), getattr(info, "width", 0), getattr(info, "height", 0))

    @classmethod
    def from_calibration_dict(cls, data):
        """From the parsed ROS camera_calibration YAML (camera_matrix/data, ...)."""
        try:
            K = data["camera_matrix"]["data"]
        except (KeyError, TypeError):
            raise CameraModelError("calibration has no camera_matrix/data")
        D = (data.get("distortion_coefficients") or {}).get("data") or ()
        return cls(K, D, data.get("image_width", 0), data.get("image_height", 0))

    @classmethod
    def from_yaml(cls, path):
        import yaml

        with open(path) as f:
            return cls.from_calibration_dict(yaml.safe_load(f))

    # -- properties ------------------------------------------------------------------------
    @property
    def fx(self):
        return float(self.K[0, 0])

    @property
    def fy(self):
        return float(self.K[1, 1])

    @property
    def cx(self):
        return float(self.K[0, 2])

    @property
    def cy(self):
        return float(self.K[1, 2])

    @property
    def has_distortion(self):
        return self.D.size > 0

    def scaled(self, factor):
        """The same camera for an image resized by `factor` (K scaled, D unchanged). Pixel
        centres are at integer coordinates, so u' = factor * (u + 0.5) - 0.5."""
        K = self.K.copy()
        K[:2, :] *= factor
        K[:2, 2] += 0.5 * (factor - 1.0)
        return PinholeCamera(K, self.D, round(self.width * factor), round(self.height * factor))

    def horizontal_fov(self):
        """Full horizontal field of view [rad] of an undistorted image (needs the width)."""
        if self.width <= 0:
            raise CameraModelError("the camera has no image width")
        return math.atan2(self.cx + 0.5, self.fx) + math.atan2(self.width - 0.5 - self.cx, self.fx)

    # -- geometry --------------------------------------------------------------------------
    def project(self, points):
        """Nx3 points in the optical frame -> Nx2 pixels (with distortion). Points at or behind
        the camera (z <= 0) give NaN."""
        import cv2

        P = np.asarray(points, dtype=np.float64).reshape(-1, 3)
        out = np.full((P.shape[0], 2), np.nan)
        front = P[:, 2] > 1e-12
        if np.any(front):
            uv, _ = cv2.projectPoints(P[front].reshape(-1, 1, 3), np.zeros(3), np.zeros(3), self.K,
                                      self.D if self.has_distortion else None)
            out[front] = uv.reshape(-1, 2)
        return out

    def normalized(self, pixels):
        """Nx2 (distorted) pixels -> Nx2 undistorted normalized image coordinates (x/z, y/z)."""
        uv = np.asarray(pixels, dtype=np.float64).reshape(-1, 2)
        if not self.has_distortion:
            return np.column_stack(((uv[:, 0] - self.cx) / self.fx, (uv[:, 1] - self.cy) / self.fy))
        import cv2

        return cv2.undistortPointsIter(uv.reshape(-1, 1, 2), self.K, self.D, None, None,
                                       (cv2.TERM_CRITERIA_COUNT | cv2.TERM_CRITERIA_EPS, 40, 1e-10)).reshape(-1, 2)

    def undistort_pixels(self, pixels):
        """Nx2 distorted pixels -> Nx2 pixels of an ideal (distortion-free) camera with the same K."""
        xy = self.normalized(pixels)
        return np.column_stack((self.fx * xy[:, 0] + self.cx, self.fy * xy[:, 1] + self.cy))

    def rays(self, pixels):
        """Nx2 pixels -> Nx3 unit bearing vectors in the optical frame."""
        xy = self.normalized(pixels)
        r = np.column_stack((xy, np.ones(len(xy))))
        return r / np.linalg.norm(r, axis=1, keepdims=True)

    def __repr__(self):
        return "PinholeCamera(fx=%.3f, fy=%.3f, cx=%.3f, cy=%.3f, D=%s, %dx%d)" % (
            self.fx, self.fy, self.cx, self.cy, self.D.tolist(), self.width, self.height)

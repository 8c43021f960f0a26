"""The camera driver's logic, without ROS: the calibration file and the capture loop.

`load_calibration(path)` / `parse_calibration(data)` read a calibration in the format of ROS's
camera_calibration_parsers (what `cameracalibrator.py` writes and camera_info_manager reads):

    image_width: 640            image_height: 480          camera_name: mbot_camera
    camera_matrix: {rows: 3, cols: 3, data: [9 numbers]}
    distortion_model: plumb_bob
    distortion_coefficients: {rows: 1, cols: 5, data: [5 numbers]}
    rectification_matrix: {rows: 3, cols: 3, data: [9 numbers]}
    projection_matrix: {rows: 3, cols: 4, data: [12 numbers]}

into a `Calibration` with CameraInfo's fields (width, height, distortion_model, D, K, R, P).
As in camera_calibration_parsers, `camera_name` is optional and a missing `distortion_model`
is plumb_bob (rational_polynomial for 8 coefficients); everything else is required. A problem
is a `CalibrationError` naming the file and the key: a missing key, a matrix whose rows/cols
are not the expected ones or whose data has another length, a value that is not a finite
number, a size that is not a positive integer, a K without focal length, a coefficient count
that the distortion model does not have.

`CaptureLoop` wraps cv2.VideoCapture: a device index (`0`), a `/dev/videoN` path (both opened
with cv2.CAP_V4L2) or a video file / image sequence (`frame_%04d.png`) for tests and replay,
with requested width, height, fps and pixel format. Each frame is stamped when it has been
grabbed (before it is decoded) and handed to `on_frame(frame, stamp, calibration)` with the
calibration for its size. A source that cannot be opened, or stops delivering frames (a
camera unplugged, the end of a video file), is logged (the first time at once, then at most
once per `warn_period` with the number of attempts) and reopened every `reopen_period`
seconds; the loop itself never raises for it. A video file therefore replays from its start
`reopen_period` after its end. Files are paced at the requested fps (0: the file's own rate);
a live device paces itself.

Frames of another size than the calibration's: with `scale_calibration` false (the default)
each such frame is dropped with a throttled error naming both sizes: a camera_info for another
resolution would make every pose wrong, and a different size usually means a cropped sensor
mode (1280x720 of a 4:3 sensor), for which no scaling of K is right. With `scale_calibration`
true, K and P are scaled to the frame's size when the aspect ratio agrees within 1 % (a binned
or resized mode of the same field of view), with pixel centres at integer coordinates
(u' = s (u + 0.5) - 0.5, as PinholeCamera.scaled); another aspect ratio is still dropped.

Without a calibration (`calibration=None`) camera_info is all zeros but for the frame's width
and height: pose estimation (mbot_vision.camera.PinholeCamera) refuses it, and the node says so
once at start-up.
"""
import math
import os
import time

import numpy as np

WARN_PERIOD = 5.0  # s between two log lines of the same kind while a problem lasts
ASPECT_TOLERANCE = 0.01  # relative difference of width/height accepted by scale_calibration

# distortion model -> number of coefficients (None: any)
DISTORTION_SIZES = {"plumb_bob": (5,), "rational_polynomial": (8,), "equidistant": (4,)}


class CalibrationError(ValueError):
    """A calibration file that cannot be used; the message names the file and the key."""


class Calibration:
    """CameraInfo's calibration fields: width, height, distortion_model, D, K (9), R (9), P (12),
    plus the file's camera_name. All lists of floats, row-major."""

    __slots__ = ("width", "height", "camera_name", "distortion_model", "D", "K", "R", "P")

    def __init__(self, width, height, K, D=(), R=None, P=None, distortion_model="plumb_bob", camera_name=""):
        self.width = int(width)
        self.height = int(height)
        self.camera_name = camera_name
        self.distortion_model = distortion_model
        self.K = [float(v) for v in K]
        self.D = [float(v) for v in D]
        self.R = [float(v) for v in (R if R is not None else (1, 0, 0, 0, 1, 0, 0, 0, 1))]
        if P is None:
            k = self.K
            P = (k[0], k[1], k[2], 0.0, k[3], k[4], k[5], 0.0, k[6], k[7], k[8], 0.0)
        self.P = [float(v) for v in P]

    @classmethod
    def uncalibrated(cls, width, height):
        """What a camera without calibration publishes: zeros, only the size is known."""
        return cls(width, height, [0.0] * 9, (), [0.0] * 9, [0.0] * 12, "", "")

    @property
    def is_calibrated(self):
        return self.K[0] > 0 and self.K[4] > 0

    def scaled_to(self, width, height):
        """This calibration for frames of width x height (K and P scaled per axis, pixel
        centres at integer coordinates; D and R unchanged)."""
        sx, sy = width / self.width, height / self.height
        K, P = list(self.K), list(self.P)
        for m, stride in ((K, 3), (P, 4)):
            for row, s in ((0, sx), (1, sy)):
                for c in range(stride):
                    m[row * stride + c] *= s
                # the principal point's row: + 0.5 (s - 1) times the homogeneous element
                m[row * stride + 2] += 0.5 * (s - 1.0) * m[2 * stride + 2]
        return Calibration(width, height, K, self.D, self.R, P, self.distortion_model, self.camera_name)

    def fill(self, info):
        """Writes the fields into a sensor_msgs/CameraInfo (or a look-alike); returns it."""
        info.width, info.height = self.width, self.height
        info.distortion_model = self.distortion_model
        info.D = list(self.D)
        info.K = list(self.K)
        info.R = list(self.R)
        info.P = list(self.P)
        return info

    def __eq__(self, other):
        return isinstance(other, Calibration) and all(getattr(self, s) == getattr(other, s) for s in self.__slots__)

    def __repr__(self):
        return "Calibration(%dx%d, K=%s, D=%s, %s)" % (self.width, self.height, self.K, self.D, self.distortion_model)


# -- the calibration file -----------------------------------------------------------------
def _number(value, where):
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise CalibrationError("%s: %r is not a number" % (where, value))
    if not math.isfinite(value):
        raise CalibrationError("%s: %r is not finite" % (where, value))
    return float(value)


def _positive_int(data, key, where):
    if key not in data:
        raise CalibrationError("%s: missing key %s" % (where, key))
    v = data[key]
    if isinstance(v, bool) or not isinstance(v, int) or v <= 0:
        raise CalibrationError("%s: %s must be a positive integer [px], got %r" % (where, key, v))
    return v


def _matrix(data, key, rows, cols, where):
    """The data of matrix `key` ({rows, cols, data}); rows/cols must be the given ones (cols
    None: any)."""
    if key not in data:
        raise CalibrationError("%s: missing key %s" % (where, key))
    m = data[key]
    if not isinstance(m, dict):
        raise CalibrationError("%s: %s must be a mapping with rows, cols and data, got %r" % (where, key, m))
    for k in ("rows", "cols", "data"):
        if k not in m:
            raise CalibrationError("%s: missing key %s/%s" % (where, key, k))
    r, c = m["rows"], m["cols"]
    for name, v, want in (("rows", r, rows), ("cols", c, cols)):
        if isinstance(v, bool) or not isinstance(v, int) or v < 0:
            raise CalibrationError("%s: %s/%s must be a non-negative integer, got %r" % (where, key, name, v))
        if want is not None and v != want:
            raise CalibrationError("%s: %s/%s must be %d, got %d" % (where, key, name, want, v))
    values = m["data"]
    if not isinstance(values, list):
        raise CalibrationError("%s: %s/data must be a list of numbers, got %r" % (where, key, values))
    if len(values) != r * c:
        raise CalibrationError("%s: %s/data has %d numbers, rows x cols is %d x %d = %d"
                               % (where, key, len(values), r, c, r * c))
    return [_number(v, "%s: %s/data[%d]" % (where, key, i)) for i, v in enumerate(values)]


def parse_calibration(data, source="calibration"):
    """A Calibration from the parsed YAML `data`; CalibrationError naming `source` and the key."""
    if not isinstance(data, dict):
        raise CalibrationError("%s: not a YAML mapping of calibration keys" % source)
    width = _positive_int(data, "image_width", source)
    height = _positive_int(data, "image_height", source)
    name = data.get("camera_name", "")
    if name is None:
        name = ""
    if not isinstance(name, (str, int)) or isinstance(name, bool):
        raise CalibrationError("%s: camera_name must be a string, got %r" % (source, name))
    K = _matrix(data, "camera_matrix", 3, 3, source)
    D = _matrix(data, "distortion_coefficients", 1, None, source)
    R = _matrix(data, "rectification_matrix", 3, 3, source)
    P = _matrix(data, "projection_matrix", 3, 4, source)
    model = data.get("distortion_model")
    if model is None:
        model = "rational_polynomial" if len(D) == 8 else "plumb_bob"
    if not isinstance(model, str) or not model:
        raise CalibrationError("%s: distortion_model must be a non-empty string, got %r" % (source, model))
    sizes = DISTORTION_SIZES.get(model)
    if sizes is not None and len(D) not in sizes:
        raise CalibrationError("%s: distortion_coefficients has %d numbers, %s has %s"
                               % (source, len(D), model, " or ".join(str(s) for s in sizes)))
    if not (K[0] > 0 and K[4] > 0 and K[8] == 1.0):
        raise CalibrationError("%s: camera_matrix has no focal length (fx=%g, fy=%g, K[2][2]=%g): "
                               "an uncalibrated camera needs no calibration file" % (source, K[0], K[4], K[8]))
    if not (P[0] > 0 and P[5] > 0 and P[10] == 1.0):
        raise CalibrationError("%s: projection_matrix has no focal length (P[0][0]=%g, P[1][1]=%g, P[2][2]=%g)"
                               % (source, P[0], P[5], P[10]))
    return Calibration(width, height, K, D, R, P, model, str(name))


def load_calibration(path):
    """The Calibration in the YAML file `path`; CalibrationError when it cannot be read or used."""
    import yaml

    try:
        with open(path) as f:
            text = f.read()
    except OSError as e:
        raise CalibrationError("%s: cannot read: %s" % (path, e.strerror or e))
    try:
        data = yaml.safe_load(text)
    except yaml.YAMLError as e:
        raise CalibrationError("%s: not valid YAML: %s" % (path, str(e).replace("\n", " ")))
    return parse_calibration(data, path)


def calibration_for_frame(calibration, width, height, scale):
    """(calibration for a width x height frame, problem or None). `calibration` None: the
    uncalibrated one."""
    if calibration is None:
        return Calibration.uncalibrated(width, height), None
    if (calibration.width, calibration.height) == (width, height):
        return calibration, None
    if scale:
        a, b = width / height, calibration.width / calibration.height
        if abs(a - b) <= ASPECT_TOLERANCE * b:
            return calibration.scaled_to(width, height), None
        return None, ("frames are %dx%d, the calibration is for %dx%d: another aspect ratio (a cropped mode?) "
                      "cannot be scaled; frame dropped" % (width, height, calibration.width, calibration.height))
    return None, ("frames are %dx%d, the calibration is for %dx%d: frame dropped (request the calibrated size "
                  "with ~width/~height, calibrate this size, or set ~scale_calibration for a resized mode)"
                  % (width, height, calibration.width, calibration.height))


# -- the capture source -------------------------------------------------------------------
def is_live_device(device):
    """True for a V4L2 device (an index like `0` or a /dev/... path), False for a file."""
    return device.strip().isdigit() or device.startswith("/dev/")


def open_capture(device, width=0, height=0, fps=0.0, fourcc=""):
    """(cv2.VideoCapture, None) or (None, why it could not be opened)."""
    import cv2

    device = device.strip()
    if device.isdigit():
        cap = cv2.VideoCapture(int(device), cv2.CAP_V4L2)
    elif device.startswith("/dev/"):
        if not os.path.exists(device):
            return None, "no such device"
        cap = cv2.VideoCapture(device, cv2.CAP_V4L2)
    else:
        if "%" not in device and not os.path.isfile(device):
            return None, "no such file"
        cap = cv2.VideoCapture(device)
    if not cap.isOpened():
        cap.release()
        return None, "OpenCV cannot open it"
    if is_live_device(device):
        if fourcc:
            cap.set(cv2.CAP_PROP_FOURCC, cv2.VideoWriter_fourcc(*fourcc))
        if width > 0:
            cap.set(cv2.CAP_PROP_FRAME_WIDTH, width)
        if height > 0:
            cap.set(cv2.CAP_PROP_FRAME_HEIGHT, height)
        if fps > 0:
            cap.set(cv2.CAP_PROP_FPS, fps)
    return cap, None


class ThrottledLog:
    """log(kind, text) at most once per `period` per kind; `reset(kind)` lets the next through."""

    def __init__(self, sink, period=WARN_PERIOD, clock=time.monotonic):
        self.sink, self.period, self.clock = sink, period, clock
        self._last = {}

    def __call__(self, kind, text):
        now = self.clock()
        if now - self._last.get(kind, -math.inf) >= self.period:
            self._last[kind] = now
            self.sink(text)
            return True
        return False

    def reset(self, kind):
        self._last.pop(kind, None)


class CaptureOptions:
    """What CaptureLoop needs from the node's parameters (mbot_vision.params.CAMERA_NODE_PARAMS)."""

    FIELDS = ("device", "width", "height", "fps", "fourcc", "reopen_period", "scale_calibration")

    def __init__(self, device="0", width=640, height=480, fps=30.0, fourcc="", reopen_period=2.0,
                 scale_calibration=False):
        self.device, self.width, self.height, self.fps = device, width, height, fps
        self.fourcc, self.reopen_period, self.scale_calibration = fourcc, reopen_period, scale_calibration

    @classmethod
    def from_params(cls, p):
        return cls(**{k: p[k] for k in cls.FIELDS})

    def problems(self):
        """Messages naming each invalid option (empty: all valid)."""
        out = []
        if not self.device.strip():
            out.append("device must not be empty")
        for name in ("width", "height"):
            if getattr(self, name) < 0:
                out.append("%s must be >= 0 [px] (0: the device's default), got %d" % (name, getattr(self, name)))
        if not (math.isfinite(self.fps) and self.fps >= 0):
            out.append("fps must be >= 0 [Hz] (0: the device's or file's rate), got %g" % self.fps)
        if self.fourcc and len(self.fourcc) != 4:
            out.append("fourcc must be empty or 4 characters (MJPG, YUYV, ...), got %r" % self.fourcc)
        if not (math.isfinite(self.reopen_period) and self.reopen_period > 0):
            out.append("reopen_period must be > 0 [s], got %g" % self.reopen_period)
        return out


class CaptureLoop:
    """Frames from a camera or file to on_frame(frame, stamp, calibration), surviving a source
    that is missing or stops (see the module doc). `now()` gives the stamps (the node passes
    rospy.Time.now); `info`, `warn` and `error` take one string each. `clock`, `sleep` and
    `opener` are for the tests."""

    def __init__(self, options, calibration, on_frame, now, info=print, warn=print, error=print,
                 clock=time.monotonic, sleep=time.sleep, opener=open_capture, warn_period=WARN_PERIOD):
        self.o = options
        self.calibration = calibration
        self.on_frame = on_frame
        self.now = now
        self.info = info
        self.clock = clock
        self.sleep = sleep
        self.opener = opener
        self.live = is_live_device(options.device)
        self.warn = ThrottledLog(warn, warn_period, clock)
        self.replay_info = ThrottledLog(info, warn_period, clock)
        self.error = ThrottledLog(error, warn_period, clock)
        self.cap = None
        self.next_open = -math.inf  # clock time of the next open attempt
        self.failed_opens = 0       # attempts since the last success (or start)
        self.frames = 0             # frames handed to on_frame
        self.frames_this_open = 0   # the same since the last open
        self.dropped = 0            # frames of a size the calibration does not fit
        self.opens = 0              # successful opens
        self._period = 0.0          # file pacing [s], 0: none
        self._next_frame = None     # clock time the next file frame is due
        self._size = None           # (w, h) of the last frame, for the "now delivering" line

    # -- one step: open, or grab one frame ---------------------------------------------------
    def step(self):
        """Tries to open the source when it is time (returns after a failure without waiting),
        or grabs, stamps and delivers one frame. Returns what happened: 'opened', 'open_failed',
        'waiting', 'frame', 'dropped' or 'stopped'."""
        if self.cap is None:
            now = self.clock()
            if now < self.next_open:
                return "waiting"
            return self._open(now)
        if self._period > 0:
            now = self.clock()
            if self._next_frame is not None and now < self._next_frame:
                self.sleep(self._next_frame - now)
            base = self._next_frame if self._next_frame is not None else now
            self._next_frame = max(base + self._period, self.clock())  # behind: no burst to catch up
        try:
            ok = self.cap.grab()
            stamp = self.now() if ok else None
            frame = self.cap.retrieve()[1] if ok else None
        except Exception as e:  # noqa: BLE001 (cv2.error and friends: the device went away)
            ok, frame, why = False, None, "%s: %s" % (type(e).__name__, e)
        else:
            why = "end of the file" if not self.live else "no frame from the device"
        if not ok or frame is None or frame.size == 0:
            self._close()
            if self.live:
                self.warn("stopped", "%s stopped delivering frames (%s) after %d frames; reopening every %g s"
                          % (self.o.device, why, self.frames_this_open, self.o.reopen_period))
            else:  # a replayed file ends: expected, so info (throttled all the same)
                self.replay_info("stopped", "%s: %s after %d frames; replaying it from the start in %g s"
                                 % (self.o.device, why, self.frames_this_open, self.o.reopen_period))
            self.next_open = self.clock() + self.o.reopen_period
            return "stopped"
        h, w = frame.shape[:2]
        if (w, h) != self._size:
            self._size = (w, h)
            self.info("%s: delivering %dx%d frames%s" % (
                self.o.device, w, h, "" if self.calibration is not None else " (uncalibrated)"))
        cal, problem = calibration_for_frame(self.calibration, w, h, self.o.scale_calibration)
        if cal is None:
            self.dropped += 1
            self.error("size", "%s: %s (%d dropped so far)" % (self.o.device, problem, self.dropped))
            return "dropped"
        self.frames += 1
        self.frames_this_open += 1
        self.on_frame(frame, stamp, cal)
        return "frame"

    def _open(self, now):
        cap, why = self.opener(self.o.device, self.o.width, self.o.height, self.o.fps, self.o.fourcc)
        if cap is None:
            self.failed_opens += 1
            self.warn("open", "cannot open %s (%s); %d attempt%s so far, retrying every %g s"
                      % (self.o.device, why, self.failed_opens, "" if self.failed_opens == 1 else "s",
                         self.o.reopen_period))
            self.next_open = now + self.o.reopen_period
            return "open_failed"
        import cv2

        self.cap = cap
        self.opens += 1
        self.frames_this_open = 0
        after_failure = self.failed_opens > 0
        self.failed_opens = 0
        self.warn.reset("open")  # the next failure to open is news again
        self._next_frame = None
        if self.live:
            self._period = 0.0
            self.info("opened %s (V4L2; requested %dx%d at %g Hz%s)" % (
                self.o.device, self.o.width, self.o.height, self.o.fps,
                ", " + self.o.fourcc if self.o.fourcc else ""))
        else:
            rate = self.o.fps if self.o.fps > 0 else cap.get(cv2.CAP_PROP_FPS)
            self._period = 1.0 / rate if rate and math.isfinite(rate) and rate > 0 else 1.0 / 30.0
            if self.opens == 1 or after_failure:
                self.info("opened %s (a file, replayed at %.3g Hz)" % (self.o.device, 1.0 / self._period))
        return "opened"

    def _close(self):
        if self.cap is not None:
            try:
                self.cap.release()
            except Exception:  # noqa: BLE001 (releasing a vanished device may fail; it is gone anyway)
                pass
        self.cap = None

    # -- the loop ------------------------------------------------------------------------------
    def run(self, should_stop):
        """step() until should_stop(); between open attempts it sleeps in pieces of at most
        0.1 s so that a stop request is seen soon."""
        try:
            while not should_stop():
                if self.step() in ("open_failed", "stopped", "waiting"):
                    wait = self.next_open - self.clock()
                    if wait > 0:
                        self.sleep(min(wait, 0.1))
        finally:
            self._close()


def image_fields(frame):
    """(encoding, height, width, step, bytes) of an OpenCV frame for a sensor_msgs/Image:
    bgr8 for 3 channels, bgra8 for 4, mono8 / mono16 for one of 8 / 16 bits."""
    frame = np.ascontiguousarray(frame)
    h, w = frame.shape[:2]
    channels = 1 if frame.ndim == 2 else frame.shape[2]
    if frame.dtype == np.uint8:
        encoding = {1: "mono8", 3: "bgr8", 4: "bgra8"}.get(channels)
    elif frame.dtype == np.uint16 and channels == 1:
        encoding = "mono16"
    else:
        encoding = None
    if encoding is None:
        raise ValueError("unsupported frame: %s with %d channels" % (frame.dtype, channels))
    return encoding, h, w, w * channels * frame.dtype.itemsize, frame.tobytes()

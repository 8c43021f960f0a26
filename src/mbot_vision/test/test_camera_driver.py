"""camera_driver without ROS: the calibration file (the good one, each malformed case), the
size check and scaling, and the capture loop on real video files written here with
cv2.VideoWriter, an image sequence, and sources that are missing or end (reopened)."""
import copy
import itertools
import os
import types

import cv2
import numpy as np
import pytest
import yaml

from mbot_vision.camera import CameraModelError, PinholeCamera
from mbot_vision.camera_driver import (Calibration, CalibrationError, CaptureLoop, CaptureOptions,
                                       ThrottledLog, calibration_for_frame, image_fields, is_live_device,
                                       load_calibration, open_capture, parse_calibration)

HERE = os.path.dirname(os.path.abspath(__file__))
PKG = os.path.normpath(os.path.join(HERE, ".."))
SHIPPED = os.path.join(PKG, "config", "camera_calibration.yaml")
SIM = os.path.normpath(os.path.join(PKG, "..", "mbot_sim", "config", "camera_info.yaml"))

GOOD = {
    "image_width": 320, "image_height": 240, "camera_name": "test_cam",
    "camera_matrix": {"rows": 3, "cols": 3, "data": [260.0, 0.0, 161.5, 0.0, 262.0, 118.25, 0.0, 0.0, 1.0]},
    "distortion_model": "plumb_bob",
    "distortion_coefficients": {"rows": 1, "cols": 5, "data": [-0.3, 0.1, 0.001, -0.002, 0.0]},
    "rectification_matrix": {"rows": 3, "cols": 3, "data": [1.0, 0, 0, 0, 1.0, 0, 0, 0, 1.0]},
    "projection_matrix": {"rows": 3, "cols": 4, "data": [250.0, 0, 160.0, 0, 0, 251.0, 119.0, 0, 0, 0, 1.0, 0]},
}


def with_change(path, value):
    """GOOD with the key at `path` ("a/b/2") replaced by value (or deleted when value is DELETE)."""
    d = copy.deepcopy(GOOD)
    keys = path.split("/")
    parent = d
    for k in keys[:-1]:
        parent = parent[int(k)] if isinstance(parent, list) else parent[k]
    last = int(keys[-1]) if isinstance(parent, list) else keys[-1]
    if value is DELETE:
        del parent[last]
    else:
        parent[last] = value
    return d


DELETE = object()


# -- the calibration file -------------------------------------------------------------------
def test_good_file_fills_camera_info_fields(tmp_path):
    path = tmp_path / "cal.yaml"
    path.write_text(yaml.safe_dump(GOOD))
    cal = load_calibration(str(path))
    assert (cal.width, cal.height, cal.camera_name, cal.distortion_model) == (320, 240, "test_cam", "plumb_bob")
    assert cal.K == GOOD["camera_matrix"]["data"]
    assert cal.D == GOOD["distortion_coefficients"]["data"]
    assert cal.R == GOOD["rectification_matrix"]["data"]
    assert cal.P == GOOD["projection_matrix"]["data"]
    info = cal.fill(types.SimpleNamespace())
    assert (info.width, info.height, info.K, info.D, info.R, info.P, info.distortion_model) == (
        320, 240, cal.K, cal.D, cal.R, cal.P, "plumb_bob")
    # what the vision nodes build from it
    cam = PinholeCamera.from_camera_info(info)
    assert (cam.fx, cam.fy, cam.cx, cam.cy, cam.width) == (260.0, 262.0, 161.5, 118.25, 320)
    assert cal.is_calibrated


def test_integers_are_numbers_and_optional_keys_have_the_parsers_defaults():
    d = with_change("camera_matrix/data", [260, 0, 160, 0, 262, 120, 0, 0, 1])
    del d["camera_name"], d["distortion_model"]
    cal = parse_calibration(d)
    assert cal.K[0] == 260.0 and isinstance(cal.K[0], float)
    assert (cal.camera_name, cal.distortion_model) == ("", "plumb_bob")
    d["distortion_coefficients"] = {"rows": 1, "cols": 8, "data": [0.1] * 8}
    assert parse_calibration(d).distortion_model == "rational_polynomial"


def test_shipped_calibration_is_the_simulated_cameras():
    shipped = load_calibration(SHIPPED)
    assert (shipped.width, shipped.height) == (640, 480)
    assert shipped.K == [500.0, 0.0, 319.5, 0.0, 500.0, 239.5, 0.0, 0.0, 1.0]
    if os.path.isfile(SIM):  # the workspace's simulator: the same intrinsics
        assert load_calibration(SIM) == shipped


@pytest.mark.parametrize("path,value,words", [
    ("image_width", DELETE, ["missing key image_width"]),
    ("image_height", 0, ["image_height", "positive integer"]),
    ("image_width", 320.5, ["image_width", "positive integer"]),
    ("image_width", "320", ["image_width", "positive integer"]),
    ("camera_matrix", DELETE, ["missing key camera_matrix"]),
    ("distortion_coefficients", DELETE, ["missing key distortion_coefficients"]),
    ("rectification_matrix", DELETE, ["missing key rectification_matrix"]),
    ("projection_matrix", DELETE, ["missing key projection_matrix"]),
    ("camera_matrix/data", DELETE, ["missing key camera_matrix/data"]),
    ("projection_matrix/rows", DELETE, ["missing key projection_matrix/rows"]),
    ("camera_matrix", [1, 2, 3], ["camera_matrix must be a mapping"]),
    ("camera_matrix/rows", 2, ["camera_matrix/rows must be 3"]),
    ("projection_matrix/cols", 3, ["projection_matrix/cols must be 4"]),
    ("rectification_matrix/cols", True, ["rectification_matrix/cols", "integer"]),
    ("distortion_coefficients/rows", 5, ["distortion_coefficients/rows must be 1"]),
    ("camera_matrix/data", [260.0, 0.0, 161.5, 0.0, 262.0, 118.25, 0.0, 0.0], ["camera_matrix/data has 8 numbers", "9"]),
    ("projection_matrix/data", [1.0] * 9, ["projection_matrix/data has 9 numbers", "12"]),
    ("distortion_coefficients/data", [0.1, 0.2, 0.0, 0.0], ["distortion_coefficients/data has 4 numbers", "5"]),
    ("camera_matrix/data", "500 0 320", ["camera_matrix/data must be a list"]),
    ("camera_matrix/data/2", float("nan"), ["camera_matrix/data[2]", "not finite"]),
    ("projection_matrix/data/5", float("inf"), ["projection_matrix/data[5]", "not finite"]),
    ("distortion_coefficients/data/0", "a", ["distortion_coefficients/data[0]", "not a number"]),
    ("rectification_matrix/data/4", None, ["rectification_matrix/data[4]", "not a number"]),
    ("camera_matrix/data/0", 0.0, ["camera_matrix has no focal length"]),
    ("camera_matrix/data/8", 0.0, ["camera_matrix has no focal length"]),
    ("projection_matrix/data/5", -1.0, ["projection_matrix has no focal length"]),
    ("distortion_model", "", ["distortion_model must be a non-empty string"]),
    ("distortion_model", "equidistant", ["distortion_coefficients has 5 numbers", "equidistant has 4"]),
    ("camera_name", ["a"], ["camera_name must be a string"]),
])
def test_each_malformed_case_names_the_key(path, value, words, tmp_path):
    f = tmp_path / "bad.yaml"
    f.write_text(yaml.safe_dump(with_change(path, value)))
    with pytest.raises(CalibrationError) as e:
        load_calibration(str(f))
    text = str(e.value)
    assert text.startswith(str(f) + ": "), text
    for w in words:
        assert w in text, text


@pytest.mark.parametrize("text,words", [
    ("", ["not a YAML mapping"]),
    ("- 1\n- 2\n", ["not a YAML mapping"]),
    ("image_width: [640\n", ["not valid YAML"]),
])
def test_files_that_are_not_calibrations(text, words, tmp_path):
    f = tmp_path / "bad.yaml"
    f.write_text(text)
    with pytest.raises(CalibrationError) as e:
        load_calibration(str(f))
    assert all(w in str(e.value) for w in words), str(e.value)


def test_missing_file_is_a_calibration_error(tmp_path):
    with pytest.raises(CalibrationError, match="cannot read"):
        load_calibration(str(tmp_path / "nope.yaml"))


# -- sizes: the check and the scaling ---------------------------------------------------------
def test_frame_of_the_calibrated_size_gets_the_calibration_itself():
    cal = parse_calibration(GOOD)
    assert calibration_for_frame(cal, 320, 240, False) == (cal, None)
    assert calibration_for_frame(cal, 320, 240, True) == (cal, None)


def test_other_size_is_refused_with_both_sizes_named():
    cal = parse_calibration(GOOD)
    got, problem = calibration_for_frame(cal, 640, 480, False)
    assert got is None and "640x480" in problem and "320x240" in problem and "scale_calibration" in problem


def test_scaled_calibration_projects_like_the_resized_image():
    cal = parse_calibration(GOOD)
    big, problem = calibration_for_frame(cal, 640, 480, True)
    assert problem is None and (big.width, big.height) == (640, 480)
    small_cam = PinholeCamera.from_camera_info(cal.fill(types.SimpleNamespace()))
    big_cam = PinholeCamera.from_camera_info(big.fill(types.SimpleNamespace()))
    X = np.array([[0.1, -0.2, 1.0], [-0.3, 0.15, 2.0]])
    # pixel centres at integer coordinates: u' = 2 (u + 0.5) - 0.5, and the same camera model
    assert np.allclose(big_cam.project(X), 2.0 * (small_cam.project(X) + 0.5) - 0.5)
    assert np.allclose(big_cam.K, small_cam.scaled(2.0).K)
    assert big.D == cal.D and big.R == cal.R
    assert big.P[0] == 500.0 and big.P[2] == 2 * 160.0 + 0.5 and big.P[5] == 502.0 and big.P[6] == 2 * 119.0 + 0.5
    half, _ = calibration_for_frame(cal, 160, 120, True)
    assert half.K[0] == 130.0 and half.K[2] == 0.5 * 161.5 - 0.25


def test_scaling_refuses_another_aspect_ratio():
    cal = parse_calibration(GOOD)  # 4:3
    got, problem = calibration_for_frame(cal, 640, 360, True)
    assert got is None and "aspect ratio" in problem


def test_uncalibrated_camera_info_is_zeros_with_the_frame_size():
    cal, problem = calibration_for_frame(None, 160, 120, False)
    assert problem is None and (cal.width, cal.height) == (160, 120) and not cal.is_calibrated
    info = cal.fill(types.SimpleNamespace())
    assert info.K == [0.0] * 9 and info.P == [0.0] * 12 and info.D == [] and info.R == [0.0] * 9
    with pytest.raises(CameraModelError):  # what pose estimation does with it
        PinholeCamera.from_camera_info(info)


# -- image fields ------------------------------------------------------------------------------
def test_image_fields_per_frame_type():
    bgr = np.arange(2 * 3 * 3, dtype=np.uint8).reshape(2, 3, 3)
    assert image_fields(bgr) == ("bgr8", 2, 3, 9, bgr.tobytes())
    assert image_fields(bgr[:, :, 0])[:4] == ("mono8", 2, 3, 3)
    assert image_fields(bgr[:, ::-1, :])[4] == np.ascontiguousarray(bgr[:, ::-1, :]).tobytes()
    assert image_fields(np.zeros((2, 3), np.uint16))[:4] == ("mono16", 2, 3, 6)
    assert image_fields(np.zeros((2, 3, 4), np.uint8))[0] == "bgra8"
    with pytest.raises(ValueError):
        image_fields(np.zeros((2, 3, 3), np.float32))


# -- options -----------------------------------------------------------------------------------
def test_options_problems_name_the_option():
    assert CaptureOptions().problems() == []
    bad = CaptureOptions(device=" ", width=-1, fps=float("nan"), fourcc="MJPEG", reopen_period=0.0)
    text = " ".join(bad.problems())
    for name in ("device", "width", "fps", "fourcc", "reopen_period"):
        assert name in text, text
    assert len(bad.problems()) == 5


def test_which_sources_are_devices():
    assert is_live_device("0") and is_live_device("12") and is_live_device("/dev/video2")
    assert not is_live_device("/tmp/x.avi") and not is_live_device("seq/frame_%04d.png")


# -- the capture loop on real files ---------------------------------------------------------------
class FakeClock:
    """Monotonic time that advances only when the loop sleeps (the tests never wait)."""

    def __init__(self):
        self.t = 100.0
        self.slept = []

    def __call__(self):
        return self.t

    def sleep(self, dt):
        self.slept.append(dt)
        self.t += max(dt, 0.0)


def levels(n):
    """Grey level of frame i: far apart, so an MJPG frame still tells its index."""
    return [20 + int(200 * i / max(n - 1, 1)) for i in range(n)]


def write_video(path, n, size=(160, 120), fps=10.0):
    w = cv2.VideoWriter(str(path), cv2.VideoWriter_fourcc(*"MJPG"), fps, size)
    assert w.isOpened()
    for g in levels(n):
        frame = np.full((size[1], size[0], 3), g, np.uint8)
        frame[:10, :10] = (0, 0, 255)  # a red corner: the channel order survives
        w.write(frame)
    w.release()
    return path


class Recorder:
    """Frames and log lines of a loop; stamps are the clock's time at capture."""

    def __init__(self, clock=None):
        self.frames, self.lines = [], []
        self.clock = clock or FakeClock()

    def now(self):
        return self.clock()

    def on_frame(self, frame, stamp, cal):
        self.frames.append((frame, stamp, cal))

    def log(self, level):
        return lambda s: self.lines.append((level, s))


def make_loop(device, cal, rec, clock, **opts):
    o = CaptureOptions(device=str(device), **opts)
    return CaptureLoop(o, cal, rec.on_frame, rec.now, info=rec.log("info"), warn=rec.log("warn"),
                       error=rec.log("error"), clock=clock, sleep=clock.sleep)


def test_video_file_frames_in_order_paced_and_replayed_after_reopen_period(tmp_path):
    path = write_video(tmp_path / "v.avi", 6)
    cal = parse_calibration(with_change("image_width", 160) | {"image_height": 120})
    clock = FakeClock()
    rec = Recorder(clock)
    loop = make_loop(path, cal, rec, clock, fps=5.0, reopen_period=0.7)
    assert loop.step() == "opened"
    t0 = clock()
    events = [loop.step() for _ in range(7)]
    assert events == ["frame"] * 6 + ["stopped"]
    stamps = [f[1] for f in rec.frames]
    assert stamps[0] == t0 and np.allclose(np.diff(stamps), 0.2)  # paced at fps, stamped at capture
    means = [f[0][20:, 20:].mean() for f in rec.frames]
    assert np.allclose(means, levels(6), atol=3)
    frame = rec.frames[0][0]
    assert frame.shape == (120, 160, 3) and frame[2, 2, 2] > 200 and frame[2, 2, 0] < 50  # BGR red
    assert all(f[2] is cal for f in rec.frames)
    assert any("replaying" in s for lvl, s in rec.lines if lvl == "info")
    # not before reopen_period
    stop_t = clock()
    assert loop.step() == "waiting"
    clock.t = stop_t + 0.69
    assert loop.step() == "waiting"
    clock.t = stop_t + 0.7
    assert loop.step() == "opened"
    assert [loop.step() for _ in range(6)] == ["frame"] * 6
    assert len(rec.frames) == 12 and loop.opens == 2
    assert not any(lvl == "warn" for lvl, _ in rec.lines)  # a file's end is no warning


def test_file_played_at_its_own_rate_when_fps_is_zero(tmp_path):
    path = write_video(tmp_path / "v.avi", 4, fps=8.0)
    clock = FakeClock()
    rec = Recorder(clock)
    loop = make_loop(path, None, rec, clock, fps=0.0)
    loop.step()
    while loop.step() == "frame":
        pass
    assert len(rec.frames) == 4 and np.allclose(np.diff([f[1] for f in rec.frames]), 1 / 8.0)


def test_wrong_size_frames_are_dropped_or_scaled(tmp_path):
    path = write_video(tmp_path / "v.avi", 3, size=(160, 120))
    cal = parse_calibration(GOOD)  # 320 x 240
    rec, clock = Recorder(), FakeClock()
    loop = make_loop(path, cal, rec, clock)
    assert [loop.step() for _ in range(5)] == ["opened", "dropped", "dropped", "dropped", "stopped"]
    assert rec.frames == [] and loop.dropped == 3
    errors = [s for lvl, s in rec.lines if lvl == "error"]
    assert len(errors) == 1 and "160x120" in errors[0] and "320x240" in errors[0]  # throttled
    rec2 = Recorder()
    loop = make_loop(path, cal, rec2, FakeClock(), scale_calibration=True)
    assert [loop.step() for _ in range(4)] == ["opened", "frame", "frame", "frame"]
    assert rec2.frames[0][2].K[0] == 130.0 and rec2.frames[0][2].width == 160


def test_uncalibrated_frames_carry_a_zero_calibration_of_their_size(tmp_path):
    path = write_video(tmp_path / "v.avi", 2, size=(96, 64))
    rec, clock = Recorder(), FakeClock()
    loop = make_loop(path, None, rec, clock)
    assert [loop.step() for _ in range(3)] == ["opened", "frame", "frame"]
    cal = rec.frames[0][2]
    assert (cal.width, cal.height, cal.K) == (96, 64, [0.0] * 9)
    assert any("uncalibrated" in s for _, s in rec.lines)


def test_image_sequence(tmp_path):
    for i, g in enumerate((10, 120, 240)):
        cv2.imwrite(str(tmp_path / ("frame_%03d.png" % i)), np.full((30, 40), g, np.uint8))
    rec, clock = Recorder(), FakeClock()
    loop = make_loop(tmp_path / "frame_%03d.png", None, rec, clock)
    assert [loop.step() for _ in range(5)] == ["opened", "frame", "frame", "frame", "stopped"]
    assert [int(f[0].mean()) for f in rec.frames] == [10, 120, 240]


def test_missing_source_is_retried_every_reopen_period_and_logged_throttled(tmp_path):
    path = tmp_path / "later.avi"
    rec, clock = Recorder(), FakeClock()
    loop = make_loop(path, None, rec, clock, reopen_period=0.5)
    assert loop.step() == "open_failed"
    warns = [s for lvl, s in rec.lines if lvl == "warn"]
    assert len(warns) == 1 and str(path) in warns[0] and "no such file" in warns[0]
    # the real loop for 12 simulated seconds: an attempt every 0.5 s, a warning every 5 s
    attempts = []
    opener = loop.opener
    loop.opener = lambda *a: (attempts.append(clock()), opener(*a))[1]
    end = clock() + 12.0
    calls = itertools.count()
    loop.run(lambda: clock() >= end or next(calls) > 1000)  # a loop that stops sleeping fails, not hangs
    assert len(attempts) == 23  # at 100.5, 101.0, ..., 111.5
    assert np.allclose(np.diff(attempts), 0.5)
    warns = [s for lvl, s in rec.lines if lvl == "warn"]
    assert len(warns) == 3 and "attempts so far" in warns[-1]  # t = 0, 5, 10 s
    assert max(clock.slept) <= 0.1 + 1e-9  # a stop request is seen within 0.1 s
    # the file appears: the next attempt opens it, and a later failure is reported at once
    write_video(path, 2)
    clock.t = loop.next_open
    assert loop.step() == "opened"
    assert [loop.step() for _ in range(2)] == ["frame", "frame"]
    os.remove(path)
    assert loop.step() == "stopped"
    clock.t = loop.next_open
    n = len([1 for lvl, _ in rec.lines if lvl == "warn"])
    assert loop.step() == "open_failed"
    assert len([1 for lvl, _ in rec.lines if lvl == "warn"]) == n + 1


def test_missing_device_paths_and_indices_fail_without_raising():
    for device in ("/dev/video_mbot_missing", "/dev/video97"):
        cap, why = open_capture(device)
        assert cap is None and why == "no such device"
    if not os.path.exists("/dev/video63"):
        cap, why = open_capture("63")
        assert cap is None and "cannot open" in why


class FailingCapture:
    """A device that delivers `good` frames, then raises (a camera unplugged mid-grab)."""

    def __init__(self, good):
        self.good, self.released = good, False

    def grab(self):
        if self.good == 0:
            raise cv2.error("VIDIOC_DQBUF: No such device")
        self.good -= 1
        return True

    def retrieve(self):
        return True, np.zeros((120, 160, 3), np.uint8)

    def get(self, prop):
        return 0.0

    def release(self):
        self.released = True


def test_device_that_stops_is_released_warned_and_reopened():
    caps = []

    def opener(device, *a):
        caps.append(FailingCapture(3))
        return caps[-1], None

    rec, clock = Recorder(), FakeClock()
    o = CaptureOptions(device="/dev/video0", reopen_period=1.5)
    loop = CaptureLoop(o, None, rec.on_frame, rec.now, info=rec.log("info"), warn=rec.log("warn"),
                       error=rec.log("error"), clock=clock, sleep=clock.sleep, opener=opener)
    assert [loop.step() for _ in range(5)] == ["opened", "frame", "frame", "frame", "stopped"]
    assert caps[0].released and loop.cap is None
    warns = [s for lvl, s in rec.lines if lvl == "warn"]
    assert len(warns) == 1 and "stopped delivering" in warns[0] and "No such device" in warns[0]
    assert not clock.slept  # a live device is not paced
    assert loop.step() == "waiting"
    clock.t += 1.5
    assert loop.step() == "opened" and len(caps) == 2
    assert [loop.step() for _ in range(4)] == ["frame", "frame", "frame", "stopped"]
    assert len([1 for lvl, _ in rec.lines if lvl == "warn"]) == 1  # throttled within 5 s


def test_throttled_log():
    clock = FakeClock()
    out = []
    log = ThrottledLog(out.append, 2.0, clock)
    assert log("a", "1") and not log("a", "2") and log("b", "3")
    clock.t += 2.0
    assert log("a", "4")
    log.reset("a")
    assert log("a", "5")
    assert out == ["1", "3", "4", "5"]


def test_calibration_defaults_R_identity_and_P_from_K():
    K = [400.0, 0.0, 320.0, 0.0, 410.0, 240.0, 0.0, 0.0, 1.0]
    cal = Calibration(640, 480, K)
    assert cal.R == [1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0]
    assert cal.P == [400.0, 0.0, 320.0, 0.0, 0.0, 410.0, 240.0, 0.0, 0.0, 0.0, 1.0, 0.0]
    assert cal != Calibration(640, 480, K, D=[0.1, 0, 0, 0, 0])

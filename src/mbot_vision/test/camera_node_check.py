#!/usr/bin/env python3
"""rostest (camera_node.test): camera_node on a video file written here after the nodes
started (until then it is missing and the node retries every 0.3 s).

- `camera/image_raw` + `camera/camera_info`: every image has a camera_info with the same stamp
  and header, 640 x 480 bgr8, frame `camera_optical`, K / D / R / P of
  config/camera_calibration.yaml; stamps at capture (just before receipt), increasing, at the
  requested 15 Hz; the frames' content in the file's order; the file replayed after its end.
- the uncalibrated node (`uncalibrated/camera/...`): zero K, R, P, no D, the frames' size.
- the node on a missing /dev/video*: alive (answers a ping), publishes nothing, and warns
  naming the device, throttled (at most one line per 5 s for its many attempts).
"""
import os
import re
import threading
import time
import unittest

import cv2
import numpy as np
import rosnode
import rospy
import rostest
from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus
from rosgraph_msgs.msg import Log
from sensor_msgs.msg import CameraInfo, Image

from mbot_vision.camera_driver import load_calibration

N_FRAMES = 20
LEVELS = [20 + 10 * i for i in range(N_FRAMES)]  # grey level of frame i: MJPG keeps them apart
FPS = 15.0  # camera_node.test's fps
MISSING = "/dev/video_mbot_missing"


def write_video(path):
    """The test video, written beside `path` and renamed into place: the node never sees a
    partial file."""
    tmp = os.path.join(os.path.dirname(path), ".partial_" + os.path.basename(path))
    w = cv2.VideoWriter(tmp, cv2.VideoWriter_fourcc(*"MJPG"), 10.0, (640, 480))
    assert w.isOpened(), "cannot write %s" % tmp
    for g in LEVELS:
        frame = np.full((480, 640, 3), g, np.uint8)
        frame[:40, :40] = (255, 0, 0)  # blue corner: the channel order
        w.write(frame)
    w.release()
    os.rename(tmp, path)


class Topic:
    """Messages of one topic with their receipt times."""

    def __init__(self, name, cls):
        self.msgs, self.lock = [], threading.Lock()
        self.sub = rospy.Subscriber(name, cls, self._cb, queue_size=100, buff_size=1 << 26)

    def _cb(self, msg):
        with self.lock:
            self.msgs.append((msg, rospy.Time.now()))

    def get(self):
        with self.lock:
            return list(self.msgs)


def wait_for(cond, seconds):
    end = time.monotonic() + seconds
    while time.monotonic() < end and not rospy.is_shutdown():
        if cond():
            return True
        time.sleep(0.05)
    return cond()


def level_index(img):
    a = np.frombuffer(img.data, np.uint8).reshape(img.height, img.width, 3)
    return int(np.argmin(np.abs(np.array(LEVELS) - a[60:, 60:].mean())))


class CameraNodeCheck(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("camera_node_check")
        cls.video = rospy.get_param("~video")
        cls.cal = load_calibration(rospy.get_param("~calibration"))
        cls.log = Topic("/rosout", Log)
        cls.diag = Topic("/diagnostics", DiagnosticArray)
        cls.started = time.monotonic()
        cls.images = Topic("camera/image_raw", Image)
        cls.infos = Topic("camera/camera_info", CameraInfo)
        cls.u_images = Topic("uncalibrated/camera/image_raw", Image)
        cls.u_infos = Topic("uncalibrated/camera/camera_info", CameraInfo)
        cls.m_images = Topic("missing/camera/image_raw", Image)
        for t in (cls.images, cls.infos, cls.u_images, cls.u_infos):
            assert wait_for(lambda: t.sub.get_num_connections() > 0, 30.0), "no publisher on " + t.sub.name
        if os.path.exists(cls.video):
            os.remove(cls.video)
        time.sleep(1.5)  # five reopen periods without the file
        cls.before_file = len(cls.images.get()) + len(cls.u_images.get())
        write_video(cls.video)
        # the whole file, its end, the reopen and part of the replay
        wait_for(lambda: len(cls.images.get()) >= N_FRAMES + 8 and len(cls.u_images.get()) >= 5, 40.0)
        time.sleep(0.5)  # the last images' camera_infos

    @classmethod
    def tearDownClass(cls):
        if os.path.exists(cls.video):
            os.remove(cls.video)

    def test_nothing_before_the_file_exists(self):
        self.assertEqual(self.before_file, 0)

    def test_every_image_has_a_camera_info_with_its_header(self):
        images = self.images.get()
        self.assertGreaterEqual(len(images), N_FRAMES + 8)
        # The node publishes each camera_info right after its image: on a loaded machine the
        # last images' infos may still be on their way when the images were listed.
        deadline = time.time() + 5.0
        while True:
            infos = self.infos.get()
            by_stamp = {m.header.stamp.to_nsec(): m for m, _ in infos}
            if all(img.header.stamp.to_nsec() in by_stamp for img, _ in images) or time.time() > deadline:
                break
            time.sleep(0.1)
        self.assertEqual(len(by_stamp), len(infos), "two camera_infos with one stamp")
        for img, _ in images:
            info = by_stamp.get(img.header.stamp.to_nsec())
            self.assertIsNotNone(info, "no camera_info stamped %s" % img.header.stamp)
            self.assertEqual((info.header.frame_id, info.header.seq), (img.header.frame_id, img.header.seq))

    def test_image_size_encoding_frame_and_calibration(self):
        for img, _ in self.images.get():
            self.assertEqual((img.width, img.height, img.encoding, img.step, len(img.data)),
                             (640, 480, "bgr8", 640 * 3, 640 * 480 * 3))
            self.assertEqual(img.header.frame_id, "camera_optical")
        a = np.frombuffer(self.images.get()[0][0].data, np.uint8).reshape(480, 640, 3)
        self.assertGreater(a[10, 10, 0], 200)  # blue stays in channel 0 (bgr8)
        self.assertLess(a[10, 10, 2], 60)
        for info, _ in self.infos.get():
            self.assertEqual((info.width, info.height, info.header.frame_id), (640, 480, "camera_optical"))
            self.assertEqual(list(info.K), self.cal.K)
            self.assertEqual(list(info.K), [500.0, 0.0, 319.5, 0.0, 500.0, 239.5, 0.0, 0.0, 1.0])
            self.assertEqual((list(info.D), list(info.R), list(info.P), info.distortion_model),
                             (self.cal.D, self.cal.R, self.cal.P, "plumb_bob"))

    def test_stamps_at_capture_and_the_rate(self):
        images = self.images.get()
        stamps = np.array([m.header.stamp.to_sec() for m, _ in images])
        received = np.array([t.to_sec() for _, t in images])
        lag = received - stamps
        self.assertTrue(np.all(lag >= 0), "an image stamped after it arrived")
        self.assertLess(np.median(lag), 0.1)
        d = np.diff(stamps)
        self.assertTrue(np.all(d > 0), "stamps not increasing")
        steady = d[d < 0.15]  # the gap of the reopen after the file's end is not a frame period
        self.assertGreater(len(steady), N_FRAMES)
        self.assertAlmostEqual(float(np.median(steady)), 1.0 / FPS, delta=0.2 / FPS)

    def test_frames_in_the_files_order_then_replayed(self):
        idx = [level_index(m) for m, _ in self.images.get()]
        self.assertEqual(idx[:N_FRAMES], list(range(N_FRAMES)))
        self.assertEqual(idx[N_FRAMES:N_FRAMES + 5], list(range(5)))  # the reopened file from its start
        stamps = [m.header.stamp.to_sec() for m, _ in self.images.get()]
        self.assertGreater(stamps[N_FRAMES] - stamps[N_FRAMES - 1], 0.3)  # reopen_period between the passes

    def test_uncalibrated_node_publishes_zeros_with_the_frame_size(self):
        infos = self.u_infos.get()
        self.assertGreaterEqual(len(infos), 5)
        stamps = {m.header.stamp.to_nsec() for m, _ in infos}
        for img, _ in self.u_images.get()[:-1]:
            self.assertIn(img.header.stamp.to_nsec(), stamps)
        for info, _ in infos:
            self.assertEqual((info.width, info.height, info.header.frame_id), (640, 480, "camera_optical"))
            self.assertEqual((list(info.K), list(info.R), list(info.P), list(info.D)),
                             ([0.0] * 9, [0.0] * 9, [0.0] * 12, []))
        warned = [m for m, _ in self.log.get() if m.name == "/camera_uncalibrated" and m.level == Log.WARN
                  and "calibration" in m.msg]
        # the start-up warning may precede our /rosout subscription; if we saw it, it is the only one
        self.assertLessEqual(len(warned), 1)

    def test_missing_device_node_stays_alive_and_warns_throttled(self):
        wait_for(lambda: time.monotonic() - self.started > 12.0, 20.0)
        self.assertTrue(rosnode.rosnode_ping("/camera_missing", max_count=1, verbose=False))
        self.assertEqual(self.m_images.get(), [])
        elapsed = time.monotonic() - self.started
        warns = [m.msg for m, _ in self.log.get() if m.name == "/camera_missing" and m.level == Log.WARN
                 and MISSING in m.msg]
        self.assertGreaterEqual(len(warns), 1, "no warning naming %s on /rosout" % MISSING)
        self.assertLessEqual(len(warns), elapsed / 5.0 + 1)  # throttled: one per 5 s, not one per 0.3 s attempt
        attempts = [int(a) for w in warns for a in re.findall(r"(\d+) attempts? so far", w)]
        self.assertTrue(attempts and max(attempts) >= 10, warns)  # it keeps trying
        # the calibrated node's wait for the file was reported too, and it recovered
        self.assertTrue(any(m.name == "/camera" and "opened" in m.msg for m, _ in self.log.get()))
        # Diagnostics: the missing device's node WARNs that no frame ever came; the calibrated
        # node counted the frames it published.
        sts = [st for a, _ in self.diag.get() for st in a.status]
        missing = [st for st in sts if st.name == "camera_missing: camera"]
        self.assertTrue(missing and missing[-1].level == DiagnosticStatus.WARN and missing[-1].message == "no frames yet",
                        [(st.name, st.message) for st in sts[-6:]])
        good = [st for st in sts if st.name == "camera: camera"]
        self.assertTrue(good, "no diagnostics of /camera")
        self.assertGreaterEqual(max(int({kv.key: kv.value for kv in st.values}["frames handled"]) for st in good), N_FRAMES)


if __name__ == "__main__":
    rostest.rosrun("mbot_vision", "camera_node_check", CameraNodeCheck)

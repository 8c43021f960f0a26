"""The ctypes binding of libapriltag (mbot_vision.apriltag_lib) against python3-apriltag: the
same library, so the same detections (ids, hamming, margins, corners, centres)
on rendered scenes and the real photos; clear errors on bad input; no spurious error for an
empty image in a thread (python3-apriltag's errno defect)."""
import os
import threading

import cv2
import numpy as np
import pytest

import apriltag_dt_truth as truth
from mbot_vision.apriltag_lib import CApriltagDetector
from mbot_vision.camera import PinholeCamera
from mbot_vision.tag_render import random_scene

apriltag = pytest.importorskip("apriltag")
CAM = PinholeCamera.from_intrinsics(500.0, 500.0, 319.5, 239.5, 640, 480)


def images():
    rng = np.random.default_rng(11)
    out = [random_scene(CAM, rng)[0] for _ in range(12)]
    data = truth.dataset_dir()
    if data:
        out += [cv2.imread(os.path.join(data, f), cv2.IMREAD_GRAYSCALE) for f in sorted(truth.EXPECTED)[:8]]
    return out


def key(d):
    return (d["id"], round(float(d["center"][0]), 6), round(float(d["center"][1]), 6))


@pytest.mark.parametrize("maxhamming", [0, 1])
def test_same_detections_as_python3_apriltag(maxhamming):
    ref = apriltag.apriltag("tag36h11", threads=1, maxhamming=maxhamming, decimate=1.0, blur=0.0, refine_edges=True)
    ours = CApriltagDetector("tag36h11", threads=1, maxhamming=maxhamming, decimate=1.0, blur=0.0, refine_edges=True)
    n = 0
    for img in images():
        a, b = sorted(ref.detect(img), key=key), sorted(ours.detect(img), key=key)
        assert [d["id"] for d in a] == [d["id"] for d in b]
        for x, y in zip(a, b):
            n += 1
            assert x["hamming"] == y["hamming"]
            assert x["margin"] == pytest.approx(y["margin"], abs=1e-4)
            assert np.asarray(x["lb-rb-rt-lt"]) == pytest.approx(y["lb-rb-rt-lt"], abs=1e-9)
            assert np.asarray(x["center"]) == pytest.approx(y["center"], abs=1e-9)
    assert n >= 20  # the scenes hold tags: the comparison compared something


def test_bad_input_is_an_error():
    with pytest.raises(ValueError, match="family"):
        CApriltagDetector("tag99h99")
    with pytest.raises(ValueError, match="HxW"):
        CApriltagDetector("tag36h11").detect(np.zeros((4, 4, 3), np.uint8))


def test_an_empty_image_in_a_thread_gives_no_tag():
    det = CApriltagDetector("tag36h11", maxhamming=0)
    result = []
    th = threading.Thread(target=lambda: result.append(det.detect(np.full((480, 640), 128, np.uint8))))
    th.start()
    th.join(30)
    assert result == [()]

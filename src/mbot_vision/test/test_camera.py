"""PinholeCamera without ROS: constructors, projection, undistortion, rejection of bad K."""
import collections

import numpy as np
import pytest

from mbot_vision.camera import CameraModelError, PinholeCamera

Info1 = collections.namedtuple("Info1", "K D width height")
Info2 = collections.namedtuple("Info2", "k d width height")
K = [400.0, 0.0, 320.0, 0.0, 410.0, 240.0, 0.0, 0.0, 1.0]


def test_from_camera_info_ros1_and_ros2_fields(tmp_path):
    a = PinholeCamera.from_camera_info(Info1(K, [0.1, -0.05, 0, 0, 0], 640, 480))
    b = PinholeCamera.from_camera_info(Info2(K, [], 640, 480))
    assert (a.fx, a.fy, a.cx, a.cy, a.width) == (400.0, 410.0, 320.0, 240.0, 640)
    assert a.has_distortion and not b.has_distortion
    path = tmp_path / "cal.yaml"
    path.write_text("image_width: 640\nimage_height: 480\ncamera_matrix: {rows: 3, cols: 3, data: %s}\n"
                    "distortion_coefficients: {rows: 1, cols: 5, data: [0.1, -0.05, 0, 0, 0]}\n" % K)
    c = PinholeCamera.from_yaml(str(path))
    assert np.allclose(c.K, a.K) and np.allclose(c.D, a.D) and c.height == 480


@pytest.mark.parametrize("bad", [[0.0] * 9, [float("nan")] + K[1:], K[:8]])
def test_zero_or_bad_K_is_rejected(bad):
    with pytest.raises(CameraModelError):
        PinholeCamera(bad)


def test_projection_and_undistortion_round_trip():
    cam = PinholeCamera(K, [-0.28, 0.09, 0.001, -0.0008, -0.01], 640, 480)
    rng = np.random.default_rng(0)
    X = np.column_stack((rng.uniform(-0.5, 0.5, 50), rng.uniform(-0.4, 0.4, 50), rng.uniform(0.8, 3, 50)))
    uv = cam.project(X)
    xy = cam.normalized(uv)
    assert np.abs(xy - X[:, :2] / X[:, 2:]).max() < 1e-7
    ideal = cam.undistort_pixels(uv)
    assert np.abs(ideal - PinholeCamera(K).project(X)).max() < 1e-4
    rays = cam.rays(uv)
    assert np.abs(rays - X / np.linalg.norm(X, axis=1, keepdims=True)).max() < 1e-7
    assert np.all(np.isnan(cam.project([[0, 0, -1.0]])))


def test_scaled_camera_keeps_pixel_centres():
    cam = PinholeCamera.from_intrinsics(400, 400, 319.5, 239.5, 640, 480)
    big = cam.scaled(4)
    assert (big.width, big.cx, big.fx) == (2560, 4 * 319.5 + 1.5, 1600)
    X = np.array([[0.1, -0.2, 1.0]])
    assert np.allclose(big.project(X), 4 * (cam.project(X) + 0.5) - 0.5)
    assert 0 < cam.horizontal_fov() < np.pi

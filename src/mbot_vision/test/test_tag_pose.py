"""tag_pose on synthetic corners from known poses: exact without noise, the covariance matches
the scatter of many noisy trials, the planar ambiguity resolved to the true pose."""
import numpy as np
import pytest

from mbot_vision.camera import PinholeCamera
from mbot_vision.tag_pose import (PoseError, quaternion_from_rotation, rotation_angle, rotation_from_quaternion,
                                  tag_object_points, tag_pose)
from mbot_vision.tag_render import look_at, rotation_xyz, true_corners

CAM = PinholeCamera.from_intrinsics(500.0, 505.0, 321.0, 238.0, 640, 480)


def random_poses(n, seed=0):
    rng = np.random.default_rng(seed)
    for _ in range(n):
        t = np.array([rng.uniform(-0.3, 0.3), rng.uniform(-0.2, 0.2), rng.uniform(0.5, 2.0)])
        R = look_at(t, roll=rng.uniform(-np.pi, np.pi)) @ rotation_xyz(*rng.uniform(-0.8, 0.8, 2), 0.0)
        yield R, t


def test_exact_corners_give_the_exact_pose():
    for R, t in random_poses(50):
        p = tag_pose(true_corners(CAM, 0.1, R, t), 0.1, CAM)
        assert np.linalg.norm(p.t - t) < 1e-6
        assert rotation_angle(p.R, R) < 1e-6
        assert p.reprojection_error < 1e-6


def test_tag_frame_convention():
    # a tag straight ahead facing the camera: z toward the camera, x right, y up (camera -y)
    t = np.array([0.0, 0.0, 1.0])
    R = np.column_stack(([1, 0, 0], [0, -1, 0], [0, 0, -1])).astype(float)
    c = true_corners(CAM, 0.1, R, t)
    assert c[0][0] < c[1][0] and c[0][1] > c[3][1]  # lb is left of rb, below lt (image y down)
    p = tag_pose(c, 0.1, CAM)
    assert np.allclose(p.R[:, 2], [0, 0, -1], atol=1e-6)
    assert np.allclose(tag_object_points(0.1)[0], [-0.05, -0.05, 0.0])


def test_distortion_is_undone_before_the_pnp():
    cam = PinholeCamera(CAM.K, [-0.25, 0.08, 0.001, -0.0005, 0.0], 640, 480)
    for R, t in random_poses(20, seed=3):
        X = tag_object_points(0.1) @ R.T + t
        p = tag_pose(cam.project(X), 0.1, cam)
        assert np.linalg.norm(p.t - t) < 1e-5
        assert rotation_angle(p.R, R) < 1e-4


@pytest.mark.parametrize("seed,distance,tilt", [(1, 1.0, 0.6), (2, 0.6, 0.3), (3, 1.5, 0.9)])
def test_predicted_covariance_matches_the_scatter_of_noisy_trials(seed, distance, tilt):
    rng = np.random.default_rng(seed)
    t = np.array([0.1, -0.05, distance])
    R = look_at(t, roll=0.4) @ rotation_xyz(tilt, 0.2, 0.0)
    sigma = 0.5
    c0 = true_corners(CAM, 0.1, R, t)
    errs, covs = [], []
    for _ in range(1500):
        p = tag_pose(c0 + rng.normal(0, sigma, c0.shape), 0.1, CAM, corner_sigma=sigma)
        if rotation_angle(p.R, R) > 0.5:
            continue  # the other branch of the ambiguity: counted below
        dR = p.R @ R.T  # small rotation in the camera frame (left perturbation)
        w = 0.5 * np.array([dR[2, 1] - dR[1, 2], dR[0, 2] - dR[2, 0], dR[1, 0] - dR[0, 1]])
        errs.append(np.concatenate((p.t - t, w)))
        covs.append(p.covariance)
    assert len(errs) > 0.9 * 1500  # the rest: the other branch of the planar ambiguity
    empirical = np.cov(np.array(errs).T)
    predicted = np.mean(covs, axis=0)
    ratio = np.diag(empirical) / np.diag(predicted)
    assert np.all((ratio > 1 / 1.5) & (ratio < 1.5)), ratio
    assert np.allclose(predicted, predicted.T)
    assert np.all(np.linalg.eigvalsh(predicted) > 0)


def test_residuals_inflate_the_covariance_when_they_contradict_the_prior():
    R, t = next(random_poses(1, seed=5))
    c = true_corners(CAM, 0.1, R, t)
    c[2] += [3.0, -2.0]  # one corner off by 3.6 px (occlusion, a bad edge)
    p = tag_pose(c, 0.1, CAM, corner_sigma=0.2)
    assert p.sigma > 0.2 * 2
    q = tag_pose(true_corners(CAM, 0.1, R, t), 0.1, CAM, corner_sigma=0.2)
    assert q.sigma == pytest.approx(0.2)
    assert np.all(np.diag(p.covariance) > np.diag(q.covariance))


def test_ambiguity_resolution_picks_the_true_pose():
    # tilted tags seen at a distance: the two IPPE solutions differ, the true one reprojects best
    wrong = 0
    n = 0
    rng = np.random.default_rng(7)
    for R, t in random_poses(200, seed=11):
        c = true_corners(CAM, 0.1, R, t) + rng.normal(0, 0.1, (4, 2))
        p = tag_pose(c, 0.1, CAM, corner_sigma=0.1)
        assert 0.0 <= p.ambiguity <= 1.0
        n += 1
        wrong += rotation_angle(p.R, R) > np.radians(10)
    assert wrong <= 2, "%d of %d poses on the wrong branch" % (wrong, n)
    # noise-free: always the true one, and the other solution is clearly worse
    R = look_at([0.0, 0.0, 1.0]) @ rotation_xyz(0.7, 0.0, 0.0)
    p = tag_pose(true_corners(CAM, 0.1, R, [0.0, 0.0, 1.0]), 0.1, CAM)
    assert rotation_angle(p.R, R) < 1e-6 and p.ambiguity < 0.01


def test_quaternion_round_trip():
    for R, _ in random_poses(30, seed=2):
        q = quaternion_from_rotation(R)
        assert q[3] >= 0 and abs(np.linalg.norm(q) - 1) < 1e-12
        assert np.abs(rotation_from_quaternion(q) - R).max() < 1e-12


def test_degenerate_input_is_a_pose_error():
    with pytest.raises(PoseError):
        tag_pose(np.zeros((4, 2)), 0.1, CAM)
    with pytest.raises(PoseError):
        tag_pose(true_corners(CAM, 0.1, np.eye(3), [0, 0, 1.0]), 0.0, CAM)

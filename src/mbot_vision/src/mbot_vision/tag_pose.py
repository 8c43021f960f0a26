"""Pose of a square tag from its four image corners, with a 6x6 covariance; no ROS.

Tag frame (the apriltag_ros convention): origin at the centre of the tag's black square, x to
the right and y up as the printed tag is seen from the front, z out of the tag face toward the
viewer. A tag facing the camera therefore has its z axis pointing at the camera (-z of
camera_optical). The library's corners lb, rb, rt, lt are the object points
(-h, -h), (h, -h), (h, h), (-h, h) with h = size / 2.

`tag_pose(corners, size, camera, ...)`:

1. undistorts the corners with the camera model (`PinholeCamera.undistort_pixels`);
2. solves the planar PnP with OpenCV's IPPE square solver (`cv2.solvePnPGeneric`,
   `SOLVEPNP_IPPE_SQUARE`), which returns both poses of the two-fold planar ambiguity;
3. adds SQPNP's solution when IPPE's best is more than `SQPNP_WHEN` px off (OpenCV 4.6's
   IPPE square is fragile for a tag seen exactly head-on), keeps the candidate with the smallest reprojection error (`ambiguity` = best /
   error of the best candidate rotated more than 1 degree from it, in [0, 1]: near 1 the two
   are indistinguishable, e.g. a small tag seen head-on; 0 when there is no such candidate)
   and refines it by Levenberg-Marquardt (`cv2.solvePnPRefineLM`, unless refine=False);
4. covariance (ROS order: x, y, z, then small rotations about the X, Y, Z axes of the parent
   frame camera_optical, i.e. R = exp([dtheta]x) R0) = s^2 (J^T J)^-1, J the 8x6 Jacobian of
   the reprojected corners at the solution (analytic, pinhole). The corner variance s^2 is the
   prior `corner_sigma`^2 unless the residuals contradict it: with 8 residuals and 6 unknowns,
   RSS / sigma^2 is chi-square with 2 dof when the prior holds; above its 99 % quantile (9.21)
   the residual estimate RSS / 2 is used instead (the corners are worse than the prior says:
   blur, partial occlusion). Two residual degrees of freedom are too few to estimate s^2 on
   their own when the prior holds, so the prior is not mixed with them.
"""
import collections
import math

import numpy as np

from mbot_common.tf_lookup import rotation_from_quaternion as _rotation_from_xyzw

CHI2_2DOF_99 = 9.2103  # 99 % quantile of chi-square with 2 degrees of freedom
# IPPE's best candidate further off than this [px RMS] calls SQPNP in (IPPE's head-on failure
# is tens of px; corner noise of real tags gives well under 1 px).
SQPNP_WHEN = 1.0

TagPose = collections.namedtuple("TagPose", "R t covariance reprojection_error ambiguity sigma")
TagPose.__doc__ = """R (3x3, tag -> camera_optical), t (3, m: tag centre in camera_optical),
covariance (6x6, ROS order, m^2 / m rad / rad^2), reprojection_error (RMS over the 4 corners,
px, undistorted pixels), ambiguity (best / second reprojection error of IPPE's two solutions,
0..1; 0 when the other is impossible), sigma (the corner standard deviation used, px)."""


def tag_object_points(size):
    """4x3 object points of the library's corners lb, rb, rt, lt in the tag frame [m]."""
    h = 0.5 * float(size)
    return np.array([[-h, -h, 0.0], [h, -h, 0.0], [h, h, 0.0], [-h, h, 0.0]])


# cv2's IPPE square solver wants (-h, h), (h, h), (h, -h), (-h, -h): our lt, rt, rb, lb.
_IPPE_ORDER = [3, 2, 1, 0]


def rotation_from_rvec(rvec):
    import cv2

    return cv2.Rodrigues(np.asarray(rvec, dtype=np.float64).reshape(3, 1))[0]


def quaternion_from_rotation(R):
    """(x, y, z, w) of a rotation matrix, w >= 0."""
    R = np.asarray(R, dtype=np.float64)
    tr = R[0, 0] + R[1, 1] + R[2, 2]
    if tr > 0:
        s = 2.0 * math.sqrt(tr + 1.0)
        q = [(R[2, 1] - R[1, 2]) / s, (R[0, 2] - R[2, 0]) / s, (R[1, 0] - R[0, 1]) / s, 0.25 * s]
    elif R[0, 0] > R[1, 1] and R[0, 0] > R[2, 2]:
        s = 2.0 * math.sqrt(1.0 + R[0, 0] - R[1, 1] - R[2, 2])
        q = [0.25 * s, (R[0, 1] + R[1, 0]) / s, (R[0, 2] + R[2, 0]) / s, (R[2, 1] - R[1, 2]) / s]
    elif R[1, 1] > R[2, 2]:
        s = 2.0 * math.sqrt(1.0 + R[1, 1] - R[0, 0] - R[2, 2])
        q = [(R[0, 1] + R[1, 0]) / s, 0.25 * s, (R[1, 2] + R[2, 1]) / s, (R[0, 2] - R[2, 0]) / s]
    else:
        s = 2.0 * math.sqrt(1.0 + R[2, 2] - R[0, 0] - R[1, 1])
        q = [(R[0, 2] + R[2, 0]) / s, (R[1, 2] + R[2, 1]) / s, 0.25 * s, (R[1, 0] - R[0, 1]) / s]
    q = np.array(q)
    q /= np.linalg.norm(q)
    return q if q[3] >= 0 else -q


def rotation_from_quaternion(q):
    """Rotation matrix of a quaternion (x, y, z, w) (mbot_common.tf_lookup's rule: normalised
    first; None for a zero or non-finite one)."""
    return _rotation_from_xyzw(*(float(v) for v in q))


def rotation_angle(R_a, R_b):
    """Angle [rad] of the rotation between two rotation matrices."""
    c = (np.trace(np.asarray(R_a).T @ np.asarray(R_b)) - 1.0) / 2.0
    return math.acos(max(-1.0, min(1.0, c)))


def _skew(v):
    return np.array([[0.0, -v[2], v[1]], [v[2], 0.0, -v[0]], [-v[1], v[0], 0.0]])


def reprojection_jacobian(R, t, object_points, fx, fy):
    """8x6 Jacobian of the pinhole projections of `object_points` (4x3, tag frame) with respect
    to (t, dtheta), dtheta a rotation about the camera axes applied on the left of R."""
    P = np.asarray(object_points) @ R.T  # R p, one row per point
    X = P + t
    iz = 1.0 / X[:, 2]
    n = len(P)
    J = np.zeros((2 * n, 6))
    # d(u)/d(X) = fx (1/Z, 0, -X/Z^2), d(v)/d(X) = fy (0, 1/Z, -Y/Z^2); d(X)/d(dtheta) = -[R p]x.
    du = np.column_stack((fx * iz, np.zeros(n), -fx * X[:, 0] * iz * iz))
    dv = np.column_stack((np.zeros(n), fy * iz, -fy * X[:, 1] * iz * iz))
    J[0::2, :3], J[1::2, :3] = du, dv
    # row . (-[p]x) = p x row (cross product), for each point's Rp.
    J[0::2, 3:] = _cross_rows(P, du)
    J[1::2, 3:] = _cross_rows(P, dv)
    return J


def _cross_rows(a, b):
    """Row-wise cross products of two Nx3 arrays (np.cross is slow on small arrays)."""
    return np.column_stack((a[:, 1] * b[:, 2] - a[:, 2] * b[:, 1], a[:, 2] * b[:, 0] - a[:, 0] * b[:, 2],
                            a[:, 0] * b[:, 1] - a[:, 1] * b[:, 0]))


def project_ideal(R, t, object_points, K):
    """Pinhole projection (no distortion) of tag-frame points with pose (R, t): Nx2 pixels."""
    X = (np.asarray(object_points) @ R.T) + t
    return np.column_stack((K[0, 0] * X[:, 0] / X[:, 2] + K[0, 2], K[1, 1] * X[:, 1] / X[:, 2] + K[1, 2]))


class PoseError(ValueError):
    """No pose: degenerate corners or a solver failure."""


def tag_pose(corners, size, camera, corner_sigma=0.5, refine=True):
    """TagPose of a tag of edge `size` [m] from its 4x2 corners (library order, distorted image
    pixels) seen by `camera` (a PinholeCamera). PoseError when there is no valid pose."""
    import cv2

    if not size > 0:
        raise PoseError("tag size must be > 0, got %r" % size)
    uv = camera.undistort_pixels(np.asarray(corners, dtype=np.float64).reshape(4, 2))
    if not np.all(np.isfinite(uv)):
        raise PoseError("corners are not finite after undistortion")
    obj = tag_object_points(size)
    K = camera.K
    ok, rvecs, tvecs, errs = cv2.solvePnPGeneric(obj[_IPPE_ORDER].reshape(4, 1, 3), uv[_IPPE_ORDER].reshape(4, 1, 2),
                                                 K, None, flags=cv2.SOLVEPNP_IPPE_SQUARE)

    def evaluate(seeds, known_errors=None):
        """(RMS reprojection error [px], R, rvec, tvec) of each valid seed; `known_errors`: the
        solver's own RMS errors of the seeds (solvePnPGeneric computes them), else projected."""
        out = []
        for k, (rv, tv) in enumerate(seeds):
            rv, tv = np.array(rv, dtype=np.float64).reshape(3, 1), np.array(tv, dtype=np.float64).reshape(3, 1)
            if not (np.all(np.isfinite(rv)) and np.all(np.isfinite(tv))) or tv[2, 0] <= 0:
                continue
            R = rotation_from_rvec(rv)
            if known_errors is not None and math.isfinite(known_errors[k]):
                err = known_errors[k]
            else:
                res = project_ideal(R, tv.reshape(3), obj, K) - uv
                err = float(np.sqrt(np.mean(np.sum(res * res, axis=1))))
            out.append((err, R, rv, tv))
        return out

    # OpenCV's RMS is over the 8 coordinates; ours over the 4 points: sqrt(2) larger.
    known = [math.sqrt(2.0) * float(e) for e in np.asarray(errs).reshape(-1)] if ok and errs is not None else None
    if known is not None and len(known) != len(rvecs):
        known = None
    candidates = evaluate(list(zip(rvecs, tvecs)), known) if ok else []
    # OpenCV 4.6's IPPE square is fragile for a tag seen exactly head-on (exact corners of a
    # fronto-parallel tag on the optical axis give a 50 px solution, off the axis 0.06-0.35 px):
    # when IPPE's best candidate is more than SQPNP_WHEN px off, SQPNP's solution joins them.
    if not candidates or min(c[0] for c in candidates) > SQPNP_WHEN:
        try:
            ok2, rv2, tv2 = cv2.solvePnP(obj.reshape(4, 1, 3), uv.reshape(4, 1, 2), K, None, flags=cv2.SOLVEPNP_SQPNP)
            if ok2:
                candidates += evaluate([(rv2, tv2)])
        except cv2.error:
            pass
    if not candidates:
        raise PoseError("no pose puts the tag in front of the camera")
    candidates.sort(key=lambda c: c[0])
    best_err, R, rv, tv = candidates[0]
    ambiguity = 0.0
    other = [c for c in candidates[1:] if rotation_angle(c[1], R) > math.radians(1.0)]
    if other:
        ambiguity = min(1.0, best_err / other[0][0]) if other[0][0] > 0 else 1.0
    if refine:  # only the chosen one: refining the others costs 0.14 ms each and changes no choice
        rv, tv = cv2.solvePnPRefineLM(obj.reshape(4, 1, 3), uv.reshape(4, 1, 2), K, None, rv, tv,
                                      (cv2.TERM_CRITERIA_COUNT | cv2.TERM_CRITERIA_EPS, 30, 1e-12))
        R = rotation_from_rvec(rv)
    t = tv.reshape(3)
    if not (np.all(np.isfinite(R)) and np.all(np.isfinite(t)) and t[2] > 0):
        raise PoseError("refined pose is not valid")
    res = (project_ideal(R, t, obj, K) - uv).ravel()
    rss = float(res @ res)
    rms = math.sqrt(rss / 4.0)
    sigma2 = float(corner_sigma) ** 2
    if sigma2 <= 0 or rss > CHI2_2DOF_99 * sigma2:
        sigma2 = max(sigma2, rss / 2.0)
    J = reprojection_jacobian(R, t, obj, K[0, 0], K[1, 1])
    try:
        cov = sigma2 * np.linalg.inv(J.T @ J)
    except np.linalg.LinAlgError:
        raise PoseError("the corners do not constrain the pose (singular Jacobian)")
    cov = 0.5 * (cov + cov.T)
    if not np.all(np.isfinite(cov)):
        raise PoseError("covariance is not finite")
    return TagPose(R, t, cov, rms, ambiguity, math.sqrt(sigma2))


def pose_dict(pose):
    """A TagPose as plain JSON-ready numbers (what detect_tags prints)."""
    return {
        "position": [float(v) for v in pose.t],
        "orientation": [float(v) for v in quaternion_from_rotation(pose.R)],
        "covariance": [float(v) for v in pose.covariance.ravel()],
        "reprojection_error": float(pose.reprojection_error),
        "ambiguity": float(pose.ambiguity),
    }

// 2D poses and angles: the one definition every package uses. Core library: no ROS.
#pragma once

#include <cmath>

namespace mbot_common {

/// A planar pose: position [m] and heading [rad], counter-clockwise from +x (REP 103).
struct Pose2D {
  double x = 0.0;      ///< [m]
  double y = 0.0;      ///< [m]
  double theta = 0.0;  ///< [rad]; the functions below return it wrapped to (-pi, pi]
};

/// Wraps an angle to (-pi, pi]. NaN and +-Inf give NaN.
double wrapAngle(double a);

/// The signed smallest rotation from `b` to `a`, wrap(a - b), in (-pi, pi].
inline double angleDiff(double a, double b) { return wrapAngle(a - b); }

/// True when x, y and theta are all finite.
inline bool isFinite(const Pose2D& p) {
  return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.theta);
}

/// `b` (given in the frame of `a`) expressed in `a`'s parent frame: a * b.
Pose2D compose(const Pose2D& a, const Pose2D& b);

/// The inverse transform: compose(p, inverse(p)) is the identity.
Pose2D inverse(const Pose2D& p);

/// `b` expressed in the frame of `a`: inverse(a) * b (the relative motion from a to b).
Pose2D between(const Pose2D& a, const Pose2D& b);

/// Linear in x and y, along the shorter arc in theta; s = 0 gives a, s = 1 gives b.
Pose2D interpolate(const Pose2D& a, const Pose2D& b, double s);

/// Advances `p` along a circular arc of length `distance` [m] with heading change `dtheta`
/// [rad] (a straight segment when dtheta -> 0). Exact for constant curvature, no singularity:
/// the chord has length distance * sinc(dtheta / 2) along the mean heading.
Pose2D integrateArc(const Pose2D& p, double distance, double dtheta);

/// Euclidean distance between the positions of two poses [m].
inline double distance(const Pose2D& a, const Pose2D& b) { return std::hypot(a.x - b.x, a.y - b.y); }

}  // namespace mbot_common

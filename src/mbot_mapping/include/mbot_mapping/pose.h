// 2D poses, their interpolation, and a time-stamped pose history. Core library: no ROS.
#pragma once

#include <cmath>
#include <deque>

namespace mbot_mapping {

struct Pose2D {
  double x = 0.0;      ///< [m]
  double y = 0.0;      ///< [m]
  double theta = 0.0;  ///< [rad]
};

inline double wrapAngle(double a) { return std::atan2(std::sin(a), std::cos(a)); }

/// a then b (b expressed in a's frame).
inline Pose2D compose(const Pose2D& a, const Pose2D& b) {
  const double c = std::cos(a.theta), s = std::sin(a.theta);
  return {a.x + c * b.x - s * b.y, a.y + s * b.x + c * b.y, wrapAngle(a.theta + b.theta)};
}

/// Linear in x, y and along the shorter arc in theta; s = 0 gives a, s = 1 gives b.
inline Pose2D interpolate(const Pose2D& a, const Pose2D& b, double s) {
  const double dth = wrapAngle(b.theta - a.theta);
  return {a.x + s * (b.x - a.x), a.y + s * (b.y - a.y), wrapAngle(a.theta + s * dth)};
}

/// Poses with increasing time stamps; interpolates between neighbours. Samples that do not
/// increase the time are ignored.
class PoseHistory {
 public:
  /// `keep_seconds`: samples older than the newest minus this are dropped (<= 0: keep all).
  explicit PoseHistory(double keep_seconds = 0.0) : keep_(keep_seconds) {}
  /// False (sample ignored) when t is not after the newest sample or not finite.
  bool add(double t, const Pose2D& p);
  /// Pose at time t, interpolated; false outside [oldest - tolerance, newest + tolerance]
  /// (inside the tolerance the nearest end sample is used).
  bool at(double t, Pose2D* p, double tolerance = 0.0) const;
  bool empty() const { return samples_.empty(); }
  size_t size() const { return samples_.size(); }
  double oldest() const { return samples_.front().t; }
  double newest() const { return samples_.back().t; }

 private:
  struct Sample {
    double t;
    Pose2D p;
  };
  double keep_;
  std::deque<Sample> samples_;
};

}  // namespace mbot_mapping

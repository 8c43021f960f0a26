// A time-stamped history of 2D poses with interpolation. Core library: no ROS.
#pragma once

#include <cstddef>
#include <deque>

#include "mbot_common/pose2d.h"

namespace mbot_common {

/// Poses with increasing time stamps; interpolates between neighbours. Samples that do not
/// increase the time, or are not finite, are ignored.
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
  void clear() { samples_.clear(); }

 private:
  struct Sample {
    double t;
    Pose2D p;
  };
  double keep_;
  std::deque<Sample> samples_;
};

}  // namespace mbot_common

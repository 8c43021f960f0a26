#include "mbot_common/pose_history.h"

#include <algorithm>
#include <cmath>

namespace mbot_common {

bool PoseHistory::add(double t, const Pose2D& p) {
  if (!std::isfinite(t) || !isFinite(p)) return false;
  if (!samples_.empty() && t <= samples_.back().t) return false;
  samples_.push_back({t, p});
  if (keep_ > 0.0) {
    while (samples_.size() > 2 && samples_.front().t < t - keep_) samples_.pop_front();
  }
  return true;
}

bool PoseHistory::at(double t, Pose2D* p, double tolerance) const {
  if (samples_.empty() || !std::isfinite(t)) return false;
  if (t <= samples_.front().t) {
    if (t < samples_.front().t - tolerance) return false;
    *p = samples_.front().p;
    return true;
  }
  if (t >= samples_.back().t) {
    if (t > samples_.back().t + tolerance) return false;
    *p = samples_.back().p;
    return true;
  }
  auto it = std::lower_bound(samples_.begin(), samples_.end(), t,
                             [](const Sample& s, double v) { return s.t < v; });
  const Sample& b = *it;
  const Sample& a = *(it - 1);
  *p = interpolate(a.p, b.p, (t - a.t) / (b.t - a.t));
  return true;
}

}  // namespace mbot_common

#include "mbot_forklift/trapezoid_profile.h"

#include <algorithm>
#include <cmath>

namespace mbot_forklift {

void TrapezoidProfile::reset(double position) {
  p_ = goal_ = position;
  v_ = 0.0;
}

double TrapezoidProfile::stoppingPoint() const {
  return p_ + (v_ >= 0.0 ? 1.0 : -1.0) * v_ * v_ / (2.0 * amax_);
}

double TrapezoidProfile::durationBound(double distance) const { return std::abs(distance) / vmax_ + vmax_ / amax_; }

void TrapezoidProfile::step(double dt) {
  if (!(dt > 0.0)) return;
  const double e = goal_ - p_;
  const double dv = amax_ * dt;
  // Within one step of the goal and slow enough to stop there: land exactly on it.
  if (std::abs(e) <= std::max(std::abs(v_), dv) * dt && std::abs(v_) <= dv) {
    p_ = goal_;
    v_ = 0.0;
    return;
  }
  // The speed from which a stop at the goal within the limit is still possible, measured from
  // where the reference will be after this step (so the deceleration never needs more than amax).
  const double sgn = e >= 0.0 ? 1.0 : -1.0;
  const double remaining = std::max(0.0, std::abs(e) - std::abs(v_) * dt);
  const double v_des = sgn * std::min(vmax_, std::sqrt(2.0 * amax_ * remaining));
  const double v_new = std::max(v_ - dv, std::min(v_ + dv, v_des));
  p_ += 0.5 * (v_ + v_new) * dt;
  v_ = v_new;
}

}  // namespace mbot_forklift

#include "mbot_sim/diff_drive.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace mbot_sim {

bool SlipOptions::valid(std::string* why) const {
  std::ostringstream msg;
  if (!(base >= 0.0 && base < 1.0)) {
    msg << "base must be in [0, 1), got " << base;
  } else if (!(accel_threshold >= 0.0)) {
    msg << "accel_threshold must be >= 0 m/s^2, got " << accel_threshold;
  } else if (!(accel_gain >= 0.0 && accel_gain <= 1.0)) {
    msg << "accel_gain must be in [0, 1] s^2/m, got " << accel_gain;
  } else if (!(turn_scrub >= 0.0 && turn_scrub <= 1.0)) {
    msg << "turn_scrub must be in [0, 1] s/rad, got " << turn_scrub;
  } else if (!(noise >= 0.0 && noise <= 0.5)) {
    msg << "noise must be in [0, 0.5], got " << noise;
  } else if (!(noise_time_constant > 0.0)) {
    msg << "noise_time_constant must be > 0 s, got " << noise_time_constant;
  } else if (!(max >= base && max < 1.0)) {
    msg << "max must be in [base, 1), got " << max;
  } else {
    return true;
  }
  if (why) *why = msg.str();
  return false;
}

WheelSlip::WheelSlip(const SlipOptions& opts, unsigned seed) : opts_(opts), rng_(seed) {}

void WheelSlip::drawNoise(double dt) {
  const double a = std::exp(-dt / opts_.noise_time_constant);
  noise_ = a * noise_ + opts_.noise * std::sqrt(std::max(0.0, 1.0 - a * a)) * normal_(rng_);
}

double WheelSlip::slip(double accel, double yaw_rate) const {
  double s = opts_.base + noise_ + opts_.turn_scrub * std::abs(yaw_rate);
  const double excess = std::abs(accel) - opts_.accel_threshold;
  if (excess > 0.0) s += opts_.accel_gain * excess;
  return std::max(-opts_.max, std::min(opts_.max, s));
}

int64_t Encoder::counts() const {
  return static_cast<int64_t>(std::floor(angle_ / (2.0 * M_PI) * counts_per_rev_));
}

}  // namespace mbot_sim

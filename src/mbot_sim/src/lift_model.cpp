#include "mbot_sim/lift_model.h"

#include <algorithm>
#include <cmath>

#include "mbot_common/params.h"

namespace mbot_sim {

bool LiftModelOptions::valid(std::string* why) const {
  mbot_common::ParamCheck c(why);
  c.rangeOpenLow("lift/speed_per_duty", speed_per_duty, 0.0, 10.0, "m/s")
      .range("lift/time_constant", time_constant, 0.0, 5.0, "s")
      .range("lift/dead_band", dead_band, 0.0, 0.9, "duty")
      .range("lift/speed_noise", speed_noise, 0.0, 0.1, "m/s")
      .rangeOpenLow("lift/meters_per_tick", meters_per_tick, 0.0, 0.01, "m")
      .rangeOpenLow("lift/max_travel", max_travel, 0.0, 1.0, "m")
      .require(std::isfinite(jam_height) && jam_height <= max_travel,
               "lift/jam_height must be < 0 (no jam) or in [0, max_travel] m, got " +
                   mbot_common::ParamRecorder::number(jam_height))
      .require(wiring == 1 || wiring == -1, "lift/wiring must be 1 or -1, got " + std::to_string(wiring))
      .range("lift/start_height", start_height, 0.0, max_travel, "m");
  return c.ok();
}

double LiftModelOptions::steadyStateSpeed(double duty, double load_duty) const {
  if (!std::isfinite(duty)) return 0.0;
  const double d = wiring * std::max(-1.0, std::min(1.0, duty)) - load_duty;
  if (std::abs(d) <= dead_band) return 0.0;
  return (d > 0.0 ? d - dead_band : d + dead_band) * speed_per_duty;
}

LiftModel::LiftModel(const LiftModelOptions& opts, unsigned seed)
    : opts_(opts), rng_(seed), height_(opts.start_height), above_jam_(opts.start_height > opts.jam_height) {
  if (opts_.valid()) tick_offset_ = countsAt(opts_.start_height);
}

int64_t LiftModel::countsAt(double height) const {
  // A millionth of a count against the rounding of height / meters_per_tick (0.03 / 1e-5 is
  // 2999.9999999999995): a lift stopped exactly on a count's edge reads that count.
  return static_cast<int64_t>(std::floor(height / opts_.meters_per_tick + 1e-6));
}

int64_t LiftModel::ticks() const { return countsAt(height_) - tick_offset_; }

void LiftModel::drawNoise(double dt) {
  // Ornstein-Uhlenbeck noise with the motor's time constant, only while driven (the stream is
  // still a function of the seed and the command history, so runs repeat exactly).
  if (!driven_ || opts_.speed_noise <= 0.0) {
    noise_ = 0.0;
    return;
  }
  const double tau = std::max(opts_.time_constant, 1e-3);
  const double a = std::exp(-dt / tau);
  noise_ = a * noise_ + opts_.speed_noise * std::sqrt(std::max(0.0, 1.0 - a * a)) * normal_(rng_);
}

bool LiftModel::integrate(double duty, double load_duty, double lo, double hi, double dt) {
  if (!(dt > 0.0)) return false;
  const double target = opts_.steadyStateSpeed(duty, load_duty);
  driven_ = target != 0.0;
  if (!driven_ && speed_ == 0.0) {  // at rest, held by static friction: nothing to integrate
    noise_ = 0.0;
    return false;
  }
  // The hard stops: the travel's ends, the jam (from the side the forks started on: they never
  // pass it) and the caller's bounds, none of which moves the forks from where they are.
  double stop_lo = 0.0, stop_hi = opts_.max_travel;
  if (opts_.jam_height >= 0.0) {
    if (above_jam_) {
      stop_lo = std::max(stop_lo, opts_.jam_height);
    } else {
      stop_hi = std::min(stop_hi, opts_.jam_height);
    }
  }
  stop_lo = std::min(std::max(stop_lo, lo), height_);
  stop_hi = std::max(std::min(stop_hi, hi), height_);
  double travel;
  if (opts_.time_constant <= 0.0) {
    speed_ = target;
    travel = target * dt;
  } else {
    const double a = std::exp(-dt / opts_.time_constant);
    const double v0 = speed_;
    speed_ = target + (v0 - target) * a;
    travel = target * dt + (v0 - target) * opts_.time_constant * (1.0 - a);
    // Static friction: an undriven lift that has (almost) stopped stays stopped.
    if (!driven_ && std::abs(speed_) < 1e-5) speed_ = 0.0;
  }
  if (!driven_) noise_ = 0.0;
  const double next = height_ + travel + noise_ * dt;
  if (next >= stop_hi && (travel + noise_ * dt) > 0.0) {
    height_ = stop_hi;
    speed_ = std::min(0.0, speed_);
    noise_ = 0.0;
    return true;
  }
  if (next <= stop_lo && (travel + noise_ * dt) < 0.0) {
    height_ = stop_lo;
    speed_ = std::max(0.0, speed_);
    noise_ = 0.0;
    return true;
  }
  height_ = next;
  return false;
}

}  // namespace mbot_sim

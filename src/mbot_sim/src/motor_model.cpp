#include "mbot_sim/motor_model.h"

#include <mbot_firmware_bridge/wheel_calibration.h>

#include <algorithm>
#include <cmath>
#include <sstream>

namespace mbot_sim {

bool MotorModelOptions::valid(std::string* why) const {
  mbot_firmware_bridge::WheelCalibration c;
  c.slope_pos = slope_pos;
  c.intercept_pos = intercept_pos;
  c.slope_neg = slope_neg;
  c.intercept_neg = intercept_neg;
  std::string w;
  std::ostringstream msg;
  if (!c.valid(&w)) {
    msg << w;
  } else if (!(time_constant >= 0.0 && time_constant <= 5.0)) {
    msg << "time_constant must be in [0, 5] s, got " << time_constant;
  } else if (!(speed_noise >= 0.0 && speed_noise <= 10.0)) {
    msg << "speed_noise must be in [0, 10] rad/s, got " << speed_noise;
  } else {
    return true;
  }
  if (why) *why = msg.str();
  return false;
}

double MotorModelOptions::steadyStateSpeed(double duty) const {
  mbot_firmware_bridge::WheelCalibration c;
  c.slope_pos = slope_pos;
  c.intercept_pos = intercept_pos;
  c.slope_neg = slope_neg;
  c.intercept_neg = intercept_neg;
  if (!std::isfinite(duty)) return 0.0;
  return c.speedForDuty(std::max(-1.0, std::min(1.0, duty)));
}

MotorModel::MotorModel(const MotorModelOptions& opts, unsigned seed) : opts_(opts), rng_(seed) {}

void MotorModel::drawNoise(double dt) {
  // Ornstein-Uhlenbeck noise with the motor's time constant (white when the lag is 0); zero
  // while the wheel is not driven (static friction holds it).
  const double n = normal_(rng_);  // always drawn, so the stream does not depend on the state
  if (!driven_) {
    noise_ = 0.0;
    return;
  }
  const double tau = std::max(opts_.time_constant, 1e-3);
  const double a = std::exp(-dt / tau);
  noise_ = a * noise_ + opts_.speed_noise * std::sqrt(std::max(0.0, 1.0 - a * a)) * n;
}

double MotorModel::integrate(double duty, double dt) {
  const double target = opts_.steadyStateSpeed(duty);
  driven_ = target != 0.0;
  const double w0 = lag_speed_;
  double angle;
  if (opts_.time_constant <= 0.0) {
    lag_speed_ = target;
    accel_ = 0.0;
    angle = target * dt;
  } else {
    const double tau = opts_.time_constant;
    const double a = std::exp(-dt / tau);
    accel_ = (target - w0) / tau;
    lag_speed_ = target + (w0 - target) * a;
    angle = target * dt + (w0 - target) * tau * (1.0 - a);
    // Static friction: an undriven wheel that has (almost) stopped stays stopped.
    if (!driven_ && std::abs(lag_speed_) < 1e-3) lag_speed_ = 0.0;
  }
  if (!driven_) noise_ = 0.0;
  return angle + noise_ * dt;
}

}  // namespace mbot_sim

#include "mbot_firmware_bridge/wheel_controller.h"

#include <algorithm>
#include <cmath>

#include "mbot_common/params.h"

namespace mbot_firmware_bridge {
namespace {
double clamp(double x, double limit) { return std::max(-limit, std::min(limit, x)); }
}  // namespace

double LowPassFilter::update(double x, double dt) {
  if (!initialised_ || tau_ <= 0.0) {
    y_ = x;
    initialised_ = true;
    return y_;
  }
  const double a = 1.0 - std::exp(-std::max(dt, 0.0) / tau_);
  y_ += a * (x - y_);
  return y_;
}

double Pid::update(double error, double dt, double feedforward) {
  if (!(dt > 0.0) || !std::isfinite(error)) return clamp(feedforward, g_.output_limit);
  const double derivative = has_prev_ ? (error - prev_error_) / dt : 0.0;
  prev_error_ = error;
  has_prev_ = true;

  const double unsat_without_i = feedforward + g_.kp * error + g_.kd * derivative;
  double candidate = integral_ + error * dt;
  if (g_.ki != 0.0) {
    const double bound = g_.integral_limit / std::abs(g_.ki);
    candidate = clamp(candidate, bound);
  }
  const double out_candidate = unsat_without_i + g_.ki * candidate;
  // Conditional integration: keep the old integral when the new one would push a saturated
  // output further into saturation.
  const bool saturating = std::abs(out_candidate) > g_.output_limit &&
                          (out_candidate > 0.0) == (error > 0.0);
  if (!saturating) integral_ = candidate;
  return clamp(unsat_without_i + g_.ki * integral_, g_.output_limit);
}

void Pid::reset() {
  integral_ = 0.0;
  prev_error_ = 0.0;
  has_prev_ = false;
}

bool WheelControllerOptions::valid(std::string* why) const {
  mbot_common::ParamCheck c(why);
  c.above("wheel_radius", wheel_radius, 0.0, "m")
      .above("track", track, 0.0, "m")
      .rangeOpenLow("max_duty", max_duty, 0.0, 1.0, "duty")
      .atLeast("wheel_speed_filter_tau", wheel_speed_filter_tau, 0.0, "s")
      .atLeast("yaw_rate_filter_tau", yaw_rate_filter_tau, 0.0, "s")
      .atLeast("wheel_kp", wheel_kp, 0.0, "duty per rad/s")
      .atLeast("wheel_ki", wheel_ki, 0.0, "duty per rad")
      .atLeast("wheel_kd", wheel_kd, 0.0, "duty s per rad")
      .atLeast("yaw_kp", yaw_kp, 0.0)
      .atLeast("yaw_ki", yaw_ki, 0.0, "1/s")
      .atLeast("yaw_kd", yaw_kd, 0.0, "s");
  return c.ok();
}

WheelController::WheelController(const WheelControllerOptions& opts, const RobotCalibration& cal)
    : opts_(opts),
      cal_(cal),
      wheel_pid_{{Pid(opts.wheelGains()), Pid(opts.wheelGains())}},
      yaw_pid_(opts.yawGains()),
      speed_filter_{{LowPassFilter(opts.wheel_speed_filter_tau),
                     LowPassFilter(opts.wheel_speed_filter_tau)}},
      yaw_filter_(opts.yaw_rate_filter_tau) {}

std::array<double, 2> WheelController::wheelSpeedsForTwist(double v, double w) const {
  const double half = 0.5 * opts_.track;
  return {{(v - w * half) / opts_.wheel_radius, (v + w * half) / opts_.wheel_radius}};
}

std::array<double, 2> WheelController::update(double v, double w,
                                              const std::array<double, 2>& measured,
                                              double gyro_z, double dt) {
  std::array<double, 2> filtered{};
  for (int i = 0; i < 2; ++i) {
    filtered[i] = speed_filter_[i].update(std::isfinite(measured[i]) ? measured[i] : 0.0, dt);
  }
  const double yaw_rate = yaw_filter_.update(std::isfinite(gyro_z) ? gyro_z : 0.0, dt);

  if (!std::isfinite(v) || !std::isfinite(w) || (v == 0.0 && w == 0.0)) {
    for (auto& p : wheel_pid_) p.reset();
    yaw_pid_.reset();
    targets_ = {{0.0, 0.0}};
    return {{0.0, 0.0}};
  }

  double w_cmd = w;
  if (opts_.use_feedback && opts_.use_yaw_loop) w_cmd = yaw_pid_.update(w - yaw_rate, dt, w);
  targets_ = wheelSpeedsForTwist(v, w_cmd);

  std::array<double, 2> duty{};
  for (int i = 0; i < 2; ++i) {
    const double ff = cal_[i].feedforward(targets_[i]);
    if (opts_.use_feedback) {
      duty[i] = wheel_pid_[i].update(targets_[i] - filtered[i], dt, ff);
    } else {
      duty[i] = ff;
    }
    duty[i] = clamp(duty[i], opts_.max_duty);
  }
  return duty;
}

void WheelController::reset() {
  for (auto& p : wheel_pid_) p.reset();
  for (auto& f : speed_filter_) f.reset();
  yaw_pid_.reset();
  yaw_filter_.reset();
  targets_ = {{0.0, 0.0}};
}

}  // namespace mbot_firmware_bridge

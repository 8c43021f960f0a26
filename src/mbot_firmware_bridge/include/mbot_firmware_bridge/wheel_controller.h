// Wheel-speed control of a differential-drive robot: calibrated feedforward plus PID on each
// wheel's filtered speed, with an optional yaw-rate loop on the gyro. Core library: no ROS.
#pragma once

#include <array>
#include <string>

#include "mbot_firmware_bridge/wheel_calibration.h"

namespace mbot_firmware_bridge {

/// First-order low-pass filter y' = (x - y) / tau, discretised exactly for each step.
class LowPassFilter {
 public:
  explicit LowPassFilter(double tau = 0.01) : tau_(tau) {}
  /// Filters `x` over a step of `dt` seconds; the first sample initialises the output.
  double update(double x, double dt);
  void reset() { initialised_ = false; y_ = 0.0; }
  double value() const { return y_; }

 private:
  double tau_;
  double y_ = 0.0;
  bool initialised_ = false;
};

struct PidGains {
  double kp = 0.0;
  double ki = 0.0;
  double kd = 0.0;
  double integral_limit = 1.0;  ///< bound on |ki * integral| [output units]
  double output_limit = 1.0;    ///< bound on |output| [output units]
};

/// PID with a clamped integrator and conditional integration (anti-windup): the integrator
/// does not grow while the output is saturated in the direction of the error.
class Pid {
 public:
  explicit Pid(const PidGains& gains = PidGains()) : g_(gains) {}
  /// One step on `error` over `dt` seconds; `feedforward` is added before output clamping so
  /// the anti-windup sees the real actuator limit.
  double update(double error, double dt, double feedforward = 0.0);
  void reset();
  double integral() const { return integral_; }
  const PidGains& gains() const { return g_; }

 private:
  PidGains g_;
  double integral_ = 0.0;
  double prev_error_ = 0.0;
  bool has_prev_ = false;
};

struct WheelControllerOptions {
  double wheel_radius = 0.04185;  ///< [m]
  double track = 0.1557;          ///< distance between the wheels' contact points [m]
  // Wheel-speed PID (duty per rad/s of error); defaults are the report's gains. Its output is
  // bounded by max_duty.
  double wheel_kp = 0.1;               ///< [duty per rad/s]
  double wheel_ki = 0.01;              ///< [duty per rad]
  double wheel_kd = 1e-8;              ///< [duty s per rad]
  double wheel_integral_limit = 0.3;   ///< bound on |ki * integral| [duty]
  // Yaw-rate PID on the gyro (rad/s of correction per rad/s of error); report's gains.
  double yaw_kp = 0.5;                 ///< [1]
  double yaw_ki = 0.0;                 ///< [1/s]
  double yaw_kd = 1e-3;                ///< [s]
  double wheel_speed_filter_tau = 0.02;  ///< low-pass on measured wheel speed [s]
  double yaw_rate_filter_tau = 0.01;     ///< low-pass on the gyro's yaw rate [s]
  bool use_yaw_loop = true;              ///< correct the turn rate with the gyro
  bool use_feedback = true;              ///< false: feedforward only (the stock firmware)
  double max_duty = 1.0;                 ///< output clamp [duty]

  /// The yaw loop's fixed bounds: |ki * integral| <= 1 rad/s, |output| <= 3 rad/s.
  static constexpr double kYawIntegralLimit = 1.0;
  static constexpr double kYawOutputLimit = 3.0;
  /// The wheel-speed PID's gains (output bounded by max_duty).
  PidGains wheelGains() const { return {wheel_kp, wheel_ki, wheel_kd, wheel_integral_limit, max_duty}; }
  /// The yaw-rate PID's gains.
  PidGains yawGains() const { return {yaw_kp, yaw_ki, yaw_kd, kYawIntegralLimit, kYawOutputLimit}; }

  /// False (with the reason, naming the parameter, its range and the value) when a value is
  /// out of range.
  bool valid(std::string* why = nullptr) const;
};

/// The parameter table of WheelControllerOptions (mbot_common/params.h) under the namespace
/// `ns` ("controller" in the bridge and the simulator; "" for top-level keys). The names are
/// the fields' names.
template <typename Get>
bool readControllerOptions(Get&& get, WheelControllerOptions* o, std::string* why, const std::string& ns = "") {
  const std::string p = ns.empty() ? "" : ns + "/";
  get(p + "wheel_radius", &o->wheel_radius);
  get(p + "track", &o->track);
  get(p + "wheel_kp", &o->wheel_kp);
  get(p + "wheel_ki", &o->wheel_ki);
  get(p + "wheel_kd", &o->wheel_kd);
  get(p + "wheel_integral_limit", &o->wheel_integral_limit);
  get(p + "yaw_kp", &o->yaw_kp);
  get(p + "yaw_ki", &o->yaw_ki);
  get(p + "yaw_kd", &o->yaw_kd);
  get(p + "wheel_speed_filter_tau", &o->wheel_speed_filter_tau);
  get(p + "yaw_rate_filter_tau", &o->yaw_rate_filter_tau);
  get(p + "use_yaw_loop", &o->use_yaw_loop);
  get(p + "use_feedback", &o->use_feedback);
  get(p + "max_duty", &o->max_duty);
  std::string err;
  if (o->valid(&err)) return true;
  if (why) *why = p + err;
  return false;
}

/// Turns a body twist into the PWM duty of each wheel.
class WheelController {
 public:
  explicit WheelController(const WheelControllerOptions& opts = WheelControllerOptions(),
                           const RobotCalibration& cal = RobotCalibration());

  void setCalibration(const RobotCalibration& cal) { cal_ = cal; }
  const RobotCalibration& calibration() const { return cal_; }
  const WheelControllerOptions& options() const { return opts_; }

  /// Wheel speeds [rad/s] (left, right) for body velocity `v` [m/s] and turn rate `w` [rad/s].
  std::array<double, 2> wheelSpeedsForTwist(double v, double w) const;

  /// One control step: target twist (`v` m/s, `w` rad/s), measured wheel speeds [rad/s],
  /// gyro yaw rate [rad/s] and step `dt` [s]. Returns the duty per wheel in [-max_duty, max_duty].
  /// A zero target stops both wheels and resets the integrators.
  std::array<double, 2> update(double v, double w, const std::array<double, 2>& measured,
                               double gyro_z, double dt);

  /// Wheel speeds [rad/s] the last update asked for (after the yaw correction).
  const std::array<double, 2>& wheelTargets() const { return targets_; }
  void reset();

 private:
  WheelControllerOptions opts_;
  RobotCalibration cal_;
  std::array<Pid, 2> wheel_pid_;
  Pid yaw_pid_;
  std::array<LowPassFilter, 2> speed_filter_;
  LowPassFilter yaw_filter_;
  std::array<double, 2> targets_{{0.0, 0.0}};
};

}  // namespace mbot_firmware_bridge

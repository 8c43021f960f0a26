// The true DC motor + gearbox of one simulated wheel: a linear duty-to-speed law with a
// dead-band (the same form as the calibration fit, but with the motor's own true values), a
// first-order lag and speed noise. Core library: no ROS headers.
#pragma once

#include <random>
#include <string>

namespace mbot_sim {

/// Truth of one motor. Duties are physical forward duties in [-1, 1] (the duty that drives this
/// wheel forward, after the wiring); speeds are wheel angular velocities [rad/s].
struct MotorModelOptions {
  double slope_pos = 0.068;       ///< duty per rad/s forward
  double intercept_pos = 0.050;   ///< duty where forward motion starts (>= 0; dead-band edge)
  double slope_neg = 0.064;       ///< duty per rad/s backward
  double intercept_neg = -0.065;  ///< duty where backward motion starts (<= 0)
  double time_constant = 0.05;    ///< first-order lag of the wheel speed [s] (0: none)
  double speed_noise = 0.05;      ///< std dev of the stationary speed noise while driven [rad/s]

  bool valid(std::string* why = nullptr) const;
  /// Steady-state speed [rad/s] for a physical duty: 0 inside [intercept_neg, intercept_pos].
  double steadyStateSpeed(double duty) const;
};

class MotorModel {
 public:
  MotorModel(const MotorModelOptions& opts, unsigned seed);

  /// Draws this step's noise (call at each physics tick, before integrating).
  void drawNoise(double dt);
  /// Integrates over `dt` [s] with the physical `duty` held; returns the wheel's rotation over
  /// the step [rad] (lag integrated exactly, plus the current noise).
  double integrate(double duty, double dt);

  double speed() const { return lag_speed_ + noise_; }  ///< current wheel speed [rad/s]
  double laggedSpeed() const { return lag_speed_; }     ///< speed without noise [rad/s]
  /// d(lagged speed)/dt [rad/s^2] at the last duty.
  double acceleration() const { return accel_; }
  const MotorModelOptions& options() const { return opts_; }

 private:
  MotorModelOptions opts_;
  std::mt19937 rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
  double lag_speed_ = 0.0;
  double noise_ = 0.0;
  double accel_ = 0.0;
  bool driven_ = false;
};

}  // namespace mbot_sim

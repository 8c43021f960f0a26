// A speed- and acceleration-limited (trapezoidal) reference trajectory, generated online one
// step at a time so that a new goal can be given at any moment (the current reference position
// and velocity carry over). Used by LiftController as the reference its PID tracks; a servo
// lift would send the same reference as its position command. Core library: no ROS.
#pragma once

namespace mbot_forklift {

class TrapezoidProfile {
 public:
  /// max_speed [units/s] > 0, max_accel [units/s^2] > 0 (not checked here: the owner validates).
  TrapezoidProfile(double max_speed = 1.0, double max_accel = 1.0) : vmax_(max_speed), amax_(max_accel) {}

  /// Restarts at rest at `position` with the goal there.
  void reset(double position);
  void setGoal(double goal) { goal_ = goal; }
  /// The goal of a stop as soon as possible within the acceleration limit (hold()).
  double stoppingPoint() const;

  /// Advances the reference by dt [s] (> 0): the velocity moves towards
  /// sign(e) * min(max_speed, sqrt(2 max_accel |e|)) by at most max_accel * dt, so the
  /// reference never exceeds either limit, and lands exactly on the goal (velocity 0) when the
  /// goal is within one step and the remaining velocity can be removed within the limit.
  void step(double dt);

  double position() const { return p_; }
  double velocity() const { return v_; }
  double goal() const { return goal_; }
  /// The reference is at the goal and at rest.
  bool done() const { return p_ == goal_ && v_ == 0.0; }
  /// An upper bound of the time a move from rest over `distance` takes: |d| / vmax + vmax / amax.
  double durationBound(double distance) const;

 private:
  double vmax_, amax_;
  double p_ = 0.0, v_ = 0.0, goal_ = 0.0;
};

}  // namespace mbot_forklift

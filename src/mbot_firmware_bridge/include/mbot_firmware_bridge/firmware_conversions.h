// Conversions between the firmware's per-motor-slot values and our forward-positive wheel
// convention, and command limiting. Core library: no ROS headers.
#pragma once

#include <array>
#include <cstdint>

#include "mbot_firmware_bridge/lift_channel.h"
#include "mbot_firmware_bridge/serial_protocol.h"
#include "mbot_firmware_bridge/wheel_calibration.h"

namespace mbot_firmware_bridge {

/// Wheel telemetry in our convention (index kLeft/kRight, forward positive): the content of
/// an mbot_msgs/WheelState (the bridge's from the firmware, the simulator's from its models).
struct WheelTelemetry {
  std::array<int64_t, 2> ticks{{0, 0}};
  std::array<int64_t, 2> delta_ticks{{0, 0}};
  double delta_time = 0.0;                  ///< [s]
  std::array<double, 2> velocity{{0, 0}};   ///< [rad/s]
  std::array<double, 2> command_velocity{{0, 0}};  ///< wheel speeds asked for [rad/s]
  std::array<double, 2> pwm{{0, 0}};        ///< duty
};

/// Counts and speeds are multiplied by encoder_polarity, duties by motor_polarity.
/// `vel` and `pwm` may be null (their fields stay 0); command_velocity is left 0.
WheelTelemetry toWheelTelemetry(const serial::Encoders& enc, const serial::MotorVel* vel,
                                const serial::MotorPwm* pwm, const RobotCalibration& cal);

/// Wheel speed [rad/s] from a count increment over `dt` seconds (0 when dt <= 0).
double wheelSpeed(int64_t delta_ticks, double dt, int ticks_per_rev);

/// MOTOR_PWM_CMD payload for forward duties: duty clamped to [-1, 1], times motor_polarity
/// (NaN -> 0); slot 2 is 0.
serial::MotorPwm toMotorPwmCommand(const std::array<double, 2>& forward_duty,
                                   const RobotCalibration& cal, int64_t utime);

/// The same with the forklift lift in slot 2: `lift_duty` (up positive) clamped to [-1, 1]
/// (NaN -> 0), times the lift's motor_polarity.
serial::MotorPwm toMotorPwmCommand(const std::array<double, 2>& forward_duty, const RobotCalibration& cal,
                                   double lift_duty, const LiftChannelOptions& lift, int64_t utime);

struct TwistLimits {
  double max_linear = 0.8;   ///< [m/s]
  double max_angular = 4.0;  ///< [rad/s]
};

/// Clamps (v, w) to the limits. Returns false (outputs untouched) when either is NaN or Inf.
bool limitTwist(double v, double w, const TwistLimits& limits, double* v_out, double* w_out);

}  // namespace mbot_firmware_bridge

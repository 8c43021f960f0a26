#include "mbot_firmware_bridge/firmware_conversions.h"

#include <algorithm>
#include <cmath>

namespace mbot_firmware_bridge {

WheelTelemetry toWheelTelemetry(const serial::Encoders& enc, const serial::MotorVel* vel,
                                const serial::MotorPwm* pwm, const RobotCalibration& cal) {
  WheelTelemetry t;
  for (int i = 0; i < 2; ++i) {
    const int ep = cal[i].encoder_polarity, mp = cal[i].motor_polarity;
    t.ticks[i] = ep * enc.ticks[i];
    t.delta_ticks[i] = ep * static_cast<int64_t>(enc.delta_ticks[i]);
    if (vel) t.velocity[i] = ep * static_cast<double>(vel->velocity[i]);
    if (pwm) t.pwm[i] = mp * static_cast<double>(pwm->pwm[i]);
  }
  t.delta_time = 1e-6 * enc.delta_time_us;
  return t;
}

double wheelSpeed(int64_t delta_ticks, double dt, int ticks_per_rev) {
  if (!(dt > 0.0) || ticks_per_rev <= 0) return 0.0;
  return 2.0 * M_PI * static_cast<double>(delta_ticks) / (ticks_per_rev * dt);
}

serial::MotorPwm toMotorPwmCommand(const std::array<double, 2>& duty, const RobotCalibration& cal,
                                   int64_t utime) {
  serial::MotorPwm m;
  m.utime = utime;
  for (int i = 0; i < 2; ++i) {
    const double d = std::isfinite(duty[i]) ? std::max(-1.0, std::min(1.0, duty[i])) : 0.0;
    m.pwm[i] = static_cast<float>(cal[i].motor_polarity * d);
  }
  m.pwm[kLiftSlot] = 0.0f;
  return m;
}

serial::MotorPwm toMotorPwmCommand(const std::array<double, 2>& duty, const RobotCalibration& cal,
                                   double lift_duty, const LiftChannelOptions& lift, int64_t utime) {
  serial::MotorPwm m = toMotorPwmCommand(duty, cal, utime);
  const double d = std::isfinite(lift_duty) ? std::max(-1.0, std::min(1.0, lift_duty)) : 0.0;
  m.pwm[kLiftSlot] = static_cast<float>(lift.motor_polarity * d);
  return m;
}

bool limitTwist(double v, double w, const TwistLimits& l, double* v_out, double* w_out) {
  if (!std::isfinite(v) || !std::isfinite(w)) return false;
  *v_out = std::max(-l.max_linear, std::min(l.max_linear, v));
  *w_out = std::max(-l.max_angular, std::min(l.max_angular, w));
  return true;
}

}  // namespace mbot_firmware_bridge

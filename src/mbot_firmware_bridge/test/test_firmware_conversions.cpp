// Firmware <-> forward-positive conventions and command limits.
#include <gtest/gtest.h>

#include <cmath>

#include "mbot_firmware_bridge/firmware_conversions.h"

using namespace mbot_firmware_bridge;  // NOLINT

TEST(FirmwareConversions, MirroredRightWheel) {
  RobotCalibration cal;
  cal[kRight].motor_polarity = -1;
  cal[kRight].encoder_polarity = -1;
  serial::Encoders e;
  e.ticks = {{1000, -2000, 0}};
  e.delta_ticks = {{10, -12, 0}};
  e.delta_time_us = 4545;
  serial::MotorVel v;
  v.velocity = {{5.0f, -4.0f, 0.0f}};
  serial::MotorPwm p;
  p.pwm = {{0.3f, -0.35f, 0.0f}};
  const WheelTelemetry t = toWheelTelemetry(e, &v, &p, cal);
  EXPECT_EQ(t.ticks[kLeft], 1000);
  EXPECT_EQ(t.ticks[kRight], 2000);
  EXPECT_EQ(t.delta_ticks[kRight], 12);
  EXPECT_NEAR(t.delta_time, 0.004545, 1e-12);
  EXPECT_NEAR(t.velocity[kRight], 4.0, 1e-6);
  EXPECT_NEAR(t.pwm[kRight], 0.35, 1e-6);
  const WheelTelemetry none = toWheelTelemetry(e, nullptr, nullptr, cal);
  EXPECT_EQ(none.velocity[0], 0.0);
  // Commands: forward duties -> firmware duties (clamped, NaN -> 0).
  const serial::MotorPwm cmd = toMotorPwmCommand({{0.4, 1.7}}, cal, 5);
  EXPECT_FLOAT_EQ(cmd.pwm[0], 0.4f);
  EXPECT_FLOAT_EQ(cmd.pwm[1], -1.0f);
  EXPECT_EQ(cmd.utime, 5);
  EXPECT_FLOAT_EQ(toMotorPwmCommand({{std::nan(""), 0.2}}, cal, 0).pwm[0], 0.0f);
  EXPECT_NEAR(wheelSpeed(3744, 1.0, 3744), 2 * M_PI, 1e-12);
  EXPECT_EQ(wheelSpeed(10, 0.0, 3744), 0.0);
}

TEST(FirmwareConversions, LimitTwist) {
  TwistLimits l;
  l.max_linear = 0.5;
  l.max_angular = 2.0;
  double v = 0, w = 0;
  EXPECT_TRUE(limitTwist(0.2, -1.0, l, &v, &w));
  EXPECT_DOUBLE_EQ(v, 0.2);
  EXPECT_DOUBLE_EQ(w, -1.0);
  EXPECT_TRUE(limitTwist(3.0, -9.0, l, &v, &w));
  EXPECT_DOUBLE_EQ(v, 0.5);
  EXPECT_DOUBLE_EQ(w, -2.0);
  v = w = 7;
  EXPECT_FALSE(limitTwist(std::nan(""), 0.0, l, &v, &w));
  EXPECT_FALSE(limitTwist(0.0, INFINITY, l, &v, &w));
  EXPECT_EQ(v, 7);
}

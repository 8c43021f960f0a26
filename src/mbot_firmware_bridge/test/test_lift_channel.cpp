// The forklift lift on motor slot 2: the duty command's checks and watchdog, refusal when
// disabled, the slot-2 composition of MOTOR_PWM_CMD and the lift telemetry's polarity.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "mbot_firmware_bridge/firmware_conversions.h"
#include "mbot_firmware_bridge/lift_channel.h"

using namespace mbot_firmware_bridge;  // NOLINT

namespace {
constexpr double kTimeout = 0.5;
}

TEST(LiftChannel, AppliesClampsAndRejects) {
  LiftDutyCommand c(LiftChannelOptions(), kTimeout, true);
  EXPECT_FALSE(c.active(0.0));
  EXPECT_EQ(c.duty(0.0), 0.0);
  EXPECT_EQ(c.set(0.4, 1.0), LiftCommandStatus::kApplied);
  EXPECT_TRUE(c.active(1.0));
  EXPECT_DOUBLE_EQ(c.duty(1.1), 0.4);
  EXPECT_EQ(c.set(-1.7, 1.2), LiftCommandStatus::kClamped);
  EXPECT_DOUBLE_EQ(c.duty(1.2), -1.0);
  EXPECT_EQ(c.set(1.0, 1.3), LiftCommandStatus::kApplied);  // the bound itself is not clamped
  // NaN/Inf: nothing applied, the previous command is kept and keeps ageing.
  EXPECT_EQ(c.set(std::nan(""), 1.6), LiftCommandStatus::kNonFinite);
  EXPECT_EQ(c.set(std::numeric_limits<double>::infinity(), 1.7), LiftCommandStatus::kNonFinite);
  EXPECT_DOUBLE_EQ(c.duty(1.7), 1.0);
  EXPECT_DOUBLE_EQ(c.age(1.7), 0.4);
  EXPECT_EQ(c.duty(1.81), 0.0) << "a NaN must not refresh the watchdog";
}

TEST(LiftChannel, WatchdogZeroesOnceAfterTimeout) {
  LiftDutyCommand c(LiftChannelOptions(), kTimeout, true);
  EXPECT_FALSE(c.checkTimeout(0.0));  // nothing commanded: nothing to time out
  c.set(0.6, 10.0);
  EXPECT_FALSE(c.checkTimeout(10.5));
  EXPECT_DOUBLE_EQ(c.duty(10.5), 0.6);  // exactly the timeout old: still applied
  EXPECT_TRUE(c.active(10.5));
  EXPECT_EQ(c.duty(10.51), 0.0);        // older: 0 even before checkTimeout ran
  EXPECT_FALSE(c.active(10.51));
  EXPECT_TRUE(c.checkTimeout(10.51));
  EXPECT_FALSE(c.checkTimeout(10.6));  // once
  EXPECT_EQ(c.duty(10.6), 0.0);
  EXPECT_TRUE(std::isinf(c.age(10.6)));
  // A new command revives it; a zero duty is a command too (MOTOR_PWM_CMD keeps going out).
  c.set(0.0, 11.0);
  EXPECT_TRUE(c.active(11.2));
  EXPECT_EQ(c.duty(11.2), 0.0);
  EXPECT_TRUE(c.checkTimeout(11.6));
}

TEST(LiftChannel, DisabledRefusesEverything) {
  LiftDutyCommand c(LiftChannelOptions(), kTimeout, false);
  EXPECT_FALSE(c.enabled());
  EXPECT_EQ(c.set(0.5, 1.0), LiftCommandStatus::kRefused);
  EXPECT_EQ(c.set(std::nan(""), 1.0), LiftCommandStatus::kRefused);
  EXPECT_FALSE(c.active(1.0));
  EXPECT_EQ(c.duty(1.0), 0.0);
  EXPECT_FALSE(c.checkTimeout(5.0));
}

TEST(LiftChannel, SlotTwoOfMotorPwmCommand) {
  RobotCalibration cal;
  cal[kRight].motor_polarity = -1;
  LiftChannelOptions lift;
  serial::MotorPwm m = toMotorPwmCommand({{0.3, 0.2}}, cal, 0.45, lift, 7);
  EXPECT_EQ(m.utime, 7);
  EXPECT_FLOAT_EQ(m.pwm[0], 0.3f);
  EXPECT_FLOAT_EQ(m.pwm[1], -0.2f);  // the wheels as without the lift
  EXPECT_FLOAT_EQ(m.pwm[kLiftSlot], 0.45f);
  lift.motor_polarity = -1;
  m = toMotorPwmCommand({{0.0, 0.0}}, cal, 0.45, lift, 7);
  EXPECT_FLOAT_EQ(m.pwm[kLiftSlot], -0.45f);
  EXPECT_FLOAT_EQ(m.pwm[0], 0.0f);
  EXPECT_FLOAT_EQ(toMotorPwmCommand({{0.0, 0.0}}, cal, 3.0, lift, 0).pwm[kLiftSlot], -1.0f);
  EXPECT_FLOAT_EQ(toMotorPwmCommand({{0.0, 0.0}}, cal, std::nan(""), lift, 0).pwm[kLiftSlot], 0.0f);
  // Without the lift, slot 2 is 0.
  EXPECT_FLOAT_EQ(toMotorPwmCommand({{0.3, 0.2}}, cal, 0).pwm[kLiftSlot], 0.0f);
  // The watchdog's duty goes through unchanged.
  LiftDutyCommand c(lift, kTimeout, true);
  c.set(0.25, 0.0);
  EXPECT_FLOAT_EQ(toMotorPwmCommand({{0.0, 0.0}}, cal, c.duty(0.1), lift, 0).pwm[kLiftSlot], -0.25f);
  EXPECT_FLOAT_EQ(toMotorPwmCommand({{0.0, 0.0}}, cal, c.duty(0.6), lift, 0).pwm[kLiftSlot], 0.0f);
}

TEST(LiftChannel, TelemetryPolarity) {
  serial::Encoders e;
  e.ticks = {{11, 22, -4321}};
  e.delta_ticks = {{1, 2, -17}};
  e.delta_time_us = 4545;
  LiftChannelOptions lift;
  LiftTelemetry t = toLiftTelemetry(e, lift, 0.3);
  EXPECT_EQ(t.ticks, -4321);
  EXPECT_EQ(t.delta_ticks, -17);
  EXPECT_NEAR(t.delta_time, 0.004545, 1e-12);
  EXPECT_DOUBLE_EQ(t.duty, 0.3);
  lift.encoder_polarity = -1;  // the encoder counts down when the forks go up
  t = toLiftTelemetry(e, lift, 0.0);
  EXPECT_EQ(t.ticks, 4321);
  EXPECT_EQ(t.delta_ticks, 17);
  EXPECT_EQ(t.duty, 0.0);
}

TEST(LiftChannel, OptionsNameTheParameter) {
  LiftChannelOptions o;
  std::string why;
  EXPECT_TRUE(o.valid(&why));
  o.motor_polarity = 0;
  EXPECT_FALSE(o.valid(&why));
  EXPECT_EQ(why, "lift/motor_polarity must be 1 or -1, got 0");
  o.motor_polarity = -1;
  o.encoder_polarity = 2;
  EXPECT_FALSE(o.valid(&why, ""));
  EXPECT_EQ(why, "encoder_polarity must be 1 or -1, got 2");
}

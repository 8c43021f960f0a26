// Wheel-speed controller: step response on a first-order motor with dead-band, anti-windup.
#include <gtest/gtest.h>

#include <cmath>

#include "mbot_firmware_bridge/wheel_controller.h"

using mbot_firmware_bridge::LowPassFilter;
using mbot_firmware_bridge::Pid;
using mbot_firmware_bridge::PidGains;
using mbot_firmware_bridge::RobotCalibration;
using mbot_firmware_bridge::WheelCalibration;
using mbot_firmware_bridge::WheelController;
using mbot_firmware_bridge::WheelControllerOptions;

namespace {

// A motor whose steady-state speed follows a calibration line with a dead-band, reached
// through a first-order lag with time constant `tau`.
struct Motor {
  WheelCalibration truth;
  double tau = 0.05;
  double load = 1.0;  // < 1: the motor is weaker than the calibration says
  double w = 0.0;
  void step(double duty, double dt) {
    const double target = load * truth.speedForDuty(duty);
    w += (1.0 - std::exp(-dt / tau)) * (target - w);
  }
};

// Drives both motors with the controller for `seconds`; returns the final wheel speeds.
std::array<double, 2> run(WheelController& ctl, std::array<Motor, 2>& m, double v, double w,
                          double seconds, double dt = 1.0 / 220.0) {
  const double r = ctl.options().wheel_radius, b = ctl.options().track;
  for (double t = 0; t < seconds; t += dt) {
    const double gyro = r * (m[1].w - m[0].w) / b;
    auto duty = ctl.update(v, w, {{m[0].w, m[1].w}}, gyro, dt);
    for (int i = 0; i < 2; ++i) m[i].step(duty[i], dt);
  }
  return {{m[0].w, m[1].w}};
}

}  // namespace

TEST(WheelCalibration, FeedforwardAndInverse) {
  WheelCalibration c;
  EXPECT_DOUBLE_EQ(c.feedforward(0.0), 0.0);
  EXPECT_NEAR(c.feedforward(10.0), 0.068 * 10 + 0.05, 1e-12);
  EXPECT_NEAR(c.feedforward(-10.0), -0.064 * 10 - 0.065, 1e-12);
  EXPECT_NEAR(c.speedForDuty(c.feedforward(7.5)), 7.5, 1e-12);
  EXPECT_NEAR(c.speedForDuty(c.feedforward(-3.0)), -3.0, 1e-12);
  EXPECT_DOUBLE_EQ(c.speedForDuty(0.04), 0.0);  // inside the dead-band
  EXPECT_TRUE(c.valid());
  std::string why;
  c.slope_neg = -1;
  EXPECT_FALSE(c.valid(&why));
  EXPECT_NE(why.find("slope_neg"), std::string::npos);
  c = WheelCalibration();
  c.motor_polarity = 0;
  EXPECT_FALSE(c.valid(&why));
}

TEST(LowPassFilter, ReachesStepWithTimeConstant) {
  LowPassFilter f(0.1);
  f.update(0.0, 0.001);
  double y = 0;
  for (int i = 0; i < 100; ++i) y = f.update(1.0, 0.001);  // one time constant
  EXPECT_NEAR(y, 1.0 - std::exp(-1.0), 1e-9);
}

// The motors are 20% weaker than the calibration, so feedforward alone keeps a 20% error.
TEST(WheelController, DefaultGainsSettleAndBeatOpenLoop) {
  const double v = 0.3;
  WheelControllerOptions ff_only;
  ff_only.use_feedback = false;
  WheelController open(ff_only);
  std::array<Motor, 2> m_open;
  for (auto& x : m_open) x.load = 0.8;
  const double expect = v / open.options().wheel_radius;
  const double open_err = expect - run(open, m_open, v, 0.0, 3.0)[0];
  EXPECT_GT(open_err, 0.18 * expect);

  // The report's gains (P 0.1, I 0.01): the proportional term removes more than half of the
  // error at once, the small integral keeps shrinking it; no overshoot, no oscillation.
  WheelController ctl;
  std::array<Motor, 2> m;
  for (auto& x : m) x.load = 0.8;
  const double w_mid = run(ctl, m, v, 0.0, 2.5)[0];
  const double w_end = run(ctl, m, v, 0.0, 0.5)[0];
  EXPECT_LT(expect - w_end, 0.5 * open_err);
  EXPECT_GT(expect - w_end, 0.0);                // approaches from below: no overshoot
  EXPECT_LT(std::abs(w_end - w_mid), 0.01 * expect);  // settled
}

TEST(WheelController, StrongerIntegralRemovesSteadyStateError) {
  WheelControllerOptions o;
  o.wheel_ki = 1.0;
  WheelController ctl(o);
  std::array<Motor, 2> m;
  m[0].load = 0.8;
  m[1].load = 0.7;
  const double v = 0.3;
  const double expect = v / ctl.options().wheel_radius;
  auto w = run(ctl, m, v, 0.0, 3.0);
  EXPECT_NEAR(w[0], expect, 0.02 * expect);
  EXPECT_NEAR(w[1], expect, 0.02 * expect);
}

TEST(WheelController, YawLoopCorrectsTurnRate) {
  const double r = 0.04185, b = 0.1557;
  auto turn_rate = [&](bool yaw_loop) {
    WheelControllerOptions o;
    o.use_yaw_loop = yaw_loop;
    WheelController ctl(o);
    std::array<Motor, 2> m;
    m[0].load = 0.9;
    m[1].load = 0.75;
    auto w = run(ctl, m, 0.0, 1.5, 3.0);
    return r * (w[1] - w[0]) / b;
  };
  const double without = turn_rate(false), with = turn_rate(true);
  // The report's yaw gain (P 0.5) removes about a third of the wheel loops' remaining error.
  EXPECT_LT(std::abs(with - 1.5), 0.75 * std::abs(without - 1.5));
  EXPECT_NEAR(with, 1.5, 0.08);
}

TEST(WheelController, ZeroCommandStops) {
  WheelController ctl;
  auto duty = ctl.update(0.0, 0.0, {{5.0, 5.0}}, 0.0, 0.01);
  EXPECT_EQ(duty[0], 0.0);
  EXPECT_EQ(duty[1], 0.0);
  duty = ctl.update(std::nan(""), 0.0, {{0.0, 0.0}}, 0.0, 0.01);
  EXPECT_EQ(duty[0], 0.0);
}

TEST(Pid, NoWindupWhileSaturated) {
  PidGains g{0.1, 1.0, 0.0, 10.0, 1.0};
  Pid pid(g);
  // A stalled actuator: a huge error for 10 s while the output is pinned at the limit.
  for (int i = 0; i < 1000; ++i) EXPECT_LE(pid.update(50.0, 0.01), 1.0);
  EXPECT_LT(pid.integral(), 1.0);  // without anti-windup this would be 500
  // When the error changes sign the output must leave saturation at once.
  EXPECT_LT(pid.update(-5.0, 0.01), 0.0);
}

TEST(Pid, IntegralClamp) {
  PidGains g{0.0, 1.0, 0.0, 0.2, 10.0};
  Pid pid(g);
  double out = 0;
  for (int i = 0; i < 1000; ++i) out = pid.update(1.0, 0.01);
  EXPECT_NEAR(out, 0.2, 1e-9);
}

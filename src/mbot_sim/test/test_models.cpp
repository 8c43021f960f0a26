// Motor model, encoders, kinematics, slip, IMU and lidar models on their own.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "mbot_sim/diff_drive.h"
#include "mbot_sim/imu_model.h"
#include "mbot_sim/lidar_model.h"
#include "mbot_sim/motor_model.h"
#include "mbot_sim/world.h"

using namespace mbot_sim;
using mbot_common::Pose2D;
using mbot_common::wrapAngle;

TEST(Encoder, QuantisesAt3744CountsPerRevolution) {
  const double tick = 2.0 * M_PI / 3744.0;
  Encoder e;
  EXPECT_EQ(e.counts(), 0);
  e.rotate(0.99 * tick);
  EXPECT_EQ(e.counts(), 0);
  e.rotate(0.02 * tick);
  EXPECT_EQ(e.counts(), 1);
  e.rotate(-1.02 * tick);  // just below zero
  EXPECT_EQ(e.counts(), -1);
  Encoder r;
  r.rotate(2.0 * M_PI * 3.0 + 0.5 * tick);
  EXPECT_EQ(r.counts(), 3 * 3744);
  Encoder b;
  b.rotate(-2.0 * M_PI - 0.5 * tick);
  EXPECT_EQ(b.counts(), -3745);
}

MotorModelOptions noiselessMotor() {
  MotorModelOptions m;
  m.slope_pos = 0.072;
  m.intercept_pos = 0.054;
  m.slope_neg = 0.061;
  m.intercept_neg = -0.060;
  m.time_constant = 0.05;
  m.speed_noise = 0.0;
  return m;
}

double runMotor(MotorModel* m, double duty, double seconds, double dt = 0.001) {
  double angle = 0.0;
  const int n = static_cast<int>(std::lround(seconds / dt));
  for (int i = 0; i < n; ++i) {
    m->drawNoise(dt);
    angle += m->integrate(duty, dt);
  }
  return angle;
}

TEST(Motor, DeadBandGivesNoMotion) {
  const MotorModelOptions o = noiselessMotor();
  for (double duty : {0.0, 0.03, 0.054, -0.02, -0.060}) {
    EXPECT_DOUBLE_EQ(o.steadyStateSpeed(duty), 0.0) << duty;
    MotorModel m(o, 1);
    EXPECT_DOUBLE_EQ(runMotor(&m, duty, 1.0), 0.0) << duty;
    EXPECT_DOUBLE_EQ(m.speed(), 0.0);
  }
  EXPECT_GT(o.steadyStateSpeed(0.06), 0.0);
  EXPECT_LT(o.steadyStateSpeed(-0.07), 0.0);
  // Out of range and NaN duties: clamped / zero.
  EXPECT_DOUBLE_EQ(o.steadyStateSpeed(5.0), o.steadyStateSpeed(1.0));
  EXPECT_DOUBLE_EQ(o.steadyStateSpeed(std::nan("")), 0.0);
}

TEST(Motor, SteadyStateAndFirstOrderLag) {
  const MotorModelOptions o = noiselessMotor();
  MotorModel m(o, 1);
  const double ss = (0.5 - 0.054) / 0.072;
  runMotor(&m, 0.5, 0.05);  // one time constant
  EXPECT_NEAR(m.speed(), ss * (1.0 - std::exp(-1.0)), 1e-9);
  runMotor(&m, 0.5, 1.0);
  EXPECT_NEAR(m.speed(), ss, 1e-6);
  MotorModel back(o, 1);
  runMotor(&back, -0.4, 1.5);
  EXPECT_NEAR(back.speed(), (-0.4 + 0.060) / 0.061, 1e-6);
  // Rotation integrates the lag exactly: over 1 s from rest, ss * (1 - tau (1 - e^-20)).
  MotorModel a(o, 1);
  EXPECT_NEAR(runMotor(&a, 0.5, 1.0, 0.01), ss * (1.0 - 0.05 * (1.0 - std::exp(-20.0))), 1e-9);
  // Speed noise has about the configured spread while driven.
  MotorModelOptions noisy = o;
  noisy.speed_noise = 0.2;
  MotorModel nm(noisy, 9);
  runMotor(&nm, 0.5, 0.5);
  double sum = 0, sum2 = 0;
  const int n = 20000;
  for (int i = 0; i < n; ++i) {
    runMotor(&nm, 0.5, 0.001);
    const double e = nm.speed() - ss;
    sum += e;
    sum2 += e * e;
  }
  EXPECT_NEAR(std::sqrt(sum2 / n - (sum / n) * (sum / n)), 0.2, 0.04);
}

TEST(Kinematics, ExactArcIntegration) {
  const Pose2D start{1.0, -2.0, 0.3};
  const Pose2D s = mbot_common::integrateArc(start, 0.5 * 2.0, 0.0 * 2.0);
  EXPECT_NEAR(s.x, 1.0 + std::cos(0.3), 1e-12);
  EXPECT_NEAR(s.y, -2.0 + std::sin(0.3), 1e-12);
  // A full circle of radius v / w returns to the start in one step.
  const Pose2D c = mbot_common::integrateArc(start, 0.2 * 2.0 * M_PI, 1.0 * 2.0 * M_PI);
  EXPECT_NEAR(c.x, start.x, 1e-12);
  EXPECT_NEAR(c.y, start.y, 1e-12);
  EXPECT_NEAR(c.theta, start.theta, 1e-12);
  // Many small steps agree with one big one (exact, not Euler).
  Pose2D p = start;
  for (int i = 0; i < 1000; ++i) p = mbot_common::integrateArc(p, 0.3 * 0.003, 0.7 * 0.003);
  const Pose2D q = mbot_common::integrateArc(start, 0.3 * 3.0, 0.7 * 3.0);
  EXPECT_NEAR(p.x, q.x, 1e-9);
  EXPECT_NEAR(p.y, q.y, 1e-9);
  EXPECT_NEAR(wrapAngle(p.theta - q.theta), 0.0, 1e-9);
  // Spin in place.
  const Pose2D sp = mbot_common::integrateArc(start, 0.0 * 1.0, 2.0 * 1.0);
  EXPECT_NEAR(sp.x, start.x, 1e-12);
  EXPECT_NEAR(sp.theta, wrapAngle(2.3), 1e-12);
}

TEST(Slip, BaseAccelerationAndTurnTerms) {
  SlipOptions o;
  o.noise = 0.0;
  WheelSlip s(o, 1);
  s.drawNoise(0.001);
  EXPECT_DOUBLE_EQ(s.slip(0.0, 0.0), o.base);
  EXPECT_DOUBLE_EQ(s.slip(o.accel_threshold, 0.0), o.base);  // up to the threshold: none extra
  EXPECT_NEAR(s.slip(o.accel_threshold + 2.0, 0.0), o.base + 2.0 * o.accel_gain, 1e-12);
  EXPECT_NEAR(s.slip(-(o.accel_threshold + 2.0), 0.0), o.base + 2.0 * o.accel_gain, 1e-12);
  EXPECT_NEAR(s.slip(0.0, -3.0), o.base + 3.0 * o.turn_scrub, 1e-12);
  EXPECT_DOUBLE_EQ(s.slip(1000.0, 0.0), o.max);
}

TEST(Imu, BiasAndNoiseStatistics) {
  ImuOptions o;
  o.gyro_bias = 0.01;
  o.gyro_bias_walk = 0.0;
  o.gyro_noise = 0.003;
  ImuModel imu(o, 4, 0.0);
  double sum = 0, sum2 = 0, yaw = 0;
  const int n = 20000;
  for (int i = 0; i < n; ++i) {
    const ImuSample s = imu.sample(i * 0.005, 0.005, 0.5, 0.0, 0.0);
    sum += s.gyro[2] - 0.5;
    sum2 += (s.gyro[2] - 0.5 - 0.01) * (s.gyro[2] - 0.5 - 0.01);
    yaw = s.yaw;
    EXPECT_NEAR(s.accel[2], 9.80665, 0.2);
  }
  EXPECT_NEAR(sum / n, 0.01, 3.0 * 0.003 / std::sqrt(n) + 1e-6);
  EXPECT_NEAR(std::sqrt(sum2 / n), 0.003, 0.0003);
  // Orientation integrates the measured rate: 100 s at 0.51 rad/s (wrapped).
  EXPECT_NEAR(wrapAngle(yaw - 0.51 * 100.0), 0.0, 0.05);
}

TEST(Lidar, NoiseDropoutsAndLimits) {
  GridWorld g(400, 400, 0.01, -2.0, -2.0);
  for (int cy = 0; cy < 400; ++cy) g.setOccupied(300, cy, true);  // wall face at x = 1.0
  LidarOptions o;
  o.range_noise = 0.02;
  o.dropout_probability = 0.1;
  LidarModel l(o, 1, 2);
  const int k_ahead = o.beams / 2;  // angle 0
  EXPECT_NEAR(l.beamAngle(k_ahead), 0.0, 1e-12);
  EXPECT_NEAR(l.trueRange(g, Pose2D{0, 0, 0}, k_ahead), 1.0, 1e-9);
  int drop = 0, n = 20000;
  double sum = 0, sum2 = 0;
  int valid = 0;
  for (int i = 0; i < n; ++i) {
    const float r = l.measure(g, Pose2D{0, 0, 0}, k_ahead);
    if (std::isinf(r)) {
      EXPECT_GT(r, 0.0f);
      ++drop;
    } else {
      sum += r - 1.0;
      sum2 += (r - 1.0) * (r - 1.0);
      ++valid;
    }
  }
  EXPECT_NEAR(static_cast<double>(drop) / n, 0.1, 0.01);
  EXPECT_NEAR(sum / valid, 0.0, 0.002);
  EXPECT_NEAR(std::sqrt(sum2 / valid), 0.02, 0.002);
  // Too close: -Inf; nothing within range: +Inf; laser mounted 0.9 m ahead sees the wall at 0.1.
  LidarOptions c;
  c.range_noise = 0.0;
  c.dropout_probability = 0.0;
  c.mount = Pose2D{0.9, 0.0, 0.0};
  LidarModel near(c, 1, 2);
  EXPECT_EQ(near.measure(g, Pose2D{0, 0, 0}, k_ahead), -std::numeric_limits<float>::infinity());
  EXPECT_EQ(near.measure(g, Pose2D{0, 0, 0}, 0), std::numeric_limits<float>::infinity());
  // Mount yaw pi/2 turns beam "ahead" to the left.
  c.mount = Pose2D{0.0, 0.0, -M_PI / 2};
  LidarModel turned(c, 1, 2);
  EXPECT_NEAR(turned.measure(g, Pose2D{0, 0, M_PI / 2}, k_ahead), 1.0, 1e-6);
}

// Odometry math: exact arcs against closed forms, gyrodometry selection, bias, covariance,
// and the wheel-sample checker (drops, out-of-order, bad dt, counter reset).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "mbot_firmware_bridge/diff_drive_odometry.h"

using mbot_firmware_bridge::DiffDriveOdometry;
using mbot_firmware_bridge::DiffDriveOdometryOptions;
using mbot_firmware_bridge::WheelSample;
using mbot_firmware_bridge::WheelSampleChecker;
using mbot_common::Pose2D;
using mbot_common::wrapAngle;

namespace {
const double kNaN = std::numeric_limits<double>::quiet_NaN();

DiffDriveOdometryOptions encodersOnly() {
  DiffDriveOdometryOptions o;
  o.use_gyro = false;
  return o;
}

// Metres per tick with the default options.
double metersPerTick() { return 2.0 * M_PI * 0.04185 / 3744.0; }
}  // namespace

TEST(DiffDriveOdometry, StraightLine) {
  DiffDriveOdometry odo(encodersOnly());
  for (int i = 0; i < 500; ++i) odo.update(20, 20, 0.01);
  const double expect = 500 * 20 * metersPerTick();
  EXPECT_NEAR(odo.pose().x, expect, 1e-12);
  EXPECT_NEAR(odo.pose().y, 0.0, 1e-12);
  EXPECT_NEAR(odo.pose().theta, 0.0, 1e-12);
  EXPECT_NEAR(odo.linearVelocity(), 20 * metersPerTick() / 0.01, 1e-12);
  EXPECT_NEAR(odo.angularVelocity(), 0.0, 1e-12);
}

TEST(DiffDriveOdometry, StraightLineAtAHeading) {
  DiffDriveOdometry odo(encodersOnly());
  odo.reset({1.0, -2.0, 3.0});
  for (int i = 0; i < 100; ++i) odo.update(-10, -10, 0.01);  // backwards
  const double d = -1000 * metersPerTick();
  EXPECT_NEAR(odo.pose().x, 1.0 + d * std::cos(3.0), 1e-12);
  EXPECT_NEAR(odo.pose().y, -2.0 + d * std::sin(3.0), 1e-12);
  EXPECT_NEAR(odo.pose().theta, 3.0, 1e-12);
}

// Constant wheel increments trace a circle: compare with the closed form. Exact arc
// integration gives the same result for any step size; forward Euler would not.
TEST(DiffDriveOdometry, ArcMatchesClosedForm) {
  const int dl = 10, dr = 14, steps = 3000;
  const double b = 0.1557;
  const double sl = steps * dl * metersPerTick(), sr = steps * dr * metersPerTick();
  const double theta = (sr - sl) / b;
  const double radius = 0.5 * b * (sr + sl) / (sr - sl);
  const double x = radius * std::sin(theta), y = radius * (1.0 - std::cos(theta));
  ASSERT_GT(theta, M_PI / 2);  // a substantial part of a circle

  DiffDriveOdometry fine(encodersOnly());
  for (int i = 0; i < steps; ++i) fine.update(dl, dr, 0.005);
  EXPECT_NEAR(fine.pose().x, x, 1e-9);
  EXPECT_NEAR(fine.pose().y, y, 1e-9);
  EXPECT_NEAR(fine.pose().theta, wrapAngle(theta), 1e-9);

  // Ten coarse steps (each turning ~0.2 rad) land on the same point.
  DiffDriveOdometry coarse(encodersOnly());
  for (int i = 0; i < 10; ++i) coarse.update(dl * steps / 10, dr * steps / 10, 1.5);
  EXPECT_NEAR(coarse.pose().x, x, 1e-9);
  EXPECT_NEAR(coarse.pose().y, y, 1e-9);

  // Forward Euler with the same ten steps is off by millimetres: the test can tell.
  Pose2D euler;
  for (int i = 0; i < 10; ++i) {
    const double d = 0.5 * (sl + sr) / 10, dth = theta / 10;
    euler.x += d * std::cos(euler.theta);
    euler.y += d * std::sin(euler.theta);
    euler.theta += dth;
  }
  EXPECT_GT(std::hypot(euler.x - x, euler.y - y), 1e-3);
}

TEST(DiffDriveOdometry, SpinInPlace) {
  DiffDriveOdometry odo(encodersOnly());
  // One full wheel revolution each way turns by 2*pi*r*2/b.
  for (int i = 0; i < 3744; ++i) odo.update(-1, 1, 0.001);
  const double turned = 2.0 * 2.0 * M_PI * 0.04185 / 0.1557;
  EXPECT_NEAR(odo.pose().x, 0.0, 1e-12);
  EXPECT_NEAR(odo.pose().y, 0.0, 1e-12);
  EXPECT_NEAR(odo.pose().theta, wrapAngle(turned), 1e-9);
  EXPECT_NEAR(odo.angularVelocity(), 2 * metersPerTick() / 0.1557 / 0.001, 1e-9);
  // Left forward alone turns clockwise.
  DiffDriveOdometry cw(encodersOnly());
  cw.update(100, 0, 0.1);
  EXPECT_LT(cw.pose().theta, 0.0);
}

TEST(DiffDriveOdometry, ArcIntegrationStraightLimitIsContinuous) {
  const Pose2D p{0.3, 0.4, 0.5};
  const Pose2D straight = mbot_common::integrateArc(p, 1.0, 0.0);
  const Pose2D tiny = mbot_common::integrateArc(p, 1.0, 1e-9);
  EXPECT_NEAR(straight.x, 0.3 + std::cos(0.5), 1e-15);
  EXPECT_NEAR(tiny.x, straight.x, 1e-9);
  EXPECT_NEAR(tiny.y, straight.y, 1e-9);
}

// Slip: the encoders report a straight line while the gyro sees the robot turn.
TEST(Gyrodometry, UsesGyroWhenRatesDisagree) {
  DiffDriveOdometryOptions o;
  o.estimate_gyro_bias = false;
  DiffDriveOdometry odo(o);
  for (int i = 0; i < 100; ++i) {
    const auto r = odo.update(20, 20, 0.01, 0.5);  // |0.5 - 0| > 0.125
    EXPECT_TRUE(r.used_gyro);
  }
  EXPECT_NEAR(odo.pose().theta, 0.5, 1e-12);
  EXPECT_NEAR(odo.angularVelocity(), 0.5, 1e-12);

  // Encoder-only on the same data keeps the (wrong) straight heading.
  DiffDriveOdometry enc(encodersOnly());
  for (int i = 0; i < 100; ++i) EXPECT_FALSE(enc.update(20, 20, 0.01, 0.5).used_gyro);
  EXPECT_NEAR(enc.pose().theta, 0.0, 1e-12);
}

TEST(Gyrodometry, UsesEncodersWhenRatesAgree) {
  DiffDriveOdometryOptions o;
  o.estimate_gyro_bias = false;
  DiffDriveOdometry odo(o);
  double enc_rate = 0;
  for (int i = 0; i < 100; ++i) {
    const auto r = odo.update(10, 14, 0.01, 0.0);  // encoder rate ~0.72, gyro 0: disagree
    enc_rate = r.encoder_rate;
    EXPECT_TRUE(r.used_gyro);
  }
  EXPECT_NEAR(odo.pose().theta, 0.0, 1e-12);
  DiffDriveOdometry agree(o);
  for (int i = 0; i < 100; ++i) {
    const auto r = agree.update(10, 14, 0.01, enc_rate + 0.1);  // within the threshold
    EXPECT_FALSE(r.used_gyro);
    EXPECT_TRUE(r.gyro_valid);
  }
  EXPECT_NEAR(agree.pose().theta, 100 * 4 * metersPerTick() / 0.1557, 1e-12);
  // A NaN gyro falls back to the encoders.
  DiffDriveOdometry nan_gyro(o);
  const auto r = nan_gyro.update(10, 14, 0.01, kNaN);
  EXPECT_FALSE(r.gyro_valid);
  EXPECT_FALSE(r.used_gyro);
  EXPECT_NEAR(nan_gyro.pose().theta, 4 * metersPerTick() / 0.1557, 1e-12);
}

TEST(Gyrodometry, ThresholdBoundary) {
  DiffDriveOdometryOptions o;
  o.estimate_gyro_bias = false;
  o.gyro_threshold = 0.2;
  o.comparison_window = 0.0;  // per step, as in the paper
  DiffDriveOdometry odo(o);
  EXPECT_FALSE(odo.update(0, 0, 0.01, 0.19).used_gyro);
  EXPECT_TRUE(odo.update(0, 0, 0.01, 0.21).used_gyro);
  EXPECT_TRUE(odo.update(0, 0, 0.01, -0.21).used_gyro);
}

// A turn in place at 220 Hz whose wheels slip: the encoders report 10% more yaw rate than the
// gyro (0.15 rad/s apart, above the threshold), but each step's encoder rate is quantised to
// ~0.1 rad/s. Compared over a window the gyro is used throughout; per step only part of the time.
TEST(Gyrodometry, ComparisonWindowIgnoresQuantisationNoise) {
  auto run = [](double window, double* gyro_fraction) {
    DiffDriveOdometryOptions o;
    o.estimate_gyro_bias = false;
    o.comparison_window = window;
    DiffDriveOdometry odo(o);
    const double dt = 1.0 / 220.0, true_rate = 1.5, enc_rate = 1.65;
    const double wheel_ticks_per_s = enc_rate * 0.5 * 0.1557 / metersPerTick();
    double acc = 0.0;
    int64_t emitted = 0, gyro_steps = 0;
    const int steps = 440;  // 2 s: 3 rad
    for (int i = 0; i < steps; ++i) {
      acc += wheel_ticks_per_s * dt;
      const int64_t d = static_cast<int64_t>(std::floor(acc)) - emitted;
      emitted += d;
      gyro_steps += odo.update(-d, d, dt, true_rate).used_gyro ? 1 : 0;
    }
    *gyro_fraction = static_cast<double>(gyro_steps) / steps;
    return std::abs(wrapAngle(odo.pose().theta - true_rate * steps * dt));
  };
  double frac_window = 0, frac_step = 0;
  const double err_window = run(0.05, &frac_window);
  const double err_step = run(0.0, &frac_step);
  EXPECT_GT(frac_window, 0.97);
  EXPECT_LT(err_window, 0.01);                      // encoder-only would be off by 0.3 rad
  EXPECT_LT(frac_step, 0.9);                        // the per-step choice follows the noise
  EXPECT_GT(err_step, 3.0 * err_window);
}

TEST(GyroBias, EstimatedWhileStandingStill) {
  DiffDriveOdometryOptions o;
  o.bias_still_time = 0.5;
  o.comparison_window = 0.0;  // per-step choice, so the first moving step already uses the gyro
  DiffDriveOdometry odo(o);
  std::mt19937 rng(7);
  std::normal_distribution<double> noise(0.0, 0.005);
  const double bias = 0.02;
  // 0.5 s still before samples count, then 2 s of samples at 100 Hz.
  for (int i = 0; i < 250; ++i) odo.update(0, 0, 0.01, bias + noise(rng));
  EXPECT_TRUE(odo.standingStill());
  EXPECT_GE(odo.biasSamples(), 195);
  EXPECT_LE(odo.biasSamples(), 201);
  EXPECT_NEAR(odo.gyroBias(), bias, 0.002);
  // Standing still never moved the pose (the gyro stayed under the threshold).
  EXPECT_NEAR(odo.pose().theta, 0.0, 1e-12);

  // Driving straight with the biased gyro and a real turn rate of 0.3 rad/s (wheels slip):
  // the bias-corrected gyro is integrated, so the heading is 0.3 rad after 1 s.
  const int64_t n = odo.biasSamples();
  for (int i = 0; i < 100; ++i) EXPECT_TRUE(odo.update(20, 20, 0.01, 0.3 + bias).used_gyro);
  EXPECT_NEAR(odo.pose().theta, 0.3, 0.003);
  EXPECT_EQ(odo.biasSamples(), n);  // moving: no bias samples
  EXPECT_FALSE(odo.standingStill());
}

TEST(GyroBias, IgnoresLargeRatesAndWaitsForStillTime) {
  DiffDriveOdometryOptions o;
  o.bias_still_time = 1.0;
  o.bias_max_rate = 0.1;
  DiffDriveOdometry odo(o);
  for (int i = 0; i < 90; ++i) odo.update(0, 0, 0.01, 0.05);
  EXPECT_EQ(odo.biasSamples(), 0);  // still for only 0.9 s
  for (int i = 0; i < 50; ++i) odo.update(0, 0, 0.01, 0.5);  // picked up and turned
  EXPECT_EQ(odo.biasSamples(), 0);
  EXPECT_DOUBLE_EQ(odo.gyroBias(), 0.0);
  DiffDriveOdometryOptions off = o;
  off.estimate_gyro_bias = false;
  off.initial_gyro_bias = 0.01;
  DiffDriveOdometry fixed(off);
  for (int i = 0; i < 300; ++i) fixed.update(0, 0, 0.01, 0.05);
  EXPECT_DOUBLE_EQ(fixed.gyroBias(), 0.01);
}

// The bias filter: after a drive during which the bias moved, a 1.5 s stop re-estimates it
// (a running mean over all earlier samples would stay near the old value).
TEST(GyroBias, ShortStopAfterDrivingFollowsAMovedBias) {
  DiffDriveOdometryOptions o;  // bias_walk 0.0002, bias_sample_noise 0.003, still time 0.5 s
  DiffDriveOdometry odo(o);
  std::mt19937 rng(3);
  std::normal_distribution<double> noise(0.0, 0.003);
  // 30 s at rest at 220 Hz with bias 0.004.
  for (int i = 0; i < 6600; ++i) odo.update(0, 0, 1.0 / 220, 0.004 + noise(rng));
  EXPECT_NEAR(odo.gyroBias(), 0.004, 2e-4);
  const double sigma_rest = odo.gyroBiasSigma();
  // At rest the filter's spread settles where the walk and the samples balance,
  // sqrt(bias_walk * bias_sample_noise * sqrt(dt)) = 2.0e-4 rad/s.
  EXPECT_NEAR(sigma_rest, 2.0e-4, 2e-5);
  // 15 s driving straight; meanwhile the bias moved to 0.006 (the filter cannot see that).
  for (int i = 0; i < 3300; ++i) odo.update(10, 10, 1.0 / 220, 0.006 + noise(rng));
  EXPECT_NEAR(odo.gyroBias(), 0.004, 2e-4);
  EXPECT_NEAR(odo.gyroBiasSigma(), std::sqrt(sigma_rest * sigma_rest + 0.0002 * 0.0002 * 15.0), 1e-6);
  // 1.5 s stop: 0.5 s before samples count, then 1 s of samples.
  for (int i = 0; i < 330; ++i) odo.update(0, 0, 1.0 / 220, 0.006 + noise(rng));
  EXPECT_NEAR(odo.gyroBias(), 0.006, 4e-4);
  // The same with bias_walk 0: the mean of every standstill sample, still near the old bias.
  DiffDriveOdometryOptions c = o;
  c.bias_walk = 0.0;
  DiffDriveOdometry mean(c);
  for (int i = 0; i < 6600; ++i) mean.update(0, 0, 1.0 / 220, 0.004 + noise(rng));
  for (int i = 0; i < 3300; ++i) mean.update(10, 10, 1.0 / 220, 0.006 + noise(rng));
  for (int i = 0; i < 330; ++i) mean.update(0, 0, 1.0 / 220, 0.006 + noise(rng));
  EXPECT_LT(mean.gyroBias(), 0.0045);
}

TEST(GyroBias, FilterOptionsValidated) {
  DiffDriveOdometryOptions o;
  std::string why;
  o.bias_walk = -1e-4;
  EXPECT_FALSE(o.valid(&why));
  EXPECT_EQ(why.rfind("bias_walk", 0), 0u) << why;
  o.bias_walk = 0.0;
  EXPECT_TRUE(o.valid(&why)) << why;
  o.bias_sample_noise = 0.0;
  EXPECT_FALSE(o.valid(&why));
  EXPECT_EQ(why.rfind("bias_sample_noise", 0), 0u) << why;
}

TEST(DiffDriveOdometry, CovarianceGrowsAndStaysSymmetric) {
  DiffDriveOdometry odo(encodersOnly());
  double prev_trace = 0;
  for (int i = 0; i < 200; ++i) {
    odo.update(12, 15, 0.01);
    const auto& c = odo.poseCovariance();
    const double trace = c[0] + c[4] + c[8];
    EXPECT_GT(trace, prev_trace);
    prev_trace = trace;
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) EXPECT_DOUBLE_EQ(c[3 * a + b], c[3 * b + a]);
    EXPECT_GE(c[0] * c[4] - c[1] * c[3], -1e-18);  // 2x2 minor non-negative
  }
  // Heading variance after distance s per wheel: k*(sl + sr)/b^2.
  const double sl = 200 * 12 * metersPerTick(), sr = 200 * 15 * metersPerTick();
  EXPECT_NEAR(odo.poseCovariance()[8], 1e-4 * (sl + sr) / (0.1557 * 0.1557), 1e-12);
  EXPECT_GT(odo.twistCovariance()[0], 0.0);
  // Standing still adds nothing; reset clears.
  const auto before = odo.poseCovariance();
  odo.update(0, 0, 0.01);
  EXPECT_EQ(before, odo.poseCovariance());
  odo.reset({1, 2, 3});
  EXPECT_DOUBLE_EQ(odo.poseCovariance()[0], 0.0);
  EXPECT_DOUBLE_EQ(odo.pose().x, 1.0);
}

TEST(DiffDriveOdometry, RejectsBadDt) {
  DiffDriveOdometry odo(encodersOnly());
  EXPECT_FALSE(odo.update(10, 10, 0.0).accepted);
  EXPECT_FALSE(odo.update(10, 10, -0.01).accepted);
  EXPECT_FALSE(odo.update(10, 10, kNaN).accepted);
  EXPECT_DOUBLE_EQ(odo.pose().x, 0.0);
  EXPECT_TRUE(odo.update(10, 10, 0.01).accepted);
  EXPECT_GT(odo.pose().x, 0.0);
}

TEST(DiffDriveOdometryOptions, Validation) {
  DiffDriveOdometryOptions o;
  EXPECT_TRUE(o.valid());
  std::string why;
  o.track = 0;
  EXPECT_FALSE(o.valid(&why));
  EXPECT_NE(why.find("track"), std::string::npos);
  o = DiffDriveOdometryOptions();
  o.ticks_per_rev = 0;
  EXPECT_FALSE(o.valid(&why));
  EXPECT_NE(why.find("ticks_per_rev"), std::string::npos);
  o = DiffDriveOdometryOptions();
  o.gyro_threshold = -1;
  EXPECT_FALSE(o.valid(&why));
}

TEST(WheelSampleChecker, OkDropOutOfOrderBadDtReset) {
  using S = WheelSampleChecker::Status;
  WheelSampleChecker c(3744.0 * 10);
  WheelSample s;
  s.stamp = 1.0; s.ticks = {{100, 200}}; s.delta_ticks = {{5, 6}}; s.delta_time = 0.01;
  EXPECT_EQ(c.check(s).status, S::kOk);
  s.stamp = 1.01; s.ticks = {{105, 206}};
  auto r = c.check(s);
  EXPECT_EQ(r.status, S::kOk);
  EXPECT_EQ(r.delta[1], 6);
  // Two samples lost: cumulative difference over the stamp gap.
  s.stamp = 1.04; s.ticks = {{120, 224}};
  r = c.check(s);
  EXPECT_EQ(r.status, S::kRecoveredDrop);
  EXPECT_EQ(r.delta[0], 15);
  EXPECT_EQ(r.delta[1], 18);
  EXPECT_NEAR(r.dt, 0.03, 1e-12);
  EXPECT_TRUE(r.integrate());
  // Older stamp: skipped.
  WheelSample old = s;
  old.stamp = 1.02;
  EXPECT_EQ(c.check(old).status, S::kOutOfOrder);
  EXPECT_FALSE(c.check(old).integrate());
  // Bad dt: skipped, and its counts come back with the next sample.
  s.stamp = 1.05; s.ticks = {{125, 230}}; s.delta_time = 0.0;
  EXPECT_EQ(c.check(s).status, S::kBadDeltaTime);
  s.stamp = 1.06; s.ticks = {{130, 236}}; s.delta_time = 0.01;
  r = c.check(s);
  EXPECT_EQ(r.status, S::kRecoveredDrop);
  EXPECT_EQ(r.delta[0], 10);
  EXPECT_NEAR(r.dt, 0.02, 1e-12);
  // Encoder reset to zero: implausible jump, delta_ticks used.
  s.stamp = 1.07; s.ticks = {{5, 6}}; s.delta_ticks = {{5, 6}};
  r = c.check(s);
  EXPECT_EQ(r.status, S::kCounterReset);
  EXPECT_EQ(r.delta[0], 5);
  EXPECT_NEAR(r.dt, 0.01, 1e-12);
  // An implausibly large jump (faster than the limit) is not integrated either.
  s.stamp = 1.08; s.ticks = {{900000, 11}}; s.delta_ticks = {{5, 5}};
  r = c.check(s);
  EXPECT_EQ(r.status, S::kCounterReset);
  EXPECT_EQ(r.delta[0], 5);
}

TEST(GyroBuffer, MeanOverTheStepsOwnInterval) {
  mbot_firmware_bridge::GyroBuffer b(1.0);
  EXPECT_TRUE(std::isnan(b.mean(0.0, 1.0, 0.1)));  // empty
  for (int i = 1; i <= 10; ++i) EXPECT_TRUE(b.add(0.005 * i, i < 6 ? 1.0 : 3.0));
  EXPECT_DOUBLE_EQ(b.covered(), 0.05);
  EXPECT_DOUBLE_EQ(b.mean(0.0, 0.025, 0.1), 1.0);    // samples 1..5
  EXPECT_DOUBLE_EQ(b.mean(0.025, 0.05, 0.1), 3.0);   // samples 6..10
  EXPECT_DOUBLE_EQ(b.mean(0.02, 0.03, 0.1), 2.0);    // samples 5 and 6
  // No sample inside the interval: hold the latest before it while it is young enough.
  EXPECT_DOUBLE_EQ(b.mean(0.05, 0.1, 0.1), 3.0);
  EXPECT_TRUE(std::isnan(b.mean(0.2, 0.3, 0.1)));
  // Out-of-order samples are refused; a non-finite one advances coverage only.
  EXPECT_FALSE(b.add(0.01, 5.0));
  EXPECT_TRUE(b.add(0.06, kNaN));
  EXPECT_DOUBLE_EQ(b.covered(), 0.06);
  EXPECT_DOUBLE_EQ(b.mean(0.05, 0.06, 0.1), 3.0);  // the NaN sample was not stored
  // Old samples are forgotten after `keep`.
  EXPECT_TRUE(b.add(2.0, 0.5));
  EXPECT_TRUE(std::isnan(b.mean(0.0, 0.05, 0.1)));
  b.clear();
  EXPECT_TRUE(b.add(0.0, 1.0));  // after clear, earlier stamps are accepted again
}

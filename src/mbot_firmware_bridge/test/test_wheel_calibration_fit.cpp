// Calibration fit: recovers known lines from noisy synthetic sweeps; statistics; polarity.
#include <gtest/gtest.h>

#include <random>

#include "mbot_firmware_bridge/wheel_calibration_fit.h"

using namespace mbot_firmware_bridge;  // NOLINT

namespace {
// A sweep 0, 0.05 ... 1.0 in both directions through a motor with the given truth, speed
// noise `noise` [rad/s] (dead-band points read exactly 0, as a stopped wheel does).
std::vector<SweepPoint> sweep(const WheelCalibration& truth, double noise, std::mt19937& rng) {
  std::normal_distribution<double> n(0.0, noise);
  std::vector<SweepPoint> pts;
  for (int dir : {1, -1}) {
    for (int k = 0; k <= 20; ++k) {
      const double duty = dir * 0.05 * k;
      double w = truth.speedForDuty(duty);
      if (w != 0.0) w += n(rng);
      pts.push_back({duty, w});
    }
  }
  return pts;
}
}  // namespace

TEST(CalibrationFit, ExactLinesRecovered) {
  WheelCalibration truth;
  truth.slope_pos = 0.072;
  truth.intercept_pos = 0.054;
  truth.slope_neg = 0.061;
  truth.intercept_neg = -0.060;
  std::mt19937 rng(1);
  const auto pts = sweep(truth, 0.0, rng);
  const LineFit pos = fitDutyVsSpeed(pts, true);
  ASSERT_TRUE(pos.ok);
  EXPECT_NEAR(pos.slope, 0.072, 1e-12);
  EXPECT_NEAR(pos.intercept, 0.054, 1e-12);
  EXPECT_EQ(pos.points, 19);  // 0 and 0.05 are in the dead-band
  EXPECT_NEAR(pos.rms, 0.0, 1e-12);
  const LineFit neg = fitDutyVsSpeed(pts, false);
  ASSERT_TRUE(neg.ok);
  EXPECT_NEAR(neg.slope, 0.061, 1e-12);
  EXPECT_NEAR(neg.intercept, -0.060, 1e-12);
}

TEST(CalibrationFit, NoisySweepsWithinTolerance) {
  WheelCalibration truth;
  truth.slope_pos = 0.060;
  truth.intercept_pos = 0.052;
  truth.slope_neg = 0.074;
  truth.intercept_neg = -0.052;
  std::mt19937 rng(42);
  std::vector<double> sp, ip, sn, in;
  for (int run = 0; run < 5; ++run) {
    WheelCalibration fit;
    std::string why;
    ASSERT_TRUE(fitWheel(sweep(truth, 0.1, rng), &fit, &why)) << why;
    sp.push_back(fit.slope_pos);
    ip.push_back(fit.intercept_pos);
    sn.push_back(fit.slope_neg);
    in.push_back(fit.intercept_neg);
  }
  EXPECT_NEAR(meanVariance(sp).mean, 0.060, 0.060 * 0.02);
  EXPECT_NEAR(meanVariance(ip).mean, 0.052, 0.052 * 0.05);
  EXPECT_NEAR(meanVariance(sn).mean, 0.074, 0.074 * 0.02);
  EXPECT_NEAR(meanVariance(in).mean, -0.052, 0.052 * 0.05);
  EXPECT_GT(meanVariance(sp).variance, 0.0);  // noise shows up in the spread
  EXPECT_LT(meanVariance(sp).variance, 1e-6);
}

TEST(CalibrationFit, RejectsTooFewPointsAndSkipsNonFinite) {
  std::vector<SweepPoint> pts = {{0.3, 4.0}, {0.0, 0.0}, {-0.3, -4.0}};
  EXPECT_FALSE(fitDutyVsSpeed(pts, true).ok);
  WheelCalibration c;
  std::string why;
  EXPECT_FALSE(fitWheel(pts, &c, &why));
  EXPECT_NE(why.find("forward"), std::string::npos);
  pts = {{0.2, 2.0}, {0.4, 5.0}, {0.6, std::nan("")}, {0.5, 3.5}};
  const LineFit f = fitDutyVsSpeed(pts, true);
  EXPECT_TRUE(f.ok);
  EXPECT_EQ(f.points, 3);
}

TEST(CalibrationStats, MeanAndSampleVariance) {
  const MeanVariance mv = meanVariance({1.0, 2.0, 3.0, 4.0});
  EXPECT_DOUBLE_EQ(mv.mean, 2.5);
  EXPECT_DOUBLE_EQ(mv.variance, 5.0 / 3.0);
  EXPECT_EQ(mv.n, 4);
  EXPECT_DOUBLE_EQ(meanVariance({7.0}).variance, 0.0);
}

TEST(CalibrationPolarity, GyroAndTickSigns) {
  // Left forward alone: clockwise (yaw < 0), ticks > 0: all correct.
  auto c = checkPolarity(kLeft, -0.8, 500);
  ASSERT_TRUE(c.ok);
  EXPECT_EQ(c.motor_correction, 1);
  EXPECT_EQ(c.encoder_correction, 1);
  // Left motor reversed: the robot turns counter-clockwise; the encoder, right, counts back.
  c = checkPolarity(kLeft, 0.8, -500);
  EXPECT_EQ(c.motor_correction, -1);
  EXPECT_EQ(c.encoder_correction, 1);
  // Right forward alone: counter-clockwise; encoder reversed.
  c = checkPolarity(kRight, 0.8, -500);
  EXPECT_EQ(c.motor_correction, 1);
  EXPECT_EQ(c.encoder_correction, -1);
  // Both reversed on the right.
  c = checkPolarity(kRight, -0.8, 500);
  EXPECT_EQ(c.motor_correction, -1);
  EXPECT_EQ(c.encoder_correction, -1);
  // Not turning: no decision.
  EXPECT_FALSE(checkPolarity(kRight, 0.01, 500).ok);
  EXPECT_FALSE(checkPolarity(kLeft, -0.8, 0).ok);
}

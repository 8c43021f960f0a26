// The odometry's kinematic calibration (per-wheel radii, effective track: UMBmark's output in
// the calibration file) and the gyro's "always" mode (the gyro's heading while it is healthy).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "mbot_common/yaml_params.h"
#include "mbot_firmware_bridge/diff_drive_odometry.h"
#include "mbot_firmware_bridge/wheel_calibration.h"

using namespace mbot_firmware_bridge;  // NOLINT

namespace {
const double kNaN = std::numeric_limits<double>::quiet_NaN();
const double kTicks = 3744.0;

DiffDriveOdometryOptions encodersOnly() {
  DiffDriveOdometryOptions o;
  o.use_gyro = false;
  return o;
}

// Stands still for `seconds` at 220 Hz with a constant gyro reading (bias estimation).
void standStill(DiffDriveOdometry* odo, double seconds, double gyro) {
  for (int i = 0; i < static_cast<int>(seconds * 220.0); ++i) odo->update(0, 0, 1.0 / 220.0, gyro);
}
}  // namespace

TEST(KinematicCalibration, UnsetIsTheNominalOdometry) {
  DiffDriveOdometryOptions nominal = encodersOnly();
  EXPECT_FALSE(nominal.calibration.hasWheelRadius());
  EXPECT_FALSE(nominal.calibration.hasTrack());
  EXPECT_DOUBLE_EQ(nominal.radius(kLeft), nominal.wheel_radius);
  EXPECT_DOUBLE_EQ(nominal.radius(kRight), nominal.wheel_radius);
  EXPECT_DOUBLE_EQ(nominal.effectiveTrack(), nominal.track);
  DiffDriveOdometry odo(nominal);
  for (int i = 0; i < 300; ++i) odo.update(10, 14, 0.01);
  const double m = 2.0 * M_PI * 0.04185 / kTicks;
  EXPECT_NEAR(odo.pose().theta, mbot_common::wrapAngle(300 * 4 * m / 0.1557), 1e-12);
}

// Equal counts on both wheels: with a larger right wheel the robot curves left, by
// (s_r - s_l) / track with each wheel's own radius; the distance is the mean.
TEST(KinematicCalibration, PerWheelRadiiAndTrack) {
  DiffDriveOdometryOptions o = encodersOnly();
  o.calibration.wheel_radius = {{0.0418, 0.0421}};
  o.calibration.track = 0.1604;
  ASSERT_TRUE(o.valid());
  DiffDriveOdometry odo(o);
  const int n = 2000;
  for (int i = 0; i < n; ++i) odo.update(20, 20, 0.01);
  const double sl = 2.0 * M_PI * 0.0418 * 20.0 * n / kTicks, sr = 2.0 * M_PI * 0.0421 * 20.0 * n / kTicks;
  const double theta = (sr - sl) / 0.1604;
  const double radius = 0.5 * 0.1604 * (sr + sl) / (sr - sl);
  EXPECT_NEAR(odo.pose().theta, theta, 1e-12);
  EXPECT_NEAR(odo.pose().x, radius * std::sin(theta), 1e-9);
  EXPECT_NEAR(odo.pose().y, radius * (1.0 - std::cos(theta)), 1e-9);
  EXPECT_GT(odo.pose().y, 0.0);  // left
  // A spin in place: the calibrated track, not the nominal one.
  DiffDriveOdometry spin(o);
  for (int i = 0; i < 100; ++i) spin.update(-10, 10, 0.01);
  const double m_l = 2.0 * M_PI * 0.0418 / kTicks, m_r = 2.0 * M_PI * 0.0421 / kTicks;
  EXPECT_NEAR(spin.pose().theta, 1000 * (m_r + m_l) / 0.1604, 1e-12);
}

TEST(KinematicCalibration, OnlyTheTrack) {
  DiffDriveOdometryOptions o = encodersOnly();
  o.calibration.track = 0.16;
  DiffDriveOdometry odo(o);
  for (int i = 0; i < 100; ++i) odo.update(-10, 10, 0.01);
  EXPECT_NEAR(odo.pose().theta, 2000 * 2.0 * M_PI * 0.04185 / kTicks / 0.16, 1e-12);
}

TEST(KinematicCalibration, ValidationNamesTheKey) {
  std::string why;
  KinematicCalibration k;
  EXPECT_TRUE(k.valid(&why)) << why;  // all absent
  k.track = -0.1;
  EXPECT_FALSE(k.valid(&why));
  EXPECT_EQ(why.rfind("track", 0), 0u) << why;
  k.track = kNaN;
  EXPECT_FALSE(k.valid(&why));
  k.track = 0.16;
  k.wheel_radius = {{0.04, 0.0}};  // only one wheel
  EXPECT_FALSE(k.valid(&why));
  EXPECT_EQ(why.rfind("wheel_radius", 0), 0u) << why;
  k.wheel_radius = {{0.04, 0.06}};  // a 50 % ratio is a typo
  EXPECT_FALSE(k.valid(&why));
  EXPECT_NE(why.find("ratio"), std::string::npos) << why;
  k.wheel_radius = {{0.0418, 0.0421}};
  EXPECT_TRUE(k.valid(&why)) << why;
  // Through the odometry's options, under calibration/.
  DiffDriveOdometryOptions o;
  o.calibration.track = 20.0;
  EXPECT_FALSE(o.valid(&why));
  EXPECT_EQ(why.rfind("calibration/track", 0), 0u) << why;
}

// A calibration file with the kinematic keys: read by readCalibration (so the bridge, the
// simulator and calibrate_wheels accept it), the keys named under the namespace in errors,
// and written back by calibrationToYaml.
TEST(KinematicCalibration, CalibrationFileTable) {
  const std::string text =
      "motor_polarity: [1, -1]\nslope_pos: [0.07, 0.06]\nwheel_radius: [0.0417, 0.0420]\ntrack: 0.1612\n";
  auto yp = mbot_common::YamlParams::fromString(text, "test");
  RobotCalibration cal;
  KinematicCalibration kin;
  std::string why;
  ASSERT_TRUE(readCalibration(yp, &cal, &why, "", &kin)) << why;
  EXPECT_TRUE(yp.unusedKeys().empty());
  EXPECT_DOUBLE_EQ(kin.wheel_radius[kLeft], 0.0417);
  EXPECT_DOUBLE_EQ(kin.wheel_radius[kRight], 0.0420);
  EXPECT_DOUBLE_EQ(kin.track, 0.1612);
  EXPECT_EQ(cal[kRight].motor_polarity, -1);
  // Without `kin` the table is the motor keys alone (the simulator's and lcm_to_bag's).
  auto yp2 = mbot_common::YamlParams::fromString(text, "test");
  RobotCalibration cal2;
  ASSERT_TRUE(readCalibration(yp2, &cal2, &why)) << why;
  EXPECT_EQ(yp2.unusedKeys().size(), 2u);
  // Round trip.
  auto back = mbot_common::YamlParams::fromString(calibrationToYaml(cal, "c", kin), "round trip");
  RobotCalibration cal3;
  KinematicCalibration kin3;
  ASSERT_TRUE(readCalibration(back, &cal3, &why, "", &kin3)) << why;
  EXPECT_NEAR(kin3.wheel_radius[kLeft], 0.0417, 1e-9);
  EXPECT_NEAR(kin3.track, 0.1612, 1e-9);
  // Uncalibrated: no kinematic keys written.
  EXPECT_EQ(calibrationToYaml(cal, "c").find("track"), std::string::npos);
  // A bad value names the key under the namespace.
  auto bad = mbot_common::YamlParams::fromString("calibration: {track: 0.0001, wheel_radius: [0.04, 2.0]}");
  EXPECT_FALSE(readCalibration(bad, &cal, &why, "calibration", &kin));
  EXPECT_EQ(why.rfind("calibration: wheel_radius", 0), 0u) << why;
}

// gyro_mode always: the gyro's heading on every step while it is healthy, even when it agrees
// with the encoders within gyro_threshold (where threshold mode keeps the encoders').
TEST(GyroAlways, UsesTheGyroOnEveryHealthyStep) {
  DiffDriveOdometryOptions o;
  o.gyro_mode = "always";
  ASSERT_TRUE(o.valid());
  DiffDriveOdometryOptions t;  // threshold, the default
  ASSERT_EQ(t.gyro_mode, "threshold");
  DiffDriveOdometry always(o), threshold(t);
  const double bias = 0.004;
  standStill(&always, 2.0, bias);
  standStill(&threshold, 2.0, bias);
  ASSERT_GE(always.biasSamples(), o.bias_min_samples);
  EXPECT_NEAR(always.gyroBias(), bias, 1e-7);  // the bias filter, 330 noiseless samples
  const double bias_left = bias - always.gyroBias();
  const double theta_rest = always.pose().theta;  // the filter's residual while it converged
  // A turn whose encoder rate is 5 % above the gyro's (0.05 rad/s at 1 rad/s: below the threshold).
  const double dt = 1.0 / 220.0;
  const double m = 2.0 * M_PI * 0.04185 / kTicks;
  const int d = 5;  // counts per step, opposite (~0.99 rad/s)
  const double enc_rate = 2.0 * d * m / 0.1557 / dt;
  const double true_rate = enc_rate / 1.05;
  int steps = 0;
  for (int i = 0; i < 200; ++i, ++steps) {
    const auto ra = always.update(-d, d, dt, true_rate + bias);
    const auto rt = threshold.update(-d, d, dt, true_rate + bias);
    ASSERT_TRUE(ra.used_gyro && ra.gyro_healthy);
    ASSERT_FALSE(rt.used_gyro);
  }
  EXPECT_NEAR(theta_rest, 0.0, 1e-6);
  EXPECT_NEAR(always.pose().theta, mbot_common::wrapAngle(theta_rest + steps * (true_rate + bias_left) * dt), 1e-9);
  EXPECT_NEAR(threshold.pose().theta, mbot_common::wrapAngle(steps * enc_rate * dt), 1e-9);
}

// Not healthy: no (finite) sample, or the bias not yet estimated at standstill -> encoders.
TEST(GyroAlways, FallsBackToTheEncodersWhenTheGyroIsNotHealthy) {
  DiffDriveOdometryOptions o;
  o.gyro_mode = "always";
  DiffDriveOdometry odo(o);
  // Moving from the start: no bias estimate yet.
  auto r = odo.update(-10, 10, 0.01, 0.3);
  EXPECT_TRUE(r.gyro_valid);
  EXPECT_FALSE(r.gyro_healthy);
  EXPECT_FALSE(r.used_gyro);
  // Still, but for fewer than bias_min_samples samples after bias_still_time.
  standStill(&odo, o.bias_still_time + 0.2, 0.0);
  EXPECT_GT(odo.biasSamples(), 0);
  EXPECT_LT(odo.biasSamples(), o.bias_min_samples);
  EXPECT_FALSE(odo.update(-10, 10, 0.01, 0.3).used_gyro);
  standStill(&odo, o.bias_still_time + 1.0, 0.0);
  ASSERT_GE(odo.biasSamples(), o.bias_min_samples);
  EXPECT_TRUE(odo.update(-10, 10, 0.01, 0.3).used_gyro);
  // A missing sample (NaN from the node: nothing within gyro_timeout).
  r = odo.update(-10, 10, 0.01, kNaN);
  EXPECT_FALSE(r.gyro_healthy);
  EXPECT_FALSE(r.used_gyro);
  EXPECT_NEAR(r.dtheta, 20 * 2.0 * M_PI * 0.04185 / kTicks / 0.1557, 1e-12);
  // use_gyro false: never.
  DiffDriveOdometryOptions off = o;
  off.use_gyro = false;
  DiffDriveOdometry enc(off);
  standStill(&enc, 3.0, 0.0);
  EXPECT_FALSE(enc.update(-10, 10, 0.01, 0.3).used_gyro);
}

// Without bias estimation the initial bias is trusted: healthy from the first sample.
TEST(GyroAlways, WithoutBiasEstimationTheInitialBiasIsTrusted) {
  DiffDriveOdometryOptions o;
  o.gyro_mode = "always";
  o.estimate_gyro_bias = false;
  o.initial_gyro_bias = 0.01;
  DiffDriveOdometry odo(o);
  const auto r = odo.update(0, 0, 0.01, 0.51);
  EXPECT_TRUE(r.used_gyro);
  EXPECT_NEAR(r.dtheta, 0.5 * 0.01, 1e-12);  // the gyro's, though the wheels are still
}

TEST(GyroAlways, ModeValidation) {
  DiffDriveOdometryOptions o;
  std::string why;
  o.gyro_mode = "sometimes";
  EXPECT_FALSE(o.valid(&why));
  EXPECT_EQ(why.rfind("gyro_mode", 0), 0u) << why;
  o.gyro_mode = "always";
  o.bias_min_samples = 0;
  EXPECT_FALSE(o.valid(&why));
  EXPECT_EQ(why.rfind("bias_min_samples", 0), 0u) << why;
}

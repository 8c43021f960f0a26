// The core of lcm_to_bag without ROS or LCM: REP 117 ranges, the lidar beams -> LaserScan geometry
// and its spacing errors, the ground-truth alignment, stamps, and the statistics' exit codes and
// warnings.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "mbot_bringup/lcm_import.h"

using namespace mbot_bringup;
using mbot_common::LaserScanData;

namespace {

constexpr int64_t kT0 = 1700000000000000;  // µs since the epoch
constexpr double kInf = std::numeric_limits<double>::infinity();

double wrap2pi(double a) {
  a = std::fmod(a, 2.0 * M_PI);
  return a < 0.0 ? a + 2.0 * M_PI : a;
}

struct Beams {
  std::vector<float> ranges, thetas;
  std::vector<int64_t> times;
};

/// n beams from `first` in steps of `step` [rad] (thetas in [0, 2 pi) as the MBot's driver gives
/// them), one every `dt_us` from kT0 + offset_us.
Beams beams(size_t n, double first, double step, int64_t dt_us, int64_t offset_us = 0) {
  Beams b;
  for (size_t i = 0; i < n; ++i) {
    b.ranges.push_back(1.0f + 0.01f * static_cast<float>(i));
    b.thetas.push_back(static_cast<float>(wrap2pi(first + static_cast<double>(i) * step)));
    b.times.push_back(kT0 + offset_us + static_cast<int64_t>(i) * dt_us);
  }
  return b;
}

bool convert(const Beams& b, const LcmImportOptions& o, LaserScanData* s, BeamSpacing* sp, std::string* why = nullptr) {
  return scanFromBeams(kT0, kT0, b.ranges, b.thetas, b.times, o, s, sp, why);
}

}  // namespace

TEST(Rep117, ZeroIsNoReturnNegativeIsErroneous) {
  EXPECT_EQ(rep117Range(0.0f), std::numeric_limits<float>::infinity());
  EXPECT_TRUE(std::isnan(rep117Range(-1.0f)));
  EXPECT_TRUE(std::isnan(rep117Range(-std::numeric_limits<float>::infinity())));
  EXPECT_TRUE(std::isnan(rep117Range(std::numeric_limits<float>::quiet_NaN())));
  EXPECT_EQ(rep117Range(std::numeric_limits<float>::infinity()), std::numeric_limits<float>::infinity());
  EXPECT_EQ(rep117Range(2.5f), 2.5f);
  EXPECT_EQ(rep117Range(0.05f), 0.05f);  // below range_min: kept, consumers drop it
}

TEST(ScanFromBeams, EvenCounterClockwiseRevolution) {
  const Beams b = beams(360, 0.0, 2.0 * M_PI / 360.0, 500);
  LaserScanData s;
  BeamSpacing sp;
  ASSERT_TRUE(convert(b, LcmImportOptions(), &s, &sp));
  EXPECT_DOUBLE_EQ(s.stamp, 1e-6 * kT0);
  EXPECT_NEAR(s.angle_min, 0.0, 1e-7);
  EXPECT_NEAR(s.angle_increment, 2.0 * M_PI / 360.0, 1e-7);
  EXPECT_NEAR(s.time_increment, 5e-4, 1e-12);
  EXPECT_NEAR(s.scan_time, 0.18, 1e-9);
  EXPECT_DOUBLE_EQ(s.range_min, 0.15);
  EXPECT_DOUBLE_EQ(s.range_max, 12.0);
  ASSERT_EQ(s.ranges.size(), 360u);
  EXPECT_FLOAT_EQ(s.ranges[10], 1.1f);
  EXPECT_TRUE(sp.even());
  EXPECT_EQ(sp.uneven_angle_beams, 0u);
  EXPECT_LT(sp.max_angle_error, 1e-5);
  EXPECT_EQ(sp.max_time_error, 0.0);
}

TEST(ScanFromBeams, ClockwiseSweepAcrossTheWrapKeepsTheOrderGiven) {
  // The MBot driver's thetas fall (clockwise) and wrap from 0 to 2 pi in the middle of the scan.
  const double step = 2.0 * M_PI / 180.0;
  const Beams b = beams(180, 0.3, -step, 1000);
  LaserScanData s;
  BeamSpacing sp;
  ASSERT_TRUE(convert(b, LcmImportOptions(), &s, &sp));
  EXPECT_NEAR(s.angle_min, 0.3, 1e-6);
  EXPECT_NEAR(s.angle_increment, -step, 1e-7);
  EXPECT_NEAR(s.time_increment, 1e-3, 1e-12);
  EXPECT_TRUE(sp.even());
  for (size_t i = 0; i < 180; ++i) {  // every beam where the log put it, in the order of its time
    EXPECT_NEAR(std::remainder(s.beamAngle(i) - b.thetas[i], 2.0 * M_PI), 0.0, 1e-5) << i;
    EXPECT_NEAR(s.beamTime(i), 1e-6 * b.times[i], 1e-6) << i;  // doubles near 1.7e9 s: 0.24 µs
  }
  // A first beam beyond pi is given in (-pi, pi].
  const Beams c = beams(10, 4.0, 0.1, 1000);
  ASSERT_TRUE(convert(c, LcmImportOptions(), &s, &sp));
  EXPECT_NEAR(s.angle_min, 4.0 - 2.0 * M_PI, 1e-6);
}

TEST(ScanFromBeams, UnevenAnglesAndTimesAreCounted) {
  const double step = 0.01;
  Beams b = beams(100, 1.0, step, 200);
  b.thetas[10] += static_cast<float>(0.6 * step);
  b.thetas[50] -= static_cast<float>(0.8 * step);
  b.times[70] += 150;  // 0.75 of a beam period
  LaserScanData s;
  BeamSpacing sp;
  ASSERT_TRUE(convert(b, LcmImportOptions(), &s, &sp));
  EXPECT_EQ(sp.uneven_angle_beams, 2u);
  EXPECT_EQ(sp.uneven_time_beams, 1u);
  EXPECT_FALSE(sp.even());
  EXPECT_NEAR(sp.max_angle_error, 0.8 * step, 1e-6);
  EXPECT_NEAR(sp.max_time_error, 150e-6, 1e-9);
  // The endpoints stay exact: the increments come from the first and last beam.
  EXPECT_NEAR(s.angle_increment, step, 1e-7);
  EXPECT_NEAR(s.time_increment, 200e-6, 1e-12);
  // A looser tolerance accepts them.
  LcmImportOptions loose;
  loose.uneven_tolerance = 0.9;
  ASSERT_TRUE(convert(b, loose, &s, &sp));
  EXPECT_TRUE(sp.even());
  // Integer µs rounding of the beam times is not unevenness.
  Beams r = beams(3, 0.0, step, 0);
  r.times = {kT0, kT0 + 1, kT0 + 1};
  ASSERT_TRUE(convert(r, LcmImportOptions(), &s, &sp));
  EXPECT_EQ(sp.uneven_time_beams, 0u);
}

TEST(ScanFromBeams, RangesFollowRep117) {
  Beams b = beams(4, 0.0, 0.1, 100);
  b.ranges = {0.0f, -2.0f, std::numeric_limits<float>::quiet_NaN(), 3.0f};
  LaserScanData s;
  BeamSpacing sp;
  ASSERT_TRUE(convert(b, LcmImportOptions(), &s, &sp));
  EXPECT_EQ(s.ranges[0], std::numeric_limits<float>::infinity());
  EXPECT_TRUE(std::isnan(s.ranges[1]));
  EXPECT_TRUE(std::isnan(s.ranges[2]));
  EXPECT_EQ(s.ranges[3], 3.0f);
  EXPECT_FALSE(s.validRange(0));
  EXPECT_TRUE(s.validRange(3));
}

TEST(ScanFromBeams, StampFromUtimeOrTheFirstBeam) {
  const Beams b = beams(5, 0.0, 0.1, 100, /*offset_us=*/-30000);  // the first beam 30 ms before utime
  LaserScanData s;
  BeamSpacing sp;
  LcmImportOptions o;
  ASSERT_TRUE(scanFromBeams(kT0 + 7, kT0, b.ranges, b.thetas, b.times, o, &s, &sp, nullptr));
  EXPECT_DOUBLE_EQ(s.stamp, 1e-6 * (kT0 + 7));
  o.scan_stamp = ScanStamp::kFirstBeam;
  ASSERT_TRUE(scanFromBeams(kT0 + 7, kT0, b.ranges, b.thetas, b.times, o, &s, &sp, nullptr));
  EXPECT_DOUBLE_EQ(s.stamp, 1e-6 * (kT0 + 7 - 30000));
}

TEST(ScanFromBeams, UnusableScansAreRefusedWithTheReason) {
  LaserScanData s;
  BeamSpacing sp;
  std::string why;
  Beams b = beams(5, 0.0, 0.1, 100);
  b.times.pop_back();
  EXPECT_FALSE(convert(b, LcmImportOptions(), &s, &sp, &why));
  EXPECT_NE(why.find("differ in length"), std::string::npos) << why;
  b = beams(5, 0.0, 0.1, 100);
  b.thetas[2] = std::numeric_limits<float>::quiet_NaN();
  EXPECT_FALSE(convert(b, LcmImportOptions(), &s, &sp, &why));
  EXPECT_NE(why.find("beam 2"), std::string::npos) << why;
  b = beams(5, 1.0, 0.0, 100);
  EXPECT_FALSE(convert(b, LcmImportOptions(), &s, &sp, &why));
  EXPECT_NE(why.find("span no angle"), std::string::npos) << why;
  // One beam or none is a scan (no increments).
  b = beams(1, 1.0, 0.1, 100);
  ASSERT_TRUE(convert(b, LcmImportOptions(), &s, &sp));
  EXPECT_EQ(s.angle_increment, 0.0);
  EXPECT_EQ(s.time_increment, 0.0);
  ASSERT_TRUE(convert(Beams(), LcmImportOptions(), &s, &sp));
  EXPECT_TRUE(s.ranges.empty());
}

TEST(GroundTruthAlignment, MovesTheFirstPoseOntoTheFirstOdometry) {
  const mbot_common::Pose2D odom0{1.0, 2.0, 0.5}, gt0{-3.0, 0.5, -1.0}, gt1{-2.0, 1.5, -0.7};
  const mbot_common::Pose2D t = groundTruthAlignment(odom0, gt0);
  const mbot_common::Pose2D a0 = mbot_common::compose(t, gt0), a1 = mbot_common::compose(t, gt1);
  EXPECT_NEAR(a0.x, 1.0, 1e-12);
  EXPECT_NEAR(a0.y, 2.0, 1e-12);
  EXPECT_NEAR(a0.theta, 0.5, 1e-12);
  const mbot_common::Pose2D before = mbot_common::between(gt0, gt1), after = mbot_common::between(a0, a1);
  EXPECT_NEAR(before.x, after.x, 1e-12);  // the motion in the robot's frame is unchanged
  EXPECT_NEAR(before.y, after.y, 1e-12);
  EXPECT_NEAR(before.theta, after.theta, 1e-12);
}

TEST(Stamps, MicrosecondsToSecondsAndNanoseconds) {
  uint32_t sec = 0, nsec = 0;
  ASSERT_TRUE(stampFromMicros(kT0 + 123456, &sec, &nsec));
  EXPECT_EQ(sec, 1700000000u);
  EXPECT_EQ(nsec, 123456000u);
  EXPECT_FALSE(stampFromMicros(0, &sec, &nsec));
  EXPECT_FALSE(stampFromMicros(-5, &sec, &nsec));
  EXPECT_FALSE(stampFromMicros(int64_t(1) << 62, &sec, &nsec));
}

TEST(Options, DefaultsAreValidAndBadValuesNamed) {
  LcmImportOptions o;
  std::string why;
  EXPECT_TRUE(o.valid(&why)) << why;
  EXPECT_EQ(o.calibration[0].encoder_polarity, 1);
  EXPECT_EQ(o.calibration[1].encoder_polarity, -1);
  o.uneven_tolerance = 0.0;
  EXPECT_FALSE(o.valid(&why));
  EXPECT_NE(why.find("--uneven-tolerance"), std::string::npos) << why;
  o = LcmImportOptions();
  o.range_max = 0.1;
  EXPECT_FALSE(o.valid(&why));
  EXPECT_NE(why.find("--range-max"), std::string::npos) << why;
  o = LcmImportOptions();
  o.ticks_per_rev = 0;
  EXPECT_FALSE(o.valid(&why));
  EXPECT_NE(why.find("--ticks-per-rev"), std::string::npos) << why;
  o = LcmImportOptions();
  o.calibration[0].encoder_polarity = 2;
  EXPECT_FALSE(o.valid(&why));
  EXPECT_NE(why.find("calibration"), std::string::npos) << why;
}

TEST(ImportStats, ExitCodes) {
  ImportStats s;
  EXPECT_EQ(exitCodeFor(s), kExitError);  // nothing read
  s.events = 10;
  s.channels["LIDAR"].type = "lidar_t";
  s.channels["MBOT_TIMESYNC"].events = 3;  // not converted
  EXPECT_EQ(exitCodeFor(s), kExitOk);
  s.damage.push_back({LogDamage::kTruncatedTail, 1000, 20, 10});
  EXPECT_TRUE(s.truncated());
  EXPECT_EQ(exitCodeFor(s), kExitOk);  // a cut-off last event is a warning
  ImportStats g = s;
  g.damage.insert(g.damage.begin(), {LogDamage::kGarbage, 500, 17, 4});
  EXPECT_EQ(exitCodeFor(g), kExitPartial);
  ImportStats b = s;
  b.damage = {{LogDamage::kUnreadable, 500, 60, 4}};
  EXPECT_EQ(exitCodeFor(b), kExitPartial);
  ImportStats u = s;
  u.damage.clear();
  u.channels["LIDAR"].undecodable = 1;
  EXPECT_EQ(exitCodeFor(u), kExitPartial);
}

TEST(ImportStats, UnevenBeamsAreOneWarningWithCounts) {
  ImportStats s;
  s.events = 3;
  BeamSpacing even, angle, time;
  angle.uneven_angle_beams = 2;
  angle.max_angle_error = 0.01;
  time.uneven_time_beams = 1;
  time.max_time_error = 3e-4;
  s.addScanSpacing(even, -100);
  s.addScanSpacing(angle, 0);
  s.addScanSpacing(time, 250);
  EXPECT_EQ(s.scans, 3u);
  EXPECT_EQ(s.uneven_scans, 2u);
  EXPECT_EQ(s.min_first_beam_offset_us, -100);
  EXPECT_EQ(s.max_first_beam_offset_us, 250);
  size_t lidar_lines = 0;
  for (const std::string& w : warnings(s)) {
    if (w.find("unevenly spaced") == std::string::npos) continue;
    ++lidar_lines;
    EXPECT_NE(w.find("2 of 3 scans"), std::string::npos) << w;
    EXPECT_NE(w.find("angle: 1 scans, 2 beams, up to 0.573 deg"), std::string::npos) << w;
    EXPECT_NE(w.find("time: 1 scans, 1 beams, up to 0.300 ms"), std::string::npos) << w;
  }
  EXPECT_EQ(lidar_lines, 1u);
  ImportStats e;
  e.addScanSpacing(even, 0);
  for (const std::string& w : warnings(e)) EXPECT_EQ(w.find("unevenly"), std::string::npos) << w;
}

TEST(ImportStats, SummaryAndWarningsNameChannelsDamageAndOffsets) {
  ImportStats s;
  s.input = "in.log";
  s.output = "out.bag";
  s.file_size = 5000;
  s.events = 12;
  s.first_log_us = kT0;
  s.last_log_us = kT0 + 2500000;
  ChannelStats& odom = s.channels["MBOT_ODOMETRY"];
  odom.type = "pose2D_t";
  odom.topic = "/odom";
  odom.events = 5;
  odom.written = 4;
  odom.dropped = 1;
  odom.first_problem = "event 3: non-finite pose";
  odom.first_stamp_us = kT0;
  odom.last_stamp_us = kT0 + 2000000;
  ChannelStats& enc = s.channels["MBOT_ENCODERS"];
  enc.type = "mbot_encoders_t";
  enc.topic = "/wheel_state";
  enc.events = enc.written = 2;
  enc.first_offset_us = -int64_t(1700000000) * 1000000;  // the Pico's clock since boot
  s.channels["MBOT_TIMESYNC"].events = 5;
  s.damage.push_back({LogDamage::kTruncatedTail, 4980, 20, 12});
  const std::string sum = formatSummary(s);
  EXPECT_NE(sum.find("in.log -> out.bag: 12 events read, 6 messages written"), std::string::npos) << sum;
  EXPECT_NE(sum.find("(2.500 s)"), std::string::npos) << sum;
  EXPECT_NE(sum.find("MBOT_ODOMETRY"), std::string::npos) << sum;
  EXPECT_NE(sum.find("/odom"), std::string::npos) << sum;
  EXPECT_NE(sum.find("skipped channels (not converted): MBOT_TIMESYNC (5)"), std::string::npos) << sum;
  EXPECT_NE(sum.find("truncated tail at byte 4980"), std::string::npos) << sum;
  const auto w = warnings(s);
  auto has = [&w](const std::string& text) {
    for (const auto& l : w) {
      if (l.find(text) != std::string::npos) return true;
    }
    return false;
  };
  EXPECT_TRUE(has("MBOT_TIMESYNC (5 events)"));
  EXPECT_TRUE(has("truncated: stopped at byte 4980 of 5000 after 12 valid events"));
  EXPECT_TRUE(has("MBOT_ODOMETRY: 1 of 5 messages dropped (first: event 3: non-finite pose)"));
  EXPECT_TRUE(has("MBOT_ENCODERS: the stamps are 1700000000.000 s behind the log time"));
  EXPECT_FALSE(has("MBOT_ODOMETRY: the stamps"));
  s.stamps_from_log = true;  // --stamps log: the message's utime is not used
  for (const auto& l : warnings(s)) EXPECT_EQ(l.find("the stamps are"), std::string::npos) << l;
}

// The whole simulated robot: driving, the virtual firmware, wiring, lidar skew, determinism.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <vector>

#include "mbot_sim/simulator.h"

using namespace mbot_sim;
using mbot_common::Pose2D;
using mbot_common::wrapAngle;

namespace {

// Drives `v`, `w` for `seconds`, re-sending the command every 0.1 s (as a controller does).
void drive(Simulator* sim, double v, double w, double seconds, SimOutputs* out) {
  const double end = sim->time() + seconds;
  while (sim->time() < end - 1e-9) {
    sim->commandVelocity(v, w);
    sim->advance(std::min(0.1, end - sim->time()), out);
  }
}

double encoderYawRate(const WheelStateSample& s, double r, double track) {
  return (s.velocity[1] - s.velocity[0]) * r / track;
}

// The firmware's calibration set to the true motors (what a perfect calibration finds).
void calibrateToTruth(SimulatorOptions* o) {
  for (int i = 0; i < 2; ++i) {
    o->calibration[i].slope_pos = o->truth.motor[i].slope_pos;
    o->calibration[i].intercept_pos = o->truth.motor[i].intercept_pos;
    o->calibration[i].slope_neg = o->truth.motor[i].slope_neg;
    o->calibration[i].intercept_neg = o->truth.motor[i].intercept_neg;
  }
}

}  // namespace

TEST(Simulator, StraightDriveMatchesTheCommandAndSlips) {
  SimulatorOptions o;
  calibrateToTruth(&o);
  Simulator sim(o, makeBuiltinWorld("empty", 0.01));
  SimOutputs out;
  drive(&sim, 0.2, 0.0, 5.0, &out);
  drive(&sim, 0.0, 0.0, 1.0, &out);  // measured standing still
  const double dist = std::hypot(sim.pose().x, sim.pose().y);
  EXPECT_NEAR(dist, 1.0, 0.05);          // 5 % of the commanded 1 m
  std::printf("straight 1 m: drove %.4f m\n", dist);
  EXPECT_NEAR(sim.pose().theta, 0.0, 0.05);
  // With the report's calibration (5-8 % off the true motors) the feedforward is wrong and the
  // report's small integral gain corrects it slowly: the robot curves much more.
  Simulator miscal(SimulatorOptions(), makeBuiltinWorld("empty", 0.01));
  SimOutputs out2;
  drive(&miscal, 0.2, 0.0, 5.0, &out2);
  EXPECT_GT(std::abs(miscal.pose().theta), 3.0 * std::abs(sim.pose().theta) + 0.05);
  std::printf("straight 1 m: heading %.4f rad calibrated, %.4f rad with the report's calibration\n",
              sim.pose().theta, miscal.pose().theta);
  // Encoders see the wheels' rotation, not the ground motion: with slip and the true radii,
  // nominal-radius encoder odometry overestimates the distance a little.
  const auto ticks = sim.reportedTicks();
  const double enc = 0.5 * (ticks[0] + ticks[1]) * 2.0 * M_PI / 3744.0 * 0.04185;
  EXPECT_GT(enc, sim.pose().x * 1.003);
  EXPECT_LT(enc, sim.pose().x * 1.10);
  // Wheel state: velocity from the encoder deltas, at the firmware rate.
  ASSERT_GT(out.wheel_states.size(), 1000u);
  EXPECT_NEAR(out.wheel_states.size() / 6.0, 220.0, 1.0);
  for (const auto& s : out.wheel_states) {
    for (int i = 0; i < 2; ++i) {
      ASSERT_NEAR(s.velocity[i], s.delta_ticks[i] * 2.0 * M_PI / 3744.0 / s.delta_time, 1e-9);
    }
  }
  const auto& cruise = out.wheel_states[4 * 220];  // t = 4 s
  EXPECT_NEAR(cruise.command_velocity[0], 0.2 / 0.04185, 0.5);
  EXPECT_NEAR(0.5 * (cruise.velocity[0] + cruise.velocity[1]) * 0.04185, 0.2, 0.03);
  EXPECT_GT(cruise.pwm[0], 0.3);
  EXPECT_EQ(out.wheel_states.back().ticks[0], ticks[0]);
}

TEST(Simulator, SpinInPlaceMatchesTheCommand) {
  SimulatorOptions o;
  Simulator sim(o, makeBuiltinWorld("empty", 0.01));
  SimOutputs out;
  drive(&sim, 0.0, 1.0, 3.0, &out);
  drive(&sim, 0.0, 0.0, 1.0, &out);
  // Heading turned by 3 rad (wrapped) within 5 %; the robot stays on the spot.
  double turned = 0.0;
  double prev = 0.0;
  for (const auto& g : out.ground_truth) {
    turned += wrapAngle(g.pose.theta - prev);
    prev = g.pose.theta;
  }
  EXPECT_NEAR(turned, 3.0, 0.15);
  std::printf("spin 3 rad: turned %.4f rad\n", turned);
  EXPECT_LT(std::hypot(sim.pose().x, sim.pose().y), 0.03);
  // With the effective track 3 % wider than nominal, encoders overestimate the turn.
  double enc_turn = 0.0;
  for (const auto& s : out.wheel_states) enc_turn += encoderYawRate(s, 0.04185, 0.1557) * s.delta_time;
  EXPECT_GT(enc_turn, turned * 1.01);
  // The gyro sees the true rate plus its bias.
  double gyro_turn = 0.0;
  for (const auto& s : out.imu) gyro_turn += s.gyro[2] * 0.005;
  EXPECT_NEAR(gyro_turn, turned, 0.05);
}

TEST(Simulator, StopsAfterTheCommandTimeoutAndHandlesBadCommands) {
  SimulatorOptions o;
  Simulator sim(o, makeBuiltinWorld("empty", 0.01));
  SimOutputs out;
  EXPECT_EQ(sim.commandVelocity(0.2, 0.0), CommandResult::kAccepted);
  sim.advance(0.45, &out);
  EXPECT_GT(sim.forwardSpeed(), 0.1);
  sim.advance(0.6, &out);  // 1.05 s after the only command: stopped
  EXPECT_NEAR(sim.forwardSpeed(), 0.0, 1e-6);
  EXPECT_EQ(out.wheel_states.back().pwm[0], 0.0);
  const Pose2D stopped = sim.pose();
  // NaN / Inf are ignored: nothing moves.
  EXPECT_EQ(sim.commandVelocity(std::nan(""), 0.0), CommandResult::kRejected);
  EXPECT_EQ(sim.commandVelocity(0.1, std::numeric_limits<double>::infinity()), CommandResult::kRejected);
  EXPECT_EQ(sim.commandPwm(std::nan(""), 0.2), CommandResult::kRejected);
  sim.advance(0.5, &out);
  EXPECT_DOUBLE_EQ(sim.pose().x, stopped.x);
  // Huge values are clamped to max_linear.
  EXPECT_EQ(sim.commandVelocity(1e9, 0.0), CommandResult::kClamped);
  sim.advance(0.3, &out);
  EXPECT_GT(sim.forwardSpeed(), 0.3);
  EXPECT_TRUE(std::isfinite(sim.pose().x));
  EXPECT_EQ(sim.commandPwm(3.0, -3.0), CommandResult::kClamped);
  out.clear();
  sim.advance(0.1, &out);
  EXPECT_DOUBLE_EQ(out.wheel_states.back().pwm[0], 1.0);
  EXPECT_DOUBLE_EQ(out.wheel_states.back().pwm[1], -1.0);
}

TEST(Simulator, PwmModeAndWiringLetACalibrationFindPolarities) {
  SimulatorOptions o;
  o.truth.motor[0].speed_noise = o.truth.motor[1].speed_noise = 0.0;
  {
    Simulator sim(o, makeBuiltinWorld("empty", 0.01));
    SimOutputs out;
    for (int i = 0; i < 10; ++i) {
      sim.commandPwm(0.4, 0.4);
      sim.advance(0.1, &out);
    }
    EXPECT_TRUE(sim.pwmMode());
    const auto& truth = o.truth.motor;
    EXPECT_NEAR(sim.wheelSpeeds()[0], (0.4 - truth[0].intercept_pos) / truth[0].slope_pos, 1e-3);
    EXPECT_NEAR(sim.wheelSpeeds()[1], (0.4 - truth[1].intercept_pos) / truth[1].slope_pos, 1e-3);
    EXPECT_DOUBLE_EQ(out.wheel_states.back().command_velocity[0], 0.0);
    EXPECT_DOUBLE_EQ(out.wheel_states.back().pwm[1], 0.4);
    sim.commandVelocity(0.1, 0.0);  // back to velocity mode
    EXPECT_FALSE(sim.pwmMode());
  }
  // Right motor wired backwards and the calibration does not know: the robot turns right and
  // the right encoder counts backwards.
  o.truth.motor_wiring = {{1, -1}};
  {
    Simulator sim(o, makeBuiltinWorld("empty", 0.01));
    SimOutputs out;
    for (int i = 0; i < 10; ++i) {
      sim.commandPwm(0.3, 0.3);
      sim.advance(0.1, &out);
    }
    EXPECT_LT(sim.pose().theta, -0.5);
    EXPECT_LT(sim.reportedTicks()[1], -500);
  }
  // The calibration's motor_polarity undoes it; encoder wiring needs encoder_polarity.
  o.calibration[1].motor_polarity = -1;
  o.truth.encoder_wiring = {{-1, 1}};
  {
    Simulator sim(o, makeBuiltinWorld("empty", 0.01));
    SimOutputs out;
    for (int i = 0; i < 10; ++i) {
      sim.commandPwm(0.3, 0.3);
      sim.advance(0.1, &out);
    }
    EXPECT_NEAR(sim.pose().theta, 0.0, 0.2);
    EXPECT_GT(sim.pose().x, 0.1);
    EXPECT_LT(sim.reportedTicks()[0], -500);  // encoder_polarity still 1: left counts backwards
    EXPECT_GT(sim.reportedTicks()[1], 500);
  }
}

TEST(Simulator, LidarBeamsAreTimedAndSkewedWhileTurning) {
  SimulatorOptions o;
  o.lidar.range_noise = 0.0;
  o.lidar.dropout_probability = 0.0;
  Simulator sim(o, makeBuiltinWorld("convex", 0.01));
  SimOutputs out;
  drive(&sim, 0.0, 2.0, 1.5, &out);
  ASSERT_GE(out.scans.size(), 11u);
  const double dt = 1.0 / (8.0 * 360.0);
  for (size_t i = 0; i < out.scans.size(); ++i) {
    EXPECT_NEAR(out.scans[i].stamp, i / 8.0, 1e-9);
    EXPECT_DOUBLE_EQ(out.scans[i].time_increment, dt);
    EXPECT_DOUBLE_EQ(out.scans[i].scan_time, 0.125);
    ASSERT_EQ(out.scans[i].ranges.size(), 360u);
  }
  // Scan 8 starts at t = 1.0 s, when ground truth also has a sample: same pose.
  const LidarScan& s = out.scans[8];
  const GroundTruthSample* at = nullptr;
  for (const auto& g : out.ground_truth) if (std::abs(g.stamp - 1.0) < 1e-12) at = &g;
  ASSERT_NE(at, nullptr);
  EXPECT_DOUBLE_EQ(s.beam_poses[0].theta, at->pose.theta);
  // Each beam's pose advanced by the yaw rate over its own time offset.
  const double rate = sim.yawRate();
  EXPECT_NEAR(rate, 2.0, 0.2);
  const double span = wrapAngle(s.beam_poses[359].theta - s.beam_poses[0].theta);
  EXPECT_NEAR(span, rate * 359 * dt, 0.03);
  // Each range is the ray cast from the pose of its own instant, not from the scan's start.
  LidarModel model(o.lidar, 0, 0);
  int skewed = 0;
  for (int k = 0; k < 360; ++k) {
    const double own = model.trueRange(sim.world(), s.beam_poses[k], k);
    const double from_start = model.trueRange(sim.world(), s.beam_poses[0], k);
    if (std::isinf(own)) {
      EXPECT_TRUE(std::isinf(s.ranges[k]));
      continue;
    }
    EXPECT_NEAR(s.ranges[k], own, 1e-5) << "beam " << k;
    if (std::abs(own - from_start) > 0.02) ++skewed;
  }
  EXPECT_GT(skewed, 60);  // the revolution turns 0.25 rad: many beams see other wall points
}

TEST(Simulator, ScansHaveDropoutsAsPositiveInfinity) {
  SimulatorOptions o;
  Simulator sim(o, makeBuiltinWorld("maze", 0.01));
  SimOutputs out;
  sim.advance(1.0, &out);
  ASSERT_EQ(out.scans.size(), 8u);
  int inf = 0, finite = 0;
  for (const auto& s : out.scans) {
    for (float r : s.ranges) {
      ASSERT_FALSE(std::isnan(r));
      if (std::isinf(r)) {
        EXPECT_GT(r, 0.0f);
        ++inf;
      } else {
        EXPECT_GE(r, 0.15f);
        EXPECT_LE(r, 12.0f);
        ++finite;
      }
    }
  }
  // In the closed maze every beam hits a wall, so the +Inf are the 2 % dropouts.
  EXPECT_NEAR(static_cast<double>(inf) / (inf + finite), 0.02, 0.01);
}

TEST(Simulator, SameSeedSameOutputDifferentSeedDifferent) {
  auto run = [](unsigned seed) {
    SimulatorOptions o;
    o.seed = seed;
    Simulator sim(o, makeBuiltinWorld("maze", 0.01));
    SimOutputs out;
    drive(&sim, 0.15, 0.5, 2.0, &out);
    return out;
  };
  const SimOutputs a = run(11), b = run(11), c = run(12);
  ASSERT_EQ(a.scans.size(), b.scans.size());
  ASSERT_EQ(a.wheel_states.size(), b.wheel_states.size());
  ASSERT_EQ(a.imu.size(), b.imu.size());
  for (size_t i = 0; i < a.scans.size(); ++i) EXPECT_EQ(a.scans[i].ranges, b.scans[i].ranges);
  for (size_t i = 0; i < a.wheel_states.size(); ++i) {
    EXPECT_EQ(a.wheel_states[i].ticks, b.wheel_states[i].ticks);
    EXPECT_EQ(a.wheel_states[i].pwm, b.wheel_states[i].pwm);
  }
  for (size_t i = 0; i < a.imu.size(); ++i) EXPECT_EQ(a.imu[i].gyro, b.imu[i].gyro);
  EXPECT_EQ(a.ground_truth.back().pose.x, b.ground_truth.back().pose.x);
  EXPECT_NE(a.ground_truth.back().pose.x, c.ground_truth.back().pose.x);
  EXPECT_NE(a.scans.back().ranges, c.scans.back().ranges);
}

TEST(Simulator, StopsAtWallsAndFlagsTheCollision) {
  SimulatorOptions o;
  Simulator sim(o, makeBuiltinWorld("empty", 0.01));
  SimOutputs out;
  drive(&sim, 0.3, 0.0, 12.0, &out);  // the east wall's face is at x = 2.475
  EXPECT_LE(sim.pose().x, 2.475 - 0.1 + 0.011);
  EXPECT_GT(sim.pose().x, 2.475 - 0.1 - 0.02);
  EXPECT_TRUE(sim.collided());
  EXPECT_TRUE(out.ground_truth.back().collided);
  EXPECT_GE(sim.collisionCount(), 1u);
  // Without collision the robot drives through.
  o.truth.collision = false;
  Simulator ghost(o, makeBuiltinWorld("empty", 0.01));
  drive(&ghost, 0.3, 0.0, 12.0, &out);
  EXPECT_GT(ghost.pose().x, 3.0);
}

TEST(Simulator, RejectsInvalidOptionsAndABlockedStart) {
  SimulatorOptions o;
  o.physics_rate = 10.0;
  EXPECT_THROW(Simulator(o, makeBuiltinWorld("empty", 0.05)), std::invalid_argument);
  SimulatorOptions p;
  p.truth.motor[1].slope_pos = -1.0;
  EXPECT_THROW(Simulator(p, makeBuiltinWorld("empty", 0.05)), std::invalid_argument);
  SimulatorOptions q;
  q.start = Pose2D{2.5, 0.0, 0.0};  // on the east wall
  EXPECT_THROW(Simulator(q, makeBuiltinWorld("empty", 0.05)), std::invalid_argument);
  SimulatorOptions r;
  r.calibration[0].motor_polarity = 3;
  std::string why;
  EXPECT_FALSE(r.valid(&why));
  EXPECT_NE(why.find("motor_polarity"), std::string::npos) << why;
}

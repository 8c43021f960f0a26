#include "mbot_sim/simulator.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <sstream>
#include <stdexcept>

namespace mbot_sim {
using mbot_common::Pose2D;

namespace {

// Independent seed for noise source `id` (one generator per source).
unsigned sourceSeed(unsigned seed, unsigned id) {
  std::seed_seq seq{seed, id, 0x6d626f74u};
  unsigned out[1];
  seq.generate(out, out + 1);
  return out[0];
}

enum SeedId : unsigned {
  kSeedMotorLeft = 1,
  kSeedMotorRight,
  kSeedSlipLeft,
  kSeedSlipRight,
  kSeedImu,
  kSeedLidarNoise,
  kSeedLidarDropout
};

bool finiteIn(double x, double lo, double hi) { return std::isfinite(x) && x >= lo && x <= hi; }

}  // namespace

std::array<MotorModelOptions, 2> defaultMotorTruth() {
  std::array<MotorModelOptions, 2> m;
  m[0].slope_pos = 0.072;      // calibration 0.068 (+5.9 %)
  m[0].intercept_pos = 0.054;  // 0.050 (+8.0 %)
  m[0].slope_neg = 0.061;      // 0.064 (-4.7 %)
  m[0].intercept_neg = -0.060; // -0.065 (-7.7 %)
  m[1].slope_pos = 0.060;      // 0.063 (-4.8 %)
  m[1].intercept_pos = 0.052;  // 0.056 (-7.1 %)
  m[1].slope_neg = 0.074;      // 0.070 (+5.7 %)
  m[1].intercept_neg = -0.052; // -0.048 (+8.3 %)
  return m;
}

bool RobotTruthOptions::valid(std::string* why) const {
  static const char* kWheel[2] = {"left", "right"};
  std::ostringstream msg;
  std::string w;
  for (int i = 0; i < 2 && msg.tellp() == 0; ++i) {
    if (!finiteIn(wheel_radius[i], 0.005, 0.5)) {
      msg << "wheel_radius (" << kWheel[i] << ") must be in [0.005, 0.5] m, got " << wheel_radius[i];
    } else if (motor_wiring[i] != 1 && motor_wiring[i] != -1) {
      msg << "motor_wiring (" << kWheel[i] << ") must be 1 or -1, got " << motor_wiring[i];
    } else if (encoder_wiring[i] != 1 && encoder_wiring[i] != -1) {
      msg << "encoder_wiring (" << kWheel[i] << ") must be 1 or -1, got " << encoder_wiring[i];
    } else if (!motor[i].valid(&w)) {
      msg << "motor (" << kWheel[i] << "): " << w;
    }
  }
  if (msg.tellp() == 0) {
    if (!finiteIn(track, 0.01, 2.0)) {
      msg << "track must be in [0.01, 2] m, got " << track;
    } else if (!(ticks_per_rev >= 1 && ticks_per_rev <= 10000000)) {
      msg << "ticks_per_rev must be in [1, 1e7], got " << ticks_per_rev;
    } else if (!slip.valid(&w)) {
      msg << "slip: " << w;
    } else if (!finiteIn(robot_radius, 0.0, 1.0)) {
      msg << "robot_radius must be in [0, 1] m, got " << robot_radius;
    } else {
      return true;
    }
  }
  if (why) *why = msg.str();
  return false;
}

bool SimulatorOptions::valid(std::string* why) const {
  std::ostringstream msg;
  std::string w;
  if (seed < 0) {
    msg << "seed must be >= 0, got " << seed;
  } else if (!finiteIn(physics_rate, 100.0, 100000.0)) {
    msg << "physics_rate must be in [100, 100000] Hz, got " << physics_rate;
  } else if (!finiteIn(firmware_rate, 1.0, 10000.0)) {
    msg << "firmware_rate must be in [1, 10000] Hz, got " << firmware_rate;
  } else if (!finiteIn(ground_truth_rate, 1.0, 10000.0)) {
    msg << "ground_truth_rate must be in [1, 10000] Hz, got " << ground_truth_rate;
  } else if (!(finiteIn(cmd_timeout, 0.0, 60.0) && cmd_timeout > 0.0)) {
    msg << "cmd_timeout must be in (0, 60] s, got " << cmd_timeout;
  } else if (!(finiteIn(max_linear, 0.0, 10.0) && max_linear > 0.0)) {
    msg << "max_linear must be in (0, 10] m/s, got " << max_linear;
  } else if (!(finiteIn(max_angular, 0.0, 100.0) && max_angular > 0.0)) {
    msg << "max_angular must be in (0, 100] rad/s, got " << max_angular;
  } else if (!(std::isfinite(start.x) && std::isfinite(start.y) && std::isfinite(start.theta))) {
    msg << "the start pose must be finite";
  } else if (!truth.valid(&w)) {
    msg << "motor_truth: " << w;
  } else if (!imu.valid(&w)) {
    msg << "imu: " << w;
  } else if (!lidar.valid(&w)) {
    msg << "lidar: " << w;
  } else if (!controller.valid(&w)) {
    msg << "controller: " << w;
  } else if (!mbot_firmware_bridge::calibrationValid(calibration, &w)) {
    msg << "calibration: " << w;
  } else {
    return true;
  }
  if (why) *why = msg.str();
  return false;
}

Simulator::Simulator(const SimulatorOptions& opts, GridWorld world)
    : opts_(opts),
      world_(std::move(world)),
      pose_(opts.start),
      motor_{{MotorModel(opts.truth.motor[0], sourceSeed(opts.seed, kSeedMotorLeft)),
              MotorModel(opts.truth.motor[1], sourceSeed(opts.seed, kSeedMotorRight))}},
      slip_{{WheelSlip(opts.truth.slip, sourceSeed(opts.seed, kSeedSlipLeft)),
             WheelSlip(opts.truth.slip, sourceSeed(opts.seed, kSeedSlipRight))}},
      encoder_{{Encoder(opts.truth.ticks_per_rev), Encoder(opts.truth.ticks_per_rev)}},
      imu_(opts.imu, sourceSeed(opts.seed, kSeedImu), opts.start.theta),
      lidar_(opts.lidar, sourceSeed(opts.seed, kSeedLidarNoise), sourceSeed(opts.seed, kSeedLidarDropout)),
      controller_(opts.controller, opts.calibration) {
  std::string why;
  if (!opts_.valid(&why)) throw std::invalid_argument("simulator options: " + why);
  pose_.theta = mbot_common::wrapAngle(pose_.theta);
  if (opts_.truth.collision && world_.clearance(pose_.x, pose_.y) < opts_.truth.robot_radius) {
    std::ostringstream msg;
    msg << "start pose (" << pose_.x << ", " << pose_.y << ") is within robot_radius "
        << opts_.truth.robot_radius << " m of a wall in world '" << world_.name() << "'";
    throw std::invalid_argument(msg.str());
  }
  rate_[kPhysics] = opts_.physics_rate;
  rate_[kFirmware] = opts_.firmware_rate;
  rate_[kImu] = opts_.imu.rate;
  rate_[kBeam] = opts_.lidar.rate * opts_.lidar.beams;
  rate_[kTruth] = opts_.ground_truth_rate;
  next_index_ = {{0, 1, 1, 0, 0}};
}

int64_t Simulator::eventTime(int source, int64_t index) const {
  return static_cast<int64_t>(std::llround(static_cast<double>(index) * 1e9 / rate_[source]));
}

int64_t Simulator::physicsStepNs() const {
  return static_cast<int64_t>(std::llround(1e9 / opts_.physics_rate));
}

std::array<int64_t, 2> Simulator::reportedTicks() const {
  std::array<int64_t, 2> t{};
  for (int i = 0; i < 2; ++i) {
    t[i] = static_cast<int64_t>(opts_.calibration[i].encoder_polarity) * opts_.truth.encoder_wiring[i] *
           encoder_[i].counts();
  }
  return t;
}

CommandResult Simulator::commandVelocity(double v, double w) {
  if (!std::isfinite(v) || !std::isfinite(w)) return CommandResult::kRejected;
  const double cv = std::max(-opts_.max_linear, std::min(opts_.max_linear, v));
  const double cw = std::max(-opts_.max_angular, std::min(opts_.max_angular, w));
  cmd_v_ = cv;
  cmd_w_ = cw;
  pwm_mode_ = false;
  have_cmd_ = true;
  cmd_ns_ = now_ns_;
  return (cv != v || cw != w) ? CommandResult::kClamped : CommandResult::kAccepted;
}

CommandResult Simulator::commandPwm(double left, double right) {
  if (!std::isfinite(left) || !std::isfinite(right)) return CommandResult::kRejected;
  cmd_pwm_ = {{std::max(-1.0, std::min(1.0, left)), std::max(-1.0, std::min(1.0, right))}};
  pwm_mode_ = true;
  have_cmd_ = true;
  cmd_ns_ = now_ns_;
  return (cmd_pwm_[0] != left || cmd_pwm_[1] != right) ? CommandResult::kClamped
                                                       : CommandResult::kAccepted;
}

void Simulator::advance(double duration, SimOutputs* out) {
  advanceTo(now_ns_ + static_cast<int64_t>(std::llround(duration * 1e9)), out);
}

void Simulator::advanceTo(int64_t target_ns, SimOutputs* out) {
  while (true) {
    int source = -1;
    int64_t t_next = std::numeric_limits<int64_t>::max();
    for (int s = 0; s < kNumSources; ++s) {
      if (s == kBeam && !opts_.lidar_enabled) continue;
      const int64_t t = eventTime(s, next_index_[s]);
      if (t < t_next) {  // ties: the lower source first (physics, firmware, IMU, beam, truth)
        t_next = t;
        source = s;
      }
    }
    if (t_next > target_ns) {
      if (target_ns > now_ns_) {
        integrate((target_ns - now_ns_) * 1e-9);
        now_ns_ = target_ns;
      }
      return;
    }
    if (t_next > now_ns_) {
      integrate((t_next - now_ns_) * 1e-9);
      now_ns_ = t_next;
    }
    switch (source) {
      case kPhysics: {
        const double dt = 1.0 / opts_.physics_rate;
        for (int i = 0; i < 2; ++i) {
          motor_[i].drawNoise(dt);
          slip_[i].drawNoise(dt);
        }
        break;
      }
      case kFirmware: firmwareStep(out); break;
      case kImu: imuStep(out); break;
      case kBeam: beamStep(out); break;
      case kTruth: truthStep(out); break;
      default: break;
    }
    ++next_index_[source];
  }
}

void Simulator::integrate(double dt) {
  if (!(dt > 0.0)) return;
  const auto& t = opts_.truth;
  std::array<double, 2> surface{}, accel{};
  for (int i = 0; i < 2; ++i) {
    accel[i] = motor_[i].acceleration() * t.wheel_radius[i];
    const double dangle = motor_[i].integrate(physical_duty_[i], dt);
    encoder_[i].rotate(dangle);
    surface[i] = t.wheel_radius[i] * dangle / dt;
  }
  const double wheel_yaw_rate = (surface[1] - surface[0]) / t.track;
  std::array<double, 2> ground{};
  for (int i = 0; i < 2; ++i) ground[i] = surface[i] * (1.0 - slip_[i].slip(accel[i], wheel_yaw_rate));
  double v = 0.5 * (ground[0] + ground[1]);
  double w = (ground[1] - ground[0]) / t.track;
  const Pose2D next = mbot_common::integrateArc(pose_, v * dt, w * dt);
  if (t.collision) {
    const double c_new = world_.clearance(next.x, next.y);
    const double c_old = world_.clearance(pose_.x, pose_.y);
    const bool blocked = c_new < t.robot_radius && c_new < c_old;
    if (blocked) {
      // Translation into the wall is stopped; the wheels keep turning (and slipping).
      if (!collided_) ++collision_count_;
      collided_ = true;
      pose_.theta = next.theta;
      v = 0.0;
    } else {
      pose_ = next;
      collided_ = c_new < t.robot_radius;
    }
  } else {
    pose_ = next;
  }
  v_ = v;
  w_ = w;
}

void Simulator::firmwareStep(SimOutputs* out) {
  WheelStateSample s;
  s.stamp = time();
  const double dt = (now_ns_ - last_fw_ns_) * 1e-9;
  s.delta_time = dt;
  const auto ticks = reportedTicks();
  const double rad_per_tick = 2.0 * M_PI / opts_.truth.ticks_per_rev;
  std::array<double, 2> measured{};
  for (int i = 0; i < 2; ++i) {
    s.ticks[i] = ticks[i];
    s.delta_ticks[i] = static_cast<int32_t>(ticks[i] - last_fw_ticks_[i]);
    measured[i] = dt > 0.0 ? s.delta_ticks[i] * rad_per_tick / dt : 0.0;
    s.velocity[i] = measured[i];
  }
  last_fw_ticks_ = ticks;
  last_fw_ns_ = now_ns_;

  const bool active =
      have_cmd_ && (now_ns_ - cmd_ns_) <= static_cast<int64_t>(std::llround(opts_.cmd_timeout * 1e9));
  std::array<double, 2> duty{{0.0, 0.0}};
  if (!active) {
    controller_.update(0.0, 0.0, measured, last_gyro_z_, dt);  // stops and resets the PIDs
    s.command_velocity = {{0.0, 0.0}};
  } else if (pwm_mode_) {
    controller_.reset();
    duty = cmd_pwm_;
    s.command_velocity = {{0.0, 0.0}};
  } else {
    duty = controller_.update(cmd_v_, cmd_w_, measured, last_gyro_z_, dt);
    s.command_velocity = controller_.wheelTargets();
  }
  for (int i = 0; i < 2; ++i) {
    s.pwm[i] = duty[i];
    physical_duty_[i] = opts_.truth.motor_wiring[i] * opts_.calibration[i].motor_polarity * duty[i];
  }
  out->wheel_states.push_back(s);
}

void Simulator::imuStep(SimOutputs* out) {
  const double dt = (now_ns_ - last_imu_ns_) * 1e-9;
  const double ax = dt > 0.0 ? (v_ - last_imu_v_) / dt : 0.0;
  const ImuSample s = imu_.sample(time(), dt, w_, ax, v_ * w_);
  last_imu_ns_ = now_ns_;
  last_imu_v_ = v_;
  last_gyro_z_ = s.gyro[2];
  out->imu.push_back(s);
}

void Simulator::beamStep(SimOutputs* out) {
  const int beams = opts_.lidar.beams;
  const int k = static_cast<int>(next_index_[kBeam] % beams);
  if (k == 0) scan_ = lidar_.makeScan(time());
  scan_.ranges.push_back(lidar_.measure(world_, pose_, k));
  scan_.beam_poses.push_back(pose_);
  if (k == beams - 1) out->scans.push_back(std::move(scan_));
}

void Simulator::truthStep(SimOutputs* out) {
  GroundTruthSample g;
  g.stamp = time();
  g.pose = pose_;
  g.v = v_;
  g.w = w_;
  g.collided = collided_;
  out->ground_truth.push_back(g);
}

}  // namespace mbot_sim

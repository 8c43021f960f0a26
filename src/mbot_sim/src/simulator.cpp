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
  kSeedLidarDropout,
  kSeedLift
};

bool finiteIn(double x, double lo, double hi) { return std::isfinite(x) && x >= lo && x <= hi; }

constexpr double kHeightEps = 1e-9;  // [m] heights closer than this touch (no overlap)

std::string palletName(const std::vector<PalletSpec>& pallets, size_t i) {
  std::ostringstream msg;
  msg << "pallet " << i;
  if (pallets[i].tag_id >= 0) msg << " (tag " << pallets[i].tag_id << ")";
  msg << " at (" << pallets[i].x << ", " << pallets[i].y << ")";
  return msg.str();
}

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
  } else if (!lift.valid(&w) || !forks.valid(&w)) {
    msg << w;
  } else if (!finiteIn(lift_encoder_rate, 1.0, 10000.0)) {
    msg << "lift/encoder_rate must be in [1, 10000] Hz, got " << lift_encoder_rate;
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

Simulator::Simulator(const SimulatorOptions& opts, GridWorld world, std::vector<PalletSpec> pallets)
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
      lift_(opts.lift, sourceSeed(opts.seed, kSeedLift)),
      pallets_(std::move(pallets)),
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
  // Pallets at their resting poses; with collisions on they must stand clear of the walls, of
  // each other and of the robot's body and forks.
  const ForkOptions& f = opts_.forks;
  reach_ = std::max(opts_.truth.robot_radius, std::hypot(f.x + f.length, 0.5 * f.width));
  reach_ = std::max(reach_, std::hypot(f.x, 0.5 * f.width));
  for (size_t i = 0; i < pallets_.size(); ++i) {
    if (!pallets_[i].valid(&why)) throw std::invalid_argument("pallet " + std::to_string(i) + ": " + why);
    PalletState st;
    st.pose = pallets_[i].restingPose();
    st.pose.theta = mbot_common::wrapAngle(st.pose.theta);
    pallet_states_.push_back(st);
    footprints_.push_back(pallets_[i].footprint(st.pose));
    sides_.push_back(pallets_[i].sideBlocks(st.pose));
    radius_.push_back(footprints_.back().radius());
    near2_.push_back((reach_ + radius_.back()) * (reach_ + radius_.back()));
  }
  wall_free_.assign(pallets_.size(), WallFree{});
  carried_.resize(pallets_.size());
  engaged_.assign(pallets_.size(), 0);
  plate_ = f.plate(pose_);
  if (opts_.truth.collision) {
    for (size_t i = 0; i < pallets_.size(); ++i) {
      if (wallPenetration(footprints_[i]) > 0.0) {
        throw std::invalid_argument(palletName(pallets_, i) + " overlaps a wall in world '" + world_.name() + "'");
      }
      for (size_t j = 0; j < i; ++j) {
        if (rectOverlap(footprints_[i], footprints_[j]) > 0.0) {
          throw std::invalid_argument(palletName(pallets_, i) + " overlaps " + palletName(pallets_, j));
        }
      }
      const bool body = opts_.truth.robot_radius - signedDistance(footprints_[i], pose_.x, pose_.y) > 0.0;
      if (body || forkPenetration(plate_, i) > 0.0) {
        std::ostringstream msg;
        msg << "start pose (" << pose_.x << ", " << pose_.y << ", " << pose_.theta << "): the robot's "
            << (body ? "body" : "forks") << " overlap " << palletName(pallets_, i);
        throw std::invalid_argument(msg.str());
      }
    }
  }
  rate_[kPhysics] = opts_.physics_rate;
  rate_[kFirmware] = opts_.firmware_rate;
  rate_[kImu] = opts_.imu.rate;
  rate_[kBeam] = opts_.lidar.rate * opts_.lidar.beams;
  rate_[kTruth] = opts_.ground_truth_rate;
  rate_[kLift] = opts_.lift_encoder_rate;
  next_index_ = {{0, 1, 1, 0, 0, 1}};
  for (int s = 0; s < kNumSources; ++s) next_ns_[s] = eventTime(s, next_index_[s]);
  if (!opts_.lidar_enabled) next_ns_[kBeam] = std::numeric_limits<int64_t>::max();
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

CommandResult Simulator::commandLift(double duty) {
  if (!std::isfinite(duty)) return CommandResult::kRejected;
  lift_cmd_ = std::max(-1.0, std::min(1.0, duty));
  have_lift_cmd_ = true;
  lift_cmd_ns_ = now_ns_;
  return lift_cmd_ != duty ? CommandResult::kClamped : CommandResult::kAccepted;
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
      if (next_ns_[s] < t_next) {  // ties: the lower source first (physics, firmware, IMU, beam, truth, lift)
        t_next = next_ns_[s];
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
        lift_.drawNoise(dt);
        break;
      }
      case kFirmware: firmwareStep(out); break;
      case kImu: imuStep(out); break;
      case kBeam: beamStep(out); break;
      case kTruth: truthStep(out); break;
      case kLift: liftEncoderStep(out); break;
      default: break;
    }
    ++next_index_[source];
    next_ns_[source] = eventTime(source, next_index_[source]);
  }
}

void Simulator::integrate(double dt) {
  if (!(dt > 0.0)) return;
  integrateLift(dt);  // the forks move at the current pose; then the body at the new lift height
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
    bool blocked = c_new < t.robot_radius && c_new < c_old;
    // Translation into the wall is stopped; the wheels keep turning (and slipping).
    Pose2D moved = blocked ? Pose2D{pose_.x, pose_.y, next.theta} : next;
    Contact hit{blocked ? ContactKind::kWall : ContactKind::kNone, -1, -1};
    OrientedRect plate = plate_;
    if (!pallets_.empty()) {
      if (palletBlocks(moved, &hit, &plate)) {
        // Into a pallet (body or forks), or a carried pallet into a wall or a pallet: the
        // whole step is refused, rotation too (it would swing the forks or the load into it).
        blocked = true;
        moved = pose_;
        w = 0.0;
      } else {
        plate_ = plate;
      }
    }
    if (blocked) {
      if (!collided_) ++collision_count_;
      collided_ = true;
      contact_ = hit;
      v = 0.0;
    } else {
      collided_ = c_new < t.robot_radius;
      contact_ = Contact{collided_ ? ContactKind::kWall : ContactKind::kNone, -1, -1};
    }
    pose_ = moved;
  } else {
    pose_ = next;
    if (!pallets_.empty()) plate_ = opts_.forks.plate(pose_);
  }
  if (!pallets_.empty()) moveCarried();
  v_ = v;
  w_ = w;
}

void Simulator::integrateLift(double dt) {
  const double duty = lift_duty_;
  double load = 0.0;
  for (size_t i = 0; i < pallets_.size(); ++i) {
    if (pallet_states_[i].carried) load += pallets_[i].load_duty;
  }
  if (lift_.resting(duty, load)) {  // nothing moves (the common case): no bounds to find
    lift_at_stop_ = false;
    return;
  }
  double lo = 0.0, hi = opts_.lift.max_travel;
  if (!pallets_.empty()) liftBounds(&lo, &hi);
  lift_at_stop_ = lift_.integrate(duty, load, lo, hi, dt);
  if (pallets_.empty()) return;
  // Lifting: an engaged pallet leaves the floor once the fork top passes its pocket's ceiling,
  // and is carried from then (its pose in base_link frozen); lowered until its lift is 0 it is
  // released where it is.
  const ForkOptions& f = opts_.forks;
  const double fork_top = f.base_height + lift_.height() + f.thickness;
  for (size_t i = 0; i < pallets_.size(); ++i) {
    PalletState& st = pallet_states_[i];
    const double lift = fork_top - pallets_[i].pocket_height;
    if (st.carried) {
      if (lift <= kHeightEps) {
        st.carried = false;
        st.lift = 0.0;
      } else {
        st.lift = lift;
      }
    } else if (engaged_[i] && lift > kHeightEps) {
      st.carried = true;
      st.lift = lift;
      Carried& c = carried_[i];
      c.in_base = mbot_common::between(pose_, st.pose);
      c.c = std::cos(c.in_base.theta);
      c.s = std::sin(c.in_base.theta);
    }
  }
}

void Simulator::liftBounds(double* lo, double* hi) {
  const ForkOptions& f = opts_.forks;
  const double under = f.base_height + lift_.height(), top = under + f.thickness;
  const OrientedRect& plate = plate_;
  for (size_t i = 0; i < pallets_.size(); ++i) {
    engaged_[i] = 0;
    const PalletSpec& p = pallets_[i];
    const PalletState& st = pallet_states_[i];
    if (st.carried) continue;
    const double dx = pose_.x - st.pose.x, dy = pose_.y - st.pose.y;
    if (dx * dx + dy * dy > near2_[i]) continue;
    if (!(rectOverlap(plate, footprints_[i]) > 0.0)) continue;  // not above or in it
    const double pallet_top = st.lift + p.height;
    if (under >= pallet_top - kHeightEps) {  // above it: its top stops the forks going down
      *lo = std::max(*lo, pallet_top - f.base_height);
      continue;
    }
    const auto& sides = sides_[i];
    if (std::max(rectOverlap(plate, sides[0]), rectOverlap(plate, sides[1])) > 0.0) continue;  // (cannot be)
    if (top <= st.lift + p.pocket_height + kHeightEps) {  // in the pocket, under its ceiling
      if (forksEngaged(f, pose_, p, st.pose)) {
        engaged_[i] = 1;  // lifting lifts it
      } else {
        *hi = std::min(*hi, st.lift + p.pocket_height - f.thickness - f.base_height);  // the ceiling stops the forks
      }
    }
  }
}

double Simulator::forkPenetration(const OrientedRect& plate, size_t i) const {
  const PalletSpec& p = pallets_[i];
  const PalletState& st = pallet_states_[i];
  const double under = opts_.forks.base_height + lift_.height(), top = under + opts_.forks.thickness;
  double pen = -std::numeric_limits<double>::infinity();
  // Above the pocket up to the top, the pallet is solid across its footprint; below, only beside
  // the pocket.
  if (top > st.lift + p.pocket_height + kHeightEps && under < st.lift + p.height - kHeightEps) {
    pen = rectOverlap(plate, footprints_[i]);
  }
  if (top > st.lift + kHeightEps && under < st.lift + p.pocket_height - kHeightEps) {
    const auto& sides = sides_[i];
    pen = std::max(pen, std::max(rectOverlap(plate, sides[0]), rectOverlap(plate, sides[1])));
  }
  return pen;
}

double Simulator::wallPenetration(const OrientedRect& r) const {
  const double res = world_.resolution();
  int ccx, ccy;
  if (world_.worldToCell(r.cx, r.cy, &ccx, &ccy)) {
    // The distance field: the nearest occupied cell centre from the centre's cell centre (at
    // most res / sqrt(2) from the centre) is farther than the rectangle reaches.
    if (world_.clearance(r.cx, r.cy) > r.radius() + res) return 0.0;
  }
  const double ex = r.hx * std::abs(r.c) + r.hy * std::abs(r.s), ey = r.hx * std::abs(r.s) + r.hy * std::abs(r.c);
  const int cx0 = std::max(0, static_cast<int>(std::floor((r.cx - ex - world_.originX()) / res)));
  const int cy0 = std::max(0, static_cast<int>(std::floor((r.cy - ey - world_.originY()) / res)));
  const int cx1 = std::min(world_.width() - 1, static_cast<int>(std::floor((r.cx + ex - world_.originX()) / res)));
  const int cy1 = std::min(world_.height() - 1, static_cast<int>(std::floor((r.cy + ey - world_.originY()) / res)));
  double pen = 0.0;
  for (int cy = cy0; cy <= cy1; ++cy) {
    for (int cx = cx0; cx <= cx1; ++cx) {
      if (!world_.occupied(cx, cy)) continue;
      const auto [px, py] = world_.cellCentre(cx, cy);
      const double dx = px - r.cx, dy = py - r.cy;
      const double depth = std::min(r.hx - std::abs(dx * r.c + dy * r.s), r.hy - std::abs(-dx * r.s + dy * r.c));
      pen = std::max(pen, depth);
    }
  }
  return pen;
}

bool Simulator::palletBlocks(const Pose2D& robot, Contact* hit, OrientedRect* plate) const {
  const double radius = opts_.truth.robot_radius;
  const double c = std::cos(robot.theta), s = std::sin(robot.theta);
  const ForkOptions& f = opts_.forks;
  const double mid = f.x + 0.5 * f.length;
  *plate = OrientedRect{robot.x + mid * c, robot.y + mid * s, c, s, 0.5 * f.length, 0.5 * f.width};
  for (size_t i = 0; i < pallets_.size(); ++i) {
    const PalletSpec& p = pallets_[i];
    const PalletState& st = pallet_states_[i];
    if (st.carried) {
      // The load against the walls and the other pallets (never against its own robot).
      const Carried& k = carried_[i];
      const OrientedRect moved{robot.x + k.in_base.x * c - k.in_base.y * s, robot.y + k.in_base.x * s + k.in_base.y * c,
                               c * k.c - s * k.s, s * k.c + c * k.s, 0.5 * p.depth, 0.5 * p.width};
      // Far from every wall while its centre stays within the margin found last time.
      WallFree& free = wall_free_[i];
      const double fx = moved.cx - free.x, fy = moved.cy - free.y;
      double wall = 0.0;
      if (!(fx * fx + fy * fy < free.margin * free.margin)) {
        wall = wallPenetration(moved);
        // The nearest occupied cell centre is at least clearance - res / sqrt(2) from the centre
        // (+Inf inside the grid: no wall at all; outside it nothing is known).
        int cx, cy;
        const bool inside = world_.worldToCell(moved.cx, moved.cy, &cx, &cy);
        const double cl = world_.clearance(moved.cx, moved.cy);
        const double margin = !inside ? 0.0 : std::max(0.0, cl - radius_[i] - 2.0 * world_.resolution());
        free = WallFree{moved.cx, moved.cy, margin};
      }
      if (wall > 0.0 && wall > wallPenetration(footprints_[i])) {
        *hit = Contact{ContactKind::kCarriedWall, static_cast<int>(i), -1};
        return true;
      }
      for (size_t j = 0; j < pallets_.size(); ++j) {
        const PalletState& o = pallet_states_[j];
        if (j == i || o.carried) continue;
        const double dx = moved.cx - o.pose.x, dy = moved.cy - o.pose.y, near = radius_[i] + radius_[j];
        if (dx * dx + dy * dy > near * near) continue;
        if (!(st.lift < o.lift + pallets_[j].height - kHeightEps && st.lift + p.height > o.lift + kHeightEps)) continue;
        const double pen = rectOverlap(moved, footprints_[j]);
        if (pen > 0.0 && pen > rectOverlap(footprints_[i], footprints_[j])) {
          *hit = Contact{ContactKind::kCarriedPallet, static_cast<int>(i), static_cast<int>(j)};
          return true;
        }
      }
      continue;
    }
    const double dx = robot.x - st.pose.x, dy = robot.y - st.pose.y;
    if (dx * dx + dy * dy > near2_[i]) continue;
    // The body (a disc from the floor up) against the whole footprint.
    const double body = radius - signedDistance(footprints_[i], robot.x, robot.y);
    if (body > 0.0 && body > radius - signedDistance(footprints_[i], pose_.x, pose_.y)) {
      *hit = Contact{ContactKind::kBody, static_cast<int>(i), -1};
      return true;
    }
    // The fork plate against the pallet's solid parts at its height.
    const double forks = forkPenetration(*plate, i);
    if (forks > 0.0 && forks > forkPenetration(plate_, i)) {
      *hit = Contact{ContactKind::kForks, static_cast<int>(i), -1};
      return true;
    }
  }
  return false;
}

void Simulator::moveCarried() {
  for (size_t i = 0; i < pallets_.size(); ++i) {
    PalletState& st = pallet_states_[i];
    if (!st.carried) continue;
    // The footprint and the side blocks from the fork plate's direction (pose_'s), no trig.
    const PalletSpec& p = pallets_[i];
    const Carried& k = carried_[i];
    const double c = plate_.c, s = plate_.s;
    OrientedRect& r = footprints_[i];
    r.cx = pose_.x + k.in_base.x * c - k.in_base.y * s;
    r.cy = pose_.y + k.in_base.x * s + k.in_base.y * c;
    r.c = c * k.c - s * k.s;
    r.s = s * k.c + c * k.s;
    st.pose = {r.cx, r.cy, mbot_common::wrapAngle(pose_.theta + k.in_base.theta)};
    const double side = 0.5 * (p.width - p.pocket_width), off = 0.5 * p.pocket_width + 0.5 * side;
    for (int b = 0; b < 2; ++b) {
      OrientedRect& q = sides_[i][b];
      const double o = b == 0 ? -off : off;
      q = r;
      q.cx = r.cx - o * r.s;
      q.cy = r.cy + o * r.c;
      q.hy = 0.5 * side;
    }
  }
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
  // The lift's slot: its own command and the same watchdog (the wheels' mode does not matter).
  const bool lift_active = have_lift_cmd_ && (now_ns_ - lift_cmd_ns_) <= static_cast<int64_t>(std::llround(
                                                                             opts_.cmd_timeout * 1e9));
  lift_duty_ = lift_active ? lift_cmd_ : 0.0;
}

void Simulator::liftEncoderStep(SimOutputs* out) {
  LiftEncoderSample s;
  s.stamp = time();
  s.ticks = lift_.ticks();
  s.delta_ticks = static_cast<int32_t>(s.ticks - last_lift_ticks_);
  s.delta_time = (now_ns_ - last_lift_ns_) * 1e-9;
  s.duty = lift_duty_;
  last_lift_ticks_ = s.ticks;
  last_lift_ns_ = now_ns_;
  out->lift_encoder.push_back(s);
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
  scan_.ranges.push_back(lidar_.measure(world_, pose_, k, footprints_.empty() ? nullptr : &footprints_));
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
  g.contact = contact_;
  g.lift_height = lift_.height();
  out->ground_truth.push_back(g);
  PalletSample p;
  p.stamp = g.stamp;
  p.pallets = pallet_states_;
  out->pallets.push_back(std::move(p));
}

}  // namespace mbot_sim

// The simulated MBot: world, virtual firmware (the wheel controller of mbot_firmware_bridge on
// the motor models, the forklift's lift motor on slot 2), drivetrain with slip, encoders, IMU,
// lidar, movable pallets and ground truth, stepped on its own clock. Deterministic: every noise
// source has its own generator seeded from `seed`. Core library: no ROS headers.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include <mbot_firmware_bridge/firmware_conversions.h>
#include <mbot_firmware_bridge/wheel_calibration.h>
#include <mbot_firmware_bridge/wheel_controller.h>

#include "mbot_common/pose2d.h"
#include "mbot_sim/diff_drive.h"
#include "mbot_sim/imu_model.h"
#include "mbot_sim/lidar_model.h"
#include "mbot_sim/lift_model.h"
#include "mbot_sim/motor_model.h"
#include "mbot_sim/pallet.h"
#include "mbot_sim/world.h"

namespace mbot_sim {

/// The robot's physical truth (what a calibration should discover).
struct RobotTruthOptions {
  std::array<double, 2> wheel_radius{{0.04185, 0.04185 * 1.005}};  ///< [m] left, right
  double track = 0.1557 * 1.03;  ///< effective distance between the contact points [m]
  int ticks_per_rev = 48 * 78;   ///< encoder counts per wheel revolution
  /// Sign from the firmware's duty to the duty that drives each wheel forward; with
  /// motor_polarity of the calibration: physical = motor_wiring * motor_polarity * forward duty.
  std::array<int, 2> motor_wiring{{1, 1}};
  /// Sign from physical forward counts to the firmware's raw counts; reported forward counts
  /// = encoder_polarity * encoder_wiring * physical forward counts.
  std::array<int, 2> encoder_wiring{{1, 1}};
  std::array<MotorModelOptions, 2> motor;  ///< true motors, see defaultMotorTruth()
  SlipOptions slip;
  bool collision = true;        ///< stop at walls and pallets
  double robot_radius = 0.1;    ///< collision radius [m]

  bool valid(std::string* why = nullptr) const;
};

/// Default true motors: 4-9 % away from the report's calibration (calibration_default.yaml).
std::array<MotorModelOptions, 2> defaultMotorTruth();

struct SimulatorOptions {
  double physics_rate = 1000.0;      ///< largest integration step is 1 / physics_rate [Hz]
  double firmware_rate = 220.0;      ///< virtual firmware loop and wheel_state [Hz]
  double ground_truth_rate = 50.0;   ///< [Hz]
  double cmd_timeout = 0.5;          ///< stop when the last command is older [s]
  double max_linear = 1.0;           ///< |cmd_vel linear.x| clamp [m/s]
  double max_angular = 8.0;          ///< |cmd_vel angular.z| clamp [rad/s]
  int seed = 1;                      ///< seed of every noise generator, >= 0
  mbot_common::Pose2D start;         ///< start pose in the world [m, rad]
  RobotTruthOptions truth;
  ImuOptions imu;
  LidarOptions lidar;
  bool lidar_enabled = true;
  LiftModelOptions lift;             ///< the true lift on motor slot 2
  double lift_encoder_rate = 100.0;  ///< lift encoder samples per second [Hz]
  ForkOptions forks;                 ///< the fork plate on the lift
  mbot_firmware_bridge::WheelControllerOptions controller;
  mbot_firmware_bridge::RobotCalibration calibration;  ///< what the virtual firmware believes

  SimulatorOptions() { truth.motor = defaultMotorTruth(); }
  bool valid(std::string* why = nullptr) const;
};

/// One wheel_state: the bridge's WheelTelemetry (ticks, delta_ticks, delta_time, velocity from
/// the encoder deltas [rad/s], command_velocity = the controller's targets [rad/s], pwm =
/// forward duty [-1, 1]) at `stamp`.
struct WheelStateSample : mbot_firmware_bridge::WheelTelemetry {
  double stamp = 0.0;  ///< [s]
};

/// One lift encoder reading (forklift/lift_encoder): slot-2 counts (positive = up), the change
/// since the previous sample, and the duty the virtual firmware applies now (0 after the
/// watchdog; the firmware's duty, before the motor's true wiring).
struct LiftEncoderSample {
  double stamp = 0.0;       ///< [s]
  int64_t ticks = 0;
  int32_t delta_ticks = 0;
  double delta_time = 0.0;  ///< [s]
  double duty = 0.0;        ///< [-1, 1]
};

/// What a refused step would have run into.
enum class ContactKind {
  kNone,
  kWall,           ///< the robot's body and a wall
  kBody,           ///< the robot's body and pallet `pallet`
  kForks,          ///< the fork plate and pallet `pallet`
  kCarriedWall,    ///< carried pallet `pallet` and a wall
  kCarriedPallet,  ///< carried pallet `pallet` and pallet `other`
};
struct Contact {
  ContactKind kind = ContactKind::kNone;
  int pallet = -1;
  int other = -1;
};

struct GroundTruthSample {
  double stamp = 0.0;
  mbot_common::Pose2D pose;
  double v = 0.0;  ///< forward speed [m/s]
  double w = 0.0;  ///< yaw rate [rad/s]
  bool collided = false;
  Contact contact;           ///< what the robot is pushing against while collided
  double lift_height = 0.0;  ///< true fork lift height above the bottom stop [m]
};

/// Every pallet at `stamp` (one per world pallet, in the world file's order).
struct PalletSample {
  double stamp = 0.0;
  std::vector<PalletState> pallets;
};

/// Everything produced by a call to advance(), in time order per kind.
struct SimOutputs {
  std::vector<WheelStateSample> wheel_states;
  std::vector<ImuSample> imu;
  std::vector<LidarScan> scans;
  std::vector<GroundTruthSample> ground_truth;
  std::vector<LiftEncoderSample> lift_encoder;
  std::vector<PalletSample> pallets;  ///< with each ground truth sample
  void clear() {
    wheel_states.clear();
    imu.clear();
    scans.clear();
    ground_truth.clear();
    lift_encoder.clear();
    pallets.clear();
  }
};

enum class CommandResult { kAccepted, kClamped, kRejected };

class Simulator {
 public:
  /// Throws std::invalid_argument when the options or a pallet are invalid, the start pose is in
  /// collision (with a wall, or the body or forks with a pallet), or with collisions on a pallet
  /// overlaps a wall or another pallet.
  Simulator(const SimulatorOptions& opts, GridWorld world, std::vector<PalletSpec> pallets = {});

  /// Body twist command (`v` m/s, `w` rad/s), effective from now. NaN/Inf: rejected (ignored);
  /// beyond max_linear/max_angular: clamped.
  CommandResult commandVelocity(double v, double w);
  /// Open-loop forward duty per wheel until the next commandVelocity. NaN/Inf: rejected;
  /// beyond [-1, 1]: clamped.
  CommandResult commandPwm(double left, double right);
  /// Lift motor duty (slot 2, positive = up), applied from the next firmware step, stopped by
  /// the same cmd_timeout watchdog (independent of the wheel commands). NaN/Inf: rejected;
  /// beyond [-1, 1]: clamped.
  CommandResult commandLift(double duty);

  /// Simulates until time() + `duration` [s], appending what the sensors produce to `out`.
  void advance(double duration, SimOutputs* out);
  /// Simulates until `t_ns` [ns] (no-op when in the past).
  void advanceTo(int64_t t_ns, SimOutputs* out);

  int64_t timeNs() const { return now_ns_; }
  double time() const { return now_ns_ * 1e-9; }
  /// Duration of one physics step [ns] (the glue's natural stepping unit).
  int64_t physicsStepNs() const;

  const mbot_common::Pose2D& pose() const { return pose_; }
  double forwardSpeed() const { return v_; }
  double yawRate() const { return w_; }
  bool collided() const { return collided_; }
  uint64_t collisionCount() const { return collision_count_; }
  bool pwmMode() const { return pwm_mode_; }
  const GridWorld& world() const { return world_; }
  const SimulatorOptions& options() const { return opts_; }
  /// True wheel angular speeds [rad/s] (physical forward).
  std::array<double, 2> wheelSpeeds() const { return {{motor_[0].speed(), motor_[1].speed()}}; }
  /// Reported (forward, polarity-corrected) encoder counts.
  std::array<int64_t, 2> reportedTicks() const;

  /// The true lift: height of the forks above the bottom stop [m], speed, encoder counts.
  const LiftModel& lift() const { return lift_; }
  double liftHeight() const { return lift_.height(); }
  /// The lift duty the virtual firmware applies now (0 without a recent command).
  double liftDuty() const { return lift_duty_; }
  /// True when a hard stop (an end of the travel, the jam, a pocket's ceiling, a pallet's top)
  /// held the forks during the last integration step.
  bool liftAtStop() const { return lift_at_stop_; }
  /// Underside of the fork plate above the floor [m] (forks/base_height + lift height).
  double forkUnderside() const { return opts_.forks.base_height + lift_.height(); }
  const std::vector<PalletSpec>& pallets() const { return pallets_; }
  const std::vector<PalletState>& palletStates() const { return pallet_states_; }
  /// What the last refused step ran into (kNone when not collided).
  const Contact& contact() const { return contact_; }

 private:
  enum Source { kPhysics = 0, kFirmware, kImu, kBeam, kTruth, kLift, kNumSources };
  int64_t eventTime(int source, int64_t index) const;
  void integrate(double dt);
  void firmwareStep(SimOutputs* out);
  void imuStep(SimOutputs* out);
  void beamStep(SimOutputs* out);
  void truthStep(SimOutputs* out);
  void liftEncoderStep(SimOutputs* out);

  // Lift and pallets (simulator.cpp).
  /// Moves the lift over dt within the stops the pallets set, then lifts / releases pallets.
  void integrateLift(double dt);
  /// The lift heights [lo, hi] the pallets allow at the current pose (a pocket's ceiling, a
  /// pallet's top); marks the pallets the forks are engaged in (engaged_).
  void liftBounds(double* lo, double* hi);
  /// True when moving the robot to `robot` would bring its body or forks into a pallet, or a
  /// carried pallet into a wall or another pallet, deeper than they are now; `hit` says which.
  /// `plate` receives the fork plate at `robot`.
  bool palletBlocks(const mbot_common::Pose2D& robot, Contact* hit, OrientedRect* plate) const;
  /// Penetration of the fork plate `plate` (underside at the current lift) into pallet i (> 0
  /// overlapping).
  double forkPenetration(const OrientedRect& plate, size_t i) const;
  /// Deepest occupied cell centre inside `r` [m]; 0 when none.
  double wallPenetration(const OrientedRect& r) const;
  /// Carried pallets follow the robot (pose_), their footprints updated.
  void moveCarried();

  SimulatorOptions opts_;
  GridWorld world_;
  std::array<double, kNumSources> rate_{};
  std::array<int64_t, kNumSources> next_index_{};
  std::array<int64_t, kNumSources> next_ns_{};  ///< eventTime(s, next_index_[s]) (max: disabled)

  // Truth state.
  int64_t now_ns_ = 0;
  mbot_common::Pose2D pose_;
  double v_ = 0.0, w_ = 0.0;
  bool collided_ = false;
  uint64_t collision_count_ = 0;
  std::array<MotorModel, 2> motor_;
  std::array<WheelSlip, 2> slip_;
  std::array<Encoder, 2> encoder_;
  ImuModel imu_;
  LidarModel lidar_;
  LiftModel lift_;
  bool lift_at_stop_ = false;
  Contact contact_;

  // Pallets: the world's, where they are now, and while carried their pose in base_link.
  std::vector<PalletSpec> pallets_;
  std::vector<PalletState> pallet_states_;
  struct Carried {
    mbot_common::Pose2D in_base;  ///< the pallet's pose in base_link while carried
    double c = 1.0, s = 0.0;      ///< cos, sin of in_base.theta
  };
  std::vector<Carried> carried_;
  // Per pallet at its current pose: the footprint (the lidar's obstacles), the blocks beside the
  // pocket, and the squared distance beyond which the robot's centre is too far to touch it.
  std::vector<OrientedRect> footprints_;
  std::vector<std::array<OrientedRect, 2>> sides_;
  std::vector<double> near2_;
  std::vector<double> radius_;  ///< footprint half diagonals
  /// While carried: no wall within `margin` of the footprint's centre moving from (x, y).
  struct WallFree {
    double x = 0.0, y = 0.0, margin = 0.0;
  };
  mutable std::vector<WallFree> wall_free_;
  std::vector<uint8_t> engaged_;  ///< liftBounds(): forks in the pocket, below its ceiling
  double reach_ = 0.0;  ///< farthest point of the body or the fork plate from the robot centre [m]
  OrientedRect plate_;  ///< the fork plate at pose_ (kept only with pallets)

  // Virtual firmware state.
  mbot_firmware_bridge::WheelController controller_;
  std::array<double, 2> physical_duty_{{0.0, 0.0}};
  double cmd_v_ = 0.0, cmd_w_ = 0.0;
  std::array<double, 2> cmd_pwm_{{0.0, 0.0}};
  bool pwm_mode_ = false;
  bool have_cmd_ = false;
  int64_t cmd_ns_ = 0;
  double lift_cmd_ = 0.0;   ///< last accepted lift duty
  bool have_lift_cmd_ = false;
  int64_t lift_cmd_ns_ = 0;
  double lift_duty_ = 0.0;  ///< applied since the last firmware step
  int64_t last_lift_ticks_ = 0;
  int64_t last_lift_ns_ = 0;
  std::array<int64_t, 2> last_fw_ticks_{{0, 0}};
  int64_t last_fw_ns_ = 0;
  double last_gyro_z_ = 0.0;

  // IMU and lidar bookkeeping.
  int64_t last_imu_ns_ = 0;
  double last_imu_v_ = 0.0;
  LidarScan scan_;
};

}  // namespace mbot_sim

// The simulated MBot: world, virtual firmware (the wheel controller of mbot_firmware_bridge on
// the motor models), drivetrain with slip, encoders, IMU, lidar and ground truth, stepped on
// its own clock. Deterministic: every noise source has its own generator seeded from `seed`.
// Core library: no ROS headers.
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
#include "mbot_sim/motor_model.h"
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
  bool collision = true;        ///< stop at walls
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

struct GroundTruthSample {
  double stamp = 0.0;
  mbot_common::Pose2D pose;
  double v = 0.0;  ///< forward speed [m/s]
  double w = 0.0;  ///< yaw rate [rad/s]
  bool collided = false;
};

/// Everything produced by a call to advance(), in time order per kind.
struct SimOutputs {
  std::vector<WheelStateSample> wheel_states;
  std::vector<ImuSample> imu;
  std::vector<LidarScan> scans;
  std::vector<GroundTruthSample> ground_truth;
  void clear() {
    wheel_states.clear();
    imu.clear();
    scans.clear();
    ground_truth.clear();
  }
};

enum class CommandResult { kAccepted, kClamped, kRejected };

class Simulator {
 public:
  /// Throws std::invalid_argument when the options are invalid or the start pose is in
  /// collision.
  Simulator(const SimulatorOptions& opts, GridWorld world);

  /// Body twist command (`v` m/s, `w` rad/s), effective from now. NaN/Inf: rejected (ignored);
  /// beyond max_linear/max_angular: clamped.
  CommandResult commandVelocity(double v, double w);
  /// Open-loop forward duty per wheel until the next commandVelocity. NaN/Inf: rejected;
  /// beyond [-1, 1]: clamped.
  CommandResult commandPwm(double left, double right);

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

 private:
  enum Source { kPhysics = 0, kFirmware, kImu, kBeam, kTruth, kNumSources };
  int64_t eventTime(int source, int64_t index) const;
  void integrate(double dt);
  void firmwareStep(SimOutputs* out);
  void imuStep(SimOutputs* out);
  void beamStep(SimOutputs* out);
  void truthStep(SimOutputs* out);

  SimulatorOptions opts_;
  GridWorld world_;
  std::array<double, kNumSources> rate_{};
  std::array<int64_t, kNumSources> next_index_{};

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

  // Virtual firmware state.
  mbot_firmware_bridge::WheelController controller_;
  std::array<double, 2> physical_duty_{{0.0, 0.0}};
  double cmd_v_ = 0.0, cmd_w_ = 0.0;
  std::array<double, 2> cmd_pwm_{{0.0, 0.0}};
  bool pwm_mode_ = false;
  bool have_cmd_ = false;
  int64_t cmd_ns_ = 0;
  std::array<int64_t, 2> last_fw_ticks_{{0, 0}};
  int64_t last_fw_ns_ = 0;
  double last_gyro_z_ = 0.0;

  // IMU and lidar bookkeeping.
  int64_t last_imu_ns_ = 0;
  double last_imu_v_ = 0.0;
  LidarScan scan_;
};

}  // namespace mbot_sim

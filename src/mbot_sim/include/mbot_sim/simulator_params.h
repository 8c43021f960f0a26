// The parameter table of SimulatorOptions (mbot_common/params.h): the simulator's parameters
// with the names its users know (config/sim.yaml, launch files). Core library: no ROS.
#pragma once

#include <array>
#include <string>

#include "mbot_firmware_bridge/wheel_calibration.h"
#include "mbot_firmware_bridge/wheel_controller.h"
#include "mbot_sim/simulator.h"

namespace mbot_sim {

namespace detail {
/// A [left, right] pair of +-1 signs.
template <typename Get>
void readSignPair(Get&& get, const std::string& name, std::array<int, 2>* v) {
  std::array<double, 2> d{{static_cast<double>((*v)[0]), static_cast<double>((*v)[1])}};
  get(name, &d);
  *v = {{static_cast<int>(d[0]), static_cast<int>(d[1])}};
}
}  // namespace detail

/// Everything of SimulatorOptions but the calibration the virtual firmware believes (the
/// node reads that with mbot_firmware_bridge::readCalibration under "calibration", from a
/// calibration file), which must be set before: this table ends with SimulatorOptions::valid.
/// Where a name differs from the field it is the established parameter name (start_yaw ->
/// start.theta, motor_truth/* -> truth.motor[left, right], kinematics_truth/* -> truth, lidar/x,
/// y, yaw -> lidar.mount, collision/enabled -> truth.collision, lift/encoder_rate ->
/// lift_encoder_rate).
template <typename Get>
bool readSimulatorOptions(Get&& get, SimulatorOptions* o, std::string* why) {
  using mbot_firmware_bridge::readPerWheel;
  get("seed", &o->seed);
  get("physics_rate", &o->physics_rate);
  get("firmware_rate", &o->firmware_rate);
  get("ground_truth_rate", &o->ground_truth_rate);
  get("cmd_timeout", &o->cmd_timeout);
  get("max_linear", &o->max_linear);
  get("max_angular", &o->max_angular);
  get("start_x", &o->start.x);
  get("start_y", &o->start.y);
  get("start_yaw", &o->start.theta);

  // The true robot.
  RobotTruthOptions& t = o->truth;
  readPerWheel(get, "motor_truth/slope_pos", &t.motor, &MotorModelOptions::slope_pos);
  readPerWheel(get, "motor_truth/intercept_pos", &t.motor, &MotorModelOptions::intercept_pos);
  readPerWheel(get, "motor_truth/slope_neg", &t.motor, &MotorModelOptions::slope_neg);
  readPerWheel(get, "motor_truth/intercept_neg", &t.motor, &MotorModelOptions::intercept_neg);
  // One value for both motors.
  double tau = t.motor[0].time_constant, noise = t.motor[0].speed_noise;
  get("motor_truth/time_constant", &tau);
  get("motor_truth/speed_noise", &noise);
  for (auto& m : t.motor) {
    m.time_constant = tau;
    m.speed_noise = noise;
  }
  detail::readSignPair(get, "motor_truth/motor_wiring", &t.motor_wiring);
  detail::readSignPair(get, "motor_truth/encoder_wiring", &t.encoder_wiring);
  get("kinematics_truth/wheel_radius", &t.wheel_radius);
  get("kinematics_truth/track", &t.track);
  get("ticks_per_rev", &t.ticks_per_rev);
  get("slip/base", &t.slip.base);
  get("slip/accel_threshold", &t.slip.accel_threshold);
  get("slip/accel_gain", &t.slip.accel_gain);
  get("slip/turn_scrub", &t.slip.turn_scrub);
  get("slip/noise", &t.slip.noise);
  get("slip/noise_time_constant", &t.slip.noise_time_constant);
  get("slip/max", &t.slip.max);
  get("collision/enabled", &t.collision);
  get("collision/robot_radius", &t.robot_radius);

  // The forklift: the lift on motor slot 2 and the fork plate.
  LiftModelOptions& lift = o->lift;
  get("lift/speed_per_duty", &lift.speed_per_duty);
  get("lift/time_constant", &lift.time_constant);
  get("lift/dead_band", &lift.dead_band);
  get("lift/speed_noise", &lift.speed_noise);
  get("lift/meters_per_tick", &lift.meters_per_tick);
  get("lift/max_travel", &lift.max_travel);
  get("lift/jam_height", &lift.jam_height);
  get("lift/wiring", &lift.wiring);
  get("lift/start_height", &lift.start_height);
  get("lift/encoder_rate", &o->lift_encoder_rate);
  ForkOptions& forks = o->forks;
  get("forks/x", &forks.x);
  get("forks/length", &forks.length);
  get("forks/width", &forks.width);
  get("forks/thickness", &forks.thickness);
  get("forks/base_height", &forks.base_height);
  get("forks/engage_depth", &forks.engage_depth);

  // Sensors.
  ImuOptions& imu = o->imu;
  get("imu/rate", &imu.rate);
  get("imu/gyro_bias", &imu.gyro_bias);
  get("imu/gyro_bias_walk", &imu.gyro_bias_walk);
  get("imu/gyro_noise", &imu.gyro_noise);
  get("imu/accel_noise", &imu.accel_noise);
  get("imu/gravity", &imu.gravity);
  get("imu/provide_orientation", &imu.provide_orientation);
  LidarOptions& l = o->lidar;
  get("lidar/enabled", &o->lidar_enabled);
  get("lidar/beams", &l.beams);
  get("lidar/rate", &l.rate);
  get("lidar/range_min", &l.range_min);
  get("lidar/range_max", &l.range_max);
  get("lidar/range_noise", &l.range_noise);
  get("lidar/dropout_probability", &l.dropout_probability);
  get("lidar/x", &l.mount.x);
  get("lidar/y", &l.mount.y);
  get("lidar/yaw", &l.mount.theta);

  // What the virtual firmware runs: the bridge's wheel controller (~controller/*).
  if (!mbot_firmware_bridge::readControllerOptions(get, &o->controller, why, "controller")) return false;
  return o->valid(why);
}

}  // namespace mbot_sim

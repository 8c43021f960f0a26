// Parameters of mbot_bridge_node: its options struct and the parameter tables (no ROS, so the
// config test reads config/bridge.yaml through the same tables).
#pragma once

#include <cmath>
#include <sstream>
#include <string>

#include "mbot_firmware_bridge/firmware_conversions.h"
#include "mbot_firmware_bridge/lift_channel.h"
#include "mbot_firmware_bridge/wheel_calibration.h"
#include "mbot_firmware_bridge/wheel_controller.h"

namespace mbot_firmware_bridge {

struct BridgeOptions {
  std::string port = "/dev/mbot_lcm";
  int baud = 115200;
  double reconnect_period = 1.0;  ///< [s]
  double read_rate = 500.0;       ///< [Hz]
  std::string control_mode = "firmware";  ///< "firmware" (VEL_CMD) or "host" (MOTOR_PWM_CMD)
  double cmd_timeout = 0.5;       ///< [s]
  TwistLimits limits;             ///< parameters max_linear, max_angular
  double timesync_rate = 10.0;    ///< [Hz]
  std::string imu_frame = "imu_link";
  std::string odom_frame = "odom";
  std::string base_frame = "base_link";
  double gyro_variance = 1e-5;         ///< [(rad/s)^2]
  double accel_variance = 1e-3;        ///< [(m/s^2)^2]
  double orientation_variance = 1e-3;  ///< [rad^2]
  int ticks_per_rev = 3744;
  double stats_period = 10.0;     ///< [s]
  int battery_channel = 3;        ///< ANALOG_IN channel of the battery voltage (the firmware's "BATT (V)"), 0..3
  double battery_warn_voltage = 10.0;  ///< [V] diagnostics WARN below, >= 0 (0: never)
  double link_timeout = 0.5;      ///< [s] diagnostics ERROR when no frame arrived this long, > 0

  bool valid(std::string* why) const {
    std::ostringstream m;
    if (port.empty()) m << "port must be a device path";
    else if (baud <= 0) m << "baud must be > 0, got " << baud;
    else if (!(reconnect_period > 0.0)) m << "reconnect_period must be > 0 s, got " << reconnect_period;
    else if (!(read_rate >= 10.0 && read_rate <= 5000.0)) m << "read_rate must be in [10, 5000] Hz, got " << read_rate;
    else if (control_mode != "firmware" && control_mode != "host")
      m << "control_mode must be 'firmware' or 'host', got '" << control_mode << "'";
    else if (!(cmd_timeout > 0.0)) m << "cmd_timeout must be > 0 s, got " << cmd_timeout;
    else if (!(limits.max_linear > 0.0 && std::isfinite(limits.max_linear)))
      m << "max_linear must be > 0 m/s, got " << limits.max_linear;
    else if (!(limits.max_angular > 0.0 && std::isfinite(limits.max_angular)))
      m << "max_angular must be > 0 rad/s, got " << limits.max_angular;
    else if (!(timesync_rate >= 2.0 && timesync_rate <= 1000.0))
      m << "timesync_rate must be in [2, 1000] Hz (the firmware's watchdog is 1 s), got " << timesync_rate;
    else if (imu_frame.empty() || odom_frame.empty() || base_frame.empty()) m << "frame names must not be empty";
    else if (!(gyro_variance >= 0.0) || !(accel_variance >= 0.0) || !(orientation_variance >= 0.0))
      m << "gyro_variance, accel_variance and orientation_variance must be >= 0";
    else if (ticks_per_rev <= 0) m << "ticks_per_rev must be > 0, got " << ticks_per_rev;
    else if (!(stats_period > 0.0)) m << "stats_period must be > 0 s, got " << stats_period;
    else if (battery_channel < 0 || battery_channel > 3) m << "battery_channel must be in 0..3, got " << battery_channel;
    else if (!(battery_warn_voltage >= 0.0)) m << "battery_warn_voltage must be >= 0 V, got " << battery_warn_voltage;
    else if (!(link_timeout > 0.0)) m << "link_timeout must be > 0 s, got " << link_timeout;
    else return true;
    if (why) *why = m.str();
    return false;
  }
};

template <typename Get>
bool readBridgeOptions(Get&& get, BridgeOptions* o, std::string* why) {
  get("port", &o->port);
  get("baud", &o->baud);
  get("reconnect_period", &o->reconnect_period);
  get("read_rate", &o->read_rate);
  get("control_mode", &o->control_mode);
  get("cmd_timeout", &o->cmd_timeout);
  get("max_linear", &o->limits.max_linear);
  get("max_angular", &o->limits.max_angular);
  get("timesync_rate", &o->timesync_rate);
  get("imu_frame", &o->imu_frame);
  get("odom_frame", &o->odom_frame);
  get("base_frame", &o->base_frame);
  get("gyro_variance", &o->gyro_variance);
  get("accel_variance", &o->accel_variance);
  get("orientation_variance", &o->orientation_variance);
  get("ticks_per_rev", &o->ticks_per_rev);
  get("stats_period", &o->stats_period);
  get("battery_channel", &o->battery_channel);
  get("battery_warn_voltage", &o->battery_warn_voltage);
  get("link_timeout", &o->link_timeout);
  return o->valid(why);
}

/// Everything mbot_bridge_node reads: its options, ~calibration/* (the calibration YAML the
/// launch file loads there), ~controller/* (the host-mode wheel controller) and ~lift/* (the
/// forklift lift on motor slot 2).
struct BridgeNodeConfig {
  BridgeOptions bridge;
  RobotCalibration calibration;
  /// The calibration file's odometry keys (UMBmark): validated, not used by the bridge.
  KinematicCalibration kinematics;
  WheelControllerOptions controller;
  LiftChannelOptions lift;
};

/// The node's whole table. config/bridge.yaml holds all but ~calibration/*, which comes from a
/// calibration file (config/calibration_*.yaml, read by readCalibration alone).
template <typename Get>
bool readBridgeNodeConfig(Get&& get, BridgeNodeConfig* c, std::string* why) {
  return readBridgeOptions(get, &c->bridge, why) && readCalibration(get, &c->calibration, why, "calibration", &c->kinematics) &&
         readControllerOptions(get, &c->controller, why, "controller") &&
         readLiftChannelOptions(get, &c->lift, why, "lift");
}

}  // namespace mbot_firmware_bridge

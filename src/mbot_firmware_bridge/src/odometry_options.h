// Parameters of odometry_node: the node's own options, the odometry core's, and the parameter
// tables (no ROS, so the config test reads config/odometry.yaml through the same tables).
#pragma once

#include <string>

#include "mbot_common/params.h"
#include "mbot_firmware_bridge/diff_drive_odometry.h"

namespace mbot_firmware_bridge {

/// What the node itself needs besides DiffDriveOdometryOptions.
struct OdometryNodeOptions {
  std::string odom_frame = "odom";      ///< frame_id of odom
  std::string base_frame = "base_link"; ///< child_frame_id of odom
  bool publish_tf = true;               ///< broadcast odom_frame -> base_frame
  /// [Hz] >= 0: odom and tf at most this often (message time; 0 = every wheel_state step). The
  /// simulator's virtual firmware steps at 220 Hz: at a 5x speed-up that is 1100 tf messages per
  /// wall second to every tf listener, which starved the 2-core machine.
  double publish_rate = 0.0;
  /// Cumulative tick jumps faster than this are an encoder reset [rad/s].
  double max_wheel_speed = 60.0;
  /// A step without a new imu sample reuses the latest one if younger than this [s].
  double gyro_timeout = 0.1;
  /// A wheel_state waits at most this long (wall time) for the imu to cover its interval [s].
  double gyro_max_latency = 0.05;

  bool valid(std::string* why) const {
    mbot_common::ParamCheck c(why);
    c.above("max_wheel_speed", max_wheel_speed, 0.0, "rad/s")
        .range("publish_rate", publish_rate, 0.0, 10000.0, "Hz")
        .range("gyro_max_latency", gyro_max_latency, 0.0, 1.0, "s")
        .atLeast("gyro_timeout", gyro_timeout, 0.0, "s")
        .require(!odom_frame.empty() && !base_frame.empty() && odom_frame != base_frame,
                 "odom_frame ('" + odom_frame + "') and base_frame ('" + base_frame + "') must be non-empty and differ");
    return c.ok();
  }
};

template <typename Get>
bool readOdometryNodeOptions(Get&& get, OdometryNodeOptions* o, std::string* why) {
  get("odom_frame", &o->odom_frame);
  get("base_frame", &o->base_frame);
  get("publish_tf", &o->publish_tf);
  get("publish_rate", &o->publish_rate);
  get("max_wheel_speed", &o->max_wheel_speed);
  get("gyro_timeout", &o->gyro_timeout);
  get("gyro_max_latency", &o->gyro_max_latency);
  return o->valid(why);
}

/// Everything odometry_node reads: config/odometry.yaml (readOdometryYaml) and the robot's
/// calibration file in ~calibration/* (odometry.launch's `calibration` argument; absent = the
/// nominal wheel_radius / track). Of the calibration only the kinematic keys are used; the
/// motor keys are read and validated (the same table as the bridge's) and otherwise ignored.
struct OdometryNodeConfig {
  DiffDriveOdometryOptions odometry;
  OdometryNodeOptions node;
  RobotCalibration motor_calibration;  ///< unused by the odometry
};

/// The part of the table in config/odometry.yaml.
template <typename Get>
bool readOdometryYaml(Get&& get, OdometryNodeConfig* c, std::string* why) {
  return readDiffDriveOdometryOptions(get, &c->odometry, why) && readOdometryNodeOptions(get, &c->node, why);
}

template <typename Get>
bool readOdometryNodeConfig(Get&& get, OdometryNodeConfig* c, std::string* why) {
  return readOdometryYaml(get, c, why) &&
         readCalibration(get, &c->motor_calibration, why, "calibration", &c->odometry.calibration) &&
         c->odometry.valid(why);
}

}  // namespace mbot_firmware_bridge

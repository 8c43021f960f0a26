// Reading the wheel calibration and the wheel controller's options from ROS parameters.
// ROS glue (library mbot_firmware_bridge_ros), shared by the bridge, the odometry and
// calibration nodes and the simulator's virtual firmware.
#pragma once

#include <ros/node_handle.h>

#include <string>

#include "mbot_firmware_bridge/wheel_calibration.h"
#include "mbot_firmware_bridge/wheel_controller.h"

namespace mbot_firmware_bridge {

/// Reads a calibration from `nh` under namespace `ns` (the keys of a calibration YAML:
/// motor_polarity, encoder_polarity, slope_pos, intercept_pos, slope_neg, intercept_neg, each a
/// list [left, right]). Keys that are absent keep the values already in `cal`. Returns false
/// and names the key in `why` when a value has the wrong type or length, or the result is not
/// a valid calibration.
bool readCalibration(const ros::NodeHandle& nh, const std::string& ns, RobotCalibration* cal,
                     std::string* why);

/// Reads WheelControllerOptions from `nh` under `ns` (keys: wheel_radius, track, wheel_kp,
/// wheel_ki, wheel_kd, wheel_integral_limit, yaw_kp, yaw_ki, yaw_kd, wheel_speed_filter_tau,
/// yaw_rate_filter_tau, use_yaw_loop, use_feedback, max_duty). Absent keys keep the values in
/// `opts`. Returns false with the reason when a value is out of range.
bool readControllerOptions(const ros::NodeHandle& nh, const std::string& ns,
                           WheelControllerOptions* opts, std::string* why);

/// Writes a calibration as YAML text in the format readCalibration reads (a header comment,
/// then one key per line).
std::string calibrationToYaml(const RobotCalibration& cal, const std::string& comment);

}  // namespace mbot_firmware_bridge

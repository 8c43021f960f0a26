// Filling the messages of the MBot's low layer: wheel_state, lift_encoder, imu and odometry,
// shared by the bridge's nodes and the simulator (which publishes the same topics). ROS glue (library
// mbot_firmware_bridge_ros); poses and quaternions through mbot_common's conversions.
#pragma once

#include <geometry_msgs/Quaternion.h>
#include <mbot_msgs/LiftEncoder.h>
#include <mbot_msgs/WheelState.h>
#include <nav_msgs/Odometry.h>
#include <ros/time.h>
#include <sensor_msgs/Imu.h>

#include <array>
#include <string>

#include "mbot_common/pose2d.h"
#include "mbot_firmware_bridge/firmware_conversions.h"
#include "mbot_firmware_bridge/lift_channel.h"

namespace mbot_firmware_bridge {

/// A WheelState of `t` (forward convention, [left, right]) stamped `stamp`.
mbot_msgs::WheelState wheelStateToMsg(const WheelTelemetry& t, const ros::Time& stamp);

/// A LiftEncoder of `t` (up positive) stamped `stamp`.
mbot_msgs::LiftEncoder liftEncoderToMsg(const LiftTelemetry& t, const ros::Time& stamp);

/// An Imu message with angular velocity `gyro` [rad/s] and linear acceleration `accel`
/// [m/s^2] (x, y, z), diagonal covariances `gyro_variance` and `accel_variance` on each
/// axis, and no orientation (identity with orientation_covariance[0] = -1, REP 145) until
/// setImuOrientation.
sensor_msgs::Imu imuToMsg(const ros::Time& stamp, const std::string& frame, const std::array<double, 3>& gyro,
                          const std::array<double, 3>& accel, double gyro_variance, double accel_variance);

/// Sets the orientation `q` with the diagonal covariance `variance` (roll, pitch, yaw).
void setImuOrientation(const geometry_msgs::Quaternion& q, const std::array<double, 3>& variance,
                       sensor_msgs::Imu* msg);
/// The firmware's orientation estimate `wxyz` ([w, x, y, z], as MBot's angles_quat), normalised,
/// with `variance` on each axis; false (the message keeps "no orientation", REP 145) when its norm
/// is not finite or not within [0.5, 1.5] (not a rotation).
bool setImuOrientationWxyz(const std::array<double, 4>& wxyz, double variance, sensor_msgs::Imu* msg);

/// An Odometry of the planar pose `pose` of `child_frame` in `frame` with forward speed `v`
/// [m/s] and yaw rate `w` [rad/s]; covariances zero (see setDiagonalCovariance).
nav_msgs::Odometry odometryToMsg(const ros::Time& stamp, const std::string& frame, const std::string& child_frame,
                                 const mbot_common::Pose2D& pose, double v, double w);

/// Sets the diagonals of the pose and the twist covariance (all six axes).
void setDiagonalCovariance(double pose_variance, double twist_variance, nav_msgs::Odometry* msg);

}  // namespace mbot_firmware_bridge

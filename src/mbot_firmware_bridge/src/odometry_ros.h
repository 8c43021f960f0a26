// ROS glue of the odometry node: wheel_state + imu in, odom + tf out, reset service.
#pragma once

#include <mbot_msgs/ResetOdometry.h>
#include <mbot_msgs/WheelState.h>
#include <ros/ros.h>
#include <sensor_msgs/Imu.h>
#include <tf2_ros/transform_broadcaster.h>

#include <memory>
#include <string>

#include "mbot_firmware_bridge/diff_drive_odometry.h"

namespace mbot_firmware_bridge {

class OdometryRos {
 public:
  /// Reads the private parameters of `pnh`; on an invalid value logs ROS_FATAL naming it and
  /// leaves ok() false.
  OdometryRos(ros::NodeHandle nh, ros::NodeHandle pnh);
  bool ok() const { return ok_; }

 private:
  void onWheelState(const mbot_msgs::WheelState::ConstPtr& msg);
  void onImu(const sensor_msgs::Imu::ConstPtr& msg);
  bool onReset(mbot_msgs::ResetOdometry::Request& req, mbot_msgs::ResetOdometry::Response& res);
  void publish(const ros::Time& stamp);

  ros::NodeHandle nh_, pnh_;
  bool ok_ = false;
  DiffDriveOdometryOptions opts_;
  std::unique_ptr<DiffDriveOdometry> odo_;
  WheelSampleChecker checker_;
  std::string odom_frame_ = "odom";
  std::string base_frame_ = "base_link";
  bool publish_tf_ = true;

  // Gyro samples since the previous wheel_state.
  double gyro_sum_ = 0.0;
  int gyro_count_ = 0;
  int64_t gyro_nan_ = 0;
  // The latest valid gyro sample, reused for a step without a new one while it is younger
  // than gyro_timeout_ (imu and wheel_state rates differ).
  double last_gyro_ = 0.0;
  ros::Time last_gyro_time_;
  bool have_gyro_ = false;
  double gyro_timeout_ = 0.1;

  int64_t steps_ = 0, gyro_steps_ = 0;

  ros::Subscriber wheel_sub_, imu_sub_;
  ros::Publisher odom_pub_;
  ros::ServiceServer reset_srv_;
  std::unique_ptr<tf2_ros::TransformBroadcaster> tf_;
};

}  // namespace mbot_firmware_bridge

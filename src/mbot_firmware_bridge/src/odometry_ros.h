// ROS glue of the odometry node: wheel_state + imu in, odom + tf out, reset service.
#pragma once

#include <mbot_msgs/ResetOdometry.h>
#include <mbot_msgs/WheelState.h>
#include <ros/ros.h>
#include <sensor_msgs/Imu.h>
#include <tf2_ros/transform_broadcaster.h>

#include <deque>
#include <limits>
#include <memory>
#include <string>

#include "mbot_firmware_bridge/diff_drive_odometry.h"
#include "odometry_options.h"

#include "mbot_common/ros/node_diagnostics.h"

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
  OdometryNodeOptions node_opts_;
  std::unique_ptr<DiffDriveOdometry> odo_;
  WheelSampleChecker checker_;

  /// Integrates the pending wheel samples whose interval the imu has covered (or that waited
  /// longer than gyro_max_latency), in stamp order.
  void processPending();
  /// A stamp more than kTimeJump before the newest: clear every buffer and restart.
  void restartAfterTimeJump(const char* topic, const ros::Time& stamp);
  /// diagnostics: wheel steps and their rate, the gyro's share, its bias, rejected samples.
  void diagnostics(diagnostic_updater::DiagnosticStatusWrapper& st);
  static constexpr double kTimeJump = 1.0;  ///< [s]
  /// Wheel steps waiting for the imu, at most (a memory cap; ~gyro_max_latency is the bound).
  static constexpr size_t kMaxPendingSteps = 2000;
  double last_wheel_stamp_ = -std::numeric_limits<double>::infinity();
  double last_publish_stamp_ = -std::numeric_limits<double>::infinity();  ///< publish_rate

  // Gyro samples by stamp; each wheel_state step takes the mean over its own interval, or
  // holds the latest sample while it is younger than gyro_timeout (the rates differ).
  GyroBuffer gyro_;
  int64_t gyro_nan_ = 0, gyro_late_ = 0;
  struct PendingStep {
    ros::Time stamp;
    WheelSampleChecker::Result chk;
    ros::WallTime arrived;  ///< when the message was received
  };
  std::deque<PendingStep> pending_;

  int64_t steps_ = 0, gyro_steps_ = 0;

  ros::Subscriber wheel_sub_, imu_sub_;
  ros::Publisher odom_pub_;
  ros::ServiceServer reset_srv_;
  ros::WallTimer flush_timer_;
  mbot_common::NodeDiagnostics diagnostics_;
  int64_t diag_steps_ = 0, diag_bad_imu_ = 0;  ///< counters at the last diagnostics
  ros::WallTime diag_time_;
  std::unique_ptr<tf2_ros::TransformBroadcaster> tf_;
};

}  // namespace mbot_firmware_bridge

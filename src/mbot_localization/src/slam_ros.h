// ROS glue of slam_node: scans + tf odometry into Slam; map (latched, at ~map_publish_rate),
// pose, particlecloud, map -> odom, slam_mode (and localization_status in localization_only)
// out; save_map and set_slam_mode services.
#pragma once

#include <mbot_msgs/SetSlamMode.h>
#include <ros/ros.h>
#include <sensor_msgs/LaserScan.h>
#include <std_srvs/Trigger.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_broadcaster.h>
#include <tf2_ros/transform_listener.h>

#include <memory>
#include <string>

#include "mbot_common/pose2d.h"
#include "mbot_common/ros/node_diagnostics.h"
#include "mbot_common/ros/scan_queue.h"
#include "mbot_common/ros/tf_lookup.h"
#include "mbot_localization/slam.h"
#include "scan_input.h"
#include "slam_node_options.h"

namespace mbot_localization {

class SlamNode {
 public:
  SlamNode(ros::NodeHandle nh, ros::NodeHandle pnh);
  bool ok() const { return ok_; }

 private:
  void scanCallback(const sensor_msgs::LaserScan::ConstPtr& msg);
  /// Processes the queued scans whose odometry at the first and last beam has arrived; drops
  /// those that waited longer than tf_timeout after their last beam.
  void processPending();
  void processScan(const sensor_msgs::LaserScan& msg, const mbot_common::Pose2D& o0, const mbot_common::Pose2D& o1);
  void publishMap(const ros::TimerEvent&);
  /// diagnostics (1 Hz): the run's health (Slam::health), WARN with the doubts; in
  /// localization_only the filter's status.
  void diagnostics(diagnostic_updater::DiagnosticStatusWrapper& st);
  bool onSave(std_srvs::Trigger::Request& req, std_srvs::Trigger::Response& res);
  /// set_slam_mode: a new Slam in the requested mode whose map frame is where the old one was.
  bool onSetMode(mbot_msgs::SetSlamMode::Request& req, mbot_msgs::SetSlamMode::Response& res);
  /// The switch itself; false with the reason (nothing changed then).
  bool switchMode(const mbot_msgs::SetSlamMode::Request& req, std::string* message);
  /// Latched `slam_mode` (std_msgs/String): the mode's name.
  void publishMode();
  /// localization_only: `localization_status` with each estimate (the filter's status).
  void publishStatus(const ros::Time& stamp);

  ros::NodeHandle nh_, pnh_;
  bool ok_ = false;
  bool sensor_logged_ = false;  // the sensor-derived options were logged (first scan)
  SlamNodeOptions opts_;
  SlamOptions slam_opts_;
  std::unique_ptr<Slam> slam_;
  tf2_ros::Buffer tf_buffer_;
  mbot_common::TfPoseLookup tf_{tf_buffer_, "slam_node"};
  std::unique_ptr<tf2_ros::TransformListener> tf_listener_;
  tf2_ros::TransformBroadcaster tf_broadcaster_;
  ros::Subscriber scan_sub_;
  ros::Publisher map_pub_, pose_pub_, ellipse_pub_, graph_pub_, cloud_pub_, mode_pub_, status_pub_;
  ros::ServiceServer save_srv_, mode_srv_;
  ros::Timer map_timer_, pending_timer_;
  mbot_common::NodeDiagnostics diagnostics_;
  mbot_common::ScanQueue scans_{"slam_node", 20, 0.5};  ///< scans waiting for their odometry (wait: tf_timeout)
  mbot_common::ScanQueue::PoseAt odom_at_;  ///< odom -> base_link from tf, for scans_
  LaserMounts laser_mounts_;
  TimeJumpDetector time_jump_;
  size_t map_version_ = 0, published_version_ = 0;
};

}  // namespace mbot_localization

// ROS glue of mcl_node: parameters, map (topic or file), scans + tf odometry into the particle
// filter, pose / particlecloud / map -> odom / localization_status (mbot_msgs/LocalizationStatus)
// out, initialpose and global_localization in.
#pragma once

#include <geometry_msgs/PoseWithCovarianceStamped.h>
#include <nav_msgs/OccupancyGrid.h>
#include <ros/ros.h>
#include <sensor_msgs/LaserScan.h>
#include <std_srvs/Empty.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_broadcaster.h>
#include <tf2_ros/transform_listener.h>

#include <memory>
#include <string>

#include "mbot_common/pose2d.h"
#include "mbot_common/ros/scan_queue.h"
#include "mbot_common/ros/tf_lookup.h"
#include "mbot_common/ros/node_diagnostics.h"
#include "mbot_localization/particle_filter.h"
#include "mcl_node_options.h"
#include "scan_input.h"

namespace mbot_localization {

class MclNode {
 public:
  MclNode(ros::NodeHandle nh, ros::NodeHandle pnh);
  /// False when a parameter was invalid (ROS_FATAL already logged).
  bool ok() const { return ok_; }

 private:
  void mapCallback(const nav_msgs::OccupancyGrid::ConstPtr& msg);
  void scanCallback(const sensor_msgs::LaserScan::ConstPtr& msg);
  /// Feeds the filter the queued scans whose odometry has arrived (scan callback and timer).
  void processScans();
  /// One scan into the filter with the odometry at its first and last beam, and the outputs.
  void useScan(const sensor_msgs::LaserScan& scan, const mbot_common::Pose2D& o0, const mbot_common::Pose2D& o1);
  void initialPoseCallback(const geometry_msgs::PoseWithCovarianceStamped::ConstPtr& msg);
  bool globalLocalization(std_srvs::Empty::Request& req, std_srvs::Empty::Response& res);
  void startFilter();
  /// diagnostics: the filter's status, fit, particles and the scan queue's counts.
  void diagnostics(diagnostic_updater::DiagnosticStatusWrapper& st);
  /// Publishes localization_status when the state changed, or always with `force` (each
  /// estimate, each (re)initialisation); `stamp` zero: now.
  void publishStatus(bool force, const ros::Time& stamp = ros::Time());
  /// Publishes pose, map -> odom and (when `cloud`) particlecloud; false when the estimate is not finite.
  // cloud: with the estimate when someone listens; cloud_always: also without listeners (latched)
  bool publish(const ros::Time& stamp, bool cloud, bool cloud_always = false);

  ros::NodeHandle nh_, pnh_;
  bool ok_ = false;
  MclNodeOptions opts_;
  std::unique_ptr<ParticleFilter> pf_;
  bool have_map_ = false;
  tf2_ros::Buffer tf_buffer_;
  mbot_common::TfPoseLookup tf_{tf_buffer_, "mcl_node"};
  std::unique_ptr<tf2_ros::TransformListener> tf_listener_;
  tf2_ros::TransformBroadcaster tf_broadcaster_;
  ros::Subscriber map_sub_, scan_sub_, initial_sub_;
  ros::Publisher pose_pub_, ellipse_pub_, cloud_pub_, status_pub_;
  ros::ServiceServer global_srv_;
  mbot_common::ScanQueue scans_{"mcl_node", 20, 0.1};  ///< scans waiting for odometry (wait: tf_timeout)
  mbot_common::ScanQueue::PoseAt odom_at_;  ///< odom -> base_link from tf, for scans_
  ros::Timer scan_timer_;
  mbot_common::NodeDiagnostics diagnostics_;
  LaserMounts laser_mounts_;
  TimeJumpDetector time_jump_;
  bool have_map_to_odom_ = false;
  int updates_ = 0;
  std::string sensor_logged_;  ///< the sensor summary last logged
  double last_fit_ = 0.0;  ///< fit of the last sensor update (0 after a (re)initialisation)
  LocalizationStatus last_status_ = LocalizationStatus::kUninitialized;
  bool status_published_ = false;
};

}  // namespace mbot_localization

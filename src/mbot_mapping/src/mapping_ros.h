// mapping_node: builds the occupancy grid from `scan` and a pose source (tf map -> base_link,
// or a nav_msgs/Odometry topic such as ground_truth/odom), publishes `map`, offers `save_map`.
#pragma once

#include <nav_msgs/OccupancyGrid.h>
#include <nav_msgs/Odometry.h>
#include <ros/ros.h>
#include <sensor_msgs/LaserScan.h>
#include <std_srvs/Trigger.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>

#include <memory>
#include <string>

#include "mapping_node_options.h"
#include "mbot_common/pose2d.h"
#include "mbot_common/pose_history.h"
#include "mbot_common/ros/scan_queue.h"
#include "mbot_common/ros/tf_lookup.h"
#include "mbot_common/ros/node_diagnostics.h"
#include "mbot_mapping/mapper.h"

namespace mbot_mapping {

class MappingNode {
 public:
  MappingNode(const ros::NodeHandle& nh, const ros::NodeHandle& pnh);
  bool init();

 private:
  void onScan(const sensor_msgs::LaserScanConstPtr& msg);
  void onPose(const nav_msgs::OdometryConstPtr& msg);
  void processPending();
  /// Pose of base_frame at `t`; `warn`: log a tf failure (throttled) instead of failing quietly
  /// while the scan may still wait for it.
  bool poseAt(const ros::Time& t, mbot_common::Pose2D* p, bool warn);
  bool laserPose(const std::string& frame, mbot_common::Pose2D* p);
  void publishMap();
  /// diagnostics: scans inserted and dropped (by reason), the grid's size.
  void diagnostics(diagnostic_updater::DiagnosticStatusWrapper& st);
  bool onSave(std_srvs::Trigger::Request& req, std_srvs::Trigger::Response& res);

  ros::NodeHandle nh_, pnh_;
  MappingNodeOptions opts_;
  std::unique_ptr<Mapper> mapper_;
  tf2_ros::Buffer tf_buffer_;
  std::unique_ptr<tf2_ros::TransformListener> tf_listener_;
  mbot_common::TfPoseLookup tf_{tf_buffer_, "mapping_node"};
  mbot_common::PoseHistory history_{30.0};
  mbot_common::ScanQueue scans_{"mapping_node", 50, 0.5};  ///< scans waiting for poses (wait: pose_wait)
  std::string laser_frame_;
  mbot_common::Pose2D base_to_laser_;
  bool have_laser_ = false;
  ros::Subscriber scan_sub_, pose_sub_;
  ros::Publisher map_pub_;
  ros::ServiceServer save_srv_;
  ros::Timer publish_timer_, pending_timer_;
  size_t dropped_ = 0;           ///< unusable scans (the queue counts its own drops)
  size_t dropped_no_mount_ = 0;  ///< scans without the laser's mounting in tf
  size_t diag_drops_ = 0;        ///< all drops at the last diagnostics
  mbot_common::NodeDiagnostics diagnostics_;
};

}  // namespace mbot_mapping

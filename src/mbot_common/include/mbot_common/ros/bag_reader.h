// Reads scans with their odometry, ground truth and tf straight from a bag (rosbag C++ API, no
// roscore), for the offline tools of every package. ROS glue (library mbot_common_ros).
#pragma once

#include <tf2/buffer_core.h>

#include <cstddef>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "mbot_common/laser_scan.h"
#include "mbot_common/pose2d.h"
#include "mbot_common/pose_history.h"

namespace mbot_common {

struct BagReadOptions {
  std::string bag;                    ///< path of the bag
  std::string scan_topic = "/scan";   ///< sensor_msgs/LaserScan
  std::string base_frame = "base_link";
  /// nav_msgs/Odometry with the pose of base_frame (empty: none).
  std::string odom_topic = "/odom";
  /// When odom_topic has no message: odometry from tf odom_frame -> base_frame (empty: no
  /// fallback).
  std::string odom_frame = "odom";
  bool require_odom = true;           ///< throw when neither gives a pose
  std::string gt_topic;               ///< ground truth nav_msgs/Odometry (empty: none; set: required)
};

struct BagData {
  std::vector<LaserScanData> scans;  ///< in bag order
  std::string laser_frame;           ///< frame of the first scan (leading '/' removed)
  Pose2D base_to_laser;              ///< tf base_frame -> laser_frame when found, else identity
  bool laser_from_tf = false;
  PoseHistory odom;                  ///< pose of base_frame in the odometry frame
  std::string odom_source;           ///< "topic /odom", "tf odom -> base_link" or "" (none)
  PoseHistory truth;                 ///< ground truth (gt_topic)
  size_t scans_in_bag = 0;           ///< messages on scan_topic (also those that were not LaserScans)
  size_t odom_messages = 0;          ///< Odometry messages on odom_topic
  size_t truth_messages = 0;         ///< Odometry messages on gt_topic
  size_t tf_rejected = 0;            ///< malformed transforms that tf refused (skipped)
  double start_time = 0.0;           ///< stamp of the bag's first message [s]
  double duration = 0.0;             ///< bag duration [s]
  /// Every transform of the bag (/tf and /tf_static).
  std::shared_ptr<tf2::BufferCore> tf;

  /// Pose of `child` in `parent` at time t [s] from the bag's tf (interpolated; chains
  /// composed); false when tf cannot answer.
  bool tfPose(const std::string& parent, const std::string& child, double t, Pose2D* pose) const;
};

/// Reads the bag; `progress(fraction)` is called now and then. Throws std::runtime_error with
/// a clear message: bag unreadable or empty, no scans, no odometry (when required), no ground
/// truth (when asked for).
BagData readBag(const BagReadOptions& opts, const std::function<void(double)>& progress = nullptr);

}  // namespace mbot_common

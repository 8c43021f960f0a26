// Reads scans and poses straight from a bag (rosbag C++ API, no roscore) for the offline tools.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "mbot_mapping/pose.h"
#include "mbot_mapping/scan_inserter.h"

namespace mbot_mapping {

struct BagScanOptions {
  std::string bag;
  std::string scan_topic = "/scan";
  std::string pose_topic = "/ground_truth/odom";  ///< nav_msgs/Odometry; used when pose_tf_frame is empty
  std::string pose_tf_frame;                      ///< e.g. "map": poses from tf pose_tf_frame -> base_frame
  std::string base_frame = "base_link";
  double pose_tolerance = 0.05;  ///< how far [s] a scan's first/last beam may lie outside the pose data
};

/// One scan with the base poses at its first and last beam.
struct ScanWithPoses {
  LaserScanData scan;
  Pose2D base_start;
  Pose2D base_end;
};

struct BagScans {
  std::vector<ScanWithPoses> scans;
  Pose2D base_to_laser;          ///< from tf_static/tf when found, else identity
  bool laser_from_tf = false;
  std::string laser_frame;
  size_t scans_in_bag = 0;       ///< scan messages on the scan topic
  size_t scans_without_pose = 0; ///< skipped: no pose covering the scan
  size_t pose_messages = 0;
  double duration = 0.0;         ///< bag duration [s]
};

/// Reads the bag; `progress(fraction)` is called now and then. Throws std::runtime_error with
/// a clear message (bag unreadable, topic missing, no poses).
BagScans readBagScans(const BagScanOptions& opts, const std::function<void(double)>& progress = nullptr);

}  // namespace mbot_mapping

// Reads scans, odometry and ground truth straight from a bag (rosbag C++ API, no roscore) for
// the offline tools.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "mbot_mapping/pose.h"
#include "mbot_mapping/scan_inserter.h"

namespace mbot_localization {

struct BagReadOptions {
  std::string bag;
  std::string scan_topic = "/scan";
  std::string odom_topic = "/odom";  ///< nav_msgs/Odometry; when absent, tf odom_frame -> base_frame
  std::string gt_topic;              ///< nav_msgs/Odometry ground truth (empty: none)
  std::string odom_frame = "odom";
  std::string base_frame = "base_link";
};

struct BagData {
  std::vector<mbot_mapping::LaserScanData> scans;
  mbot_mapping::PoseHistory odom;
  mbot_mapping::PoseHistory truth;
  mbot_mapping::Pose2D base_to_laser;  ///< from tf_static / tf when found, else identity
  bool laser_from_tf = false;
  std::string odom_source;  ///< "topic /odom" or "tf odom -> base_link"
  double duration = 0.0;    ///< bag duration [s]
};

/// Throws std::runtime_error with a clear message (bag unreadable, no scans, no odometry).
BagData readBag(const BagReadOptions& opts, const std::function<void(double)>& progress = nullptr);

}  // namespace mbot_localization

// The bag tools' view of a bag (a thin adapter over mbot_common::readBag, rosbag C++ API, no
// roscore): every scan with the base poses at its first and last beam, from a nav_msgs/Odometry
// topic or from tf.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "mbot_common/laser_scan.h"
#include "mbot_common/pose2d.h"
#include "mbot_common/tool_args.h"

namespace mbot_mapping {

struct BagScanOptions {
  std::string bag;
  std::string scan_topic = "/scan";
  std::string pose_topic = "/ground_truth/odom";  ///< nav_msgs/Odometry; used when pose_tf_frame is empty
  std::string pose_tf_frame;                      ///< e.g. "map": poses from tf pose_tf_frame -> base_frame
  std::string base_frame = "base_link";
  double pose_tolerance = 0.05;  ///< how far [s] a scan's first/last beam may lie outside the pose-topic data
};

/// The bag tools' bag flags: --bag, --scan-topic, --pose-topic, --pose-tf, --base-frame; the
/// values of `o` are the defaults.
inline BagScanOptions bagScanToolOptions(mbot_common::ToolArgs& args, BagScanOptions o) {
  o.bag = args.take("--bag");
  o.scan_topic = args.take("--scan-topic", o.scan_topic);
  o.pose_topic = args.take("--pose-topic", o.pose_topic);
  o.pose_tf_frame = args.take("--pose-tf", o.pose_tf_frame);
  o.base_frame = args.take("--base-frame", o.base_frame);
  return o;
}

/// One scan with the base poses at its first and last beam.
struct ScanWithPoses {
  mbot_common::LaserScanData scan;
  mbot_common::Pose2D base_start;
  mbot_common::Pose2D base_end;
};

struct BagScans {
  std::vector<ScanWithPoses> scans;
  mbot_common::Pose2D base_to_laser;  ///< from tf_static/tf when found, else identity
  bool laser_from_tf = false;
  std::string laser_frame;
  size_t scans_in_bag = 0;        ///< LaserScan messages on the scan topic
  size_t scans_without_pose = 0;  ///< skipped: no pose covering the scan
  size_t pose_messages = 0;       ///< Odometry messages on the pose topic (0 with tf poses)
  double duration = 0.0;          ///< bag duration [s]
};

/// Reads the bag; `progress(fraction)` is called now and then. Throws std::runtime_error with
/// a clear message (bag unreadable or empty, no scans, no poses on the pose topic).
BagScans readBagScans(const BagScanOptions& opts, const std::function<void(double)>& progress = nullptr);

}  // namespace mbot_mapping

// Scan input that mcl_node and slam_node share: a scan stamp that jumps back in time (a bag
// that loops, a restarted simulator) and the laser's mounting from tf (unusable scans and the
// queue for their odometry: mbot_common/ros/scan_queue.h). ROS glue.
#pragma once

#include <ros/time.h>
#include <sensor_msgs/LaserScan.h>

#include <map>
#include <string>

#include "mbot_common/pose2d.h"
#include "mbot_common/ros/tf_lookup.h"

namespace mbot_localization {

/// Remembers the stamp of the last scan and reports a jump back in time.
class TimeJumpDetector {
 public:
  /// True when `stamp` is older than the previous stamp by more than `tolerance` [s]; `stamp`
  /// becomes the previous one either way (`previous`, when given, gets the one before).
  bool jumpedBack(const ros::Time& stamp, double tolerance, ros::Time* previous = nullptr);

 private:
  ros::Time last_;
};

/// The mounting (pose in the base frame) of each laser frame, looked up in tf once and kept.
class LaserMounts {
 public:
  /// The pose of `laser_frame` (a leading '/' ignored) in `base_frame`; false (after the tf
  /// helper's throttled warning) while tf does not have it.
  bool get(const mbot_common::TfPoseLookup& tf, const std::string& base_frame, const std::string& laser_frame,
           mbot_common::Pose2D* mount);

 private:
  std::map<std::string, mbot_common::Pose2D> mounts_;
};

}  // namespace mbot_localization

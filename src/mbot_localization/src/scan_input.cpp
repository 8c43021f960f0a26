#include "scan_input.h"

#include <algorithm>
#include <cmath>

#include "mbot_common/ros/msg_conversion.h"

namespace mbot_localization {

bool TimeJumpDetector::jumpedBack(const ros::Time& stamp, double tolerance, ros::Time* previous) {
  const ros::Time last = last_;
  last_ = stamp;
  if (previous) *previous = last;
  return !last.isZero() && stamp + ros::Duration(tolerance) < last;
}

const char* unusableScanReason(const sensor_msgs::LaserScan& s) {
  if (s.ranges.empty()) return "empty scan (0 beams)";
  if (!std::isfinite(s.angle_min) || !std::isfinite(s.angle_increment) || !std::isfinite(s.time_increment) ||
      !std::isfinite(s.range_min) || !std::isfinite(s.range_max) || !(s.range_max > 0.0f)) {
    return "scan with non-finite angles, time increment or range limits";
  }
  return nullptr;
}

ros::Time lastBeamStamp(const sensor_msgs::LaserScan& s) {
  const double span = s.ranges.size() > 1 ? static_cast<double>(s.time_increment) * (s.ranges.size() - 1) : 0.0;
  return s.header.stamp + ros::Duration(std::max(0.0, span));
}

bool LaserMounts::get(const mbot_common::TfPoseLookup& tf, const std::string& base_frame,
                      const std::string& laser_frame, mbot_common::Pose2D* mount) {
  const std::string laser = mbot_common::stripSlash(laser_frame);
  auto it = mounts_.find(laser);
  if (it == mounts_.end()) {
    const mbot_common::TfPoseResult r = tf.lookup(base_frame, laser, ros::Time(0));
    if (!r) return false;
    it = mounts_.emplace(laser, r.pose).first;
  }
  *mount = it->second;
  return true;
}

}  // namespace mbot_localization

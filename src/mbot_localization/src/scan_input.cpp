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

#include "mbot_common/ros/scan_queue.h"

#include <ros/console.h>

#include <algorithm>
#include <cmath>
#include <utility>

namespace mbot_common {

ros::Time lastBeamStamp(const sensor_msgs::LaserScan& s) {
  const double inc = static_cast<double>(s.time_increment);
  const double span = s.ranges.size() > 1 && std::isfinite(inc) ? inc * static_cast<double>(s.ranges.size() - 1) : 0.0;
  return s.header.stamp + ros::Duration(std::max(0.0, span));
}

const char* unusableScanReason(const sensor_msgs::LaserScan& s) {
  if (s.ranges.empty()) return "empty scan (0 beams)";
  if (!std::isfinite(s.angle_min) || !std::isfinite(s.angle_increment) || !std::isfinite(s.time_increment) ||
      !std::isfinite(s.range_min) || !std::isfinite(s.range_max) || !(s.range_max > 0.0f)) {
    return "scan with non-finite angles, time increment or range limits";
  }
  return nullptr;
}

ScanQueue::ScanQueue(std::string who, size_t capacity, double wait)
    : who_(std::move(who)), capacity_(std::max<size_t>(1, capacity)), wait_(std::max(0.0, wait)) {}

void ScanQueue::push(const sensor_msgs::LaserScan::ConstPtr& scan) {
  while (pending_.size() >= capacity_) {
    pending_.pop_front();
    ++dropped_full_;
    ROS_WARN_THROTTLE(5.0, "%s: %zu scans wait for their poses: dropping the oldest (%zu so far)", who_.c_str(),
                      capacity_, dropped_full_);
  }
  pending_.push_back(scan);
}

void ScanQueue::process(const ros::Time& now, const PoseAt& pose_at, const Use& use) {
  while (!pending_.empty()) {
    const sensor_msgs::LaserScan::ConstPtr msg = pending_.front();
    const ros::Time t0 = msg->header.stamp, t1 = lastBeamStamp(*msg);
    const bool give_up = (now - t1).toSec() > wait_;
    Pose2D a, b;
    if (pose_at(t1, give_up, &b) && pose_at(t0, give_up, &a)) {
      pending_.pop_front();
      ++used_;
      use(*msg, a, b);
      continue;
    }
    if (!give_up) return;  // may still come: keep the order
    pending_.pop_front();
    ++dropped_late_;
    ROS_WARN_THROTTLE(5.0, "%s: no pose at the scan's first and last beam (%.3f .. %.3f) %.2f s after it: scan "
                      "dropped (%zu so far)", who_.c_str(), t0.toSec(), t1.toSec(), wait_, dropped_late_);
  }
}

ScanQueue::PoseAt tfPoseSource(const TfPoseLookup& tf, const std::string& target, const std::string& source) {
  return [&tf, target, source](const ros::Time& t, bool give_up, Pose2D* p) {
    const TfPoseResult r = tf.lookup(target, source, t, 0.0, give_up);
    if (r) *p = r.pose;
    return r.ok();
  };
}

}  // namespace mbot_common

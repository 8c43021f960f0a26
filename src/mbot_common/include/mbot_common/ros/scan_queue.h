// Laser scans waiting for the robot's pose: odometry (tf or a pose topic) usually arrives after
// a scan, and a scan's last beam is up to its sweep time later than its stamp. mapping_node,
// mcl_node and slam_node each need the pose at the first and the last beam; a callback that
// blocks on tf, or one that gives up at once and assumes the robot stood still during the
// sweep, turns a late tf into a wrong scan. ScanQueue keeps the scans in order until both
// poses are known, or until they have waited long enough, and never blocks. ROS glue (library
// mbot_common_ros).
#pragma once

#include <ros/time.h>
#include <sensor_msgs/LaserScan.h>

#include <cstddef>
#include <deque>
#include <functional>
#include <string>

#include "mbot_common/pose2d.h"
#include "mbot_common/ros/tf_lookup.h"

namespace mbot_common {

/// Stamp of the scan's last beam: its stamp plus time_increment for each further beam (a
/// negative or non-finite time_increment counts as 0).
ros::Time lastBeamStamp(const sensor_msgs::LaserScan& scan);

/// Why a scan cannot be used at all, or nullptr when it can: no beams, or a non-finite angle,
/// time increment or range limit, or range_max <= 0.
const char* unusableScanReason(const sensor_msgs::LaserScan& scan);

class ScanQueue {
 public:
  /// The robot's pose at time t, or false while it is not known. `give_up`: this is the last
  /// try for the scan (the source may log why it failed; before that a miss is normal).
  using PoseAt = std::function<bool(const ros::Time& t, bool give_up, Pose2D* pose)>;
  /// A scan with the poses at its first and last beam.
  using Use = std::function<void(const sensor_msgs::LaserScan& scan, const Pose2D& start, const Pose2D& end)>;

  /// `who`: the node's name for the log lines; `capacity`: scans kept at most (the oldest drops
  /// out); `wait` [s, ROS time]: a scan still without both poses this long after its last beam
  /// is dropped.
  ScanQueue(std::string who, size_t capacity, double wait);

  /// Queues a scan (a full queue drops its oldest, with a throttled warning).
  void push(const sensor_msgs::LaserScan::ConstPtr& scan);
  /// Hands each scan whose poses are known to `use`, oldest first, and drops the ones that
  /// waited `wait` (a throttled warning); stops at the first scan that may still wait, so the
  /// scans are used in order. `now`: the current ROS time.
  void process(const ros::Time& now, const PoseAt& pose_at, const Use& use);
  void clear() { pending_.clear(); }

  size_t size() const { return pending_.size(); }
  size_t used() const { return used_; }
  size_t droppedLate() const { return dropped_late_; }  ///< waited `wait` without their poses
  size_t droppedFull() const { return dropped_full_; }  ///< pushed out of a full queue
  double wait() const { return wait_; }

 private:
  std::string who_;
  size_t capacity_;
  double wait_;
  std::deque<sensor_msgs::LaserScan::ConstPtr> pending_;
  size_t used_ = 0, dropped_late_ = 0, dropped_full_ = 0;
};

/// The pose source of a ScanQueue that looks up `source` in `target` in tf at each time (the
/// lookup's throttled warning only on the last try). `tf` must outlive the returned function.
ScanQueue::PoseAt tfPoseSource(const TfPoseLookup& tf, const std::string& target, const std::string& source);

}  // namespace mbot_common

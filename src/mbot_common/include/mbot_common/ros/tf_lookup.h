// The one tf helper: the pose of a frame in another as a Pose2D, with a typed failure and a
// throttled warning that names the frames and the time, never silent. ROS glue (library
// mbot_common_ros).
#pragma once

#include <ros/time.h>
#include <tf2_ros/buffer.h>

#include <map>
#include <string>
#include <utility>

#include "mbot_common/pose2d.h"

namespace mbot_common {

enum class TfError {
  kNone,         ///< found
  kLookup,       ///< tf has no such transform at that time (unknown frame, extrapolation, timeout)
  kNotFinite,    ///< the transform is not finite (or its rotation has no yaw)
};
const char* tfErrorName(TfError e);  ///< "", "Lookup", "NotFinite"

struct TfPoseResult {
  TfError error = TfError::kNone;
  std::string message;  ///< why it failed (empty when found)
  Pose2D pose;          ///< the pose of `source` in `target` (x, y, yaw)
  ros::Time stamp;      ///< the transform's stamp
  bool ok() const { return error == TfError::kNone; }
  explicit operator bool() const { return ok(); }
};

/// Looks up poses in a tf2 buffer; one per node. Failures are logged as warnings throttled per
/// (target, source) pair, so one missing transform never hides another.
class TfPoseLookup {
 public:
  /// `who`: the node's name for the log lines; `warn_period`: seconds between two warnings
  /// about the same pair (wall time, so it works at any sim speed-up).
  TfPoseLookup(const tf2_ros::Buffer& buffer, std::string who, double warn_period = 5.0);

  /// The pose of `source` in `target` at `time` (ros::Time(0): the latest), waiting up to
  /// `timeout` seconds. On failure, a throttled warning (unless `warn` is false) and the typed
  /// error with its message.
  TfPoseResult lookup(const std::string& target, const std::string& source, const ros::Time& time,
                      double timeout = 0.0, bool warn = true) const;
  /// The pose of `source` in `target` composed through `via` from each link's *latest*
  /// transform: (target <- via) x (via <- source). For a slow link on top of a fast one (SLAM's
  /// map -> odom over odom -> base_link): tf's own latest common time would be the slow link's.
  /// stamp = the via -> source link's; `upper_stamp` (optional) gets the target -> via link's.
  /// Warnings like lookup().
  TfPoseResult lookupThrough(const std::string& target, const std::string& via, const std::string& source,
                             ros::Time* upper_stamp = nullptr, bool warn = true) const;

 private:
  const tf2_ros::Buffer& buffer_;
  std::string who_;
  double warn_period_;
  mutable std::map<std::pair<std::string, std::string>, double> last_warn_;  ///< wall time [s]
};

}  // namespace mbot_common

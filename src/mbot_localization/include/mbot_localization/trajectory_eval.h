// Pose files and accuracy metrics: trajectory error against ground truth and the Kümmerle et
// al. (2009) relation metric. Core library: no ROS headers.
#pragma once

#include <string>
#include <vector>

#include "mbot_common/pose2d.h"
#include "mbot_common/pose_history.h"

namespace mbot_localization {

struct StampedPose {
  double t = 0.0;  ///< [s]
  mbot_common::Pose2D p;
};

/// Reads "stamp x y theta" lines ('#' comments and blank lines skipped). Throws
/// std::runtime_error naming the file and line on a malformed line or an unreadable file.
std::vector<StampedPose> readPoseFile(const std::string& path);
/// Writes one "stamp x y theta" line per pose (stamp with 9 decimals). Throws on failure.
void writePoseFile(const std::string& path, const std::vector<StampedPose>& poses);

/// Estimate against ground truth at the estimate's stamps.
struct TrajectoryError {
  size_t evaluated = 0;       ///< poses with ground truth at their stamp
  size_t skipped = 0;         ///< poses without ground truth (outside its time span)
  double rms_position = 0.0;  ///< [m]
  double max_position = 0.0;  ///< [m]
  double mean_position = 0.0;  ///< [m]
  double rms_heading = 0.0;   ///< [rad]
  std::vector<double> t, position_error, heading_error;  ///< per evaluated pose
  std::vector<mbot_common::Pose2D> estimate, truth;                   ///< per evaluated pose
};

/// Ground truth is interpolated (PoseHistory) at each stamp; `skip_before` drops estimates
/// earlier than this time [s] (e.g. a global-localization convergence phase).
TrajectoryError evaluateTrajectory(const std::vector<StampedPose>& estimate, const mbot_common::PoseHistory& truth,
                                   double tolerance = 0.0, double skip_before = -1e300);

/// A localization run judged against a reference trajectory (ground truth, or the trajectory
/// SLAM optimised on the same data, in the same map frame).
struct LocalizationEval {
  size_t evaluated = 0;            ///< poses with a reference at their stamp
  double localized_after = -1.0;   ///< [s] from the first pose to the first `localized` one (-1: never)
  double converged_after = -1.0;   ///< [s] ... to the first `localized` pose within `wrong_error` (-1: never)
  size_t wrong_localized = 0;      ///< `localized` poses farther than `wrong_error` from the reference
  size_t status_changes = 0;       ///< changes of the localized flag after the first `localized` pose
  /// Position error [m] of the poses from the first `localized` one on: median, 95th and 99th
  /// percentile, maximum (0 when there are none).
  double median = 0.0, p95 = 0.0, p99 = 0.0, max = 0.0;
};

/// `localized[i]` is the status at `estimate[i]`. The reference is interpolated (linearly,
/// within `tolerance` [s] of its samples) at each pose's stamp; poses outside it are skipped.
LocalizationEval evaluateLocalization(const std::vector<StampedPose>& estimate, const std::vector<bool>& localized,
                                      const std::vector<StampedPose>& reference, double wrong_error = 0.5,
                                      double tolerance = 0.5);

/// A ground-truth relation: the pose of the robot at t2 in the frame of the robot at t1.
struct Relation {
  double t1 = 0.0, t2 = 0.0;
  mbot_common::Pose2D d;
};
/// Reads "t1 t2 x y z roll pitch yaw" lines. Throws std::runtime_error on a malformed line.
std::vector<Relation> readRelations(const std::string& path);

struct RelationError {
  size_t used = 0, total = 0;
  double trans_mean = 0.0, trans_std = 0.0;  ///< [m]
  double rot_mean = 0.0, rot_std = 0.0;      ///< [rad]
  std::vector<double> t, trans_error, rot_error;  ///< per used relation (t = t2)
};

/// The metric of Kümmerle et al.: for each relation with estimates at both stamps (matched
/// within `stamp_tolerance` s), d = x(t1)^-1 x(t2), e = d^-1 d*, statistics of |translation(e)|
/// and |rotation(e)| (standard deviation with the 1/n convention).
RelationError evaluateRelations(const std::vector<StampedPose>& estimate, const std::vector<Relation>& relations,
                                double stamp_tolerance = 1e-3);

}  // namespace mbot_localization

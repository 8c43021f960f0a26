// The exploration state machine: IDLE -> IN_PROGRESS -> RETURNING_HOME -> COMPLETE, FAILED with a
// reason. Driven by time and inputs only (the node feeds it), so every transition is
// unit-tested. Core: no ROS.
#pragma once

#include <string>

#include "mbot_common/pose2d.h"

namespace mbot_explore {

/// Numbers equal mbot_msgs/ExplorationStatus's constants.
enum class ExploreState { kInProgress = 0, kReturningHome = 1, kComplete = 2, kFailed = 3, kIdle = 4 };
const char* exploreStateName(ExploreState s);  ///< "IN_PROGRESS", ...

struct ExplorerOptions {
  double stuck_timeout = 60.0;       ///< [s] FAILED when the robot moves less than stuck_distance for this long, > 0
  double stuck_distance = 0.1;       ///< [m] movement that counts as progress, > 0
  double localization_grace = 5.0;   ///< [s] localization LOST for longer than this: FAILED, >= 0
  double home_tolerance = 0.05;      ///< [m] home reached within this, > 0
  int home_plan_attempts = 5;        ///< consecutive failed plans home before FAILED, >= 1
  /// [m^2] no reachable frontier left while less free space than this is known: FAILED "boxed
  /// in" (the robot cannot get anywhere), not COMPLETE, >= 0 (0: never)
  double min_free_area = 1.0;
  bool valid(std::string* why) const;
};

struct ExplorerInputs {
  bool pose_valid = false;
  mbot_common::Pose2D pose;
  bool localization_lost = false;   ///< localization reports LOST now
  /// no fresh robot pose now (tf map -> base_link missing, or older than the node's
  /// pose_timeout: the localization stopped publishing); FAILED after localization_grace too
  bool pose_missing = false;
  bool exploration_done = false;    ///< IN_PROGRESS: no reachable frontier target is left
  std::string done_note;            ///< e.g. "2 unreachable frontiers" (kept in the reason)
  double free_area = 0.0;           ///< [m^2] known free area of the map (with exploration_done)
  bool home_plan_failed = false;    ///< RETURNING_HOME: the last plan home failed (one attempt)
  bool home_plan_ok = false;        ///< RETURNING_HOME: the last plan home succeeded (resets the count)
};

class Explorer {
 public:
  explicit Explorer(const ExplorerOptions& opts = ExplorerOptions());
  const ExplorerOptions& options() const { return opts_; }

  /// IDLE, COMPLETE or FAILED -> IN_PROGRESS with `home` as the start pose (false with the
  /// reason when already running or `home` is not finite).
  bool start(double now, const mbot_common::Pose2D& home, std::string* why);
  /// Any state -> IDLE.
  void stop(double now, const std::string& why = "stopped");
  /// One step; returns true when the state changed.
  bool update(double now, const ExplorerInputs& in);

  ExploreState state() const { return state_; }
  bool running() const { return state_ == ExploreState::kInProgress || state_ == ExploreState::kReturningHome; }
  const std::string& reason() const { return reason_; }
  const mbot_common::Pose2D& home() const { return home_; }
  double distance() const { return distance_; }  ///< driven since start [m]
  double elapsed(double now) const;              ///< since start [s], frozen when finished
  int transitions() const { return transitions_; }

 private:
  void enter(ExploreState s, const std::string& why, double now);

  ExplorerOptions opts_;
  ExploreState state_ = ExploreState::kIdle;
  std::string reason_;
  mbot_common::Pose2D home_;
  double started_at_ = 0.0, ended_at_ = -1.0;
  double distance_ = 0.0;
  bool have_last_ = false;
  mbot_common::Pose2D last_, anchor_;
  double anchor_at_ = 0.0;
  double lost_since_ = -1.0;
  double missing_since_ = -1.0;
  int home_failures_ = 0;
  int transitions_ = 0;
};

}  // namespace mbot_explore

// Choice of the frontier target: planned path cost traded against the expected information
// gain, with commitment (hysteresis, replan period), progress monitoring and a blacklist that is
// retried once at the end. Core: no ROS. The path cost comes from a callback (the planner's cost
// field in the node, exact values in the tests).
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "mbot_explore/frontier_goals.h"

namespace mbot_explore {

struct TargetSelectorOptions {
  double cost_weight = 1.0;           ///< score per metre of planned path cost, >= 0
  double gain_weight = 0.1;           ///< score per m^2 of unknown area within lidar range, >= 0
  double min_frontier_length = 0.3;   ///< [m] shorter frontiers only when no longer one is reachable, >= 0
  double replan_period = 3.0;         ///< [s] a committed target is re-evaluated this often, > 0
  double hysteresis = 1.0;            ///< [score] another target must be better by this to switch, >= 0
  double reached_distance = 0.15;     ///< [m] the target is reached when the robot is this close, > 0
  /// [s] > 0; no approach by progress_distance (nor a goal that moved with its receding
  /// frontier) within this: blacklisted
  double progress_timeout = 20.0;
  double progress_distance = 0.2;     ///< [m] path-cost decrease that counts as progress, > 0
  double blacklist_radius = 0.4;      ///< [m] goals within this of a blacklisted one are skipped, > 0
  double match_radius = 0.5;          ///< [m] the target follows the nearest goal within this as the map grows, > 0
  /// [s] > 0; a reached target's area, or one whose frontier disappeared, is skipped this long
  /// (the map catches up with the scans); a second time it is skipped until the final retry
  double revisit_delay = 5.0;
  /// The BotLab report's commitment: a target whose frontier disappeared (seen on the way) is
  /// still driven to until it is reached or replan_period has passed. false: dropped at once.
  bool keep_target_when_seen = false;
  bool valid(std::string* why) const;
};

/// A candidate target: a frontier's goal cell (FrontierGoal with found = true).
using Candidate = FrontierGoal;
/// Planned path cost [m-equivalent] from the robot to (x, y); +inf when unreachable. A
/// candidate's cost is this + its extra_cost.
using PathCostFn = std::function<double(double x, double y)>;

struct Target {
  bool active = false;
  int frontier_id = -1;
  double x = 0.0, y = 0.0;   ///< goal [m]
  double cost = 0.0;         ///< path cost at the last decision
  double gain_m2 = 0.0;
  double score = 0.0;        ///< cost_weight * cost - gain_weight * gain (lower is better)
  double chosen_at = 0.0;    ///< [s]
  bool staged = false;       ///< a staging point towards an unreachable goal (FrontierGoal::staged)
};

struct BlacklistEntry {
  double x = 0.0, y = 0.0;  ///< [m]
  std::string why;
  bool after_retry = false;  ///< added after the final retry (permanent)
  double until = -1.0;       ///< [s] a reached area: skipped until then (< 0: until the final retry)
  bool reached = false;      ///< a reached target or one whose frontier disappeared, not a failure
  bool staged = false;       ///< a reached staging point: skips staged candidates only
};

struct Decision {
  /// kWaiting: no target now, but a recently reached area comes back after revisit_delay.
  enum class Kind { kTarget, kWaiting, kExhausted };
  Kind kind = Kind::kExhausted;
  Target target;
  bool new_target = false;   ///< a different target than before (the node plans to it)
  bool goal_moved = false;   ///< same target, goal moved by > reached_distance (the node replans)
  bool switched = false;     ///< dropped the previous target for a better one
  std::string why;           ///< why the target changed (empty when kept)
  int reachable = 0;         ///< candidates with a finite cost, not blacklisted
  int unreachable = 0;       ///< candidates with an infinite cost
};

class TargetSelector {
 public:
  explicit TargetSelector(const TargetSelectorOptions& opts = TargetSelectorOptions());
  const TargetSelectorOptions& options() const { return opts_; }

  /// One decision at time `now` [s] with the robot at (rx, ry).
  Decision decide(double now, double rx, double ry, const std::vector<Candidate>& candidates, const PathCostFn& cost);
  /// The current target could not be planned to: it is blacklisted and dropped.
  void reportPlanFailure(const std::string& why);
  /// Forget the target, the blacklist and the counters (a new exploration).
  void reset();
  /// Drop the current target without blacklisting it.
  void clearTarget() { target_.active = false; }

  const Target& target() const { return target_; }
  int switches() const { return switches_; }
  /// Blacklist entries ever added for a failure (plan failed, no progress); reached targets
  /// are skipped areas too ("reached") but not counted.
  int blacklistedCount() const { return blacklisted_count_; }
  const std::vector<BlacklistEntry>& blacklist() const { return blacklist_; }
  bool retried() const { return retried_; }
  /// A candidate at (x, y) is skipped (at time `now`); reached staging points skip staged candidates only.
  bool isBlacklisted(double x, double y, double now = -1e300, bool staged = false) const;
  /// Seconds since the path cost to the target last decreased by progress_distance.
  double secondsWithoutProgress(double now) const { return target_.active ? now - progress_at_ : 0.0; }
  double score(double cost, double gain_m2) const { return opts_.cost_weight * cost - opts_.gain_weight * gain_m2; }

 private:
  void addBlacklist(double x, double y, const std::string& why);
  void addReached(double now, double x, double y, bool staged, const char* why);
  bool applies(const BlacklistEntry& b, double x, double y, double now, bool staged) const;
  void commit(double now, const Candidate& c, double cost);

  TargetSelectorOptions opts_;
  Target target_;
  double evaluated_at_ = 0.0;
  double best_cost_ = 0.0;
  double progress_at_ = 0.0;
  int switches_ = 0;
  int blacklisted_count_ = 0;
  bool retried_ = false;
  std::vector<BlacklistEntry> blacklist_;
};

}  // namespace mbot_explore

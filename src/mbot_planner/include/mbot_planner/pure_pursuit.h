// Pure Pursuit path follower (the BotLab report's law) with turn-in-place, final approach,
// and velocity/acceleration limits. Core library: no ROS.
#pragma once

#include <string>
#include <vector>

#include "mbot_common/pose2d.h"
#include "mbot_planner/astar_planner.h"

namespace mbot_planner {

struct PurePursuitOptions {
  double lookahead = 0.4;             ///< [m] L, > 0
  double linear_gain = 1.0;           ///< k_v: v = k_v * distance to go [1/s], > 0
  double angular_gain = 2.0;          ///< k_w: w = k_w * 2 v y_L / L^2, > 0
  double max_linear = 0.3;            ///< [m/s] > 0
  double min_linear = 0.03;           ///< [m/s] floor while driving (motor dead-band), [0, max_linear]
  double max_angular = 2.5;           ///< [rad/s] > 0
  double max_linear_accel = 0.6;      ///< [m/s^2] > 0
  double max_angular_accel = 6.0;     ///< [rad/s^2] > 0
  double turn_in_place_angle = 0.9;   ///< [rad] heading error above which the robot turns in place, (0, pi]
  double turn_in_place_exit = 0.3;    ///< [rad] turning in place ends below this error, (0, turn_in_place_angle]
  double turn_gain = 3.0;             ///< [1/s] w = turn_gain * heading error while turning in place, > 0
  double goal_tolerance = 0.02;       ///< [m] stop when this close to the last waypoint, > 0
  double search_window = 1.0;         ///< [m] how far ahead of the last progress the nearest point is searched, > 0
  /// [m] >= 0 (0 = off): the lookahead shrinks (down to min_lookahead) until every path vertex
  /// between the nearest point and the target is within this of the straight line from the
  /// robot to the target, so the robot does not cut a corner (a wall end) by more than this
  double max_corner_cut = 0.03;
  double min_lookahead = 0.15;        ///< [m] (0, lookahead]: the shortest lookahead max_corner_cut may use
  bool valid(std::string* why) const;
};

struct Command {
  double v = 0.0;  ///< [m/s]
  double w = 0.0;  ///< [rad/s]
};

enum class FollowState { kIdle, kTurning, kTracking, kArrived };

/// The arc Pure Pursuit steers along: the circle through the robot, tangent to its heading, and
/// through `target` (curvature 2 y / (x^2 + y^2), target at (x, y) in the robot's frame),
/// sampled from the robot to the target about every `step` metres (at least 2 points; a
/// straight segment when the target lies on the heading line). Non-finite input: empty.
std::vector<Point2> pursuitArc(const mbot_common::Pose2D& pose, const Point2& target, double step = 0.02);
const char* followStateName(FollowState s);

class PurePursuit {
 public:
  /// Throws std::invalid_argument when the options are invalid.
  explicit PurePursuit(const PurePursuitOptions& opts = PurePursuitOptions());
  const PurePursuitOptions& options() const { return opts_; }

  /// A new path (>= 1 point; an empty path stops). Resets the progress; keeps the current
  /// velocity so the acceleration limits apply across path changes.
  void setPath(const std::vector<Point2>& path);
  void clear();
  /// One control step: the pose now and the time since the previous step [s] (> 0).
  Command update(const mbot_common::Pose2D& pose, double dt);
  /// Command a stop (decelerating within the limits); used on a stale pose.
  Command stop(double dt);

  FollowState state() const { return state_; }
  bool hasPath() const { return !path_.empty(); }
  /// Remaining path length from the current progress point [m].
  double distanceToGo() const { return dist_to_go_; }
  Point2 lookaheadPoint() const { return target_; }
  /// The lookahead of the last update [m]: lookahead, or shorter before a corner (max_corner_cut).
  double lastLookahead() const { return last_lookahead_; }
  const std::vector<Point2>& path() const { return path_; }

 private:
  Command limit(double v, double w, double dt);
  Point2 pointAt(double s) const;  ///< point at arc length s along the path
  /// Largest distance of the path vertices strictly between arc lengths s0 and s1 from the
  /// segment a -> b.
  double cornerCut(const Point2& a, double s0, double s1, const Point2& b) const;

  PurePursuitOptions opts_;
  std::vector<Point2> path_;
  std::vector<double> cum_;  ///< arc length at each vertex
  double progress_ = 0.0;    ///< arc length of the nearest point found last
  double dist_to_go_ = 0.0;
  Point2 target_;
  double last_lookahead_ = 0.0;
  FollowState state_ = FollowState::kIdle;
  Command last_;
};

}  // namespace mbot_planner

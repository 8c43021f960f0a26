#include "mbot_planner/pure_pursuit.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace mbot_planner {

std::vector<Point2> pursuitArc(const mbot_common::Pose2D& pose, const Point2& target, double step) {
  if (!mbot_common::isFinite(pose) || !std::isfinite(target.x) || !std::isfinite(target.y) || !(step > 0.0)) return {};
  const double c = std::cos(pose.theta), s = std::sin(pose.theta);
  const double dx = target.x - pose.x, dy = target.y - pose.y;
  const double x = c * dx + s * dy, y = -s * dx + c * dy;  // the target in the robot's frame
  const double d2 = x * x + y * y;
  std::vector<Point2> out;
  if (d2 < 1e-12) return {{pose.x, pose.y}};
  const double kappa = 2.0 * y / d2;
  // Heading change along the arc to the target: twice the chord's angle to the heading.
  const double turn = 2.0 * std::atan2(y, x);
  const double length = std::abs(kappa) < 1e-9 ? std::sqrt(d2) : std::abs(turn / kappa);
  const int n = std::max(1, static_cast<int>(std::ceil(length / step)));
  out.reserve(static_cast<size_t>(n) + 1);
  for (int i = 0; i <= n; ++i) {
    const double t = length * i / n;
    double lx, ly;  // the point at arc length t, in the robot's frame
    if (std::abs(kappa) < 1e-9) {
      lx = t * (x >= 0.0 ? 1.0 : -1.0);
      ly = 0.0;
    } else {
      lx = std::sin(kappa * t) / kappa;
      ly = (1.0 - std::cos(kappa * t)) / kappa;
    }
    out.push_back({pose.x + c * lx - s * ly, pose.y + s * lx + c * ly});
  }
  return out;
}

namespace {
double clampAbs(double v, double m) { return std::max(-m, std::min(m, v)); }
}  // namespace

const char* followStateName(FollowState s) {
  switch (s) {
    case FollowState::kIdle: return "idle";
    case FollowState::kTurning: return "turning";
    case FollowState::kTracking: return "tracking";
    case FollowState::kArrived: return "arrived";
  }
  return "unknown";
}

bool PurePursuitOptions::valid(std::string* why) const {
  auto fail = [why](const char* s) {
    if (why) *why = s;
    return false;
  };
  auto pos = [](double v) { return v > 0.0 && std::isfinite(v); };
  if (!pos(lookahead) || lookahead > 10.0) return fail("lookahead must be in (0, 10] m");
  if (!pos(linear_gain)) return fail("linear_gain must be > 0 (1/s)");
  if (!pos(angular_gain)) return fail("angular_gain must be > 0");
  if (!pos(max_linear) || max_linear > 5.0) return fail("max_linear must be in (0, 5] m/s");
  if (!(min_linear >= 0.0 && min_linear <= max_linear)) return fail("min_linear must be in [0, max_linear] m/s");
  if (!pos(max_angular) || max_angular > 20.0) return fail("max_angular must be in (0, 20] rad/s");
  if (!pos(max_linear_accel)) return fail("max_linear_accel must be > 0 m/s^2");
  if (!pos(max_angular_accel)) return fail("max_angular_accel must be > 0 rad/s^2");
  if (!(turn_in_place_angle > 0.0 && turn_in_place_angle <= M_PI)) return fail("turn_in_place_angle must be in (0, pi] rad");
  if (!(turn_in_place_exit > 0.0 && turn_in_place_exit <= turn_in_place_angle))
    return fail("turn_in_place_exit must be in (0, turn_in_place_angle] rad");
  if (!pos(turn_gain)) return fail("turn_gain must be > 0 (1/s)");
  if (!pos(goal_tolerance) || goal_tolerance > 5.0) return fail("goal_tolerance must be in (0, 5] m");
  if (!pos(search_window)) return fail("search_window must be > 0 m");
  if (!(max_corner_cut >= 0.0 && std::isfinite(max_corner_cut))) return fail("max_corner_cut must be >= 0 m");
  if (!(min_lookahead > 0.0 && min_lookahead <= lookahead)) return fail("min_lookahead must be in (0, lookahead] m");
  return true;
}

PurePursuit::PurePursuit(const PurePursuitOptions& opts) : opts_(opts) {
  std::string why;
  if (!opts_.valid(&why)) throw std::invalid_argument("PurePursuit: " + why);
}

void PurePursuit::setPath(const std::vector<Point2>& path) {
  path_.clear();
  cum_.clear();
  for (const Point2& p : path) {
    if (!path_.empty() && std::hypot(p.x - path_.back().x, p.y - path_.back().y) < 1e-9) continue;
    cum_.push_back(path_.empty() ? 0.0 : cum_.back() + std::hypot(p.x - path_.back().x, p.y - path_.back().y));
    path_.push_back(p);
  }
  progress_ = 0.0;
  dist_to_go_ = cum_.empty() ? 0.0 : cum_.back();
  state_ = path_.empty() ? FollowState::kIdle : FollowState::kTracking;
  if (!path_.empty()) target_ = path_.front();
}

void PurePursuit::clear() { setPath({}); }

Point2 PurePursuit::pointAt(double s) const {
  if (s <= 0.0) return path_.front();
  if (s >= cum_.back()) return path_.back();
  const size_t i = static_cast<size_t>(std::upper_bound(cum_.begin(), cum_.end(), s) - cum_.begin()) - 1;
  const double t = (s - cum_[i]) / (cum_[i + 1] - cum_[i]);
  return {path_[i].x + t * (path_[i + 1].x - path_[i].x), path_[i].y + t * (path_[i + 1].y - path_[i].y)};
}

double PurePursuit::cornerCut(const Point2& a, double s0, double s1, const Point2& b) const {
  const double bx = b.x - a.x, by = b.y - a.y;
  const double len2 = bx * bx + by * by;
  double worst = 0.0;
  // The vertices strictly between s0 and s1 (cum_ is sorted).
  for (size_t i = static_cast<size_t>(std::upper_bound(cum_.begin(), cum_.end(), s0) - cum_.begin());
       i < path_.size() && cum_[i] < s1; ++i) {
    const double px = path_[i].x - a.x, py = path_[i].y - a.y;
    double t = len2 > 1e-18 ? (px * bx + py * by) / len2 : 0.0;
    t = std::max(0.0, std::min(1.0, t));
    worst = std::max(worst, std::hypot(px - t * bx, py - t * by));
  }
  return worst;
}

Command PurePursuit::limit(double v, double w, double dt) {
  v = clampAbs(v, opts_.max_linear);
  w = clampAbs(w, opts_.max_angular);
  v = last_.v + clampAbs(v - last_.v, opts_.max_linear_accel * dt);
  w = last_.w + clampAbs(w - last_.w, opts_.max_angular_accel * dt);
  last_ = {v, w};
  return last_;
}

Command PurePursuit::stop(double dt) { return limit(0.0, 0.0, dt); }

Command PurePursuit::update(const mbot_common::Pose2D& pose, double dt) {
  if (!(dt > 0.0) || !std::isfinite(dt)) dt = 1e-3;
  if (path_.empty() || state_ == FollowState::kArrived || state_ == FollowState::kIdle) return stop(dt);
  const Point2& end = path_.back();
  const double to_end = std::hypot(end.x - pose.x, end.y - pose.y);
  // Nearest point on the path within the search window ahead of the last progress.
  double best_s = progress_, best_d = 1e300;
  const double s_max = progress_ + opts_.search_window;
  for (size_t i = 0; i + 1 < path_.size() && cum_[i] <= s_max; ++i) {
    if (cum_[i + 1] < progress_) continue;
    const double ax = path_[i].x, ay = path_[i].y;
    const double bx = path_[i + 1].x - ax, by = path_[i + 1].y - ay;
    const double len = cum_[i + 1] - cum_[i];
    double t = ((pose.x - ax) * bx + (pose.y - ay) * by) / (len * len);
    t = std::max(0.0, std::min(1.0, t));
    double s = cum_[i] + t * len;
    if (s < progress_) s = progress_;
    if (s > s_max) s = s_max;
    const Point2 p = pointAt(s);
    const double d = std::hypot(p.x - pose.x, p.y - pose.y);
    if (d < best_d) best_d = d, best_s = s;
  }
  progress_ = best_s;
  dist_to_go_ = cum_.back() - progress_;
  const double remaining = std::max(dist_to_go_, to_end);
  if (to_end <= opts_.goal_tolerance && dist_to_go_ <= opts_.lookahead) {
    state_ = FollowState::kArrived;
    return stop(dt);
  }
  // The lookahead, shortened before a corner so that the straight way to the target does not
  // cut it by more than max_corner_cut (steps of 0.02 m: the cut shrinks with the lookahead).
  double look = opts_.lookahead;
  const Point2 here{pose.x, pose.y};
  if (opts_.max_corner_cut > 0.0) {
    while (look > opts_.min_lookahead &&
           cornerCut(here, progress_, progress_ + look, pointAt(progress_ + look)) > opts_.max_corner_cut) {
      look = std::max(opts_.min_lookahead, look - 0.02);
    }
  }
  last_lookahead_ = look;
  target_ = pointAt(progress_ + look);
  // Target in the robot frame.
  const double dx = target_.x - pose.x, dy = target_.y - pose.y;
  const double c = std::cos(pose.theta), s = std::sin(pose.theta);
  const double xl = c * dx + s * dy, yl = -s * dx + c * dy;
  const double l2 = xl * xl + yl * yl;
  const double alpha = std::atan2(yl, xl);
  if (state_ == FollowState::kTracking && std::abs(alpha) > opts_.turn_in_place_angle) state_ = FollowState::kTurning;
  if (state_ == FollowState::kTurning && std::abs(alpha) < opts_.turn_in_place_exit) state_ = FollowState::kTracking;
  if (state_ == FollowState::kTurning) {
    // Proportional, but never faster than the robot can stop in before the error is zero
    // (w^2 <= 2 a |error|): a turn that ends at full rate overshoots by w^2 / 2a (0.5 rad at
    // 2.5 rad/s) and then drives off along the overshoot.
    const double e = mbot_common::wrapAngle(alpha);
    const double w = std::min(opts_.turn_gain * std::abs(e), std::sqrt(2.0 * opts_.max_angular_accel * std::abs(e)));
    return limit(0.0, std::copysign(w, e), dt);
  }
  // Forward speed from the distance to go; never faster than the robot can stop in.
  double v = opts_.linear_gain * remaining;
  v = std::min(v, std::sqrt(2.0 * opts_.max_linear_accel * remaining));
  v = std::max(opts_.min_linear, std::min(opts_.max_linear, v));
  // Curvature law with the actual distance to the target (shorter than L near the end).
  double w = l2 > 1e-12 ? opts_.angular_gain * 2.0 * v * yl / l2 : 0.0;
  if (std::abs(w) > opts_.max_angular) {
    v *= opts_.max_angular / std::abs(w);  // keep the curvature when w saturates
    w = clampAbs(w, opts_.max_angular);
  }
  return limit(v, w, dt);
}

}  // namespace mbot_planner

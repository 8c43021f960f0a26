#include "mbot_explore/explorer.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "mbot_common/params.h"

namespace mbot_explore {

const char* exploreStateName(ExploreState s) {
  switch (s) {
    case ExploreState::kInProgress: return "IN_PROGRESS";
    case ExploreState::kReturningHome: return "RETURNING_HOME";
    case ExploreState::kComplete: return "COMPLETE";
    case ExploreState::kFailed: return "FAILED";
    case ExploreState::kIdle: return "IDLE";
  }
  return "?";
}

bool ExplorerOptions::valid(std::string* why) const {
  mbot_common::ParamCheck c(why);
  c.above("stuck_timeout", stuck_timeout, 0.0, "s")
      .above("stuck_distance", stuck_distance, 0.0, "m")
      .atLeast("localization_grace", localization_grace, 0.0, "s")
      .above("home_tolerance", home_tolerance, 0.0, "m")
      .range("home_plan_attempts", home_plan_attempts, 1, 1000)
      .atLeast("min_free_area", min_free_area, 0.0, "m^2");
  return c.ok();
}

Explorer::Explorer(const ExplorerOptions& opts) : opts_(opts) {
  std::string why;
  if (!opts_.valid(&why)) throw std::invalid_argument("ExplorerOptions: " + why);
}

void Explorer::enter(ExploreState s, const std::string& why, double now) {
  state_ = s;
  reason_ = why;
  ++transitions_;
  if (!running()) ended_at_ = now;
}

bool Explorer::start(double now, const mbot_common::Pose2D& home, std::string* why) {
  if (running()) {
    if (why) *why = std::string("already ") + exploreStateName(state_);
    return false;
  }
  if (!mbot_common::isFinite(home)) {
    if (why) *why = "the start pose is not finite";
    return false;
  }
  home_ = home;
  started_at_ = now;
  ended_at_ = -1.0;
  distance_ = 0.0;
  have_last_ = false;
  anchor_ = home;
  anchor_at_ = now;
  lost_since_ = -1.0;
  missing_since_ = -1.0;
  home_failures_ = 0;
  enter(ExploreState::kInProgress, "exploring", now);
  return true;
}

void Explorer::stop(double now, const std::string& why) { enter(ExploreState::kIdle, why, now); }

double Explorer::elapsed(double now) const {
  if (state_ == ExploreState::kIdle && ended_at_ < 0.0) return 0.0;
  return (ended_at_ >= 0.0 ? ended_at_ : now) - started_at_;
}

bool Explorer::update(double now, const ExplorerInputs& in) {
  if (!running()) return false;
  const ExploreState before = state_;
  if (in.pose_valid && mbot_common::isFinite(in.pose)) {
    if (have_last_) distance_ += std::hypot(in.pose.x - last_.x, in.pose.y - last_.y);
    last_ = in.pose;
    have_last_ = true;
    if (std::hypot(in.pose.x - anchor_.x, in.pose.y - anchor_.y) >= opts_.stuck_distance) {
      anchor_ = in.pose;
      anchor_at_ = now;
    }
  }
  // Localization lost, or no fresh pose, for longer than the grace period.
  const auto graceOver = [&](bool bad, double* since) {
    if (!bad) *since = -1.0;
    else if (*since < 0.0) *since = now;
    return bad && now - *since > opts_.localization_grace;
  };
  if (graceOver(in.localization_lost, &lost_since_)) {
    std::ostringstream s;
    s << "localization lost for " << now - lost_since_ << " s";
    enter(ExploreState::kFailed, s.str(), now);
    return true;
  }
  if (graceOver(in.pose_missing, &missing_since_)) {
    std::ostringstream s;
    s << "no robot pose for " << now - missing_since_
      << " s (tf map -> base_link stale or missing: is the localization running?)";
    enter(ExploreState::kFailed, s.str(), now);
    return true;
  }
  if (now - anchor_at_ > opts_.stuck_timeout) {
    std::ostringstream s;
    s << "no progress for " << now - anchor_at_ << " s (moved less than " << opts_.stuck_distance << " m)";
    enter(ExploreState::kFailed, s.str(), now);
    return true;
  }
  if (state_ == ExploreState::kInProgress && in.exploration_done && in.free_area < opts_.min_free_area) {
    std::ostringstream s;
    s.precision(2);
    s << std::fixed << "boxed in: no reachable frontier and only " << in.free_area << " m^2 of free space known (< "
      << opts_.min_free_area << ")" << (in.done_note.empty() ? std::string() : "; " + in.done_note);
    enter(ExploreState::kFailed, s.str(), now);
    return true;
  }
  if (state_ == ExploreState::kInProgress && in.exploration_done) {
    enter(ExploreState::kReturningHome,
          "no reachable frontier left" + (in.done_note.empty() ? std::string() : " (" + in.done_note + ")"), now);
    anchor_at_ = now;  // the return gets its own stuck_timeout
    anchor_ = have_last_ ? last_ : anchor_;
    home_failures_ = 0;
  }
  if (state_ == ExploreState::kReturningHome) {
    if (in.home_plan_ok) home_failures_ = 0;
    if (in.home_plan_failed && ++home_failures_ >= opts_.home_plan_attempts) {
      enter(ExploreState::kFailed, "home unreachable (" + std::to_string(home_failures_) + " plans failed)", now);
      return true;
    }
    if (have_last_ && std::hypot(last_.x - home_.x, last_.y - home_.y) <= opts_.home_tolerance) {
      const std::string note = reason_.rfind("no reachable frontier left", 0) == 0 ? reason_.substr(26) : "";
      enter(ExploreState::kComplete, "map complete, back home" + note, now);
    }
  }
  return state_ != before;
}

}  // namespace mbot_explore

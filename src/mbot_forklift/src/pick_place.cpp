#include "mbot_forklift/pick_place.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "mbot_common/format.h"
#include "mbot_common/params.h"

namespace mbot_forklift {

using mbot_common::Pose2D;

namespace {
using mbot_common::formatString;
constexpr double kRadToDeg = 180.0 / M_PI;
}  // namespace

const char* taskName(Task t) {
  switch (t) {
    case Task::kNone: return "none";
    case Task::kPick: return "PICK";
    case Task::kPlace: return "PLACE";
    case Task::kSetHeight: return "SET_HEIGHT";
    case Task::kApproach: return "APPROACH";
  }
  return "unknown";
}

const char* phaseName(Phase p) {
  switch (p) {
    case Phase::kIdle: return "IDLE";
    case Phase::kSearch: return "SEARCH";
    case Phase::kApproach: return "APPROACH";
    case Phase::kAlign: return "ALIGN";
    case Phase::kRetreat: return "RETREAT";
    case Phase::kLower: return "LOWER";
    case Phase::kInsert: return "INSERT";
    case Phase::kLift: return "LIFT";
    case Phase::kDrive: return "DRIVE";
    case Phase::kPlaceAlign: return "PLACE_ALIGN";
    case Phase::kBackOut: return "BACK_OUT";
    case Phase::kDone: return "DONE";
    case Phase::kFailed: return "FAILED";
    case Phase::kCancelled: return "CANCELLED";
  }
  return "UNKNOWN";
}

bool PickPlaceOptions::valid(std::string* why) const {
  mbot_common::ParamCheck c(why);
  c.range("insert_height", insert_height, 0.0, 10.0, "m")
      .range("carry_height", carry_height, insert_height, 10.0, "m")
      .range("place_height", place_height, 0.0, 10.0, "m")
      .above("lift_tolerance", lift_tolerance, 0.0, "m")
      .above("insertion_depth", insertion_depth, 0.0, "m")
      .above("back_out_distance", back_out_distance, 0.0, "m")
      .above("retry_back_off", retry_back_off, 0.0, "m")
      .require(max_retries >= 0, "max_retries must be >= 0, got " + std::to_string(max_retries))
      .finite("search_angular", search_angular, "rad/s")
      .require(search_angular != 0.0, "search_angular must not be 0 rad/s")
      .above("straight_speed", straight_speed, 0.0, "m/s")
      .range("straight_min_speed", straight_min_speed, 0.0, straight_speed, "m/s")
      .above("straight_accel", straight_accel, 0.0, "m/s^2")
      .atLeast("heading_gain", heading_gain, 0.0, "1/s")
      .above("distance_tolerance", distance_tolerance, 0.0, "m")
      .atLeast("align_settle_time", align_settle_time, 0.0, "s")
      .above("search_timeout", search_timeout, 0.0, "s")
      .above("approach_timeout", approach_timeout, 0.0, "s")
      .above("align_timeout", align_timeout, 0.0, "s")
      .above("retreat_timeout", retreat_timeout, 0.0, "s")
      .above("lower_timeout", lower_timeout, 0.0, "s")
      .above("insert_timeout", insert_timeout, 0.0, "s")
      .above("lift_timeout", lift_timeout, 0.0, "s")
      .above("drive_timeout", drive_timeout, 0.0, "s")
      .above("back_out_timeout", back_out_timeout, 0.0, "s")
      .above("pallet_depth", pallet_depth, 0.0, "m")
      .above("place_run_in", place_run_in, 0.0, "m")
      .above("place_lateral_tolerance", place_lateral_tolerance, 0.0, "m")
      .above("place_align_timeout", place_align_timeout, 0.0, "s");
  return c.ok();
}

namespace {
PickPlaceOptions checked(const PickPlaceOptions& o) {
  std::string why;
  if (!o.valid(&why)) throw std::invalid_argument("PickPlaceMachine: " + why);
  return o;
}
}  // namespace

namespace {
// PLACE_ALIGN's controller: the approach's, with the place's lateral tolerance (at the line,
// aligned needs the yaw too; misaligned is only the lateral offset).
ApproachOptions placeApproachOptions(ApproachOptions a, const PickPlaceOptions& o) {
  a.lateral_tolerance = o.place_lateral_tolerance;
  return a;
}
}  // namespace

PickPlaceMachine::PickPlaceMachine(const PickPlaceOptions& opts, const ApproachOptions& approach)
    : opts_(checked(opts)), approach_(approach), place_approach_(placeApproachOptions(approach, opts_)) {
  pallet_in_base_ = Pose2D{approach.standoff - opts_.insertion_depth + 0.5 * opts_.pallet_depth, 0.0, 0.0};
}

Pose2D PickPlaceMachine::robotPlacePose(const Pose2D& place_pose) const {
  return mbot_common::compose(place_pose, mbot_common::inverse(pallet_in_base_));
}

void PickPlaceMachine::reset() {
  task_ = Task::kNone;
  phase_ = Phase::kIdle;
  reason_.clear();
  started_ = false;
  approach_.reset();
  place_approach_.reset();
}

void PickPlaceMachine::startPick(int tag_id) {
  reset();
  task_ = Task::kPick;
  tag_id_ = tag_id;
}

void PickPlaceMachine::startPlace(const Pose2D& place_pose) {
  reset();
  task_ = Task::kPlace;
  place_pose_ = place_pose;
}

void PickPlaceMachine::startApproach(int tag_id) {
  reset();
  task_ = Task::kApproach;
  tag_id_ = tag_id;
}

void PickPlaceMachine::startSetHeight(double height) {
  reset();
  task_ = Task::kSetHeight;
  set_height_ = height;
}

void PickPlaceMachine::enter(Phase p, double t) {
  phase_ = p;
  phase_start_ = t;
  phase_entered_ = true;
  move_v_ = 0.0;
}

void PickPlaceMachine::fail(const std::string& why) {
  reason_ = std::string(phaseName(phase_)) + ": " + why;
  phase_ = Phase::kFailed;
}

bool PickPlaceMachine::liftAt(const LiftStatus& lift, double height) const {
  return (lift.state == LiftState::kHolding || lift.state == LiftState::kIdle) &&
         std::abs(lift.height - height) <= opts_.lift_tolerance;
}

bool PickPlaceMachine::feedbackPhase(FeedbackPhase* out) const {
  switch (phase_) {
    case Phase::kSearch: *out = FeedbackPhase::kSearching; return true;
    case Phase::kApproach: *out = FeedbackPhase::kApproaching; return true;
    case Phase::kInsert: *out = FeedbackPhase::kInserting; return true;
    case Phase::kAlign: *out = FeedbackPhase::kAligning; return true;
    case Phase::kLower: *out = FeedbackPhase::kLowering; return true;
    case Phase::kLift: *out = lift_down_ ? FeedbackPhase::kLowering : FeedbackPhase::kLifting; return true;
    case Phase::kDrive:
    case Phase::kPlaceAlign: *out = FeedbackPhase::kCarrying; return true;
    case Phase::kRetreat:
    case Phase::kBackOut: *out = FeedbackPhase::kBackingOff; return true;
    default: return false;
  }
}

bool PickPlaceMachine::straightStep(double t, const Pose2D& odom, double sign, double distance, PickPlaceOutputs* out) {
  const double dt = std::max(0.0, t - t_prev_);
  const double c = std::cos(move_start_.theta), s = std::sin(move_start_.theta);
  const double travelled = sign * ((odom.x - move_start_.x) * c + (odom.y - move_start_.y) * s);
  const double remaining = distance - travelled;
  out->distance_to_target = std::max(0.0, remaining);
  if (remaining <= opts_.distance_tolerance) {
    move_v_ = 0.0;
    return true;
  }
  double v = std::min(opts_.straight_speed, std::sqrt(2.0 * opts_.straight_accel * remaining));
  v = std::max(v, opts_.straight_min_speed);
  v = std::min(v, move_v_ + opts_.straight_accel * dt);
  if (dt > 0.0) v = std::min(v, remaining / dt);
  move_v_ = v;
  out->drive = DriveMode::kVelocity;
  out->v = sign * v;
  out->w = opts_.heading_gain * mbot_common::angleDiff(move_start_.theta, odom.theta);
  return false;
}

PickPlaceOutputs PickPlaceMachine::step(const PickPlaceInputs& in) {
  PickPlaceOutputs out;
  const double t = in.t;
  if (task_ == Task::kNone) {
    out.phase = phase_;
    return out;
  }
  if (!started_ && !finished()) {
    started_ = true;
    t_prev_ = t;
    retries_ = 0;
    last_seen_ = -1.0;
    switch (task_) {
      case Task::kPick:
      case Task::kApproach: enter(Phase::kSearch, t); break;
      case Task::kPlace: enter(Phase::kDrive, t); break;
      case Task::kSetHeight: enter(Phase::kLift, t); break;
      case Task::kNone: break;
    }
  }
  if (in.tag_seen && (task_ == Task::kPick || task_ == Task::kApproach)) {
    const double tt = in.tag_time >= 0.0 ? in.tag_time : t;
    approach_.observeTag(tt, in.tag_in_base, in.has_odom_at_tag ? in.odom_at_tag : in.odom);
    last_seen_ = std::max(last_seen_, tt);
  }

  if (!finished()) {
    if (in.cancel) {
      if (phase_ == Phase::kDrive) out.follow_cancel = true;
      reason_ = std::string("cancelled in ") + phaseName(phase_);
      phase_ = Phase::kCancelled;
      out.lift_request = LiftRequest::kHold;
    } else if (in.lift.state == LiftState::kFault) {
      if (phase_ == Phase::kDrive) out.follow_cancel = true;
      fail("lift fault: " + in.lift.reason);
    }
  }

  // Phase logic: a transition may run the next phase's entry in the same cycle.
  for (int guard = 0; guard < 4 && !finished(); ++guard) {
    const Phase before = phase_;
    const bool entry = phase_entered_;
    phase_entered_ = false;
    switch (phase_) {
      case Phase::kSearch:
        if (approach_.hasTag()) {
          enter(Phase::kApproach, t);
        } else if (timedOut(t, opts_.search_timeout)) {
          fail(formatString("tag %d not seen within %.1f s%s", tag_id_, opts_.search_timeout,
                      in.camera_ok ? "" : " (no tag detections arriving)"));
        } else if (!in.camera_ok) {
          out.drive = DriveMode::kStop;  // turning blind would turn past the tag
        } else {
          out.drive = DriveMode::kVelocity;
          out.v = 0.0;
          out.w = opts_.search_angular;
        }
        break;
      case Phase::kApproach: {
        const ApproachCommand c = approach_.update(t, in.odom);
        out.distance_to_target = c.errors.rho;
        out.has_errors = true;
        out.errors = c.errors;
        if (c.status == ApproachStatus::kLost) {
          fail(formatString("tag %d lost for %.1f s", tag_id_, c.since_seen));
        } else if (c.status == ApproachStatus::kAligned || c.status == ApproachStatus::kMisaligned) {
          enter(Phase::kAlign, t);
        } else if (timedOut(t, opts_.approach_timeout)) {
          fail(formatString("standoff not reached within %.1f s (%.3f m to go)", opts_.approach_timeout, c.errors.rho));
        } else {
          out.drive = DriveMode::kVelocity;
          out.v = c.v;
          out.w = c.w;
        }
        break;
      }
      case Phase::kAlign: {
        const ApproachOptions& ao = approach_.options();
        const bool fresh = last_seen_ >= phase_start_ + opts_.align_settle_time;
        if (fresh && t - phase_start_ >= opts_.align_settle_time) {
          const ApproachErrors e = approach_.errors(in.odom);
          out.has_errors = true;
          out.errors = e;
          const bool lateral_ok = std::abs(e.lateral) <= ao.lateral_tolerance;
          const bool yaw_ok = std::abs(e.yaw) <= ao.yaw_tolerance;
          const bool axis_ok = e.distance <= ao.axis_tolerance + opts_.distance_tolerance;
          if (lateral_ok && yaw_ok && axis_ok) {
            if (task_ == Task::kApproach) {
              phase_ = Phase::kDone;
            } else {
              enter(Phase::kLower, t);
            }
          } else if (retries_ >= opts_.max_retries) {
            fail(formatString("lateral %.3f m, yaw %.1f deg, %.3f m to the standoff line out of tolerance "
                        "(%.3f m, %.1f deg) after %d retries",
                        e.lateral, e.yaw * kRadToDeg, e.distance, ao.lateral_tolerance, ao.yaw_tolerance * kRadToDeg,
                        retries_));
          } else {
            ++retries_;
            // Lateral offset (only fixed by driving): back off first. Yaw or a sighting that moved
            // the standoff away: the approach fixes it from here.
            if (!lateral_ok) {
              move_start_ = in.odom;
              enter(Phase::kRetreat, t);
            } else {
              enter(Phase::kApproach, t);
            }
          }
        } else if (t - std::max(last_seen_, phase_start_) > ao.tag_timeout) {
          fail(formatString("tag %d lost for %.1f s", tag_id_, t - std::max(last_seen_, phase_start_)));
        } else if (timedOut(t, opts_.align_timeout)) {
          fail(formatString("no sighting at rest within %.1f s", opts_.align_timeout));
        }
        break;
      }
      case Phase::kRetreat:
        if (straightStep(t, in.odom, -1.0, opts_.retry_back_off, &out)) {
          enter(task_ == Task::kPlace ? Phase::kPlaceAlign : Phase::kApproach, t);
        } else if (timedOut(t, opts_.retreat_timeout)) {
          fail(formatString("%.3f m back not driven within %.1f s", opts_.retry_back_off, opts_.retreat_timeout));
        }
        break;
      case Phase::kLower:
      case Phase::kLift: {
        double h = opts_.carry_height;
        if (phase_ == Phase::kLower) h = task_ == Task::kPick ? opts_.insert_height : opts_.place_height;
        if (phase_ == Phase::kLift && task_ == Task::kSetHeight) h = set_height_;
        if (entry) {
          if (in.lift.state == LiftState::kUnhomed || in.lift.state == LiftState::kHoming) {
            fail("lift not homed");
            break;
          }
          out.lift_request = LiftRequest::kMoveTo;
          out.lift_target = h;
          lift_requested_ = h;
          lift_down_ = h < in.lift.height;
          if (phase_ == Phase::kLift && task_ == Task::kPick) {
            carrying_ = true;
            // The pallet is on the forks from here: its footprint centre in base_link, from the tag
            // estimate (the last sighting moved by odometry through INSERT).
            if (approach_.hasTag()) {
              pallet_in_base_ = mbot_common::compose(approach_.tagInBase(in.odom), Pose2D{-0.5 * opts_.pallet_depth, 0.0, 0.0});
            }
          }
          break;  // the lift's status answers from the next cycle on
        }
        if (liftAt(in.lift, lift_requested_)) {
          if (phase_ == Phase::kLower && task_ == Task::kPick) {
            move_start_ = in.odom;
            enter(Phase::kInsert, t);
          } else if (phase_ == Phase::kLower) {
            carrying_ = false;
            move_start_ = in.odom;
            enter(Phase::kBackOut, t);
          } else if (task_ == Task::kPick) {
            move_start_ = in.odom;
            enter(Phase::kBackOut, t);
          } else {
            phase_ = Phase::kDone;
          }
        } else if (timedOut(t, phase_ == Phase::kLower ? opts_.lower_timeout : opts_.lift_timeout)) {
          fail(formatString("lift not at %.3f m within %.1f s (at %.3f m, %s)", lift_requested_,
                      phase_ == Phase::kLower ? opts_.lower_timeout : opts_.lift_timeout, in.lift.height,
                      liftStateName(in.lift.state)));
        }
        break;
      }
      case Phase::kInsert:
        if (straightStep(t, in.odom, 1.0, opts_.insertion_depth, &out)) {
          enter(Phase::kLift, t);
        } else if (timedOut(t, opts_.insert_timeout)) {
          fail(formatString("%.3f m forward not driven within %.1f s", opts_.insertion_depth, opts_.insert_timeout));
        }
        break;
      case Phase::kBackOut:
        if (straightStep(t, in.odom, -1.0, opts_.back_out_distance, &out)) {
          phase_ = Phase::kDone;
        } else if (timedOut(t, opts_.back_out_timeout)) {
          fail(formatString("%.3f m back not driven within %.1f s", opts_.back_out_distance, opts_.back_out_timeout));
        }
        break;
      case Phase::kDrive:
        out.drive = DriveMode::kFollow;
        if (entry) {
          robot_place_ = robotPlacePose(place_pose_);
          out.follow_request = true;
          out.follow_goal = mbot_common::compose(robot_place_, Pose2D{-opts_.place_run_in, 0.0, 0.0});
          break;  // the follower's status answers from the next cycle on
        }
        if (in.follower == FollowerStatus::kArrived) {
          place_approach_.reset();
          enter(Phase::kPlaceAlign, t);
          out.drive = DriveMode::kStop;
        } else if (in.follower == FollowerStatus::kFailed) {
          fail("the follower failed to reach the place pose");
          out.drive = DriveMode::kStop;
        } else if (timedOut(t, opts_.drive_timeout)) {
          fail(formatString("place pose not reached within %.1f s", opts_.drive_timeout));
          out.follow_cancel = true;
          out.drive = DriveMode::kStop;
        }
        break;
      case Phase::kPlaceAlign: {
        if (in.has_map_pose) {
          // The robot's place pose as the standoff pose of a virtual tag `standoff` beyond it.
          const Pose2D virtual_tag =
              mbot_common::compose(robot_place_, Pose2D{place_approach_.options().standoff, 0.0, M_PI});
          place_approach_.observeTag(t, mbot_common::between(in.map_pose, virtual_tag), in.odom);
        }
        if (!place_approach_.hasTag()) {
          if (timedOut(t, opts_.place_align_timeout)) fail("no robot pose in the place pose's frame");
          break;
        }
        const ApproachCommand c = place_approach_.update(t, in.odom);
        out.distance_to_target = c.errors.rho;
        out.has_errors = true;
        out.errors = c.errors;
        if (c.status == ApproachStatus::kAligned) {
          enter(Phase::kLower, t);
        } else if (c.status == ApproachStatus::kMisaligned && retries_ < opts_.max_retries) {
          // Back off along the heading and drive onto the place pose again.
          ++retries_;
          move_start_ = in.odom;
          enter(Phase::kRetreat, t);
        } else if (c.status == ApproachStatus::kMisaligned) {
          fail(formatString("stopped %.3f m across the place pose (tolerance %.3f m) after %d retries", c.errors.lateral,
                      opts_.place_lateral_tolerance, retries_));
        } else if (c.status == ApproachStatus::kLost) {
          fail(formatString("no robot pose in the place pose's frame for %.1f s", c.since_seen));
        } else if (timedOut(t, opts_.place_align_timeout)) {
          fail(formatString("place pose not reached within %.1f s (%.3f m to go)", opts_.place_align_timeout, c.errors.rho));
        } else {
          out.drive = DriveMode::kVelocity;
          out.v = c.v;
          out.w = c.w;
        }
        break;
      }
      default: break;
    }
    if (phase_ == before || finished()) break;
    // A new phase: drop this cycle's command of the old one and run the new phase's entry now.
    out.drive = DriveMode::kStop;
    out.v = out.w = 0.0;
  }

  t_prev_ = t;
  out.phase = phase_;
  out.retries = retries_;
  if (finished()) {
    out.finished = true;
    out.success = phase_ == Phase::kDone;
    out.reason = reason_;
    out.drive = DriveMode::kStop;
    out.v = out.w = 0.0;
  }
  return out;
}

}  // namespace mbot_forklift

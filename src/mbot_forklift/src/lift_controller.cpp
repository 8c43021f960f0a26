#include "mbot_forklift/lift_controller.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "mbot_common/format.h"
#include "mbot_common/params.h"

namespace mbot_forklift {

namespace {
using mbot_common::formatString;
double clampAbs(double v, double m) { return std::max(-m, std::min(m, v)); }
}  // namespace

const char* liftStateName(LiftState s) {
  switch (s) {
    case LiftState::kUnhomed: return "unhomed";
    case LiftState::kHoming: return "homing";
    case LiftState::kIdle: return "idle";
    case LiftState::kMoving: return "moving";
    case LiftState::kHolding: return "holding";
    case LiftState::kFault: return "fault";
  }
  return "unknown";
}

ForkliftStateCode forkliftStateCode(LiftState s) {
  switch (s) {
    case LiftState::kUnhomed:
    case LiftState::kIdle: return ForkliftStateCode::kIdle;
    case LiftState::kHoming:
    case LiftState::kMoving: return ForkliftStateCode::kMoving;
    case LiftState::kHolding: return ForkliftStateCode::kHolding;
    case LiftState::kFault: return ForkliftStateCode::kFault;
  }
  return ForkliftStateCode::kFault;
}

bool LiftOptions::valid(std::string* why) const {
  mbot_common::ParamCheck c(why);
  c.finite("meters_per_tick", meters_per_tick, "m/tick")
      .require(meters_per_tick != 0.0, "meters_per_tick must not be 0 m/tick")
      .range("min_height", min_height, 0.0, 10.0, "m")
      .range("max_height", max_height, min_height, 10.0, "m")
      .require(max_height > min_height, "max_height must be > min_height")
      .above("limit_margin", limit_margin, 0.0, "m")
      .above("max_speed", max_speed, 0.0, "m/s")
      .above("max_accel", max_accel, 0.0, "m/s^2")
      .atLeast("kp", kp, 0.0, "duty/m")
      .atLeast("ki", ki, 0.0, "duty/(m s)")
      .atLeast("kd", kd, 0.0, "duty/(m/s)")
      .atLeast("kv", kv, 0.0, "duty/(m/s)")
      .atLeast("ka", ka, 0.0, "duty/(m/s^2)")
      .rangeOpenLow("max_duty", max_duty, 0.0, 1.0)
      .range("friction_duty", friction_duty, 0.0, max_duty)
      .require(friction_duty < max_duty, "friction_duty must be < max_duty")
      .range("max_integral_duty", max_integral_duty, 0.0, max_duty)
      .range("gravity_duty", gravity_duty, 0.0, max_duty)
      .require(gravity_duty < max_duty, "gravity_duty must be < max_duty")
      .above("position_tolerance", position_tolerance, 0.0, "m")
      .above("move_timeout", move_timeout, 0.0, "s")
      .above("speed_window", speed_window, 0.0, "s")
      .rangeOpenLow("homing_duty", homing_duty, 0.0, max_duty)
      .above("homing_stall_speed", homing_stall_speed, 0.0, "ticks/s")
      .above("homing_stall_time", homing_stall_time, 0.0, "s")
      .above("homing_timeout", homing_timeout, 0.0, "s")
      .rangeOpenLow("stall_duty", stall_duty, 0.0, max_duty)
      .above("stall_speed", stall_speed, 0.0, "ticks/s")
      .above("stall_time", stall_time, 0.0, "s")
      .rangeOpenLow("reverse_duty", reverse_duty, 0.0, max_duty)
      .above("reverse_speed", reverse_speed, 0.0, "m/s")
      .above("reverse_time", reverse_time, 0.0, "s");
  return c.ok();
}

LiftController::LiftController(const LiftOptions& opts) : opts_(opts), profile_(opts.max_speed, opts.max_accel) {
  std::string why;
  if (!opts_.valid(&why)) throw std::invalid_argument("LiftController: " + why);
  reason_ = "not homed";
}

LiftStatus LiftController::status() const {
  LiftStatus s;
  s.state = state_;
  s.height = height_;
  s.target = target_;
  s.reason = reason_;
  return s;
}

void LiftController::home() {
  state_ = LiftState::kHoming;
  reason_.clear();
  homing_start_ = -1.0;
  anchor_valid_ = false;
  reverse_since_ = -1.0;
  integral_ = 0.0;
}

TargetResult LiftController::setTarget(double height, std::string* note) {
  auto reject = [&](const std::string& why) {
    if (note) *note = why;
    return TargetResult::kRejected;
  };
  if (!std::isfinite(height)) return reject("target height is not finite");
  switch (state_) {
    case LiftState::kUnhomed: return reject("lift not homed");
    case LiftState::kHoming: return reject("lift is homing");
    case LiftState::kFault: return reject("lift fault: " + reason_);
    default: break;
  }
  TargetResult r = TargetResult::kAccepted;
  double h = height;
  if (h < opts_.min_height || h > opts_.max_height) {
    h = std::max(opts_.min_height, std::min(opts_.max_height, h));
    r = TargetResult::kClamped;
    if (note)
      *note = formatString("target %.4f m outside the soft limits [%.4f, %.4f] m: clamped to %.4f m", height, opts_.min_height,
                     opts_.max_height, h);
  } else if (note) {
    note->clear();
  }
  if (state_ == LiftState::kIdle) {
    profile_.reset(height_);
    integral_ = 0.0;
  }
  target_ = h;
  profile_.setGoal(h);
  move_start_ = t_prev_;
  move_deadline_ = t_prev_ + profile_.durationBound(h - profile_.position()) +
                   std::abs(profile_.velocity()) / opts_.max_accel + opts_.move_timeout;
  state_ = LiftState::kMoving;
  anchor_valid_ = false;
  reverse_since_ = -1.0;
  return r;
}

void LiftController::hold() {
  if (state_ != LiftState::kMoving && state_ != LiftState::kHolding) return;
  const double stop_at = std::max(opts_.min_height, std::min(opts_.max_height, profile_.stoppingPoint()));
  setTarget(stop_at);
}

void LiftController::stop() {
  duty_ = 0.0;
  integral_ = 0.0;
  if (state_ == LiftState::kHoming) {
    state_ = LiftState::kUnhomed;
    reason_ = "not homed";
  } else if (state_ == LiftState::kMoving || state_ == LiftState::kHolding) {
    state_ = LiftState::kIdle;
  }
}

double LiftController::fault(const std::string& reason) {
  state_ = LiftState::kFault;
  reason_ = reason;
  duty_ = 0.0;
  integral_ = 0.0;
  return 0.0;
}

bool LiftController::stalled(double t, int64_t ticks, double duty_abs, double min_duty, double speed_ticks, double time) {
  if (duty_abs < min_duty) {
    anchor_valid_ = false;
    return false;
  }
  const double travel = speed_ticks * time;  // [ticks] the most a stalled lift may move in `time`
  if (!anchor_valid_ || std::abs(static_cast<double>(ticks - anchor_ticks_)) > travel) {
    // The duty was applied since the previous cycle: the interval starts there.
    anchor_valid_ = true;
    const bool moved = std::abs(static_cast<double>(ticks - ticks_)) > travel;
    anchor_t_ = moved ? t : t_prev_;
    anchor_ticks_ = moved ? ticks : ticks_;
  }
  return t - anchor_t_ >= time - 1e-9;
}

double LiftController::update(double t, int64_t encoder_ticks, bool loaded) {
  if (!std::isfinite(t)) return duty_;
  if (!have_t_) {
    have_t_ = true;
    t_prev_ = t;
    ticks_ = encoder_ticks;
    window_.clear();
    window_.emplace_back(t, encoder_ticks);
    if (state_ == LiftState::kHoming) {
      homing_start_ = t;
      duty_ = -opts_.homing_duty;
    }
    return duty_;
  }
  const double dt = t - t_prev_;
  if (!(dt > 0.0)) return duty_;

  // Measured speed over the window (at least one cycle).
  window_.emplace_back(t, encoder_ticks);
  while (window_.size() > 2 && window_[1].first <= t - opts_.speed_window) window_.pop_front();
  const double speed_ticks = static_cast<double>(encoder_ticks - window_.front().second) / (t - window_.front().first);
  speed_ = speed_ticks * opts_.meters_per_tick;
  height_ = static_cast<double>(encoder_ticks - zero_ticks_) * opts_.meters_per_tick;

  double out = 0.0;
  switch (state_) {
    case LiftState::kHoming: out = homingStep(t, encoder_ticks); break;
    case LiftState::kMoving:
    case LiftState::kHolding: {
      // Guards on the interval that just ended, driven by the previous duty.
      const double drive = duty_ - (loaded ? opts_.gravity_duty : 0.0);
      if (stalled(t, encoder_ticks, std::abs(duty_), opts_.stall_duty, opts_.stall_speed, opts_.stall_time)) {
        out = fault(formatString("stall: |duty| >= %.2f with no motion for %.2f s at %.4f m (jammed or overloaded)",
                           opts_.stall_duty, opts_.stall_time, height_));
        break;
      }
      if (std::abs(drive) >= opts_.reverse_duty && (drive > 0 ? speed_ : -speed_) < -opts_.reverse_speed) {
        if (reverse_since_ < 0.0) reverse_since_ = t_prev_;
        if (t - reverse_since_ >= opts_.reverse_time - 1e-9) {
          out = fault(formatString("wrong polarity: driven %s but moving %s at %.4f m/s for %.2f s (motor or encoder reversed)",
                             drive > 0 ? "up" : "down", drive > 0 ? "down" : "up", speed_, opts_.reverse_time));
          break;
        }
      } else {
        reverse_since_ = -1.0;
      }
      if (height_ > opts_.max_height + opts_.limit_margin ||
          (height_ < opts_.min_height - opts_.limit_margin && speed_ < -opts_.reverse_speed)) {
        out = fault(formatString("height %.4f m beyond the soft limits [%.4f, %.4f] m", height_, opts_.min_height,
                           opts_.max_height));
        break;
      }
      if (state_ == LiftState::kMoving && t > move_deadline_) {
        out = fault(formatString("move timeout: target %.4f m not reached within %.1f s (at %.4f m)", target_,
                           move_deadline_ - move_start_, height_));
        break;
      }
      out = controlStep(t, dt, loaded);
      break;
    }
    default: out = 0.0; break;
  }
  if (state_ != LiftState::kFault) duty_ = out;
  t_prev_ = t;
  ticks_ = encoder_ticks;
  return duty_;
}

double LiftController::homingStep(double t, int64_t ticks) {
  if (homing_start_ < 0.0) homing_start_ = t_prev_;
  // The lift must move down (height decreasing) while driven down.
  if (speed_ > opts_.reverse_speed) {
    if (reverse_since_ < 0.0) reverse_since_ = t_prev_;
    if (t - reverse_since_ >= opts_.reverse_time - 1e-9)
      return fault(formatString("homing: wrong polarity: driven down but moving up at %.4f m/s (motor or encoder reversed)",
                          speed_));
  } else {
    reverse_since_ = -1.0;
  }
  if (stalled(t, ticks, std::abs(duty_), opts_.homing_duty, opts_.homing_stall_speed, opts_.homing_stall_time)) {
    zero_ticks_ = ticks;
    height_ = 0.0;
    target_ = 0.0;
    profile_.reset(0.0);
    state_ = LiftState::kIdle;
    anchor_valid_ = false;
    return 0.0;
  }
  if (t - homing_start_ > opts_.homing_timeout)
    return fault(formatString("homing: bottom stop not found within %.1f s", opts_.homing_timeout));
  return -opts_.homing_duty;
}

double LiftController::controlStep(double t, double dt, bool loaded) {
  (void)t;
  const double v_before = profile_.velocity();
  profile_.step(dt);
  const double accel = (profile_.velocity() - v_before) / dt;
  const double e = profile_.position() - height_;
  const double vr = profile_.velocity();
  const double friction = vr > 0.0 ? opts_.friction_duty : (vr < 0.0 ? -opts_.friction_duty : 0.0);
  const double ff = opts_.kv * vr + opts_.ka * accel + friction + (loaded ? opts_.gravity_duty : 0.0);
  const double pd = opts_.kp * e + opts_.kd * (profile_.velocity() - speed_);
  // Conditional integration: not while the output is saturated in the direction of the error.
  const double trial = ff + pd + integral_;
  if (!(std::abs(trial) >= opts_.max_duty && trial * e > 0.0))
    integral_ = clampAbs(integral_ + opts_.ki * e * dt, opts_.max_integral_duty);
  double u = clampAbs(ff + pd + integral_, opts_.max_duty);

  if (state_ == LiftState::kMoving && profile_.done() && std::abs(target_ - height_) <= opts_.position_tolerance) {
    if (target_ <= opts_.position_tolerance) {
      // At the bottom stop: rest on it with the motor off instead of pushing into it.
      state_ = LiftState::kIdle;
      integral_ = 0.0;
      return 0.0;
    }
    state_ = LiftState::kHolding;
  }
  return u;
}

}  // namespace mbot_forklift

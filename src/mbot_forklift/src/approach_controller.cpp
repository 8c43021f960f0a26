#include "mbot_forklift/approach_controller.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "mbot_common/params.h"

namespace mbot_forklift {

using mbot_common::Pose2D;

const char* approachStatusName(ApproachStatus s) {
  switch (s) {
    case ApproachStatus::kNoTag: return "no tag";
    case ApproachStatus::kApproaching: return "approaching";
    case ApproachStatus::kAligned: return "aligned";
    case ApproachStatus::kMisaligned: return "misaligned";
    case ApproachStatus::kLost: return "lost";
  }
  return "unknown";
}

bool ApproachOptions::valid(std::string* why) const {
  mbot_common::ParamCheck c(why);
  c.above("standoff", standoff, 0.0, "m")
      .above("k_rho", k_rho, 0.0, "1/s")
      .above("k_alpha", k_alpha, k_rho, "1/s")
      .finite("k_beta", k_beta, "1/s")
      .require(k_beta < 0.0, "k_beta must be < 0 (1/s)")
      .above("max_linear", max_linear, 0.0, "m/s")
      .range("min_linear", min_linear, 0.0, max_linear, "m/s")
      .above("max_angular", max_angular, 0.0, "rad/s")
      .above("max_linear_accel", max_linear_accel, 0.0, "m/s^2")
      .above("max_angular_accel", max_angular_accel, 0.0, "rad/s^2")
      .above("yaw_gain", yaw_gain, 0.0, "1/s")
      .above("axis_tolerance", axis_tolerance, 0.0, "m")
      .above("lateral_tolerance", lateral_tolerance, 0.0, "m")
      .rangeOpenLow("yaw_tolerance", yaw_tolerance, 0.0, M_PI, "rad")
      .require(yaw_tolerance < M_PI, "yaw_tolerance must be < pi rad")
      .above("tag_timeout", tag_timeout, 0.0, "s")
      .range("max_tag_bearing", max_tag_bearing, 0.0, 0.5 * M_PI, "rad")
      .require(max_tag_bearing < 0.5 * M_PI, "max_tag_bearing must be < pi/2 rad")
      .atLeast("tag_half_width", tag_half_width, 0.0, "m")
      .finite("camera_x", camera_x, "m")
      .atLeast("view_gain", view_gain, 0.0, "1/s");
  return c.ok();
}

ApproachController::ApproachController(const ApproachOptions& opts) : opts_(opts) {
  std::string why;
  if (!opts_.valid(&why)) throw std::invalid_argument("ApproachController: " + why);
}

void ApproachController::reset() {
  have_tag_ = false;
  have_t_ = false;
  v_prev_ = w_prev_ = 0.0;
}

void ApproachController::observeTag(double t, const Pose2D& tag_in_base, const Pose2D& odom_at_image) {
  if (!std::isfinite(t) || !mbot_common::isFinite(tag_in_base) || !mbot_common::isFinite(odom_at_image)) return;
  tag_odom_ = mbot_common::compose(odom_at_image, tag_in_base);
  seen_t_ = have_tag_ ? std::max(seen_t_, t) : t;
  have_tag_ = true;
}

Pose2D ApproachController::tagInBase(const Pose2D& odom) const { return mbot_common::between(odom, tag_odom_); }

Pose2D ApproachController::standoffInOdom() const {
  return mbot_common::compose(tag_odom_, Pose2D{opts_.standoff, 0.0, M_PI});
}

ApproachErrors ApproachController::errors(const Pose2D& odom) const {
  ApproachErrors e;
  if (!have_tag_) return e;
  const Pose2D r = mbot_common::between(standoffInOdom(), odom);  // the robot in the goal frame
  e.distance = -r.x;
  e.lateral = r.y;
  e.yaw = mbot_common::wrapAngle(r.theta);
  e.rho = std::hypot(r.x, r.y);
  return e;
}

bool ApproachController::withinTolerance(const ApproachErrors& e) const {
  return e.distance <= opts_.axis_tolerance && std::abs(e.lateral) <= opts_.lateral_tolerance &&
         std::abs(e.yaw) <= opts_.yaw_tolerance;
}

ApproachCommand ApproachController::stopped(ApproachStatus s, const ApproachErrors& e, double since) {
  v_prev_ = w_prev_ = 0.0;
  ApproachCommand c;
  c.status = s;
  c.errors = e;
  c.since_seen = since;
  return c;
}

double ApproachController::keepInView(const Pose2D& odom, double v, double w) const {
  if (opts_.max_tag_bearing <= 0.0) return w;
  const Pose2D tag = tagInBase(odom);
  const double bx = tag.x - opts_.camera_x, by = tag.y;
  const double r = std::hypot(bx, by);
  if (bx <= 0.0 || r < 1e-3) return w;
  const double b = std::atan2(by, bx);
  // The tag's outer edge: close up the tag is wide and its edge leaves the image first.
  const double excess = std::abs(b) + std::atan2(opts_.tag_half_width, r) - opts_.max_tag_bearing;
  if (excess <= 0.0) return w;
  // The bearing changes at db/dt = -w + v sin(b) / r: turning towards the tag at least this fast
  // stops it from drifting further out and brings it back.
  const double s = b > 0.0 ? 1.0 : -1.0;
  const double w_min = v * std::abs(std::sin(b)) / r + opts_.view_gain * excess;
  return s * w < w_min ? s * w_min : w;
}

ApproachCommand ApproachController::update(double t, const Pose2D& odom) {
  if (!have_tag_) return stopped(ApproachStatus::kNoTag, ApproachErrors(), 0.0);
  const double since = std::max(0.0, t - seen_t_);
  const ApproachErrors e = errors(odom);
  const double dt = have_t_ ? t - t_prev_ : 0.0;
  have_t_ = true;
  t_prev_ = t;
  if (since > opts_.tag_timeout) return stopped(ApproachStatus::kLost, e, since);

  double v = 0.0, w = 0.0;
  if (e.distance <= opts_.axis_tolerance) {
    // At the standoff line: no more forward motion. The yaw can still be fixed in place, the
    // lateral offset cannot.
    if (std::abs(e.lateral) > opts_.lateral_tolerance) {
      return stopped(ApproachStatus::kMisaligned, e, since);
    }
    // Turn to within half the tolerance: the check that follows (ALIGN, on a new sighting at
    // rest) sees the estimate's noise on top, and the forks need the true yaw within tolerance.
    if (std::abs(e.yaw) <= 0.5 * opts_.yaw_tolerance) {
      return stopped(ApproachStatus::kAligned, e, since);
    }
    w = -opts_.yaw_gain * e.yaw;
  } else {
    // Polar coordinates of the goal seen from the robot (goal frame: the robot at (x, y, th)).
    const double x = -e.distance, y = e.lateral, th = e.yaw;
    const double alpha = mbot_common::wrapAngle(std::atan2(-y, -x) - th);
    const double beta = mbot_common::wrapAngle(-th - alpha);
    const double d = e.distance;
    if (std::abs(alpha) <= 0.5 * M_PI) {
      v = std::min({opts_.max_linear, opts_.k_rho * d, std::sqrt(2.0 * opts_.max_linear_accel * d)});
      v = std::max(v, opts_.min_linear);
      if (dt > 0.0) v = std::min(v, d / dt);  // never past the line within one cycle
    }
    w = opts_.k_alpha * alpha + opts_.k_beta * beta;
    w = keepInView(odom, v, w);
  }
  w = std::max(-opts_.max_angular, std::min(opts_.max_angular, w));
  if (dt > 0.0) {
    v = std::min(v, v_prev_ + opts_.max_linear_accel * dt);
    w = std::max(w_prev_ - opts_.max_angular_accel * dt, std::min(w_prev_ + opts_.max_angular_accel * dt, w));
  } else {
    v = std::min(v, v_prev_);
    w = w_prev_;
  }
  v_prev_ = v;
  w_prev_ = w;
  ApproachCommand c;
  c.v = v;
  c.w = w;
  c.status = ApproachStatus::kApproaching;
  c.errors = e;
  c.since_seen = since;
  return c;
}

}  // namespace mbot_forklift

#include "mbot_localization/action_model.h"

#include <cmath>
#include <stdexcept>

namespace mbot_localization {

using mbot_common::Pose2D;
using mbot_common::wrapAngle;

bool ActionModelOptions::valid(std::string* why) const {
  auto nonneg = [&](double v, const char* name, const char* unit) {
    if (!(v >= 0.0) || !std::isfinite(v)) {
      *why = std::string(name) + " must be >= 0 " + unit;
      return false;
    }
    return true;
  };
  return nonneg(k1, "k1", "[rad^2/rad]") && nonneg(k2, "k2", "[m^2/m]") && nonneg(rot_floor, "rot_floor", "[rad]") &&
         nonneg(trans_floor, "trans_floor", "[m]") && nonneg(k_rot_from_trans, "k_rot_from_trans", "[rad^2/m]") &&
         nonneg(k_trans_from_rot, "k_trans_from_rot", "[m^2/rad]") && nonneg(min_trans, "min_trans", "[m]") &&
         nonneg(min_rot, "min_rot", "[rad]");
}

OdometryIncrement decompose(const Pose2D& from, const Pose2D& to) {
  OdometryIncrement inc;
  const double dx = to.x - from.x, dy = to.y - from.y;
  inc.trans = std::hypot(dx, dy);
  const double dth = wrapAngle(to.theta - from.theta);
  if (inc.trans < 1e-9) {
    inc.trans = 0.0;
    inc.rot1 = 0.0;
    inc.rot2 = dth;
    return inc;
  }
  inc.rot1 = wrapAngle(std::atan2(dy, dx) - from.theta);
  if (std::fabs(inc.rot1) > M_PI / 2.0) {  // driving backwards
    inc.rot1 = wrapAngle(inc.rot1 - M_PI);
    inc.trans = -inc.trans;
  }
  inc.rot2 = wrapAngle(dth - inc.rot1);
  return inc;
}

ActionModel::ActionModel(const ActionModelOptions& opts) : opts_(opts) {
  std::string why;
  if (!opts_.valid(&why)) throw std::invalid_argument(why);
}

bool ActionModel::update(const Pose2D& odom) {
  if (!have_) {
    last_ = odom;
    have_ = true;
    inc_ = OdometryIncrement();
    return false;
  }
  const double d = std::hypot(odom.x - last_.x, odom.y - last_.y);
  const double r = std::fabs(wrapAngle(odom.theta - last_.theta));
  if (d < opts_.min_trans && r < opts_.min_rot) return false;
  inc_ = decompose(last_, odom);
  last_ = odom;
  return true;
}

void ActionModel::noiseStd(const OdometryIncrement& inc, double* s_rot1, double* s_trans, double* s_rot2) const {
  const double t = std::fabs(inc.trans), r1 = std::fabs(inc.rot1), r2 = std::fabs(inc.rot2);
  double v1 = opts_.k1 * r1, vt = opts_.k2 * t, v2 = opts_.k1 * r2;
  if (opts_.cross_terms) {
    v1 += opts_.k_rot_from_trans * t;
    v2 += opts_.k_rot_from_trans * t;
    vt += opts_.k_trans_from_rot * (r1 + r2);
  }
  *s_rot1 = std::sqrt(v1) + opts_.rot_floor;
  *s_trans = std::sqrt(vt) + opts_.trans_floor;
  *s_rot2 = std::sqrt(v2) + opts_.rot_floor;
}

Pose2D ActionModel::sample(const Pose2D& p, const OdometryIncrement& inc, std::mt19937& rng) const {
  double s1, st, s2;
  noiseStd(inc, &s1, &st, &s2);
  std::normal_distribution<double> n01(0.0, 1.0);
  const double r1 = inc.rot1 + s1 * n01(rng);
  const double t = inc.trans + st * n01(rng);
  const double r2 = inc.rot2 + s2 * n01(rng);
  const double h = p.theta + r1;
  return {p.x + t * std::cos(h), p.y + t * std::sin(h), wrapAngle(h + r2)};
}

void ActionModel::apply(ParticleSet* particles, std::mt19937& rng) const {
  for (Particle& q : *particles) {
    const Pose2D n = sample(q.pose(), inc_, rng);
    q.x = n.x;
    q.y = n.y;
    q.theta = n.theta;
  }
}

}  // namespace mbot_localization

#include "mbot_common/pose2d.h"

namespace mbot_common {

double wrapAngle(double a) {
  if (a > -M_PI && a <= M_PI) return a;  // the common case, exactly unchanged
  if (!std::isfinite(a)) return std::nan("");
  a = std::fmod(a + M_PI, 2.0 * M_PI);
  if (a <= 0.0) a += 2.0 * M_PI;
  return a - M_PI;
}

Pose2D compose(const Pose2D& a, const Pose2D& b) {
  const double c = std::cos(a.theta), s = std::sin(a.theta);
  return {a.x + c * b.x - s * b.y, a.y + s * b.x + c * b.y, wrapAngle(a.theta + b.theta)};
}

Pose2D inverse(const Pose2D& p) {
  const double c = std::cos(p.theta), s = std::sin(p.theta);
  return {-c * p.x - s * p.y, s * p.x - c * p.y, wrapAngle(-p.theta)};
}

Pose2D between(const Pose2D& a, const Pose2D& b) {
  const double c = std::cos(a.theta), s = std::sin(a.theta);
  const double dx = b.x - a.x, dy = b.y - a.y;
  return {c * dx + s * dy, -s * dx + c * dy, wrapAngle(b.theta - a.theta)};
}

Pose2D interpolate(const Pose2D& a, const Pose2D& b, double s) {
  const double dth = wrapAngle(b.theta - a.theta);
  return {a.x + s * (b.x - a.x), a.y + s * (b.y - a.y), wrapAngle(a.theta + s * dth)};
}

Pose2D integrateArc(const Pose2D& p, double distance, double dtheta) {
  const double h = 0.5 * dtheta;
  // sinc(h) = sin(h) / h; its Taylor series below 1e-6 is exact to double precision.
  const double sinc = std::fabs(h) < 1e-6 ? 1.0 - h * h / 6.0 : std::sin(h) / h;
  const double chord = distance * sinc;
  const double mid = p.theta + h;
  return {p.x + chord * std::cos(mid), p.y + chord * std::sin(mid), wrapAngle(p.theta + dtheta)};
}

}  // namespace mbot_common

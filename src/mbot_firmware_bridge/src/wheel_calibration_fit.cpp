#include "mbot_firmware_bridge/wheel_calibration_fit.h"

#include <cmath>
#include <sstream>

namespace mbot_firmware_bridge {

LineFit fitDutyVsSpeed(const std::vector<SweepPoint>& points, bool forward, double min_speed) {
  double sw = 0, sd = 0, sww = 0, swd = 0;
  int n = 0;
  for (const SweepPoint& p : points) {
    if (!std::isfinite(p.duty) || !std::isfinite(p.speed)) continue;
    const bool use = forward ? (p.duty > 0 && p.speed >= min_speed)
                             : (p.duty < 0 && p.speed <= -min_speed);
    if (!use) continue;
    sw += p.speed;
    sd += p.duty;
    sww += p.speed * p.speed;
    swd += p.speed * p.duty;
    ++n;
  }
  LineFit f;
  f.points = n;
  if (n < 2) return f;
  const double denom = n * sww - sw * sw;
  if (!(std::abs(denom) > 1e-12 * std::max(1.0, n * sww))) return f;
  f.slope = (n * swd - sw * sd) / denom;
  f.intercept = (sd - f.slope * sw) / n;
  double ss = 0;
  for (const SweepPoint& p : points) {
    const bool use = forward ? (p.duty > 0 && p.speed >= min_speed)
                             : (p.duty < 0 && p.speed <= -min_speed);
    if (!use || !std::isfinite(p.duty) || !std::isfinite(p.speed)) continue;
    const double r = p.duty - (f.slope * p.speed + f.intercept);
    ss += r * r;
  }
  f.rms = std::sqrt(ss / n);
  f.ok = true;
  return f;
}

bool fitWheel(const std::vector<SweepPoint>& points, WheelCalibration* cal, std::string* why,
              double min_speed) {
  const LineFit pos = fitDutyVsSpeed(points, true, min_speed);
  const LineFit neg = fitDutyVsSpeed(points, false, min_speed);
  std::ostringstream m;
  if (!pos.ok) {
    m << "forward fit needs >= 2 moving points, got " << pos.points;
  } else if (!neg.ok) {
    m << "backward fit needs >= 2 moving points, got " << neg.points;
  } else {
    WheelCalibration c = *cal;
    c.slope_pos = pos.slope;
    c.intercept_pos = pos.intercept;
    c.slope_neg = neg.slope;
    c.intercept_neg = neg.intercept;
    std::string err;
    if (c.valid(&err)) {
      *cal = c;
      return true;
    }
    m << "fit is not a valid calibration: " << err;
  }
  if (why) *why = m.str();
  return false;
}

MeanVariance meanVariance(const std::vector<double>& v) {
  MeanVariance r;
  r.n = static_cast<int>(v.size());
  if (v.empty()) return r;
  double s = 0;
  for (double x : v) s += x;
  r.mean = s / r.n;
  if (r.n < 2) return r;
  double ss = 0;
  for (double x : v) ss += (x - r.mean) * (x - r.mean);
  r.variance = ss / (r.n - 1);
  return r;
}

PolarityCheck checkPolarity(Wheel wheel, double yaw_rate, double delta_ticks,
                            double min_yaw_rate) {
  PolarityCheck c;
  if (!std::isfinite(yaw_rate) || std::abs(yaw_rate) < min_yaw_rate) {
    std::ostringstream m;
    m << (wheel == kLeft ? "left" : "right") << " wheel alone: |yaw rate| " << yaw_rate
      << " rad/s is below " << min_yaw_rate << " rad/s (wheel not turning?)";
    c.why = m.str();
    return c;
  }
  if (delta_ticks == 0.0) {
    c.why = std::string(wheel == kLeft ? "left" : "right") + " wheel alone: no encoder counts";
    return c;
  }
  const double expected_sign = wheel == kLeft ? -1.0 : 1.0;
  const int physical = (yaw_rate * expected_sign > 0) ? 1 : -1;  // wheel really went forward?
  c.motor_correction = physical;
  c.encoder_correction = (delta_ticks > 0 ? 1 : -1) * physical;
  c.ok = true;
  return c;
}

}  // namespace mbot_firmware_bridge

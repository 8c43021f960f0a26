#include "mbot_firmware_bridge/diff_drive_odometry.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <sstream>

namespace mbot_firmware_bridge {
using mbot_common::Pose2D;

namespace {

// sin(h)/h and its derivative, with the series near 0 (for the Jacobians of the arc step;
// the step itself is mbot_common::integrateArc).
double sinc(double h) { return std::abs(h) < 1e-6 ? 1.0 - h * h / 6.0 : std::sin(h) / h; }
double sincDerivative(double h) {
  return std::abs(h) < 1e-4 ? -h / 3.0 : (h * std::cos(h) - std::sin(h)) / (h * h);
}

// C = A * B * A^T for 3x3 A (row-major) and symmetric 3x3 B.
Covariance3 sandwich3(const Covariance3& a, const Covariance3& b) {
  Covariance3 ab{}, out{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k) ab[3 * i + j] += a[3 * i + k] * b[3 * k + j];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k) out[3 * i + j] += ab[3 * i + k] * a[3 * j + k];
  return out;
}

}  // namespace

bool DiffDriveOdometryOptions::valid(std::string* why) const {
  std::ostringstream msg;
  std::string cal_why;
  if (!(wheel_radius > 0.0 && wheel_radius < 1.0)) {
    msg << "wheel_radius must be in (0, 1) m, got " << wheel_radius;
  } else if (!(track > 0.0 && track < 10.0)) {
    msg << "track must be in (0, 10) m, got " << track;
  } else if (ticks_per_rev <= 0) {
    msg << "ticks_per_rev must be > 0, got " << ticks_per_rev;
  } else if (gyro_mode != "threshold" && gyro_mode != "always") {
    msg << "gyro_mode must be threshold or always, got '" << gyro_mode << "'";
  } else if (!(gyro_threshold >= 0.0)) {
    msg << "gyro_threshold must be >= 0 rad/s, got " << gyro_threshold;
  } else if (!(comparison_window >= 0.0 && comparison_window <= 1.0)) {
    msg << "comparison_window must be in [0, 1] s, got " << comparison_window;
  } else if (!std::isfinite(initial_gyro_bias) || std::abs(initial_gyro_bias) > 1.0) {
    msg << "initial_gyro_bias must be in [-1, 1] rad/s, got " << initial_gyro_bias;
  } else if (!(bias_still_time >= 0.0)) {
    msg << "bias_still_time must be >= 0 s, got " << bias_still_time;
  } else if (!(bias_max_rate > 0.0)) {
    msg << "bias_max_rate must be > 0 rad/s, got " << bias_max_rate;
  } else if (!(bias_walk >= 0.0) || !std::isfinite(bias_walk)) {
    msg << "bias_walk must be finite and >= 0 rad/s/sqrt(s), got " << bias_walk;
  } else if (!(bias_sample_noise > 0.0) || !std::isfinite(bias_sample_noise)) {
    msg << "bias_sample_noise must be finite and > 0 rad/s, got " << bias_sample_noise;
  } else if (bias_min_samples < 1) {
    msg << "bias_min_samples must be >= 1 sample, got " << bias_min_samples;
  } else if (!calibration.valid(&cal_why)) {
    msg << "calibration/" << cal_why;
  } else if (!(wheel_variance_per_meter >= 0.0)) {
    msg << "wheel_variance_per_meter must be >= 0 m^2/m, got " << wheel_variance_per_meter;
  } else if (!(gyro_variance_rate >= 0.0)) {
    msg << "gyro_variance_rate must be >= 0 rad^2/s, got " << gyro_variance_rate;
  } else {
    return true;
  }
  if (why) *why = msg.str();
  return false;
}

DiffDriveOdometry::DiffDriveOdometry(const DiffDriveOdometryOptions& opts)
    // Before the first standstill sample the bias is only known to lie within +-bias_max_rate
    // (larger readings are never taken for it): the variance of a uniform spread there.
    : opts_(opts), bias_(opts.initial_gyro_bias), bias_var_(opts.bias_max_rate * opts.bias_max_rate / 3.0) {}

double DiffDriveOdometry::ticksToMeters(double ticks, int wheel) const {
  return 2.0 * M_PI * opts_.radius(wheel) * ticks / opts_.ticks_per_rev;
}

bool DiffDriveOdometry::gyroHealthy(double gyro_z) const {
  return opts_.use_gyro && std::isfinite(gyro_z) &&
         (!opts_.estimate_gyro_bias || bias_samples_ >= opts_.bias_min_samples);
}

std::pair<double, double> DiffDriveOdometry::windowRates(double dt, double enc, double gyro) {
  window_.push_back({dt, enc, gyro});
  window_dt_ += dt;
  window_enc_ += enc;
  window_gyro_ += gyro;
  // Keep the newest steps that span the window (at least the current one).
  while (window_.size() > 1 && window_dt_ - window_.front().dt >= opts_.comparison_window) {
    window_dt_ -= window_.front().dt;
    window_enc_ -= window_.front().enc;
    window_gyro_ -= window_.front().gyro;
    window_.pop_front();
  }
  if (window_.size() == 1) {  // no drift of the running sums
    window_dt_ = dt;
    window_enc_ = enc;
    window_gyro_ = gyro;
  }
  return {window_enc_ / window_dt_, window_gyro_ / window_dt_};
}

void DiffDriveOdometry::reset(const Pose2D& pose) {
  pose_ = pose;
  pose_.theta = mbot_common::wrapAngle(pose.theta);
  pose_cov_.fill(0.0);
  window_.clear();
  window_dt_ = window_enc_ = window_gyro_ = 0.0;
  v_ = w_ = 0.0;
  twist_cov_.fill(0.0);
}

void DiffDriveOdometry::updateBias(int64_t dl, int64_t dr, double dt, double gyro_z) {
  // Kalman prediction: the bias wanders by bias_walk^2 per second, moving or not.
  bias_var_ += opts_.bias_walk * opts_.bias_walk * dt;
  if (dl != 0 || dr != 0) {
    still_time_ = 0.0;
    return;
  }
  still_time_ += dt;
  if (!opts_.estimate_gyro_bias || !standingStill() || !std::isfinite(gyro_z) ||
      std::abs(gyro_z) > opts_.bias_max_rate)
    return;
  ++bias_samples_;
  // Kalman update with the standstill reading (the true rate is zero).
  const double r = opts_.bias_sample_noise * opts_.bias_sample_noise;
  const double k = bias_var_ / (bias_var_ + r);
  bias_ += k * (gyro_z - bias_);
  bias_var_ *= 1.0 - k;
}

OdometryStepResult DiffDriveOdometry::update(int64_t dl, int64_t dr, double dt, double gyro_z) {
  OdometryStepResult r;
  if (!(dt > 0.0) || !std::isfinite(dt)) return r;
  r.accepted = true;
  updateBias(dl, dr, dt, gyro_z);

  const double sl = ticksToMeters(static_cast<double>(dl), kLeft);
  const double sr = ticksToMeters(static_cast<double>(dr), kRight);
  const double d = 0.5 * (sl + sr);
  const double b = opts_.effectiveTrack();
  const double dtheta_enc = (sr - sl) / b;
  r.encoder_rate = dtheta_enc / dt;
  r.gyro_valid = opts_.use_gyro && std::isfinite(gyro_z);
  double dtheta = dtheta_enc;
  if (r.gyro_valid) {
    r.gyro_rate = gyro_z - bias_;
    r.gyro_healthy = gyroHealthy(gyro_z);
    const auto rates = windowRates(dt, dtheta_enc, r.gyro_rate * dt);
    if (opts_.alwaysGyro() ? r.gyro_healthy : std::abs(rates.second - rates.first) > opts_.gyro_threshold) {
      r.used_gyro = true;
      dtheta = r.gyro_rate * dt;
    }
  }
  r.distance = d;
  r.dtheta = dtheta;

  // Covariance of the step's (d, dtheta).
  const double kl = opts_.wheel_variance_per_meter * std::abs(sl);
  const double kr = opts_.wheel_variance_per_meter * std::abs(sr);
  const double var_d = 0.25 * (kl + kr);
  double var_th, cov_d_th;
  if (r.used_gyro) {
    var_th = opts_.gyro_variance_rate * dt;
    cov_d_th = 0.0;
  } else {
    var_th = (kl + kr) / (b * b);
    cov_d_th = 0.5 * (kr - kl) / b;
  }

  // Propagate: pose' = f(pose, d, dtheta) with the chord form of integrateArc.
  const double h = 0.5 * dtheta;
  const double s = sinc(h);
  const double chord = d * s;
  const double mid = pose_.theta + h;
  const double cm = std::cos(mid), sm = std::sin(mid);
  const double dchord_dth = 0.5 * d * sincDerivative(h);
  // Jacobians wrt the state and wrt the input (d, dtheta), embedded as 3x3 so one helper works.
  const Covariance3 f{1, 0, -chord * sm, 0, 1, chord * cm, 0, 0, 1};
  const Covariance3 g{s * cm, dchord_dth * cm - 0.5 * chord * sm, 0,
                      s * sm, dchord_dth * sm + 0.5 * chord * cm, 0,
                      0,      1,                                  0};
  const Covariance3 q{var_d, cov_d_th, 0, cov_d_th, var_th, 0, 0, 0, 0};
  const Covariance3 p1 = sandwich3(f, pose_cov_);
  const Covariance3 p2 = sandwich3(g, q);
  for (int i = 0; i < 9; ++i) pose_cov_[i] = p1[i] + p2[i];
  // Keep it exactly symmetric.
  for (int i = 0; i < 3; ++i)
    for (int j = i + 1; j < 3; ++j) pose_cov_[3 * j + i] = pose_cov_[3 * i + j] =
        0.5 * (pose_cov_[3 * i + j] + pose_cov_[3 * j + i]);

  pose_ = mbot_common::integrateArc(pose_, d, dtheta);
  v_ = d / dt;
  w_ = dtheta / dt;
  const double dt2 = dt * dt;
  twist_cov_ = {var_d / dt2, cov_d_th / dt2, cov_d_th / dt2, var_th / dt2};
  return r;
}

WheelSampleChecker::Result WheelSampleChecker::check(const WheelSample& s) {
  Result r;
  if (!(s.delta_time > 0.0) || !std::isfinite(s.delta_time) || !std::isfinite(s.stamp)) {
    // prev_ is kept, so the counts of this sample are recovered with the next one.
    r.status = Status::kBadDeltaTime;
    return r;
  }
  if (has_prev_ && !(s.stamp > prev_.stamp)) {
    r.status = Status::kOutOfOrder;
    return r;
  }
  r.delta = s.delta_ticks;
  r.dt = s.delta_time;
  if (has_prev_) {
    const std::array<int64_t, 2> cum{{s.ticks[0] - prev_.ticks[0], s.ticks[1] - prev_.ticks[1]}};
    const bool counts_static = cum[0] == 0 && cum[1] == 0;  // publisher fills no totals
    if (!counts_static && (cum[0] != s.delta_ticks[0] || cum[1] != s.delta_ticks[1])) {
      const double gap = s.stamp - prev_.stamp;
      const double limit = max_rate_ * gap + 1.0;
      // Totals equal to this sample's increments: the counter restarted from zero.
      const bool restarted = s.ticks == s.delta_ticks;
      if (!restarted && std::abs(static_cast<double>(cum[0])) <= limit &&
          std::abs(static_cast<double>(cum[1])) <= limit) {
        r.status = Status::kRecoveredDrop;
        r.delta = cum;
        r.dt = gap;
      } else {
        r.status = Status::kCounterReset;
      }
    }
  }
  has_prev_ = true;
  prev_ = s;
  return r;
}

const char* WheelSampleChecker::name(Status s) {
  switch (s) {
    case Status::kOk: return "ok";
    case Status::kRecoveredDrop: return "dropped sample(s) recovered from cumulative ticks";
    case Status::kCounterReset: return "cumulative ticks jumped (encoder reset?)";
    case Status::kOutOfOrder: return "out-of-order sample (stamp not after the previous one)";
    case Status::kBadDeltaTime: return "delta_time <= 0 or not finite";
  }
  return "unknown";
}

bool GyroBuffer::add(double stamp, double rate) {
  if (!std::isfinite(stamp) || stamp < covered_) return false;
  covered_ = stamp;
  if (std::isfinite(rate)) samples_.emplace_back(stamp, rate);
  while (!samples_.empty() && samples_.front().first < covered_ - keep_) samples_.pop_front();
  return true;
}

double GyroBuffer::mean(double t0, double t1, double hold) const {
  double sum = 0.0;
  int n = 0;
  const std::pair<double, double>* latest = nullptr;
  for (const auto& s : samples_) {
    if (s.first > t1) break;
    if (s.first > t0) {
      sum += s.second;
      ++n;
    }
    latest = &s;
  }
  if (n > 0) return sum / n;
  if (latest && t1 - latest->first <= hold) return latest->second;
  return std::numeric_limits<double>::quiet_NaN();
}

void GyroBuffer::clear() {
  samples_.clear();
  covered_ = -std::numeric_limits<double>::infinity();
}

}  // namespace mbot_firmware_bridge

// Odometry of a differential-drive robot from wheel encoders, optionally fused with a gyro
// (gyrodometry, Borenstein & Feng 1996). Core library: no ROS headers.
#pragma once

#include <array>
#include <cmath>
#include <cstdint>
#include <deque>
#include <limits>
#include <string>
#include <utility>

#include "mbot_common/pose2d.h"
#include "mbot_firmware_bridge/wheel_calibration.h"

namespace mbot_firmware_bridge {

struct DiffDriveOdometryOptions {
  double wheel_radius = 0.04185;  ///< [m]
  double track = 0.1557;          ///< distance between the wheels' contact points [m]
  int ticks_per_rev = 3744;       ///< encoder counts per wheel revolution (48 x 78)
  bool use_gyro = true;           ///< gyrodometry; false: encoders only
  /// How the gyro's heading is used (with use_gyro): "threshold" = gyrodometry (Borenstein &
  /// Feng), the gyro's heading change in a step when |gyro rate - encoder rate| exceeds
  /// gyro_threshold, otherwise the encoders'; "always" = the gyro's on every step while it is
  /// healthy (gyroHealthy()), the encoders' otherwise.
  std::string gyro_mode = "threshold";
  /// Gyrodometry: integrate the gyro's heading change in a step when |gyro rate - encoder
  /// rate| exceeds this [rad/s]; otherwise the encoders'.
  double gyro_threshold = 0.125;
  /// The two rates are compared as means over the last `comparison_window` seconds of steps
  /// (0: per step, as in the paper). At 220 Hz one encoder count is ~0.1 rad/s of yaw rate in
  /// a single step, so a per-step comparison is decided by quantisation noise [s].
  double comparison_window = 0.05;
  bool estimate_gyro_bias = true;  ///< estimate the gyro bias while standing still
  double initial_gyro_bias = 0.0;  ///< bias before (or without) estimation [rad/s]
  /// Standing still = both wheels' delta_ticks 0 for at least this long [s].
  double bias_still_time = 0.5;
  /// Gyro samples with |rate| above this are not used for the bias (robot picked up) [rad/s].
  double bias_max_rate = 0.1;
  /// The bias is a scalar Kalman filter's state: a random walk of this strength (a MEMS gyro's
  /// bias wanders with temperature), so its uncertainty grows while the robot moves and a short
  /// stop re-estimates it; 0 = a constant bias (the mean of every standstill sample)
  /// [rad/s/sqrt(s)].
  double bias_walk = 0.0002;
  /// Standard deviation of one step's gyro rate at standstill (the sensor's white noise at the
  /// step rate), the filter's measurement noise [rad/s].
  double bias_sample_noise = 0.003;
  /// gyro_mode "always": the gyro is healthy only once the bias estimate holds at least this
  /// many standstill samples (with estimate_gyro_bias; without, initial_gyro_bias is trusted)
  /// [samples].
  int bias_min_samples = 100;
  /// Variance of each wheel's travelled distance per metre it travels [m^2/m].
  double wheel_variance_per_meter = 1e-4;
  /// Variance of the gyro's heading change per second of integration [rad^2/s].
  double gyro_variance_rate = 1e-5;
  /// The kinematic calibration (UMBmark) from the robot's calibration file, ~calibration/*
  /// (not in this table nor in config/odometry.yaml): where set, its per-wheel radii and its
  /// track replace wheel_radius and track.
  KinematicCalibration calibration;

  bool alwaysGyro() const { return gyro_mode == "always"; }
  /// The radius used for `wheel` (kLeft, kRight) [m].
  double radius(int wheel) const {
    return calibration.hasWheelRadius() ? calibration.wheel_radius[wheel] : wheel_radius;
  }
  /// The track used [m].
  double effectiveTrack() const { return calibration.hasTrack() ? calibration.track : track; }

  /// False (with the reason, naming the value and its allowed range) when a value is invalid.
  bool valid(std::string* why = nullptr) const;
};

/// The parameter table of DiffDriveOdometryOptions (mbot_common/params.h): every parameter's
/// name is its field's name, its default the field's initial value.
template <typename Get>
bool readDiffDriveOdometryOptions(Get&& get, DiffDriveOdometryOptions* o, std::string* why) {
  get("wheel_radius", &o->wheel_radius);
  get("track", &o->track);
  get("ticks_per_rev", &o->ticks_per_rev);
  get("use_gyro", &o->use_gyro);
  get("gyro_mode", &o->gyro_mode);
  get("gyro_threshold", &o->gyro_threshold);
  get("comparison_window", &o->comparison_window);
  get("estimate_gyro_bias", &o->estimate_gyro_bias);
  get("initial_gyro_bias", &o->initial_gyro_bias);
  get("bias_still_time", &o->bias_still_time);
  get("bias_max_rate", &o->bias_max_rate);
  get("bias_walk", &o->bias_walk);
  get("bias_sample_noise", &o->bias_sample_noise);
  get("bias_min_samples", &o->bias_min_samples);
  get("wheel_variance_per_meter", &o->wheel_variance_per_meter);
  get("gyro_variance_rate", &o->gyro_variance_rate);
  return o->valid(why);
}

/// Covariance of (x, y, theta) or of (v, w), row-major.
using Covariance3 = std::array<double, 9>;
using Covariance2 = std::array<double, 4>;

/// What one odometry step did.
struct OdometryStepResult {
  bool accepted = false;  ///< false: dt <= 0 or not finite; the pose is unchanged
  bool used_gyro = false;  ///< the heading change came from the gyro
  bool gyro_valid = false;  ///< the gyro rate was finite and used for the comparison
  bool gyro_healthy = false;  ///< gyroHealthy() for this step's sample
  double distance = 0.0;   ///< distance travelled along the arc [m]
  double dtheta = 0.0;     ///< heading change [rad]
  double encoder_rate = 0.0;  ///< encoders' yaw rate [rad/s]
  double gyro_rate = 0.0;     ///< bias-corrected gyro yaw rate [rad/s] (0 when invalid)
};

/// Integrates (left, right) encoder increments over exact circular arcs
/// (mbot_common::integrateArc).
class DiffDriveOdometry {
 public:
  explicit DiffDriveOdometry(const DiffDriveOdometryOptions& opts = DiffDriveOdometryOptions());

  /// One step: forward-positive count increments of the left and right wheel over `dt`
  /// seconds, and the mean gyro yaw rate [rad/s, counter-clockwise positive] over the same
  /// interval (NaN when there is none: the encoders' heading is used).
  OdometryStepResult update(int64_t delta_left, int64_t delta_right, double dt,
                            double gyro_z = std::numeric_limits<double>::quiet_NaN());

  /// Sets the pose and clears its covariance (the bias estimate is kept).
  void reset(const mbot_common::Pose2D& pose = mbot_common::Pose2D());

  const mbot_common::Pose2D& pose() const { return pose_; }
  const Covariance3& poseCovariance() const { return pose_cov_; }
  double linearVelocity() const { return v_; }    ///< of the last accepted step [m/s]
  double angularVelocity() const { return w_; }   ///< of the last accepted step [rad/s]
  const Covariance2& twistCovariance() const { return twist_cov_; }  ///< of (v, w)
  double gyroBias() const { return bias_; }         ///< current bias estimate [rad/s]
  double gyroBiasSigma() const { return std::sqrt(bias_var_); }  ///< its standard deviation [rad/s]
  int64_t biasSamples() const { return bias_samples_; }  ///< samples in the bias estimate
  bool standingStill() const { return still_time_ >= opts_.bias_still_time; }
  /// The gyro is healthy for a sample `gyro_z` (the node passes NaN when the imu gave no sample
  /// within gyro_timeout of the step, so a finite one is fresh): use_gyro, `gyro_z` finite, and
  /// the bias estimated at standstill from at least bias_min_samples samples (or not estimated
  /// at all: estimate_gyro_bias false trusts initial_gyro_bias).
  bool gyroHealthy(double gyro_z) const;
  const DiffDriveOdometryOptions& options() const { return opts_; }

  /// Metres travelled by wheel `wheel` (kLeft, kRight) for `ticks` counts.
  double ticksToMeters(double ticks, int wheel) const;

 private:
  void updateBias(int64_t delta_left, int64_t delta_right, double dt, double gyro_z);
  /// Adds a step to the comparison window; returns the mean (encoder, gyro) yaw rates over it.
  std::pair<double, double> windowRates(double dt, double dtheta_enc, double dtheta_gyro);

  struct WindowStep {
    double dt, enc, gyro;  ///< step length [s] and heading changes [rad]
  };
  std::deque<WindowStep> window_;
  double window_dt_ = 0.0, window_enc_ = 0.0, window_gyro_ = 0.0;

  DiffDriveOdometryOptions opts_;
  mbot_common::Pose2D pose_;
  Covariance3 pose_cov_{};
  Covariance2 twist_cov_{};
  double v_ = 0.0;
  double w_ = 0.0;
  double bias_ = 0.0;
  double bias_var_ = 0.0;  ///< variance of bias_ [rad^2/s^2]
  int64_t bias_samples_ = 0;
  double still_time_ = 0.0;
};

/// One wheel-state sample as the firmware or the simulator reports it (forward-positive).
struct WheelSample {
  double stamp = 0.0;  ///< [s]
  std::array<int64_t, 2> ticks{{0, 0}};        ///< cumulative counts
  std::array<int64_t, 2> delta_ticks{{0, 0}};  ///< counts since the previous sample
  double delta_time = 0.0;                     ///< time since the previous sample [s]
};

/// Checks a stream of WheelSamples for dropped, out-of-order and malformed samples and says
/// which increments to integrate.
class WheelSampleChecker {
 public:
  enum class Status {
    kOk,            ///< integrate delta_ticks over delta_time
    kRecoveredDrop, ///< samples were lost: integrate the cumulative difference over the gap
    kCounterReset,  ///< cumulative counts jumped implausibly (encoder reset): delta_ticks used
    kOutOfOrder,    ///< stamp not after the previous one: skip
    kBadDeltaTime,  ///< delta_time <= 0 or not finite: skip
  };
  struct Result {
    Status status = Status::kOk;
    std::array<int64_t, 2> delta{{0, 0}};  ///< increments to integrate
    double dt = 0.0;                       ///< over this interval [s]
    bool integrate() const { return status != Status::kOutOfOrder && status != Status::kBadDeltaTime; }
  };

  /// `max_ticks_per_second`: above this per wheel a cumulative jump is a counter reset.
  explicit WheelSampleChecker(double max_ticks_per_second = 3744.0 * 10.0)
      : max_rate_(max_ticks_per_second) {}
  Result check(const WheelSample& s);
  void reset() { has_prev_ = false; }
  static const char* name(Status s);

 private:
  double max_rate_;
  bool has_prev_ = false;
  WheelSample prev_;
};

/// Recent gyro yaw-rate samples by stamp, so each odometry step gets the gyro of its own time
/// interval whatever order the imu and wheel messages arrive in.
class GyroBuffer {
 public:
  /// `keep`: samples older than the newest stamp minus this are dropped [s].
  explicit GyroBuffer(double keep = 1.0) : keep_(keep) {}
  /// Records that the imu reported at `stamp` (advances covered() even when `rate` is not
  /// finite) and stores a finite rate. False when `stamp` is before the newest one (ignored).
  bool add(double stamp, double rate);
  /// The newest stamp the imu reported (-inf before the first).
  double covered() const { return covered_; }
  /// Mean rate of the samples with stamps in (t0, t1]; when there is none, the latest sample
  /// at or before t1 if it is at most `hold` seconds older than t1; NaN otherwise.
  double mean(double t0, double t1, double hold) const;
  void clear();

 private:
  double keep_;
  double covered_ = -std::numeric_limits<double>::infinity();
  std::deque<std::pair<double, double>> samples_;  ///< (stamp, rate), stamps increasing
};

}  // namespace mbot_firmware_bridge

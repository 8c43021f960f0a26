// The simulated IMU (gyro + accelerometer in imu_link, aligned with base_link): constant gyro
// bias, bias random walk and white noise; orientation from integrating the measured yaw rate
// (so it drifts like the firmware's estimate). Core library: no ROS headers.
#pragma once

#include <array>
#include <random>
#include <string>

namespace mbot_sim {

struct ImuOptions {
  double rate = 200.0;             ///< sample rate [Hz]
  double gyro_bias = 0.004;        ///< constant z gyro bias at start [rad/s]
  double gyro_bias_walk = 2e-4;    ///< bias random walk [rad/s/sqrt(s)]
  double gyro_noise = 0.003;       ///< white noise per sample on each gyro axis [rad/s]
  double accel_noise = 0.03;       ///< white noise per sample on each accelerometer axis [m/s^2]
  double gravity = 9.80665;        ///< [m/s^2]
  bool provide_orientation = true; ///< false: orientation covariance[0] = -1 (not provided)

  bool valid(std::string* why = nullptr) const;
};

struct ImuSample {
  double stamp = 0.0;                       ///< [s]
  std::array<double, 3> gyro{};             ///< angular velocity [rad/s]
  std::array<double, 3> accel{};            ///< specific force incl. gravity [m/s^2]
  double yaw = 0.0;                         ///< orientation estimate (integrated gyro) [rad]
  bool has_orientation = true;
  double gyro_variance = 0.0;               ///< per axis [(rad/s)^2]
  double accel_variance = 0.0;              ///< per axis [(m/s^2)^2]
  double yaw_variance = 0.0;                ///< grows with the bias uncertainty [rad^2]
};

class ImuModel {
 public:
  /// `initial_yaw`: the true heading at start (the integrated orientation starts there).
  ImuModel(const ImuOptions& opts, unsigned seed, double initial_yaw = 0.0);

  /// One sample at `stamp` [s], `dt` [s] after the previous one, for the true yaw rate [rad/s]
  /// and body-frame acceleration (ax forward, ay left) [m/s^2].
  ImuSample sample(double stamp, double dt, double true_yaw_rate, double ax, double ay);
  double bias() const { return bias_; }

 private:
  ImuOptions opts_;
  std::mt19937 rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
  double bias_;
  double yaw_;
  double elapsed_ = 0.0;
};

}  // namespace mbot_sim

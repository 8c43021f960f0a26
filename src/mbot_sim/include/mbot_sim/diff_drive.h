// Ground truth of a differential-drive robot: wheel slip and quantised encoders (poses, angles
// and the exact arc step are mbot_common's pose2d.h). Core library: no ROS headers.
#pragma once

#include <cstdint>
#include <random>
#include <string>

namespace mbot_sim {

/// Wheel slip: the fraction of a wheel's surface speed that does not become ground motion.
struct SlipOptions {
  double base = 0.01;             ///< always present [fraction]
  double accel_threshold = 1.0;   ///< surface acceleration that starts extra slip [m/s^2]
  double accel_gain = 0.04;       ///< extra slip per m/s^2 above the threshold [fraction s^2/m]
  double turn_scrub = 0.04;       ///< extra slip per rad/s of yaw rate [fraction s/rad]
  double noise = 0.005;           ///< std dev of the random slip [fraction]
  double noise_time_constant = 0.2;  ///< correlation time of the random slip [s]
  double max = 0.8;               ///< upper bound on the slip [fraction]

  bool valid(std::string* why = nullptr) const;
};

class WheelSlip {
 public:
  WheelSlip(const SlipOptions& opts, unsigned seed);
  /// Draws this step's random part (call at each physics tick).
  void drawNoise(double dt);
  /// Slip fraction for a wheel with surface acceleration `accel` [m/s^2] on a robot turning at
  /// `yaw_rate` [rad/s]; clamped to [-max, max].
  double slip(double accel, double yaw_rate) const;

 private:
  SlipOptions opts_;
  std::mt19937 rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
  double noise_ = 0.0;
};

/// A quadrature encoder on a wheel: counts = floor(angle / 2 pi * counts_per_rev).
class Encoder {
 public:
  explicit Encoder(int counts_per_rev = 3744) : counts_per_rev_(counts_per_rev) {}
  void rotate(double dangle) { angle_ += dangle; }
  double angle() const { return angle_; }  ///< true wheel angle [rad]
  int64_t counts() const;
  int countsPerRev() const { return counts_per_rev_; }

 private:
  int counts_per_rev_;
  double angle_ = 0.0;
};

}  // namespace mbot_sim

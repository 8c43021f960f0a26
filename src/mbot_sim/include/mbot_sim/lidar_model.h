// The simulated rotating lidar (RPLidar A1-like): beams cast on the world grid, range noise,
// random dropouts. The simulator measures each beam at its own time from the robot's pose at
// that instant. Core library: no ROS headers.
#pragma once

#include <random>
#include <string>
#include <vector>

#include "mbot_common/pose2d.h"
#include "mbot_sim/pallet.h"
#include "mbot_sim/world.h"

namespace mbot_sim {

struct LidarOptions {
  int beams = 360;                   ///< beams per revolution
  double rate = 8.0;                 ///< revolutions per second [Hz]
  double range_min = 0.15;           ///< [m]; closer returns are reported as -Inf
  double range_max = 12.0;           ///< [m]; no return within it is reported as +Inf
  double range_noise = 0.01;         ///< std dev of the Gaussian range noise [m]
  double dropout_probability = 0.02; ///< chance a beam gets no return (+Inf) [0..1]
  mbot_common::Pose2D mount;         ///< laser pose in base_link (x, y [m], theta [rad])

  bool valid(std::string* why = nullptr) const;
  double angleIncrement() const;     ///< 2 pi / beams [rad]
  double timeIncrement() const;      ///< 1 / (rate * beams) [s]
};

/// One revolution. Beam k has angle angle_min + k * angle_increment (counter-clockwise, 0 =
/// straight ahead) and was measured at stamp + k * time_increment.
struct LidarScan {
  double stamp = 0.0;  ///< time of the first beam [s]
  double time_increment = 0.0;
  double scan_time = 0.0;
  double angle_min = -M_PI;
  double angle_increment = 0.0;
  double range_min = 0.0;
  double range_max = 0.0;
  std::vector<float> ranges;        ///< [m]; +Inf no return (REP 117), -Inf closer than range_min
  std::vector<mbot_common::Pose2D> beam_poses;  ///< true robot (base_link) pose at each beam's time
};

class LidarModel {
 public:
  LidarModel(const LidarOptions& opts, unsigned noise_seed, unsigned dropout_seed);
  const LidarOptions& options() const { return opts_; }
  double beamAngle(int k) const { return -M_PI + k * opts_.angleIncrement(); }
  /// Noise-free range of beam `k` from the robot pose (laser origin to the wall, or to the
  /// nearest of `obstacles`: rectangles standing in the lidar's plane, e.g. pallets) [m], +Inf
  /// beyond range_max.
  double trueRange(const GridWorld& world, const mbot_common::Pose2D& robot, int k,
                   const std::vector<OrientedRect>* obstacles = nullptr) const;
  /// Measured range of beam `k`: true range + noise, dropouts and limits applied.
  float measure(const GridWorld& world, const mbot_common::Pose2D& robot, int k,
                const std::vector<OrientedRect>* obstacles = nullptr);
  /// An empty scan with the fixed fields set.
  LidarScan makeScan(double stamp) const;

 private:
  LidarOptions opts_;
  std::mt19937 noise_rng_;
  std::mt19937 dropout_rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
  std::uniform_real_distribution<double> uniform_{0.0, 1.0};
};

}  // namespace mbot_sim

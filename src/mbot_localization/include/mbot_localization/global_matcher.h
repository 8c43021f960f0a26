// Global localization by scan matching: a branch-and-bound search of the whole map (every free
// cell, every heading) for the poses that explain one scan best, after Hess et al. (2016),
// "Real-time loop closure in 2D LIDAR SLAM", section V.C. The particle filter seeds its global
// start around these candidates instead of relying on uniform samples, which in a building of
// a few thousand square metres put no particle near the true pose. Core library: no ROS.
#pragma once

#include <string>
#include <vector>

#include "mbot_common/pose2d.h"
#include "mbot_localization/sensor_model.h"
#include "mbot_mapping/occupancy_grid.h"

namespace mbot_localization {

struct GlobalMatcherOptions {
  double sigma = 0.15;          ///< [m] width of the hit score exp(-d^2 / 2 sigma^2), > 0
  double heading_step = 0.0175;  ///< [rad] search step in heading (1 degree), (0, 0.5]
  int levels = 6;               ///< tile edge 2^levels cells at the root, [0, 12]
  int candidates = 20;          ///< best distinct poses kept, >= 1
  double min_separation = 1.0;  ///< [m] candidates closer than this ...
  double min_separation_theta = 0.35;  ///< [rad] ... and this in heading are one
  double min_score_ratio = 0.7;  ///< candidates scoring below this x the best are dropped, (0, 1]
  bool valid(std::string* why) const;
};

struct GlobalCandidate {
  mbot_common::Pose2D pose;
  double score = 0.0;  ///< mean hit score of the beams that returned, [0, 1]
};

class GlobalMatcher {
 public:
  /// Throws std::invalid_argument when the options are invalid.
  explicit GlobalMatcher(const GlobalMatcherOptions& opts = GlobalMatcherOptions());
  /// Builds the score pyramid for `grid` (distance field, hit scores, max-pooled levels).
  void setMap(const mbot_mapping::OccupancyGrid& grid);
  bool hasMap() const { return width_ > 0; }
  /// The best distinct poses for the beams (robot frame; max-range readings are ignored), best
  /// first; a pose's cell is a known free cell. Empty without a map or without a returned beam.
  std::vector<GlobalCandidate> search(const std::vector<PreparedBeam>& beams) const { return search(beams, 0.0, 0.0, -1.0); }
  /// The same over the cells whose centre lies within `radius` [m] of (x, y) (radius < 0: the
  /// whole map): a lost filter's search around where it got lost.
  std::vector<GlobalCandidate> search(const std::vector<PreparedBeam>& beams, double x, double y, double radius) const;
  /// Tiles scored by the last search (a cost measure for tests and benchmarks).
  size_t lastNodes() const { return nodes_; }

 private:
  GlobalMatcherOptions opts_;
  int width_ = 0, height_ = 0;
  double res_ = 0.05, ox_ = 0.0, oy_ = 0.0;
  /// levels_[k][y * width_ + x]: max hit score over cells [x, x + 2^k) x [y, y + 2^k).
  std::vector<std::vector<float>> levels_;
  std::vector<unsigned char> free_;
  mutable size_t nodes_ = 0;
};

}  // namespace mbot_localization

// Uniform samples over the known free cells of a map (unknown cells are not free: the bug the
// BotLab report found). Core library: no ROS headers.
#pragma once

#include <random>
#include <vector>

#include "mbot_common/pose2d.h"
#include "mbot_localization/particle.h"
#include "mbot_mapping/occupancy_grid.h"

namespace mbot_localization {

class FreeSpaceSampler {
 public:
  FreeSpaceSampler() = default;
  /// Collects the free cells (log-odds < 0) of the grid.
  explicit FreeSpaceSampler(const mbot_mapping::OccupancyGrid& grid);
  size_t freeCells() const { return free_.size(); }
  bool empty() const { return free_.empty(); }
  /// A pose uniform over the free cells (uniform inside the cell) with a uniform heading.
  /// Requires !empty().
  mbot_common::Pose2D sample(std::mt19937& rng) const;
  /// A pose uniform over the free part of the disc of `radius` [m] around (x, y), uniform
  /// heading; sample() when 32 tries find no free cell there. Requires !empty().
  mbot_common::Pose2D sampleNear(double x, double y, double radius, std::mt19937& rng) const;

 private:
  std::vector<int> free_;
  std::vector<unsigned char> is_free_;
  int width_ = 0, height_ = 0;
  double res_ = 0.05, ox_ = 0.0, oy_ = 0.0;
};

}  // namespace mbot_localization

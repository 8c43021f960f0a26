#include "mbot_localization/free_space_sampler.h"

#include <cmath>

namespace mbot_localization {

using mbot_common::Pose2D;

FreeSpaceSampler::FreeSpaceSampler(const mbot_mapping::OccupancyGrid& grid)
    : width_(grid.width()), res_(grid.resolution()), ox_(grid.originX()), oy_(grid.originY()) {
  const auto& cells = grid.cells();
  for (size_t i = 0; i < cells.size(); ++i) {
    if (cells[i] < 0) free_.push_back(static_cast<int>(i));
  }
}

Pose2D FreeSpaceSampler::sample(std::mt19937& rng) const {
  std::uniform_int_distribution<size_t> pick(0, free_.size() - 1);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  std::uniform_real_distribution<double> heading(-M_PI, M_PI);
  const int idx = free_[pick(rng)];
  const int cx = idx % width_, cy = idx / width_;
  // Strictly inside the cell so that floor() maps back to it.
  const double fx = 1e-6 + (1.0 - 2e-6) * u01(rng), fy = 1e-6 + (1.0 - 2e-6) * u01(rng);
  return {ox_ + (cx + fx) * res_, oy_ + (cy + fy) * res_, heading(rng)};
}

}  // namespace mbot_localization

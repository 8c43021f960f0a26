#include "mbot_localization/free_space_sampler.h"

#include <cmath>

namespace mbot_localization {

using mbot_common::Pose2D;

FreeSpaceSampler::FreeSpaceSampler(const mbot_mapping::OccupancyGrid& grid)
    : width_(grid.width()), height_(grid.height()), res_(grid.resolution()), ox_(grid.originX()), oy_(grid.originY()) {
  const auto& cells = grid.cells();
  is_free_.assign(cells.size(), 0);
  for (size_t i = 0; i < cells.size(); ++i) {
    if (cells[i] < 0) {
      free_.push_back(static_cast<int>(i));
      is_free_[i] = 1;
    }
  }
}

Pose2D FreeSpaceSampler::sampleNear(double x, double y, double radius, std::mt19937& rng) const {
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  std::uniform_real_distribution<double> heading(-M_PI, M_PI);
  for (int attempt = 0; attempt < 32; ++attempt) {
    // Uniform in the disc: sqrt of a uniform radius fraction.
    const double r = radius * std::sqrt(u01(rng)), a = 2.0 * M_PI * u01(rng);
    const double px = x + r * std::cos(a), py = y + r * std::sin(a);
    const double fx = std::floor((px - ox_) / res_), fy = std::floor((py - oy_) / res_);
    if (fx < 0 || fy < 0 || fx >= width_ || fy >= height_) continue;
    if (is_free_[static_cast<size_t>(fy) * width_ + static_cast<size_t>(fx)]) return {px, py, heading(rng)};
  }
  return sample(rng);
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

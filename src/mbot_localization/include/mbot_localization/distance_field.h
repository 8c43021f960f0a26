// Distance from every cell to the nearest occupied cell (exact Euclidean distance transform,
// Felzenszwalb-Huttenlocher), the likelihood field's lookup table. Core library: no ROS.
#pragma once

#include <vector>

#include "mbot_mapping/occupancy_grid.h"

namespace mbot_localization {

class ObstacleDistanceField {
 public:
  ObstacleDistanceField() = default;
  /// Builds the field for `grid`; distances are capped at `max_distance` [m] (> 0).
  ObstacleDistanceField(const mbot_mapping::OccupancyGrid& grid, double max_distance);
  int width() const { return width_; }
  int height() const { return height_; }
  double maxDistance() const { return max_distance_; }
  bool empty() const { return dist_.empty(); }
  /// Distance [m] from the centre of cell (cx, cy) to the nearest occupied cell centre;
  /// max_distance outside the grid or when no obstacle is nearer.
  float at(int cx, int cy) const {
    return (cx >= 0 && cy >= 0 && cx < width_ && cy < height_) ? dist_[static_cast<size_t>(cy) * width_ + cx]
                                                               : static_cast<float>(max_distance_);
  }
  /// Distance at a world point (the cell containing it).
  float atWorld(double x, double y) const {
    const double gx = (x - origin_x_) * inv_res_, gy = (y - origin_y_) * inv_res_;
    if (!(gx >= 0.0 && gy >= 0.0 && gx < width_ && gy < height_)) return static_cast<float>(max_distance_);
    return dist_[static_cast<size_t>(gy) * width_ + static_cast<size_t>(gx)];
  }

 private:
  int width_ = 0, height_ = 0;
  double origin_x_ = 0.0, origin_y_ = 0.0, inv_res_ = 1.0, max_distance_ = 1.0;
  std::vector<float> dist_;
};

}  // namespace mbot_localization

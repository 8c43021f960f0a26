// Obstacle-distance grid: the exact Euclidean distance from every cell to the nearest obstacle
// cell (Felzenszwalb-Huttenlocher distance transform, linear time). Core library: no ROS.
#pragma once

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "mbot_common/grid_geometry.h"

namespace mbot_planner {

struct ObstacleDistanceGridOptions {
  /// A cell is an obstacle when its value is >= this (0..100 scale), 1..100.
  int occupied_threshold = 50;
  /// Unknown cells (value < 0) count as obstacles.
  bool unknown_is_obstacle = true;
  /// Distances are capped at this value [m] (>= 0; 0 = no cap, exact everywhere). A cap makes
  /// updateRegion() exact with work proportional to the changed region. It must not be below
  /// the distances the planner looks at (robot radius + margin, the clearance cost's range).
  double distance_cap = 1.0;
  /// The cap as a distance: +inf when distance_cap is 0.
  double cap() const { return distance_cap > 0.0 ? distance_cap : std::numeric_limits<double>::infinity(); }
  bool valid(std::string* why) const;
};

/// Occupancy values in the nav_msgs/OccupancyGrid convention (-1 unknown, 0..100) on an
/// mbot_common::GridGeometry (row-major from the lowest row, origin = lower-left corner of
/// cell (0, 0)).
///
/// Distances [m] between cell centres: a cell's value is the distance from its centre to the
/// centre of the nearest obstacle cell (0 for an obstacle cell; min(cap, +inf) when the grid has
/// no obstacle). Cells outside the grid are not obstacles and have no distance (see at()).
class ObstacleDistanceGrid {
 public:
  explicit ObstacleDistanceGrid(const ObstacleDistanceGridOptions& opts = ObstacleDistanceGridOptions());

  /// Builds from occupancy values (size must be width*height; throws std::invalid_argument).
  void build(const mbot_common::GridGeometry& geometry, const std::vector<int8_t>& values);
  /// Recomputes after the values changed only inside cells [x0, x1] x [y0, y1] (inclusive,
  /// clipped to the grid). `values` is the whole new grid (same geometry). Exact for capped
  /// distances; with an infinite cap it rebuilds everything. Throws std::invalid_argument.
  void updateRegion(const std::vector<int8_t>& values, int x0, int y0, int x1, int y1);

  const mbot_common::GridGeometry& geometry() const { return geom_; }
  const ObstacleDistanceGridOptions& options() const { return opts_; }
  bool empty() const { return geom_.size() == 0; }
  /// Distance of a cell [m]; 0 outside the grid (the outside is never safe to plan in).
  float at(int cx, int cy) const { return geom_.inside(cx, cy) ? dist_[geom_.index(cx, cy)] : 0.0f; }
  /// Distance of the cell containing (x, y); 0 outside the grid.
  float atWorld(double x, double y) const;
  bool isObstacle(int cx, int cy) const { return geom_.inside(cx, cy) && obstacle_[geom_.index(cx, cy)] != 0; }
  const std::vector<float>& distances() const { return dist_; }
  /// Changes (to a value never used before, across all grids) whenever the distances change.
  uint64_t version() const { return version_; }
  /// The box of cells whose distances may differ between `version` (an earlier version() of this
  /// grid) and now: true with [x0, x1] x [y0, y1] (x0 > x1 when nothing changed) when the grid
  /// knows it — only updateRegion() calls since `version`, at most kHistory of them; false
  /// otherwise (build() since, too old, another grid's version): everything may have changed.
  bool changedSince(uint64_t version, int* x0, int* y0, int* x1, int* y1) const;
  static constexpr size_t kHistory = 64;
  bool isObstacleValue(int8_t v) const {
    return v < 0 ? opts_.unknown_is_obstacle : v >= opts_.occupied_threshold;
  }

 private:
  /// Squared EDT (in cells^2) of the window [x0, x1] x [y0, y1]; writes distances of the cells
  /// in [wx0, wx1] x [wy0, wy1] (a sub-window).
  void transformWindow(int x0, int y0, int x1, int y1, int wx0, int wy0, int wx1, int wy1);

  ObstacleDistanceGridOptions opts_;
  mbot_common::GridGeometry geom_;
  std::vector<uint8_t> obstacle_;
  std::vector<float> dist_;
  uint64_t version_ = 0;
  /// updateRegion() calls since the last build(): version before, version after, written box.
  struct Change {
    uint64_t from, to;
    int x0, y0, x1, y1;
  };
  std::vector<Change> history_;
  // Scratch buffers of the 1-D transform.
  std::vector<double> f_, d_, z_, col_;
  std::vector<int> v_;
};

/// 1-D squared distance transform (Felzenszwalb & Huttenlocher 2012) of f[0..n): d[q] =
/// min_p (q - p)^2 + f[p]. f uses a large finite value for "no obstacle". Scratch v, z sized
/// n and n + 1.
void distanceTransform1d(const double* f, int n, double* d, int* v, double* z);

}  // namespace mbot_planner

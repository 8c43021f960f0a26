// Frontier detection on an occupancy grid: frontier cells are known-free cells with an unknown
// 4-neighbour, grouped by 8-connectivity. Incremental: update() recomputes only the changed
// region (+1 cell) and the groups touching it; compute() is the full reference. Core: no ROS.
#pragma once

#include <cstdint>
#include <string>
#include <unordered_map>
#include <vector>

#include "mbot_common/grid_geometry.h"

namespace mbot_explore {

struct FrontierFinderOptions {
  /// Values >= this are occupied (0..100 scale, like mbot_planner's distance grid), 1..100;
  /// 0 <= v < this is free; v < 0 unknown.
  int occupied_threshold = 50;
  bool valid(std::string* why) const;
};

/// Inclusive cell box [x0, x1] x [y0, y1].
struct CellBox {
  int x0 = 0, y0 = 0, x1 = -1, y1 = -1;
  bool empty() const { return x1 < x0 || y1 < y0; }
};

/// One frontier: an 8-connected group of frontier cells.
struct Frontier {
  int id = -1;                  ///< unique over the finder's life (a changed group gets a new id)
  std::vector<int32_t> cells;   ///< cell indices (row-major), sorted ascending
  double centroid_x = 0.0;      ///< mean of the cell centres [m]
  double centroid_y = 0.0;
  double length_m = 0.0;        ///< cells x resolution [m] (a one-cell-wide frontier's length)
  size_t size() const { return cells.size(); }
};

class FrontierFinder {
 public:
  explicit FrontierFinder(const FrontierFinderOptions& opts = FrontierFinderOptions());

  /// Full recomputation (the reference). Throws std::invalid_argument when values.size() !=
  /// geometry.size() or the geometry is invalid.
  void compute(const mbot_common::GridGeometry& geometry, const std::vector<int8_t>& values);
  /// The values changed only inside `changed` (clipped to the grid); `values` is the whole new
  /// grid with the same geometry (else: compute()). Recomputes the frontier flags of the box
  /// +1 cell and regroups only the groups touching it. Throws like compute().
  void update(const std::vector<int8_t>& values, const CellBox& changed);

  const mbot_common::GridGeometry& geometry() const { return geom_; }
  /// The current groups, ordered by id.
  std::vector<const Frontier*> frontiers() const;
  size_t count() const { return groups_.size(); }
  const Frontier* find(int id) const;
  bool isFrontierCell(int cx, int cy) const { return geom_.inside(cx, cy) && flag_[geom_.index(cx, cy)] != 0; }
  /// Group id of a cell, -1 when not a frontier cell.
  int groupOf(int cx, int cy) const { return geom_.inside(cx, cy) ? label_[geom_.index(cx, cy)] : -1; }
  bool isFree(int8_t v) const { return v >= 0 && v < opts_.occupied_threshold; }
  bool isOccupied(int8_t v) const { return v >= opts_.occupied_threshold; }
  /// Cells whose flag was recomputed by the last compute/update (work measure).
  size_t lastCellsVisited() const { return last_visited_; }
  /// Ids of groups removed / created by the last compute/update.
  const std::vector<int>& lastRemoved() const { return removed_; }
  const std::vector<int>& lastCreated() const { return created_; }

  /// The cell box of the differences between two grids of the same size (empty when equal).
  static CellBox diffBox(const mbot_common::GridGeometry& g, const std::vector<int8_t>& a, const std::vector<int8_t>& b);

 private:
  bool frontierAt(const std::vector<int8_t>& v, int cx, int cy) const;
  void checkSize(const std::vector<int8_t>& values) const;
  /// Flood fill (8-connected) over unlabelled frontier cells from `seed`; makes a new group.
  void grow(int32_t seed);

  FrontierFinderOptions opts_;
  mbot_common::GridGeometry geom_;
  std::vector<uint8_t> flag_;
  std::vector<int32_t> label_;
  std::unordered_map<int, Frontier> groups_;
  int next_id_ = 0;
  size_t last_visited_ = 0;
  std::vector<int> removed_, created_;
  std::vector<int32_t> stack_;
};

}  // namespace mbot_explore

// Comparison of two occupancy grids (e.g. ours against MRPT's, or against a world map).
// Core library: no ROS.
#pragma once

#include <cstddef>
#include <string>

#include "mbot_mapping/occupancy_grid.h"

namespace mbot_mapping {

/// Metrics over a common grid (see compareMaps). Ratios are NaN when their denominator is 0.
struct MapComparison {
  double resolution = 0.0;        ///< resolution of the common grid [m]
  int width = 0;                  ///< common grid size [cells]
  int height = 0;
  size_t occupied_a = 0;          ///< occupied cells of A on the common grid
  size_t occupied_b = 0;
  size_t occupied_both = 0;       ///< occupied in A and in B
  size_t free_a = 0;
  size_t free_b = 0;
  size_t free_both = 0;
  size_t observed_both = 0;       ///< cells known (occupied or free) in both maps
  size_t class_agree = 0;         ///< of those, cells with the same class
  size_t occupied_observed_union = 0;  ///< of those, cells occupied in A or in B
  /// |occ A ∩ occ B| / |occ A ∪ occ B| over the whole common grid.
  double occupied_iou = 0.0;
  /// The same restricted to cells both maps observed (a wall one map never saw does not count).
  double occupied_iou_observed = 0.0;
  /// Free-space agreement: |free A ∩ free B| / |free A ∪ free B|.
  double free_agreement = 0.0;
  /// Fraction of the cells known in both maps whose class (occupied / free) is the same.
  double class_agreement = 0.0;
};

/// Compares A and B cell class by cell class after putting both on one common grid: its
/// resolution is the coarser of the two, its origin is A's origin and it covers both maps.
/// Each source cell goes to the common cell that contains its centre; when several source cells
/// fall in one common cell (resampling from a finer map) the cell is occupied if any is
/// occupied, else free if any is free, else unknown. Same resolution and origins that differ by
/// whole cells give an exact cell-to-cell comparison.
MapComparison compareMaps(const OccupancyGrid& a, const OccupancyGrid& b);

/// One JSON object on one line (no trailing newline); NaN is written as null.
std::string toJson(const MapComparison& c);

}  // namespace mbot_mapping

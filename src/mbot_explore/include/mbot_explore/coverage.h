// Coverage of a map against the world: the share of the world's reachable free area that the
// map marks free. Core: no ROS.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "mbot_common/grid_geometry.h"

namespace mbot_explore {

struct CoverageResult {
  bool ok = false;
  std::string error;           ///< why not ok (start not on reachable floor, bad sizes)
  double coverage = 0.0;       ///< covered / reachable, [0, 1]
  size_t reachable_cells = 0;  ///< world cells of the reachable area
  size_t covered_cells = 0;    ///< of those, the ones whose centre the map marks free
  size_t known_cells = 0;      ///< of those, the ones whose centre the map marks free or occupied
  size_t band_cells = 0;       ///< reachable cells left out as closer than wall_tolerance to a wall
  double reachable_area_m2 = 0.0;
};

/// The reachable area: the world's free cells (0 <= v < occupied_threshold; unknown is a wall)
/// whose centre is at least `robot_radius` from every wall cell centre and that are
/// 8-connected to the start's cell through such cells, plus every free cell within one robot
/// radius of them. Covered: its centre falls in a map cell with 0 <= v < occupied_threshold.
/// The map may have another geometry than the world. `wall_tolerance` [m]: reachable cells whose
/// centre is closer than this to a wall cell centre are left out (counted in band_cells): a map
/// of resolution r cannot mark free the floor inside the cell that holds a wall surface, so
/// explore_eval passes the map's resolution; 0 counts the floor up to the wall.
CoverageResult coverage(const mbot_common::GridGeometry& world_geometry, const std::vector<int8_t>& world,
                        double start_x, double start_y, const mbot_common::GridGeometry& map_geometry,
                        const std::vector<int8_t>& map, double robot_radius = 0.1, int occupied_threshold = 50,
                        double wall_tolerance = 0.0);

/// The reachable cells of coverage() (1 = reachable area), for tests and plots.
std::vector<uint8_t> reachableArea(const mbot_common::GridGeometry& world_geometry, const std::vector<int8_t>& world,
                                   double start_x, double start_y, double robot_radius, int occupied_threshold,
                                   std::string* error);

}  // namespace mbot_explore

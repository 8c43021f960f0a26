// The simulator's world: a 2D occupancy grid (map_server PGM+YAML or a built-in world), exact
// ray casting on the grid and the distance to the nearest wall. Core library: no ROS headers.
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "mbot_common/grid_geometry.h"

namespace mbot_sim {

/// Thrown when a world cannot be built or loaded; the message names the file and the key.
class WorldError : public std::runtime_error {
 public:
  explicit WorldError(const std::string& what) : std::runtime_error(what) {}
};

/// Occupancy grid in the world frame (`map`) on an mbot_common::GridGeometry: cell (cx, cy)
/// covers [origin_x + cx * res, origin_x + (cx + 1) * res) x [origin_y + cy * res, ...). Row 0
/// is the lowest y. Cells outside the grid are free (a ray that leaves the grid gets no return).
class GridWorld {
 public:
  GridWorld() = default;
  /// An all-free grid; throws WorldError on a non-positive size or resolution.
  GridWorld(int width, int height, double resolution, double origin_x, double origin_y);

  const mbot_common::GridGeometry& geometry() const { return geo_; }
  int width() const { return geo_.width; }
  int height() const { return geo_.height; }
  double resolution() const { return geo_.resolution; }
  double originX() const { return geo_.origin_x; }
  double originY() const { return geo_.origin_y; }
  const std::string& name() const { return name_; }
  void setName(const std::string& n) { name_ = n; }

  bool inside(int cx, int cy) const { return geo_.inside(cx, cy); }
  /// False outside the grid.
  bool occupied(int cx, int cy) const {
    return inside(cx, cy) && cells_[geo_.index(cx, cy)] != 0;
  }
  void setOccupied(int cx, int cy, bool occ);
  /// Cell containing (x, y); false when outside the grid.
  bool worldToCell(double x, double y, int* cx, int* cy) const;
  /// World coordinates of a cell's centre.
  std::pair<double, double> cellCentre(int cx, int cy) const;
  size_t occupiedCount() const;

  /// Distance [m] from (x, y) along direction `angle` [rad] to the first occupied cell's
  /// boundary, by exact grid traversal (Amanatides & Woo). 0 when (x, y) is in an occupied cell;
  /// +Inf when nothing is hit within `max_range` [m].
  double castRay(double x, double y, double angle, double max_range) const;

  /// Distance [m] from the centre of the cell containing (x, y) to the nearest occupied cell
  /// centre (exact Euclidean distance transform, computed on first use after an edit). +Inf
  /// when the grid has no occupied cell or (x, y) is outside the grid.
  double clearance(double x, double y) const;

  /// Marks every cell whose centre lies inside the convex polygon (vertices in either order).
  void fillConvexPolygon(const std::vector<std::pair<double, double>>& vertices);
  /// A straight wall of `thickness` [m] from (x1, y1) to (x2, y2), extended by half the
  /// thickness at both ends.
  void addWall(double x1, double y1, double x2, double y2, double thickness);

 private:
  void updateDistanceField() const;

  mbot_common::GridGeometry geo_;
  std::string name_;
  std::vector<uint8_t> cells_;
  mutable std::vector<double> dist2_;  ///< squared distance in cells to the nearest occupied
  mutable bool dist_valid_ = false;
};

/// Loads a map_server map: the YAML file (keys image, resolution, origin, negate,
/// occupied_thresh, free_thresh, optional mode trinary|scale) and its PGM image (P5 or P2; path
/// relative to the YAML file). A cell is occupied when its occupancy probability
/// ((maxval - value) / maxval, or value / maxval with negate) exceeds occupied_thresh; every
/// other cell, unknown ones included, is free. Throws WorldError naming the file and the key.
GridWorld loadMapYaml(const std::string& yaml_path);

/// Names of the built-in worlds: "empty", "convex", "maze".
std::vector<std::string> builtinWorldNames();
/// A built-in world at `resolution` [m]:
///  - empty:  a 4 x 4 m arena (wall centre lines at x, y = -1.5 and 2.5), walls 0.05 m;
///  - convex: an octagonal room with five convex obstacles (triangle, rectangle, pentagon,
///            hexagon, diamond) outside the square x, y in [-0.35, 1.35];
///  - maze:   a BotLab-style 5 x 5 cell maze, 3 x 3 m, 0.6 m corridors, 0.05 m walls, with the
///            start (0, 0) in the middle of the west column.
/// Throws WorldError for an unknown name or a resolution outside [0.005, 0.1] m.
GridWorld makeBuiltinWorld(const std::string& name, double resolution);

/// The world named by `spec`: a built-in name, or otherwise the path of a map YAML file.
GridWorld makeWorld(const std::string& spec, double resolution);

}  // namespace mbot_sim

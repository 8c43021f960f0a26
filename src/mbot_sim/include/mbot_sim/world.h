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
  /// castRay along the unit direction (dx, dy) = (cos angle, sin angle), for a caller that has it.
  double castRayDir(double x, double y, double dx, double dy, double max_range) const;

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

struct MazeOptions;  // mbot_sim/maze_generator.h

/// Loads a map_server map: the YAML file (keys image, resolution, origin, negate,
/// occupied_thresh, free_thresh, optional mode trinary|scale) and its PGM image (P5 or P2; path
/// relative to the YAML file). With p the occupancy probability ((maxval - value) / maxval, or
/// value / maxval with negate) a cell is occupied when p > occupied_thresh, free when
/// p < free_thresh (as map_server), and unknown otherwise (205 in a trinary PGM); unknown cells
/// are walls when `unknown_is_wall` (the default: a SLAM map's unexplored outside and unseen
/// pockets stop the robot and the lidar), else free. Throws WorldError naming the file and the
/// key.
GridWorld loadMapYaml(const std::string& yaml_path, bool unknown_is_wall = true);

/// Writes a map_server map: `yaml_path` and a trinary P5 image beside it (the YAML's name with
/// .pgm): cells[index] 100 -> 0 (occupied), 0 -> 254 (free), anything else -> 205 (unknown);
/// mode trinary, occupied_thresh 0.65, free_thresh 0.196, row 0 of the grid the image's bottom
/// row. loadMapYaml reads it back. Throws WorldError on a size mismatch or a file that cannot
/// be written.
void saveMapYaml(const std::string& yaml_path, const mbot_common::GridGeometry& geo, const std::vector<int8_t>& cells);

/// Names of the built-in worlds: "empty", "convex", "maze", "maze_gen", "corridor_loop",
/// "large_floor".
std::vector<std::string> builtinWorldNames();
/// A built-in world at `resolution` [m]:
///  - empty:  a 4 x 4 m arena (wall centre lines at x, y = -1.5 and 2.5), walls 0.05 m;
///  - convex: an octagonal room with five convex obstacles (triangle, rectangle, pentagon,
///            hexagon, diamond) outside the square x, y in [-0.35, 1.35];
///  - maze:   a BotLab-style 5 x 5 cell maze, 3 x 3 m, 0.6 m corridors, 0.05 m walls, with the
///            start (0, 0) in the middle of the west column;
///  - maze_gen: a generated maze (mbot_sim/maze_generator.h) from `maze`, the start cell's
///            centre at (0, 0) (default MazeOptions in the overload without `maze`);
///  - corridor_loop: a 68 m loop of plain 2 m corridors around a 26 m x 4 m block;
///  - large_floor: a 50 x 50 m office floor (outer walls on x, y = -10 and 40): a 108 m loop of
///            2 m corridors (centre lines y = 0 and 22, x = -4 and 28) with rooms, an open-plan
///            office, a hall and a second corridor off it, doors 0.9-1.2 m, some clutter; the
///            start (0, 0) on the south corridor's centre line.
/// Throws WorldError for an unknown name, a resolution outside [0.005, 0.1] m or invalid maze
/// options (the message names the parameter).
GridWorld makeBuiltinWorld(const std::string& name, double resolution);
GridWorld makeBuiltinWorld(const std::string& name, double resolution, const MazeOptions& maze);

/// The world named by `spec`: a built-in name, or otherwise the path of a map YAML file
/// (unknown cells are walls). The overload is the node's: maze options for `maze_gen`, and
/// unknown_is_wall for a map file.
GridWorld makeWorld(const std::string& spec, double resolution);
GridWorld makeWorld(const std::string& spec, double resolution, const MazeOptions& maze, bool unknown_is_wall);

}  // namespace mbot_sim

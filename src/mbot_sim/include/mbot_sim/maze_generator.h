// The maze generator behind the built-in world `maze_gen`: a perfect maze (randomized
// depth-first search on an N x M cell graph), then loops, open 2 x 2 rooms, closed (unreachable)
// cells and optionally a boxed-in start, rasterised on a GridWorld with an outer wall all around.
// Deterministic from its options on every platform (raw std::mt19937 output only, no
// std::uniform_int_distribution or std::shuffle, whose results are implementation-defined).
// Core library: no ROS headers.
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "mbot_common/params.h"
#include "mbot_sim/world.h"

namespace mbot_sim {

/// The `maze_gen` world's options. The field names are the parameter names (`~maze_seed`, ...).
struct MazeOptions {
  int maze_seed = 1;                    ///< seed of the maze's generator, >= 0
  int maze_cells = 6;                   ///< cells along x (and y when maze_cells_y is 0), 2..20
  int maze_cells_y = 0;                 ///< cells along y, 2..20; 0 = maze_cells
  double maze_cell_size = 0.6;          ///< cell pitch (wall centre line to centre line) [m], 0.3..2
  double maze_wall_thickness = 0.05;    ///< [m], 0.005..0.3; corridor = cell size - thickness >= 0.2 m
  double maze_loops = 0.0;              ///< fraction of the inner walls left by the perfect maze removed, 0..1
  int maze_rooms = 0;                   ///< number of open 2 x 2-cell rooms carved, >= 0
  std::string maze_start = "corner";    ///< start cell: `corner` (the south-west cell) or `middle`
  int maze_closed_rooms = 0;            ///< cells walled off on all four sides (unreachable), never the start
  bool maze_boxed_start = false;        ///< the start cell walled on all four sides

  int cellsX() const { return maze_cells; }
  int cellsY() const { return maze_cells_y > 0 ? maze_cells_y : maze_cells; }
  bool valid(std::string* why) const;
};

/// The parameter table of MazeOptions (mbot_common/params.h).
template <typename Get>
bool readMazeOptions(Get&& get, MazeOptions* o, std::string* why) {
  get("maze_seed", &o->maze_seed);
  get("maze_cells", &o->maze_cells);
  get("maze_cells_y", &o->maze_cells_y);
  get("maze_cell_size", &o->maze_cell_size);
  get("maze_wall_thickness", &o->maze_wall_thickness);
  get("maze_loops", &o->maze_loops);
  get("maze_rooms", &o->maze_rooms);
  get("maze_start", &o->maze_start);
  get("maze_closed_rooms", &o->maze_closed_rooms);
  get("maze_boxed_start", &o->maze_boxed_start);
  return o->valid(why);
}

/// A maze as a cell graph. Cell (cx, cy), cx in [0, nx), cy in [0, ny), has its centre at
/// ((cx - start_cx) * cell_size, (cy - start_cy) * cell_size): the start cell's centre is the
/// world origin. Outer walls are always present.
struct Maze {
  int nx = 0;
  int ny = 0;
  int start_cx = 0;
  int start_cy = 0;
  std::vector<uint8_t> east;    ///< east[index(cx, cy)]: wall between (cx, cy) and (cx + 1, cy); outer when cx = nx - 1
  std::vector<uint8_t> north;   ///< north[index(cx, cy)]: wall between (cx, cy) and (cx, cy + 1); outer when cy = ny - 1
  std::vector<uint8_t> closed;  ///< closed[index(cx, cy)]: a walled-off cell (maze_closed_rooms)
  std::vector<std::pair<int, int>> rooms;  ///< south-west cell of each open 2 x 2 room
  int loops_removed = 0;        ///< inner walls removed by maze_loops

  int index(int cx, int cy) const { return cy * nx + cx; }
  bool inside(int cx, int cy) const { return cx >= 0 && cy >= 0 && cx < nx && cy < ny; }
  /// Wall on side `dir` of the cell (0 east, 1 north, 2 west, 3 south); outer walls are true.
  bool wall(int cx, int cy, int dir) const;
  /// Inner wall slots: (nx - 1) * ny + nx * (ny - 1).
  int innerWallSlots() const { return (nx - 1) * ny + nx * (ny - 1); }
  /// Inner walls present.
  int innerWalls() const;
  /// Inner walls removed (a perfect maze on all cells removes nx * ny - 1).
  int removedWalls() const { return innerWallSlots() - innerWalls(); }
  /// Cells reachable from (cx, cy) through removed walls (breadth-first), as a mask by index.
  std::vector<uint8_t> reachableFrom(int cx, int cy) const;
};

/// Builds the cell graph. Throws WorldError (naming the parameter) on invalid options or when
/// maze_rooms rooms do not fit beside the closed cells.
Maze generateMaze(const MazeOptions& o);

/// Rasterises a maze at `resolution` [m] (cell centres on multiples of the resolution, every
/// wall at least one grid cell thick so no ray passes through). Throws WorldError on a
/// resolution outside [0.005, 0.1] m or a grid of more than 25 million cells.
GridWorld rasterizeMaze(const Maze& maze, const MazeOptions& o, double resolution);

/// generateMaze + rasterizeMaze; the world's name is "maze_gen".
GridWorld makeMazeWorld(const MazeOptions& o, double resolution);

}  // namespace mbot_sim

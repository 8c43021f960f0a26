// The maze generator (world `maze_gen`) and BotLab-sized map files with unknown cells as walls.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <deque>
#include <limits>
#include <string>
#include <vector>

#include "mbot_common/yaml_params.h"
#include "mbot_sim/maze_generator.h"
#include "mbot_sim/simulator.h"
#include "mbot_sim/world.h"

using mbot_sim::GridWorld;
using mbot_sim::Maze;
using mbot_sim::MazeOptions;
using mbot_sim::WorldError;

namespace {

constexpr double kRobotRadius = 0.1;  // the simulator's default collision radius [m]

// Grid cells reachable from (x, y) by the robot's centre: 4-connected cells whose centre has
// clearance >= radius (the simulator's own collision rule).
std::vector<uint8_t> robotReachable(const GridWorld& g, double x, double y, double radius) {
  std::vector<uint8_t> seen(g.geometry().size(), 0);
  int sx, sy;
  if (!g.worldToCell(x, y, &sx, &sy)) return seen;
  auto ok = [&](int cx, int cy) {
    const auto [px, py] = g.cellCentre(cx, cy);
    return g.clearance(px, py) >= radius;
  };
  if (!ok(sx, sy)) return seen;
  std::deque<std::pair<int, int>> q{{sx, sy}};
  seen[g.geometry().index(sx, sy)] = 1;
  const int dx[4] = {1, -1, 0, 0}, dy[4] = {0, 0, 1, -1};
  while (!q.empty()) {
    const auto [cx, cy] = q.front();
    q.pop_front();
    for (int d = 0; d < 4; ++d) {
      const int nx = cx + dx[d], ny = cy + dy[d];
      if (!g.inside(nx, ny) || seen[g.geometry().index(nx, ny)] || !ok(nx, ny)) continue;
      seen[g.geometry().index(nx, ny)] = 1;
      q.emplace_back(nx, ny);
    }
  }
  return seen;
}

bool reached(const GridWorld& g, const std::vector<uint8_t>& seen, double x, double y) {
  int cx, cy;
  return g.worldToCell(x, y, &cx, &cy) && seen[g.geometry().index(cx, cy)] != 0;
}

// Centre of maze cell (cx, cy) in the world.
std::pair<double, double> mazeCellCentre(const Maze& m, const MazeOptions& o, int cx, int cy) {
  return {(cx - m.start_cx) * o.maze_cell_size, (cy - m.start_cy) * o.maze_cell_size};
}

// Robot-free grid cells inside the outer walls that the robot cannot reach.
int unreachedFreeInside(const GridWorld& g, const Maze& m, const MazeOptions& o, const std::vector<uint8_t>& seen) {
  const double s = o.maze_cell_size;
  const double x0 = (-m.start_cx - 0.5) * s, y0 = (-m.start_cy - 0.5) * s;
  int n = 0;
  for (int cy = 0; cy < g.height(); ++cy) {
    for (int cx = 0; cx < g.width(); ++cx) {
      const auto [x, y] = g.cellCentre(cx, cy);
      if (x < x0 || y < y0 || x > x0 + m.nx * s || y > y0 + m.ny * s) continue;
      if (g.clearance(x, y) >= kRobotRadius && !seen[g.geometry().index(cx, cy)]) ++n;
    }
  }
  return n;
}

std::vector<uint8_t> cellsOf(const GridWorld& g) {
  std::vector<uint8_t> v(g.geometry().size());
  for (int cy = 0; cy < g.height(); ++cy) {
    for (int cx = 0; cx < g.width(); ++cx) v[g.geometry().index(cx, cy)] = g.occupied(cx, cy) ? 1 : 0;
  }
  return v;
}

MazeOptions opts(int seed, int cells, double cell_size) {
  MazeOptions o;
  o.maze_seed = seed;
  o.maze_cells = cells;
  o.maze_cell_size = cell_size;
  return o;
}

}  // namespace

TEST(Maze, SameSeedSameGridDifferentSeedDifferentGrid) {
  for (int cells : {3, 6, 8}) {
    MazeOptions o = opts(11, cells, 0.6);
    o.maze_loops = 0.2;
    o.maze_rooms = 1;
    const GridWorld a = mbot_sim::makeMazeWorld(o, 0.01);
    const GridWorld b = mbot_sim::makeMazeWorld(o, 0.01);
    EXPECT_EQ(a.width(), b.width());
    EXPECT_EQ(a.height(), b.height());
    EXPECT_EQ(cellsOf(a), cellsOf(b)) << cells;
    int differing = 0;
    for (int seed = 12; seed < 17; ++seed) {
      MazeOptions p = o;
      p.maze_seed = seed;
      const GridWorld c = mbot_sim::makeMazeWorld(p, 0.01);
      ASSERT_EQ(c.width(), a.width());  // the size depends on the cells only
      differing += cellsOf(c) != cellsOf(a) ? 1 : 0;
    }
    EXPECT_EQ(differing, 5) << "every other seed gives another maze, " << cells << " cells";
  }
  // Pinned layout: the generator is raw mt19937 output only, the same on every platform.
  const Maze m = mbot_sim::generateMaze(opts(3, 4, 0.6));
  std::string east, north;
  for (size_t i = 0; i < m.east.size(); ++i) east += m.east[i] ? '1' : '0', north += m.north[i] ? '1' : '0';
  EXPECT_EQ(m.removedWalls(), 15);
  EXPECT_EQ(east, "0011010100110101");
  EXPECT_EQ(north, "1100011001001111");
}

TEST(Maze, EveryFreeCellReachableFromTheStart) {
  // Tight (0.45 m cells, 0.05 m walls: 0.40 m corridors) to wide, corner and middle starts,
  // loops and rooms, at the default 0.01 m and a coarse 0.05 m resolution.
  int worlds = 0;
  for (double res : {0.01, 0.05}) {
    for (double size : {0.45, 0.6, 0.9}) {
      for (int cells : {2, 5, 8}) {
        for (const char* start : {"corner", "middle"}) {
          MazeOptions o = opts(worlds + 1, cells, size);
          o.maze_start = start;
          o.maze_loops = (worlds % 3) * 0.2;
          o.maze_rooms = cells >= 5 ? worlds % 3 : 0;
          const Maze m = mbot_sim::generateMaze(o);
          const GridWorld g = mbot_sim::rasterizeMaze(m, o, res);
          SCOPED_TRACE(testing::Message() << "res " << res << " size " << size << " cells " << cells << " " << start);
          ASSERT_GE(g.clearance(0.0, 0.0), kRobotRadius);
          const auto seen = robotReachable(g, 0.0, 0.0, kRobotRadius);
          for (int cy = 0; cy < m.ny; ++cy) {
            for (int cx = 0; cx < m.nx; ++cx) {
              const auto [x, y] = mazeCellCentre(m, o, cx, cy);
              EXPECT_TRUE(reached(g, seen, x, y)) << "maze cell " << cx << "," << cy;
            }
          }
          EXPECT_EQ(unreachedFreeInside(g, m, o, seen), 0);
          // The cell graph agrees: everything connected.
          const auto graph = m.reachableFrom(m.start_cx, m.start_cy);
          for (uint8_t r : graph) EXPECT_TRUE(r);
          ++worlds;
        }
      }
    }
  }
  EXPECT_EQ(worlds, 36);
}

TEST(Maze, ClosedRoomsAreUnreachableAndTheRestIsConnected) {
  for (int seed = 1; seed <= 6; ++seed) {
    MazeOptions o = opts(seed, 6, 0.6);
    o.maze_closed_rooms = seed % 3 + 1;
    o.maze_loops = 0.1;
    o.maze_rooms = 1;
    o.maze_start = seed % 2 ? "corner" : "middle";
    const Maze m = mbot_sim::generateMaze(o);
    const GridWorld g = mbot_sim::rasterizeMaze(m, o, 0.01);
    SCOPED_TRACE(testing::Message() << "seed " << seed);
    int closed = 0;
    for (uint8_t c : m.closed) closed += c;
    EXPECT_EQ(closed, o.maze_closed_rooms);
    EXPECT_FALSE(m.closed[m.index(m.start_cx, m.start_cy)]) << "never the start cell";
    const auto seen = robotReachable(g, 0.0, 0.0, kRobotRadius);
    for (int cy = 0; cy < m.ny; ++cy) {
      for (int cx = 0; cx < m.nx; ++cx) {
        const auto [x, y] = mazeCellCentre(m, o, cx, cy);
        const bool is_closed = m.closed[m.index(cx, cy)] != 0;
        EXPECT_EQ(reached(g, seen, x, y), !is_closed) << "maze cell " << cx << "," << cy;
        if (is_closed) {
          EXPECT_GE(g.clearance(x, y), 0.2) << "a closed room is an empty pocket, not solid";
          for (int d = 0; d < 4; ++d) EXPECT_TRUE(m.wall(cx, cy, d));
        }
      }
    }
    // Unreached free space = exactly the closed cells' interiors.
    EXPECT_GT(unreachedFreeInside(g, m, o, seen), 0);
  }
}

TEST(Maze, BoxedStartReachesNothingBeyondItsCell) {
  for (const char* start : {"corner", "middle"}) {
    MazeOptions o = opts(5, 6, 0.6);
    o.maze_boxed_start = true;
    o.maze_start = start;
    o.maze_loops = 0.5;
    o.maze_rooms = 2;
    const Maze m = mbot_sim::generateMaze(o);
    const GridWorld g = mbot_sim::rasterizeMaze(m, o, 0.01);
    const auto seen = robotReachable(g, 0.0, 0.0, kRobotRadius);
    int n = 0;
    for (int cy = 0; cy < g.height(); ++cy) {
      for (int cx = 0; cx < g.width(); ++cx) {
        if (!seen[g.geometry().index(cx, cy)]) continue;
        ++n;
        const auto [x, y] = g.cellCentre(cx, cy);
        EXPECT_LT(std::abs(x), 0.3);
        EXPECT_LT(std::abs(y), 0.3);
      }
    }
    EXPECT_GT(n, 100) << start;  // the robot can move inside its cell
    for (int d = 0; d < 4; ++d) EXPECT_TRUE(m.wall(m.start_cx, m.start_cy, d)) << start;
    // The lidar sees the box: every direction hits a wall within the cell.
    for (int k = 0; k < 16; ++k) EXPECT_LT(g.castRay(0.0, 0.0, k * M_PI / 8, 12.0), 0.43) << start;
  }
}

TEST(Maze, LoopsAndRoomsCreateCycles) {
  for (int seed = 1; seed <= 5; ++seed) {
    MazeOptions o = opts(seed, 7, 0.6);
    const Maze perfect = mbot_sim::generateMaze(o);
    const int cells = perfect.nx * perfect.ny;
    EXPECT_EQ(perfect.removedWalls(), cells - 1) << "a perfect maze is a spanning tree";
    o.maze_loops = 0.25;
    const Maze loops = mbot_sim::generateMaze(o);
    EXPECT_GT(loops.loops_removed, 0);
    EXPECT_EQ(loops.removedWalls(), cells - 1 + loops.loops_removed);
    // Standing inner walls after the tree: slots - (cells - 1); a quarter of them removed.
    EXPECT_EQ(loops.loops_removed, static_cast<int>(std::lround(0.25 * (loops.innerWallSlots() - (cells - 1)))));
    o.maze_loops = 0.0;
    o.maze_rooms = 3;
    const Maze rooms = mbot_sim::generateMaze(o);
    EXPECT_GT(rooms.removedWalls(), cells - 1);
    ASSERT_EQ(rooms.rooms.size(), 3u);
    const GridWorld g = mbot_sim::rasterizeMaze(rooms, o, 0.01);
    for (const auto& [rx, ry] : rooms.rooms) {
      // The room's middle (the corner its four cells share) is open: no pillar.
      const auto [x, y] = mazeCellCentre(rooms, o, rx, ry);
      EXPECT_GE(g.clearance(x + 0.3, y + 0.3), 0.6 - 0.025 - 0.011) << "room at " << rx << "," << ry;
      EXPECT_FALSE(rooms.wall(rx, ry, 0));
      EXPECT_FALSE(rooms.wall(rx, ry, 1));
      EXPECT_FALSE(rooms.wall(rx + 1, ry + 1, 2));
      EXPECT_FALSE(rooms.wall(rx + 1, ry + 1, 3));
    }
    const auto all = rooms.reachableFrom(0, 0);
    for (uint8_t r : all) EXPECT_TRUE(r);
  }
}

TEST(Maze, SizeAndStartAtTheOrigin) {
  const double res = 0.01;
  for (const char* start : {"corner", "middle"}) {
    MazeOptions o = opts(2, 5, 0.5);
    o.maze_cells_y = 3;
    o.maze_wall_thickness = 0.06;
    o.maze_start = start;
    const Maze m = mbot_sim::generateMaze(o);
    EXPECT_EQ(m.nx, 5);
    EXPECT_EQ(m.ny, 3);
    if (std::string(start) == "corner") {
      EXPECT_EQ(m.start_cx, 0);
      EXPECT_EQ(m.start_cy, 0);
    } else {
      EXPECT_EQ(m.start_cx, 2);
      EXPECT_EQ(m.start_cy, 1);
    }
    const GridWorld g = mbot_sim::rasterizeMaze(m, o, res);
    EXPECT_EQ(g.name(), "maze_gen");
    // Outer faces: 5 x 0.5 + 0.06 by 3 x 0.5 + 0.06, plus a 0.1 m margin, within 4 cells.
    EXPECT_NEAR(g.width() * res, 2.56 + 0.2, 4 * res);
    EXPECT_NEAR(g.height() * res, 1.56 + 0.2, 4 * res);
    // Cell centres on multiples of the resolution; the start cell's centre is (0, 0).
    int cx, cy;
    ASSERT_TRUE(g.worldToCell(0.0, 0.0, &cx, &cy));
    EXPECT_NEAR(g.cellCentre(cx, cy).first, 0.0, 1e-9);
    EXPECT_NEAR(g.cellCentre(cx, cy).second, 0.0, 1e-9);
    // Walls: every side of the start cell with a wall is 0.25 - 0.03 m away (within a cell).
    const double expect = 0.25 - 0.03;
    for (int d = 0; d < 4; ++d) {
      const double r = g.castRay(0.0, 0.0, d * M_PI / 2, 12.0);
      if (m.wall(m.start_cx, m.start_cy, d)) {
        EXPECT_NEAR(r, expect, res + 1e-9) << start << " side " << d;
      } else {
        EXPECT_GT(r, expect + 0.4) << start << " side " << d;
      }
    }
    // The extent of the walls: from the start, the west outer face is start_cx cells away.
    const double west_face = (m.start_cx + 0.5) * 0.5 + 0.03;
    double west_max = 0.0;
    for (int cyy = 0; cyy < g.height(); ++cyy) {
      for (int cxx = 0; cxx < g.width(); ++cxx) {
        if (g.occupied(cxx, cyy)) west_max = std::max(west_max, -g.cellCentre(cxx, cyy).first);
      }
    }
    EXPECT_NEAR(west_max, west_face, res + 1e-9) << start;
  }
  // Thin walls at a coarse grid still block every ray (at least one cell thick).
  MazeOptions thin = opts(4, 4, 0.45);
  thin.maze_wall_thickness = 0.01;
  const GridWorld coarse = mbot_sim::makeMazeWorld(thin, 0.1);
  for (int k = 0; k < 360; ++k) EXPECT_TRUE(std::isfinite(coarse.castRay(0.0, 0.0, k * M_PI / 180, 12.0))) << k;
  // Through makeWorld as the node does.
  EXPECT_NO_THROW(mbot_sim::makeWorld("maze_gen", 0.01));
  EXPECT_EQ(mbot_sim::makeWorld("maze_gen", 0.02, thin, true).name(), "maze_gen");
}

// Each bad value is rejected with a message naming the parameter.
TEST(Maze, BadParametersAreRejectedWithAClearError) {
  struct Bad {
    std::string yaml, name;
  };
  const std::vector<Bad> bad = {
      {"maze_cells: 1", "maze_cells"},
      {"maze_cells: 21", "maze_cells"},
      {"maze_cells_y: 1", "maze_cells_y"},
      {"maze_cell_size: 0.2", "maze_cell_size"},
      {"maze_cell_size: 2.5", "maze_cell_size"},
      {"maze_wall_thickness: 0.0", "maze_wall_thickness"},
      {"maze_wall_thickness: 0.3\nmaze_cell_size: 0.45", "maze_wall_thickness"},
      {"maze_loops: -0.1", "maze_loops"},
      {"maze_loops: 1.5", "maze_loops"},
      {"maze_rooms: -1", "maze_rooms"},
      {"maze_rooms: 26\nmaze_cells: 6", "maze_rooms"},
      {"maze_start: edge", "maze_start"},
      {"maze_closed_rooms: 36\nmaze_cells: 6", "maze_closed_rooms"},
      {"maze_closed_rooms: -2", "maze_closed_rooms"},
      {"maze_seed: -5", "maze_seed"},
  };
  for (const auto& b : bad) {
    MazeOptions o;
    std::string why;
    auto yp = mbot_common::YamlParams::fromString(b.yaml);
    EXPECT_FALSE(mbot_sim::readMazeOptions(yp, &o, &why)) << b.yaml;
    EXPECT_NE(why.find(b.name), std::string::npos) << b.yaml << ": " << why;
    try {
      mbot_sim::makeMazeWorld(o, 0.01);
      ADD_FAILURE() << "no error for " << b.yaml;
    } catch (const WorldError& e) {
      EXPECT_NE(std::string(e.what()).find(b.name), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("maze_gen"), std::string::npos) << e.what();
    }
  }
  // The corridor rule: 0.45 - 0.3 = 0.15 m is too narrow for the robot.
  MazeOptions narrow;
  narrow.maze_cell_size = 0.45;
  narrow.maze_wall_thickness = 0.26;
  std::string why;
  EXPECT_FALSE(narrow.valid(&why));
  EXPECT_NE(why.find("corridor"), std::string::npos) << why;
  // Rooms that cannot fit beside the closed cells: a 2 x 2 maze with a closed cell has no
  // 2 x 2 block of open cells.
  MazeOptions tiny = opts(1, 2, 0.6);
  tiny.maze_rooms = 1;
  tiny.maze_closed_rooms = 1;
  ASSERT_TRUE(tiny.valid(&why)) << why;
  EXPECT_THROW(mbot_sim::generateMaze(tiny), WorldError);
  // Resolution and grid size.
  EXPECT_THROW(mbot_sim::makeMazeWorld(MazeOptions(), 0.2), WorldError);
  EXPECT_THROW(mbot_sim::makeMazeWorld(opts(1, 20, 2.0), 0.005), WorldError);  // 40 m at 5 mm
  // Defaults are valid and every closed-room count up to all cells but the start works.
  EXPECT_TRUE(MazeOptions().valid(&why)) << why;
  MazeOptions all = opts(9, 3, 0.6);
  all.maze_closed_rooms = 8;
  const Maze m = mbot_sim::generateMaze(all);
  const auto r = m.reachableFrom(m.start_cx, m.start_cy);
  int n = 0;
  for (uint8_t v : r) n += v;
  EXPECT_EQ(n, 1);
}

// ---- A BotLab-sized map: 800 x 800 at 0.025 m, unknown cells (205) as walls ----

namespace {

// A SLAM-like map: the maze's walls occupied, its inside free, the outside unknown, and an
// unseen (unknown) pocket in a corridor; 800 x 800 cells at 0.025 m centred on the origin.
std::vector<int8_t> botlabLikeMap(const mbot_common::GridGeometry& geo, const GridWorld& maze, double pocket_x,
                                  double pocket_y) {
  std::vector<int8_t> cells(geo.size(), -1);
  const double inner = 0.5 * 6 * 0.6 - 0.025;  // the 6 x 6 maze of 0.6 m cells spans x, y in [-0.3, 3.3]
  for (int cy = 0; cy < geo.height; ++cy) {
    for (int cx = 0; cx < geo.width; ++cx) {
      const double x = geo.cellCentreX(cx), y = geo.cellCentreY(cy);
      int mx, my;
      const bool occ = maze.worldToCell(x, y, &mx, &my) && maze.occupied(mx, my);
      const bool in = std::abs(x - 1.5) < inner && std::abs(y - 1.5) < inner;
      if (occ) cells[geo.index(cx, cy)] = 100;
      else if (in) cells[geo.index(cx, cy)] = 0;
      if (std::abs(x - pocket_x) < 0.1 && std::abs(y - pocket_y) < 0.1) cells[geo.index(cx, cy)] = -1;
    }
  }
  return cells;
}

std::string tempDir() {
  char tmpl[] = "/tmp/mbot_sim_maze_XXXXXX";
  const char* d = mkdtemp(tmpl);
  return d ? std::string(d) : std::string("/tmp");
}

}  // namespace

TEST(BotlabMap, LoadsWithUnknownAsWallsAndRuns) {
  const GridWorld maze = mbot_sim::makeMazeWorld(opts(7, 6, 0.6), 0.025);  // start cell (0, 0) at the origin
  const mbot_common::GridGeometry geo{800, 800, 0.025, -10.0, -10.0};
  const double pocket_x = 0.6, pocket_y = 0.0;  // inside maze cell (1, 0)
  const auto cells = botlabLikeMap(geo, maze, pocket_x, pocket_y);
  size_t n_occ = 0, n_unknown = 0;
  for (int8_t c : cells) n_occ += c == 100, n_unknown += c == -1;
  ASSERT_GT(n_unknown, 600000u);
  const std::string yaml = tempDir() + "/botlab.yaml";
  mbot_sim::saveMapYaml(yaml, geo, cells);

  const GridWorld wall = mbot_sim::loadMapYaml(yaml);  // default: unknown is wall
  ASSERT_EQ(wall.width(), 800);
  ASSERT_EQ(wall.height(), 800);
  EXPECT_DOUBLE_EQ(wall.resolution(), 0.025);
  EXPECT_EQ(wall.occupiedCount(), n_occ + n_unknown);
  const GridWorld free = mbot_sim::loadMapYaml(yaml, false);
  EXPECT_EQ(free.occupiedCount(), n_occ);
  for (int cy = 0; cy < 800; cy += 7) {
    for (int cx = 0; cx < 800; cx += 7) {
      const int8_t c = cells[geo.index(cx, cy)];
      ASSERT_EQ(wall.occupied(cx, cy), c != 0) << cx << "," << cy;
      ASSERT_EQ(free.occupied(cx, cy), c == 100) << cx << "," << cy;
    }
  }
  // The unseen pocket blocks the lidar: ahead of the start (facing +x) the first return is the
  // pocket's face at 0.5 m (or the wall between the cells, if any, before it).
  const double ahead = wall.castRay(0.0, 0.0, 0.0, 12.0);
  EXPECT_LE(ahead, 0.5 + 1e-9);
  EXPECT_GT(free.castRay(0.0, 0.0, 0.0, 12.0), ahead - 1e-9);
  // Through the node's makeWorld, and the simulator runs on it: scans return within the maze.
  const GridWorld via = mbot_sim::makeWorld(yaml, 0.01, MazeOptions(), true);
  EXPECT_EQ(via.occupiedCount(), wall.occupiedCount());
  mbot_sim::SimulatorOptions so;
  so.seed = 3;
  mbot_sim::Simulator sim(so, via);
  mbot_sim::SimOutputs out;
  size_t scans = 0, finite = 0, beams = 0;
  while (sim.timeNs() < 5'000'000'000LL) {
    sim.commandVelocity(0.0, 1.0);
    out.clear();
    sim.advanceTo(sim.timeNs() + sim.physicsStepNs(), &out);
    for (const auto& s : out.scans) {
      ++scans;
      for (float r : s.ranges) {
        ++beams;
        if (std::isfinite(r)) {
          ++finite;
          EXPECT_LT(r, 4.7f);  // never beyond the maze (corner at 4.67 m): unknown outside is a wall
        }
      }
    }
  }
  EXPECT_GE(scans, 38u);
  EXPECT_GT(finite, beams * 9 / 10);  // every beam but the 2 % dropouts hits something
  // The pocket: a wall by default, free with unknown_is_wall false.
  int px, py;
  ASSERT_TRUE(wall.worldToCell(pocket_x, pocket_y, &px, &py));
  EXPECT_TRUE(wall.occupied(px, py));
  EXPECT_FALSE(free.occupied(px, py));
}

// World grid: exact ray casting, distance field, built-in worlds, map_server file loading.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "mbot_sim/world.h"

using mbot_sim::GridWorld;
using mbot_sim::WorldError;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Brute force: entry distance of the ray into every occupied cell's box (slab method), minimum.
double bruteForceRay(const GridWorld& g, double x, double y, double a, double max_range) {
  const double dx = std::cos(a), dy = std::sin(a);
  double best = kInf;
  for (int cy = 0; cy < g.height(); ++cy) {
    for (int cx = 0; cx < g.width(); ++cx) {
      if (!g.occupied(cx, cy)) continue;
      const double x0 = g.originX() + cx * g.resolution(), x1 = x0 + g.resolution();
      const double y0 = g.originY() + cy * g.resolution(), y1 = y0 + g.resolution();
      double tmin = 0.0, tmax = kInf;
      bool miss = false;
      const double lo[2] = {x0, y0}, hi[2] = {x1, y1}, p[2] = {x, y}, d[2] = {dx, dy};
      for (int k = 0; k < 2; ++k) {
        if (d[k] == 0.0) {
          if (p[k] < lo[k] || p[k] >= hi[k]) miss = true;
          continue;
        }
        double ta = (lo[k] - p[k]) / d[k], tb = (hi[k] - p[k]) / d[k];
        if (ta > tb) std::swap(ta, tb);
        tmin = std::max(tmin, ta);
        tmax = std::min(tmax, tb);
      }
      if (!miss && tmin <= tmax) best = std::min(best, tmin);
    }
  }
  return best <= max_range ? best : kInf;
}

std::string tempDir() {
  char tmpl[] = "/tmp/mbot_sim_test_XXXXXX";
  const char* d = mkdtemp(tmpl);
  return d ? std::string(d) : std::string("/tmp");
}

void writeFile(const std::string& path, const std::string& content) {
  std::ofstream out(path, std::ios::binary);
  out << content;
}

// 4 x 3 P5 image: top row black (occupied), middle row mid-grey (unknown), bottom row white.
std::string smallPgm() {
  std::string s = "P5\n# test map\n4 3\n255\n";
  for (int i = 0; i < 4; ++i) s.push_back(static_cast<char>(0));
  for (int i = 0; i < 4; ++i) s.push_back(static_cast<char>(128));
  for (int i = 0; i < 4; ++i) s.push_back(static_cast<char>(254));
  return s;
}

}  // namespace

TEST(World, RayCastMatchesBruteForceOnRandomGrids) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int trial = 0; trial < 5; ++trial) {
    GridWorld g(40, 30, 0.05, -1.3, 0.7);
    for (int cy = 0; cy < g.height(); ++cy) {
      for (int cx = 0; cx < g.width(); ++cx) g.setOccupied(cx, cy, u(rng) < 0.04);
    }
    int hits = 0;
    for (int i = 0; i < 400; ++i) {
      const double x = -1.3 + u(rng) * 2.0, y = 0.7 + u(rng) * 1.5;
      const double a = (u(rng) * 2.0 - 1.0) * M_PI;
      const double expected = bruteForceRay(g, x, y, a, 1.5);
      const double got = g.castRay(x, y, a, 1.5);
      if (std::isinf(expected)) {
        EXPECT_TRUE(std::isinf(got)) << "trial " << trial << " ray " << i << " got " << got;
      } else {
        ++hits;
        EXPECT_NEAR(got, expected, 1e-9) << "trial " << trial << " ray " << i;
      }
    }
    EXPECT_GT(hits, 100);
  }
}

TEST(World, RayCastAgainstAnalyticWallAndFromOutside) {
  GridWorld g(100, 100, 0.01, 0.0, 0.0);  // 1 x 1 m
  for (int cy = 0; cy < 100; ++cy) g.setOccupied(70, cy, true);  // wall face at x = 0.70
  for (double a : {-1.2, -0.5, 0.0, 0.3, 1.0}) {
    const double expected = (0.70 - 0.2) / std::cos(a);
    const double y_hit = 0.5 + expected * std::sin(a);
    const double got = g.castRay(0.2, 0.5, a, 12.0);
    if (y_hit >= 0.0 && y_hit < 1.0) {
      EXPECT_NEAR(got, expected, 1e-9) << "angle " << a;
    } else {
      EXPECT_TRUE(std::isinf(got)) << "angle " << a;
    }
  }
  EXPECT_TRUE(std::isinf(g.castRay(0.2, 0.5, M_PI, 12.0)));      // leaves the grid
  EXPECT_TRUE(std::isinf(g.castRay(0.2, 0.5, 0.0, 0.4)));        // beyond max range
  EXPECT_NEAR(g.castRay(-0.3, 0.5, 0.0, 12.0), 1.0, 1e-9);       // starts outside the grid
  EXPECT_DOUBLE_EQ(g.castRay(0.705, 0.5, 0.0, 12.0), 0.0);       // inside a wall
}

TEST(World, ClearanceMatchesBruteForce) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  GridWorld g(50, 40, 0.02, 0.0, 0.0);
  for (int i = 0; i < 30; ++i) g.setOccupied(static_cast<int>(u(rng) * 50), static_cast<int>(u(rng) * 40), true);
  for (int cy = 0; cy < 40; ++cy) {
    for (int cx = 0; cx < 50; ++cx) {
      double best = kInf;
      for (int oy = 0; oy < 40; ++oy)
        for (int ox = 0; ox < 50; ++ox)
          if (g.occupied(ox, oy)) best = std::min(best, std::hypot(ox - cx, oy - cy) * 0.02);
      const auto [x, y] = g.cellCentre(cx, cy);
      ASSERT_NEAR(g.clearance(x, y), best, 1e-9) << cx << "," << cy;
    }
  }
  EXPECT_TRUE(std::isinf(GridWorld(5, 5, 0.1, 0, 0).clearance(0.2, 0.2)));  // no obstacle
}

TEST(World, BuiltinWorldsHaveAFreeStartAndRoomForTheSquare) {
  for (const auto& name : mbot_sim::builtinWorldNames()) {
    const GridWorld g = mbot_sim::makeBuiltinWorld(name, 0.01);
    EXPECT_GT(g.occupiedCount(), 1000u) << name;
    EXPECT_GE(g.clearance(0.0, 0.0), 0.2) << name;
    if (name == "maze" || name == "maze_gen") continue;  // mazes: test_maze.cpp
    if (name == "corridor_loop") {
      // Along the bottom corridor's centre line: 0.95 m from the outer wall's face (1 m from
      // the block's, and from the outer wall at the niches).
      for (double x = 0.0; x <= 28.0; x += 0.5) {
        EXPECT_GT(g.clearance(x, 0.0), 0.93) << x;
        EXPECT_LT(g.clearance(x, 0.0), 1.01) << x;
      }
      EXPECT_NEAR(g.clearance(28.0, 3.0), 0.95, 0.02);  // the east corridor
      EXPECT_NEAR(g.clearance(14.0, 6.0), 0.95, 0.02);  // the north one
      continue;
    }
    if (name == "large_floor") {
      // 50 m x 50 m: the outer walls' centre lines on x, y = -10 and 40, faces 0.1 m inside.
      EXPECT_NEAR(g.width() * g.resolution(), 50.6, 0.05);
      EXPECT_NEAR(g.height() * g.resolution(), 50.6, 0.05);
      EXPECT_NEAR(g.clearance(0.0, 0.0), 0.95, 0.02);  // the start: mid-corridor
      // The 108 m loop's centre lines are free (>= 0.55 m: cabinets along the walls), and the
      // south corridor is plain for x in [14, 22.5]: both walls 0.95 m away, nothing else.
      const double loop[5][2] = {{-4, 0}, {28, 0}, {28, 22}, {-4, 22}, {-4, 0}};
      double loop_length = 0.0;
      for (int k = 0; k < 4; ++k) {
        const double dx = loop[k + 1][0] - loop[k][0], dy = loop[k + 1][1] - loop[k][1];
        const double len = std::hypot(dx, dy);
        loop_length += len;
        for (double s = 0.0; s <= len; s += 0.05) {
          const double x = loop[k][0] + dx * s / len, y = loop[k][1] + dy * s / len;
          ASSERT_GE(g.clearance(x, y), 0.54) << x << ", " << y;
        }
      }
      EXPECT_DOUBLE_EQ(loop_length, 108.0);
      for (double x = 14.0; x <= 22.5; x += 0.25) EXPECT_NEAR(g.clearance(x, 0.0), 0.95, 0.02) << x;
      // Walls, doors and clutter by ray: the block's south wall; through a door into the room
      // behind it (its far wall at y = 6.95); through the meeting room's door to the south outer
      // wall (face y = -9.9), and its table; through another south room's door to the outer
      // wall; through the hall's door to the east outer wall; through the open-plan office's
      // door to a column; up the spur to the north corridor's far wall.
      EXPECT_NEAR(g.castRay(0.0, 0.0, M_PI / 2, 50.0), 0.95, 0.02);
      EXPECT_NEAR(g.castRay(1.0, 0.0, M_PI / 2, 50.0), 6.95, 0.02);
      EXPECT_NEAR(g.castRay(13.0, 0.0, -M_PI / 2, 50.0), 9.9, 0.02);
      EXPECT_NEAR(g.castRay(16.0, -3.0, -M_PI / 2, 50.0), 1.5, 0.02);
      EXPECT_NEAR(g.castRay(3.5, 0.0, -M_PI / 2, 50.0), 9.9, 0.02);
      EXPECT_NEAR(g.castRay(28.0, 14.0, 0.0, 50.0), 11.9, 0.02);
      EXPECT_NEAR(g.castRay(-4.0, 11.0, 0.0, 50.0), 4.3, 0.02);
      EXPECT_NEAR(g.castRay(6.0, 22.0, M_PI / 2, 50.0), 11.95, 0.02);
      EXPECT_NEAR(g.castRay(2.0, 0.0, M_PI / 2, 50.0), 0.95, 0.02);  // no door at x = 2
      // Not symmetric: the 360-beam, 12 m scans at the loop's four corners differ from each
      // other under every rotation by a multiple of 90 degrees (mean difference > 0.3 m).
      std::vector<std::vector<double>> scans;
      for (int k = 0; k < 4; ++k) {
        std::vector<double> r(360);
        for (int b = 0; b < 360; ++b) r[b] = std::min(12.0, g.castRay(loop[k][0], loop[k][1], b * M_PI / 180, 12.0));
        scans.push_back(r);
      }
      for (int i = 0; i < 4; ++i) {
        for (int j = i + 1; j < 4; ++j) {
          for (int rot = 0; rot < 360; rot += 90) {
            double diff = 0.0;
            for (int b = 0; b < 360; ++b) diff += std::abs(scans[i][b] - scans[j][(b + rot) % 360]) / 360;
            EXPECT_GT(diff, 0.3) << "corners " << i << " and " << j << " rotated " << rot;
          }
        }
      }
      continue;
    }
    // The 1 m square forward-left, with the robot's 0.1 m radius and margin.
    double worst = kInf;
    for (int i = 0; i <= 100; ++i) {
      const double s = i / 100.0;
      worst = std::min({worst, g.clearance(s, 0.0), g.clearance(1.0, s), g.clearance(1.0 - s, 1.0),
                        g.clearance(0.0, 1.0 - s)});
    }
    EXPECT_GE(worst, 0.3) << name;
  }
  EXPECT_THROW(mbot_sim::makeBuiltinWorld("nope", 0.01), WorldError);
  EXPECT_THROW(mbot_sim::makeBuiltinWorld("maze", 0.5), WorldError);
}

TEST(World, SavedMapLoadsBack) {
  const std::string dir = tempDir();
  const mbot_common::GridGeometry geo{7, 5, 0.05, -0.2, 0.35};
  std::vector<int8_t> cells(geo.size());
  std::mt19937 rng(2);
  const int8_t values[3] = {0, 100, -1};
  for (auto& c : cells) c = values[rng() % 3];
  mbot_sim::saveMapYaml(dir + "/s.yaml", geo, cells);
  const GridWorld walls = mbot_sim::loadMapYaml(dir + "/s.yaml");
  const GridWorld free = mbot_sim::loadMapYaml(dir + "/s.yaml", false);
  ASSERT_EQ(walls.width(), 7);
  ASSERT_EQ(walls.height(), 5);
  EXPECT_DOUBLE_EQ(walls.resolution(), 0.05);
  EXPECT_DOUBLE_EQ(walls.originX(), -0.2);
  EXPECT_DOUBLE_EQ(walls.originY(), 0.35);
  for (int cy = 0; cy < 5; ++cy) {
    for (int cx = 0; cx < 7; ++cx) {
      const int8_t c = cells[geo.index(cx, cy)];
      EXPECT_EQ(walls.occupied(cx, cy), c != 0) << cx << "," << cy;
      EXPECT_EQ(free.occupied(cx, cy), c == 100) << cx << "," << cy;
    }
  }
  EXPECT_THROW(mbot_sim::saveMapYaml(dir + "/bad.yaml", geo, std::vector<int8_t>(3, 0)), WorldError);
  EXPECT_THROW(mbot_sim::saveMapYaml("/nonexistent_dir/x.yaml", geo, cells), WorldError);
}

TEST(World, EmptyArenaAndMazeGeometry) {
  // Empty: walls 0.05 m thick centred on x = 2.5 and x = -1.5.
  const GridWorld e = mbot_sim::makeBuiltinWorld("empty", 0.01);
  EXPECT_NEAR(e.castRay(0.0, 0.0, 0.0, 12.0), 2.475, 1e-9);
  EXPECT_NEAR(e.castRay(0.0, 0.0, M_PI, 12.0), 1.475, 1e-9);
  EXPECT_NEAR(e.castRay(0.0, 0.0, M_PI / 2, 12.0), 2.475, 1e-9);
  // Maze: the start is in the middle of a 0.6 m cell of the west column: the west outer wall
  // (centre line x = -0.3) is 0.275 m away; all four sides are within one cell pitch.
  for (double res : {0.01, 0.05}) {
    const GridWorld m = mbot_sim::makeBuiltinWorld("maze", res);
    EXPECT_NEAR(m.castRay(0.0, 0.0, M_PI, 12.0), 0.275, 1e-9) << res;
    // Outer walls: 3 x 3 m between centre lines -> 3.05 m across the outer faces.
    EXPECT_NEAR(m.castRay(-1.0, 0.0, 0.0, 12.0), 0.675, 1e-9) << res;
    const double east = m.castRay(-0.3 - 0.5, 1.2, 0.0, 12.0);
    EXPECT_NEAR(east, 0.475, 1e-9) << res;
  }
}

TEST(World, LoadsMapServerPgmAndYaml) {
  const std::string dir = tempDir();
  writeFile(dir + "/m.pgm", smallPgm());
  writeFile(dir + "/m.yaml",
            "image: m.pgm\nresolution: 0.1\norigin: [-1.0, 2.0, 0.0]\nnegate: 0\n"
            "occupied_thresh: 0.65\nfree_thresh: 0.196\n");
  const GridWorld g = mbot_sim::loadMapYaml(dir + "/m.yaml");
  ASSERT_EQ(g.width(), 4);
  ASSERT_EQ(g.height(), 3);
  EXPECT_DOUBLE_EQ(g.resolution(), 0.1);
  EXPECT_DOUBLE_EQ(g.originX(), -1.0);
  EXPECT_DOUBLE_EQ(g.originY(), 2.0);
  for (int cx = 0; cx < 4; ++cx) {
    EXPECT_TRUE(g.occupied(cx, 2)) << "image top row is the highest y";
    EXPECT_TRUE(g.occupied(cx, 1)) << "unknown is a wall by default";
    EXPECT_FALSE(g.occupied(cx, 0));
  }
  const GridWorld u = mbot_sim::loadMapYaml(dir + "/m.yaml", false);
  for (int cx = 0; cx < 4; ++cx) {
    EXPECT_TRUE(u.occupied(cx, 2));
    EXPECT_FALSE(u.occupied(cx, 1)) << "unknown is free with unknown_is_wall false";
    EXPECT_FALSE(u.occupied(cx, 0));
  }
  // The thresholds decide, as in map_server: 205 (p = 0.196078 > free_thresh 0.196) is
  // unknown, 206 free.
  writeFile(dir + "/th.pgm", std::string("P5\n2 1\n255\n") + static_cast<char>(205) + static_cast<char>(206));
  writeFile(dir + "/th.yaml", "image: th.pgm\nresolution: 0.05\norigin: [0, 0, 0]\nmode: trinary\n");
  const GridWorld th = mbot_sim::loadMapYaml(dir + "/th.yaml");
  EXPECT_TRUE(th.occupied(0, 0));
  EXPECT_FALSE(th.occupied(1, 0));
  int cx, cy;
  ASSERT_TRUE(g.worldToCell(-0.95, 2.25, &cx, &cy));
  EXPECT_EQ(cx, 0);
  EXPECT_EQ(cy, 2);
  // negate: white is occupied; ASCII P2.
  writeFile(dir + "/n.pgm", "P2\n2 1\n100\n0 100\n");
  writeFile(dir + "/n.yaml", "image: n.pgm\nresolution: 0.05\norigin: [0, 0, 0]\nnegate: 1\n");
  const GridWorld n = mbot_sim::loadMapYaml(dir + "/n.yaml");
  EXPECT_FALSE(n.occupied(0, 0));
  EXPECT_TRUE(n.occupied(1, 0));
  EXPECT_NO_THROW(mbot_sim::makeWorld(dir + "/n.yaml", 0.01));
}

// The error message must name the file and what is wrong with it.
void expectWorldError(const std::string& yaml, const std::string& must_contain) {
  try {
    mbot_sim::loadMapYaml(yaml);
    ADD_FAILURE() << "no error for " << yaml;
  } catch (const WorldError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(yaml), std::string::npos) << what;
    EXPECT_NE(what.find(must_contain), std::string::npos) << what;
  }
}

TEST(World, CorruptMapFilesGiveClearErrors) {
  const std::string dir = tempDir();
  std::string truncated = smallPgm();
  truncated.resize(truncated.size() - 5);
  writeFile(dir + "/t.pgm", truncated);
  writeFile(dir + "/t.yaml", "image: t.pgm\nresolution: 0.1\norigin: [0, 0, 0]\n");
  expectWorldError(dir + "/t.yaml", "truncated");
  writeFile(dir + "/good.pgm", smallPgm());
  writeFile(dir + "/nores.yaml", "image: good.pgm\norigin: [0, 0, 0]\n");
  expectWorldError(dir + "/nores.yaml", "'resolution'");
  writeFile(dir + "/badres.yaml", "image: good.pgm\nresolution: -1\norigin: [0, 0, 0]\n");
  expectWorldError(dir + "/badres.yaml", "'resolution'");
  writeFile(dir + "/badorigin.yaml", "image: good.pgm\nresolution: 0.1\norigin: [0, 0]\n");
  expectWorldError(dir + "/badorigin.yaml", "'origin'");
  writeFile(dir + "/noimg.yaml", "image: missing.pgm\nresolution: 0.1\norigin: [0, 0, 0]\n");
  expectWorldError(dir + "/noimg.yaml", "missing.pgm");
  writeFile(dir + "/notpgm.pgm", "P6\n1 1\n255\nabc");
  writeFile(dir + "/notpgm.yaml", "image: notpgm.pgm\nresolution: 0.1\norigin: [0, 0, 0]\n");
  expectWorldError(dir + "/notpgm.yaml", "PGM");
  writeFile(dir + "/garbage.yaml", "image: [unclosed\n");
  expectWorldError(dir + "/garbage.yaml", "YAML");
  expectWorldError(dir + "/does_not_exist.yaml", "cannot open");
  writeFile(dir + "/thresh.yaml", "image: good.pgm\nresolution: 0.1\norigin: [0, 0, 0]\nfree_thresh: 0.9\n");
  expectWorldError(dir + "/thresh.yaml", "'free_thresh'");
}

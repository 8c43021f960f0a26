// FrontierFinder (full and incremental), goal cells, line of sight and the unknown-area counter.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <set>
#include <vector>

#include "grid_helpers.h"
#include "mbot_explore/frontier_finder.h"
#include "mbot_explore/frontier_goals.h"
#include "mbot_planner/obstacle_distance_grid.h"

using namespace mbot_explore;
using mbot_explore_test::filled;
using mbot_explore_test::fromText;
using mbot_explore_test::TextGrid;

namespace {
// The groups as a canonical set of sorted cell lists.
std::set<std::vector<int32_t>> groupsOf(const FrontierFinder& f) {
  std::set<std::vector<int32_t>> out;
  for (const Frontier* g : f.frontiers()) out.insert(g->cells);
  return out;
}

mbot_planner::ObstacleDistanceGrid distances(const TextGrid& g) {
  mbot_planner::ObstacleDistanceGridOptions o;
  o.distance_cap = 0.0;
  mbot_planner::ObstacleDistanceGrid d(o);
  d.build(g.geometry, g.values);
  return d;
}
}  // namespace

TEST(FrontierFinder, SingleFreeCellInUnknownIsOneFrontier) {
  TextGrid g = filled(7, 5, -1);
  g.at(3, 2) = 0;
  FrontierFinder f;
  f.compute(g.geometry, g.values);
  ASSERT_EQ(f.count(), 1u);
  const Frontier* fr = f.frontiers()[0];
  ASSERT_EQ(fr->size(), 1u);
  EXPECT_EQ(fr->cells[0], static_cast<int32_t>(g.geometry.index(3, 2)));
  EXPECT_NEAR(fr->centroid_x, 3.5 * 0.05, 1e-12);
  EXPECT_NEAR(fr->centroid_y, 2.5 * 0.05, 1e-12);
  EXPECT_NEAR(fr->length_m, 0.05, 1e-12);
}

TEST(FrontierFinder, FullyKnownMapHasNoFrontier) {
  FrontierFinder f;
  TextGrid g = fromText({"#######", "#.....#", "#..#..#", "#.....#", "#######"});
  f.compute(g.geometry, g.values);
  EXPECT_EQ(f.count(), 0u);
  TextGrid free_only = filled(6, 6, 0);
  f.compute(free_only.geometry, free_only.values);
  EXPECT_EQ(f.count(), 0u);  // the grid's edge is not unknown
}

TEST(FrontierFinder, ThinFrontiersAndEightConnectivity) {
  // A one-cell corridor along unknown: one frontier of 5 cells; a diagonal chain joins by
  // 8-connectivity; unknown only diagonal to a free cell is not a frontier (4-neighbours only).
  TextGrid g = fromText({
      "?????????",
      ".....####",
      "#########",
  });
  FrontierFinder f;
  f.compute(g.geometry, g.values);
  ASSERT_EQ(f.count(), 1u);
  EXPECT_EQ(f.frontiers()[0]->size(), 5u);
  EXPECT_NEAR(f.frontiers()[0]->length_m, 0.25, 1e-12);

  TextGrid d = fromText({
      "#???",
      "#.??",
      "##.?",
      "###.",
  });
  f.compute(d.geometry, d.values);
  ASSERT_EQ(f.count(), 1u);
  EXPECT_EQ(f.frontiers()[0]->size(), 3u);

  TextGrid diag = fromText({
      "##?",
      "#.#",
      "###",
  });
  f.compute(diag.geometry, diag.values);
  EXPECT_EQ(f.count(), 0u);
}

TEST(FrontierFinder, FrontiersBehindWallsAreNotFrontiers) {
  // Unknown behind a wall: free cells touch the wall, not the unknown.
  TextGrid g = fromText({
      "..........",
      "..........",
      "##########",
      "??????????",
  });
  FrontierFinder f;
  f.compute(g.geometry, g.values);
  EXPECT_EQ(f.count(), 0u);
  // A gap in the wall: the free cell in the gap is a frontier.
  g.at(4, 2) = 0;
  f.compute(g.geometry, g.values);
  ASSERT_EQ(f.count(), 1u);
  EXPECT_EQ(f.frontiers()[0]->cells, std::vector<int32_t>{static_cast<int32_t>(g.geometry.index(4, 2))});
  // Two separate gaps: two groups.
  g.at(8, 2) = 0;
  f.compute(g.geometry, g.values);
  EXPECT_EQ(f.count(), 2u);
}

TEST(FrontierFinder, RejectsWrongSizes) {
  FrontierFinder f;
  TextGrid g = filled(4, 4, 0);
  std::vector<int8_t> wrong(5, 0);
  EXPECT_THROW(f.compute(g.geometry, wrong), std::invalid_argument);
  f.compute(g.geometry, g.values);
  EXPECT_THROW(f.update(wrong, CellBox{0, 0, 1, 1}), std::invalid_argument);
  mbot_common::GridGeometry bad = g.geometry;
  bad.resolution = 0.0;
  EXPECT_THROW(f.compute(bad, g.values), std::invalid_argument);
  FrontierFinderOptions o;
  o.occupied_threshold = 0;
  EXPECT_THROW(FrontierFinder{o}, std::invalid_argument);
}

TEST(FrontierFinder, DiffBox) {
  TextGrid a = filled(10, 8, -1), b = a;
  EXPECT_TRUE(FrontierFinder::diffBox(a.geometry, a.values, b.values).empty());
  b.at(2, 3) = 0;
  b.at(7, 5) = 100;
  const CellBox box = FrontierFinder::diffBox(a.geometry, a.values, b.values);
  EXPECT_EQ(box.x0, 2);
  EXPECT_EQ(box.y0, 3);
  EXPECT_EQ(box.x1, 7);
  EXPECT_EQ(box.y1, 5);
}

TEST(FrontierFinder, IncrementalEqualsFullOnRandomEdits) {
  // Hundreds of random edit sequences: boxes set to random values (as a map does when a scan
  // clears and marks cells), and exploration-like disc reveals. After every edit the
  // incremental groups equal a full recomputation, cell for cell.
  std::mt19937 rng(42);
  int compared = 0;
  size_t visited_incremental = 0, visited_full = 0;
  for (int seq = 0; seq < 300; ++seq) {
    const int w = 10 + static_cast<int>(rng() % 30), h = 10 + static_cast<int>(rng() % 30);
    TextGrid g = filled(w, h, -1);
    std::uniform_int_distribution<int> ux(0, w - 1), uy(0, h - 1), kind(0, 9);
    // Start with a random known patch.
    for (int k = 0; k < 3; ++k) {
      const int cx = ux(rng), cy = uy(rng);
      for (int y = std::max(0, cy - 3); y <= std::min(h - 1, cy + 3); ++y)
        for (int x = std::max(0, cx - 3); x <= std::min(w - 1, cx + 3); ++x) g.at(x, y) = kind(rng) < 8 ? 0 : 100;
    }
    FrontierFinder inc, full;
    inc.compute(g.geometry, g.values);
    for (int e = 0; e < 12; ++e) {
      int x0 = ux(rng), y0 = uy(rng);
      int x1 = std::min(w - 1, x0 + static_cast<int>(rng() % 6)), y1 = std::min(h - 1, y0 + static_cast<int>(rng() % 6));
      const int mode = kind(rng);
      for (int y = y0; y <= y1; ++y)
        for (int x = x0; x <= x1; ++x) {
          const int r = kind(rng);
          if (mode < 6) g.at(x, y) = r < 7 ? 0 : (r < 9 ? 100 : -1);   // reveal
          else if (mode < 8) g.at(x, y) = r < 5 ? -1 : 0;             // unknown again (map reset)
          else g.at(x, y) = r < 5 ? 100 : 30;                         // occupied / low-probability free
        }
      // Report a box that covers the edit, sometimes larger than it.
      CellBox box{x0, y0, x1, y1};
      if (mode == 9) box = CellBox{x0 - 2, y0 - 2, x1 + 3, y1 + 3};
      inc.update(g.values, box);
      full.compute(g.geometry, g.values);
      visited_incremental += inc.lastCellsVisited();
      visited_full += full.lastCellsVisited();
      ASSERT_EQ(groupsOf(inc), groupsOf(full)) << "sequence " << seq << " edit " << e;
      // Stats equal too.
      for (const Frontier* a : inc.frontiers()) {
        const int id = full.groupOf(a->cells[0] % w, a->cells[0] / w);
        const Frontier* b = full.find(id);
        ASSERT_NE(b, nullptr);
        EXPECT_NEAR(a->centroid_x, b->centroid_x, 1e-9);
        EXPECT_NEAR(a->centroid_y, b->centroid_y, 1e-9);
        EXPECT_DOUBLE_EQ(a->length_m, b->length_m);
      }
      ++compared;
    }
  }
  EXPECT_EQ(compared, 3600);
  EXPECT_LT(visited_incremental, visited_full / 2);  // the incremental update looks at far fewer cells
}

TEST(FrontierFinder, IncrementalKeepsUntouchedGroupIds) {
  TextGrid g = filled(40, 10, -1);
  for (int x = 0; x < 40; ++x)
    for (int y = 0; y < 3; ++y) g.at(x, y) = 0;
  for (int y = 0; y < 10; ++y) g.at(20, y) = 100;  // splits the frontier into two groups
  FrontierFinder f;
  f.compute(g.geometry, g.values);
  ASSERT_EQ(f.count(), 2u);
  const int left = f.groupOf(2, 2), right = f.groupOf(30, 2);
  ASSERT_NE(left, right);
  for (int x = 30; x < 33; ++x) g.at(x, 3) = 0;  // right side grows
  f.update(g.values, CellBox{30, 3, 32, 3});
  EXPECT_EQ(f.groupOf(2, 2), left);       // untouched
  EXPECT_NE(f.groupOf(30, 3), right);     // regrouped
  EXPECT_EQ(f.lastRemoved(), std::vector<int>{right});
}

TEST(LineOfSight, WallsBlockUnknownDoesNot) {
  TextGrid g = fromText({
      "..........",
      "....#.....",
      "....?.....",
      "..........",
  });
  EXPECT_TRUE(lineOfSight(g.geometry, g.values, 50, 0, 0, 9, 0));
  EXPECT_FALSE(lineOfSight(g.geometry, g.values, 50, 0, 1, 9, 1));
  EXPECT_TRUE(lineOfSight(g.geometry, g.values, 50, 0, 2, 9, 2));  // unknown does not block
  EXPECT_FALSE(lineOfSight(g.geometry, g.values, 50, 4, 1, 4, 1));
  // Through a diagonal corner between two walls: blocked (supercover checks both side cells).
  TextGrid c = fromText({
      "..#",
      ".#.",
      "...",
  });
  EXPECT_FALSE(lineOfSight(c.geometry, c.values, 50, 0, 0, 2, 2));
  EXPECT_TRUE(lineOfSight(c.geometry, c.values, 50, 0, 0, 0, 2));
}

TEST(UnknownAreaCounter, EqualsBruteForceAndUpdates) {
  std::mt19937 rng(7);
  TextGrid g = filled(50, 40, 0);
  for (auto& v : g.values) v = (rng() % 3 == 0) ? -1 : 0;
  UnknownAreaCounter c;
  c.compute(g.geometry, g.values);
  auto brute = [&](int cx, int cy, double r) {
    int n = 0;
    for (int y = 0; y < g.geometry.height; ++y)
      for (int x = 0; x < g.geometry.width; ++x)
        if (g.values[g.geometry.index(x, y)] < 0 && std::hypot(x - cx, y - cy) * 0.05 <= r + 1e-12) ++n;
    return n * 0.05 * 0.05;
  };
  for (int k = 0; k < 50; ++k) {
    const int cx = rng() % 50, cy = rng() % 40;
    const double r = 0.05 * (rng() % 25);
    ASSERT_NEAR(c.unknownArea(cx, cy, r), brute(cx, cy, r), 1e-9) << cx << " " << cy << " " << r;
  }
  for (int y = 10; y < 20; ++y)
    for (int x = 5; x < 30; ++x) g.at(x, y) = 0;
  c.update(g.values, CellBox{5, 10, 29, 19});
  for (int k = 0; k < 50; ++k) {
    const int cx = rng() % 50, cy = rng() % 40;
    ASSERT_NEAR(c.unknownArea(cx, cy, 0.6), brute(cx, cy, 0.6), 1e-9);
  }
}

namespace {
// The goal satisfies its contract: free, safe, sees a frontier cell within range.
void expectValidGoal(const FrontierGoal& goal, const Frontier& fr, const TextGrid& g,
                     const mbot_planner::ObstacleDistanceGrid& d, const FrontierGoalOptions& o) {
  ASSERT_TRUE(goal.found);
  EXPECT_EQ(g.values[g.geometry.index(goal.cx, goal.cy)], 0);
  EXPECT_GE(d.at(goal.cx, goal.cy), o.safeDistance() - 1e-6);
  bool sees = false;
  for (int32_t c : fr.cells) {
    const int x = c % g.geometry.width, y = c / g.geometry.width;
    sees |= std::hypot(x - goal.cx, y - goal.cy) * g.geometry.resolution <= o.lidar_range &&
            lineOfSight(g.geometry, g.values, 50, goal.cx, goal.cy, x, y);
  }
  EXPECT_TRUE(sees);
}
}  // namespace

TEST(FrontierGoals, LShapedFrontierCentroidInsideWall) {
  // A room whose unknown corner region forms an L-shaped frontier around a wall block: the
  // centroid falls in the wall block; the goal is a safe free cell in view of the frontier.
  TextGrid g = filled(40, 40, 100);
  for (int y = 1; y < 39; ++y)
    for (int x = 1; x < 39; ++x) g.at(x, y) = 0;
  // Unknown L along the top and right edges of the free area.
  for (int x = 1; x < 39; ++x) g.at(x, 38) = -1;
  for (int y = 1; y < 39; ++y) g.at(38, y) = -1;
  // A wall block where the centroid of the L lies.
  for (int y = 20; y < 36; ++y)
    for (int x = 20; x < 36; ++x) g.at(x, y) = 100;
  FrontierFinder f;
  f.compute(g.geometry, g.values);
  ASSERT_EQ(f.count(), 1u);
  const Frontier& fr = *f.frontiers()[0];
  int ccx, ccy;
  ASSERT_TRUE(g.geometry.worldToCell(fr.centroid_x, fr.centroid_y, &ccx, &ccy));
  ASSERT_EQ(g.values[g.geometry.index(ccx, ccy)], 100) << "the test needs the centroid inside the wall";
  const auto d = distances(g);
  FrontierGoalOptions o;
  FrontierGoalFinder gf(o);
  UnknownAreaCounter gain;
  gain.compute(g.geometry, g.values);
  const FrontierGoal goal = gf.find(fr, f, g.values, d, &gain);
  expectValidGoal(goal, fr, g, d, o);
  EXPECT_LE(goal.offset_m, 0.2);  // next to the frontier, not at the centroid
  EXPECT_GT(goal.gain_m2, 0.0);
}

TEST(FrontierGoals, CurvedFrontierCentroidInWall) {
  // A free ring around a circular wall; unknown beyond the ring's upper half, a wall beyond its
  // lower half: the frontier is a semicircular arc whose centroid (r = 2R/pi) lies inside the
  // central wall disc.
  TextGrid g = filled(80, 80, -1);
  const double c = 39.5;
  for (int y = 0; y < 80; ++y)
    for (int x = 0; x < 80; ++x) {
      const double r = std::hypot(x - c, y - c);
      if (r < 20) g.at(x, y) = 100;
      else if (r < 30) g.at(x, y) = 0;
      else if (r < 31.5 && y < c) g.at(x, y) = 100;
    }
  FrontierFinder f;
  f.compute(g.geometry, g.values);
  ASSERT_EQ(f.count(), 1u);
  const Frontier& fr = *f.frontiers()[0];
  EXPECT_GT(fr.size(), 50u);
  int ccx, ccy;
  ASSERT_TRUE(g.geometry.worldToCell(fr.centroid_x, fr.centroid_y, &ccx, &ccy));
  ASSERT_EQ(g.values[g.geometry.index(ccx, ccy)], 100) << "the test needs the centroid inside the wall";
  const auto d = distances(g);
  FrontierGoalOptions o;
  const FrontierGoal goal = FrontierGoalFinder(o).find(fr, f, g.values, d, nullptr);
  expectValidGoal(goal, fr, g, d, o);
  const double rg = std::hypot(goal.cx - c, goal.cy - c);
  EXPECT_GT(rg, 20.0);
  EXPECT_LT(rg, 30.0);  // in the ring, next to the arc
}

TEST(FrontierGoals, NoGoalWhenNoSafeCellInView) {
  // A one-cell-wide corridor ending in unknown: no cell is safe for a 0.1 m robot.
  TextGrid g = fromText({
      "###########",
      "..........?",
      "###########",
  });
  FrontierFinder f;
  f.compute(g.geometry, g.values);
  ASSERT_EQ(f.count(), 1u);
  const auto d = distances(g);
  FrontierGoalFinder gf;
  EXPECT_FALSE(gf.find(*f.frontiers()[0], f, g.values, d, nullptr).found);
  // The safe cell must also see the frontier: a wide room whose frontier is behind a corner.
  TextGrid r = filled(30, 30, 100);
  for (int y = 1; y < 29; ++y)
    for (int x = 1; x < 29; ++x) r.at(x, y) = 0;
  for (int y = 1; y < 20; ++y) r.at(15, y) = 100;  // a wall
  r.at(14, 1) = -1;                                 // the unknown cell left of the wall
  f.compute(r.geometry, r.values);
  ASSERT_EQ(f.count(), 1u);
  const auto dr = distances(r);
  FrontierGoalOptions o;
  const FrontierGoal goal = FrontierGoalFinder(o).find(*f.frontiers()[0], f, r.values, dr, nullptr);
  expectValidGoal(goal, *f.frontiers()[0], r, dr, o);
  EXPECT_LT(goal.cx, 15);  // on the frontier's side of the wall
}

TEST(VisibleUnknownArea, CountsWhatTheLidarCanSeeNotWhatIsBehindWalls) {
  // 4 m x 4 m at 0.05 m, all unknown; a known-free room x 0..1.95 (cells 0..39) walled at x 2.0
  // (column 40) except a door y 1.5..2.5 (cells 30..49); the robot at the room's centre.
  TextGrid g = filled(80, 80, -1);
  for (int y = 0; y < 80; ++y)
    for (int x = 0; x <= 40; ++x) g.at(x, y) = x < 40 ? 0 : ((y >= 30 && y < 50) ? 0 : 100);
  const int cx = 20, cy = 40;  // (1.025, 2.025)
  const double range = 3.0;
  const double seen = visibleUnknownArea(g.geometry, g.values, 50, cx, cy, range, 720);
  // Exact: the unknown part (x >= 2.05) of the wedge through the door, within 3 m. The door spans
  // y 1.5..2.5 at x 2.0, ~1 m from the robot: half-angle atan(0.5 / 0.975) = 0.474 rad.
  double exact = 0.0;
  const double x0 = (cx + 0.5) * 0.05, y0 = (cy + 0.5) * 0.05;
  for (double a = -M_PI / 2; a < M_PI / 2; a += 1e-4) {
    const double c = std::cos(a), s = std::sin(a);
    const double t_wall = (2.0 - x0) / c;  // where the ray crosses x = 2.0
    const double y_wall = y0 + t_wall * s;
    if (y_wall < 1.5 || y_wall > 2.5 || t_wall > range) continue;
    const double t_unknown = (2.05 - x0) / c;  // the first unknown column
    exact += 0.5 * (range * range - t_unknown * t_unknown) * 1e-4;
  }
  EXPECT_NEAR(seen, exact, 0.1 * exact);
  // The disc count sees everything unknown within 3 m, through the walls.
  UnknownAreaCounter disc;
  disc.compute(g.geometry, g.values);
  EXPECT_GT(disc.unknownArea(cx, cy, range), 1.5 * seen);
  // No door: nothing visible; a goal off the grid or no rays: 0.
  for (int y = 30; y < 50; ++y) g.at(40, y) = 100;
  EXPECT_NEAR(visibleUnknownArea(g.geometry, g.values, 50, cx, cy, range, 720), 0.0, 1e-12);
  EXPECT_EQ(visibleUnknownArea(g.geometry, g.values, 50, -1, cy, range, 72), 0.0);
  EXPECT_EQ(visibleUnknownArea(g.geometry, g.values, 50, cx, cy, range, 0), 0.0);
}

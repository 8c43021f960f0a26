// Coverage: the reachable area of a world and the share a map marks free.
#include <gtest/gtest.h>

#include "grid_helpers.h"
#include "mbot_explore/coverage.h"

using namespace mbot_explore;
using mbot_explore_test::filled;
using mbot_explore_test::TextGrid;

namespace {
// A 2 m x 1 m room (walls one cell thick) at 0.05 m, and a closed 0.6 m x 0.5 m pocket in its corner.
TextGrid room(bool pocket) {
  TextGrid g = filled(42, 22, 100);
  for (int y = 1; y < 21; ++y)
    for (int x = 1; x < 41; ++x) g.at(x, y) = 0;
  if (pocket) {
    for (int y = 10; y < 21; ++y)
      for (int x = 28; x < 41; ++x) g.at(x, y) = (x == 28 || y == 10) ? 100 : 0;
  }
  return g;
}
}  // namespace

TEST(Coverage, FullMapIsOneAndUnknownCountsAsNotCovered) {
  TextGrid w = room(false);
  CoverageResult r = coverage(w.geometry, w.values, 0.5, 0.5, w.geometry, w.values, 0.1);
  ASSERT_TRUE(r.ok) << r.error;
  // Every free cell is within one robot radius of a reachable centre (the walls are thin):
  // the reachable area is the whole 40 x 20 floor.
  EXPECT_EQ(r.reachable_cells, 800u);
  EXPECT_DOUBLE_EQ(r.coverage, 1.0);
  EXPECT_NEAR(r.reachable_area_m2, 2.0, 1e-9);
  // A map that knows only the left half.
  TextGrid m = w;
  for (int y = 0; y < 22; ++y)
    for (int x = 21; x < 42; ++x) m.at(x, y) = -1;
  r = coverage(w.geometry, w.values, 0.5, 0.5, m.geometry, m.values, 0.1);
  ASSERT_TRUE(r.ok);
  EXPECT_NEAR(r.coverage, 400.0 / 800.0, 1e-12);
  // A map on another grid (coarser, shifted origin) covering the whole world.
  TextGrid big = filled(30, 20, 0, 0.1);
  big.geometry.origin_x = -0.5;
  big.geometry.origin_y = -0.5;
  r = coverage(w.geometry, w.values, 0.5, 0.5, big.geometry, big.values, 0.1);
  EXPECT_DOUBLE_EQ(r.coverage, 1.0);
}

TEST(Coverage, ClosedPocketIsNotReachable) {
  TextGrid w = room(true);
  CoverageResult r = coverage(w.geometry, w.values, 0.5, 0.5, w.geometry, w.values, 0.1);
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_EQ(r.reachable_cells, 800u - 23u - 120u);  // the floor minus the pocket's walls (23) and inside (120)
  EXPECT_DOUBLE_EQ(r.coverage, 1.0);
}

TEST(Coverage, NarrowGapOnlyReachedWithinOneRadius) {
  // Two rooms joined by a gap narrower than the robot: the far room is not reachable, only the
  // cells within one robot radius of the near room's reachable centres.
  TextGrid w = filled(60, 20, 100);
  for (int y = 1; y < 19; ++y)
    for (int x = 1; x < 59; ++x) w.at(x, y) = 0;
  for (int y = 0; y < 20; ++y) w.at(30, y) = (y == 10) ? 0 : 100;  // a one-cell gap
  std::string err;
  const auto area = reachableArea(w.geometry, w.values, 0.5, 0.5, 0.1, 50, &err);
  ASSERT_FALSE(area.empty()) << err;
  EXPECT_EQ(area[w.geometry.index(45, 10)], 0);  // far room
  EXPECT_EQ(area[w.geometry.index(10, 10)], 1);
  EXPECT_EQ(area[w.geometry.index(30, 10)], 1);  // the gap cell: 0.1 m from a reachable centre (x=28)
  EXPECT_EQ(area[w.geometry.index(31, 10)], 0);  // 0.15 m: beyond one radius
}

TEST(Coverage, BadInputIsAnError) {
  TextGrid w = room(false);
  CoverageResult r = coverage(w.geometry, w.values, 0.0, 0.0, w.geometry, w.values, 0.1);  // in the wall corner
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.error.find("start"), std::string::npos);
  r = coverage(w.geometry, w.values, 50.0, 0.5, w.geometry, w.values, 0.1);  // outside
  EXPECT_FALSE(r.ok);
  std::vector<int8_t> short_map(3, 0);
  r = coverage(w.geometry, w.values, 0.5, 0.5, w.geometry, short_map, 0.1);
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.error.find("map"), std::string::npos);
}

TEST(Coverage, WallToleranceLeavesOutTheBandAMapCannotResolve) {
  // The world at 0.01 m: a 1 m x 0.6 m room. The map at 0.05 m marks its outer ring of cells
  // occupied (the cells holding the wall surfaces), as a SLAM map does.
  TextGrid w = filled(102, 62, 100, 0.01);
  for (int y = 1; y < 61; ++y)
    for (int x = 1; x < 101; ++x) w.at(x, y) = 0;
  TextGrid m = filled(21, 13, 100, 0.05);  // 1.05 m x 0.65 m from the same origin
  for (int y = 1; y < 12; ++y)
    for (int x = 1; x < 20; ++x) m.at(x, y) = 0;
  const CoverageResult exact = coverage(w.geometry, w.values, 0.5, 0.3, m.geometry, m.values, 0.1);
  ASSERT_TRUE(exact.ok) << exact.error;
  EXPECT_LT(exact.coverage, 0.95);  // the band next to the walls is occupied in the map
  EXPECT_EQ(exact.band_cells, 0u);
  const CoverageResult tol = coverage(w.geometry, w.values, 0.5, 0.3, m.geometry, m.values, 0.1, 50, 0.05);
  ASSERT_TRUE(tol.ok) << tol.error;
  EXPECT_DOUBLE_EQ(tol.coverage, 1.0);
  EXPECT_EQ(tol.band_cells + tol.reachable_cells, exact.reachable_cells);
  EXPECT_EQ(tol.known_cells, tol.reachable_cells);
  // A map that misses part of the room still shows it with the tolerance.
  TextGrid half = m;
  for (int y = 0; y < 13; ++y)
    for (int x = 11; x < 21; ++x) half.at(x, y) = -1;
  const CoverageResult h = coverage(w.geometry, w.values, 0.5, 0.3, half.geometry, half.values, 0.1, 50, 0.05);
  EXPECT_LT(h.coverage, 0.6);
  EXPECT_LT(h.known_cells, h.reachable_cells);
}

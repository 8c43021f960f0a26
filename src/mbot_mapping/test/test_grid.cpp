// OccupancyGrid: saturation, coordinates, growth, conversions to nav_msgs values.
#include <gtest/gtest.h>

#include <cmath>

#include "mbot_mapping/occupancy_grid.h"

using namespace mbot_mapping;

TEST(OccupancyGrid, SaturatesAtPlusMinus127) {
  OccupancyGrid g(4, 4, 0.05, 0.0, 0.0);
  for (int i = 0; i < 100; ++i) g.add(1, 1, 3);
  EXPECT_EQ(g.at(1, 1), 127);
  g.add(1, 1, 100);
  EXPECT_EQ(g.at(1, 1), 127);
  for (int i = 0; i < 300; ++i) g.add(2, 2, -1);
  EXPECT_EQ(g.at(2, 2), -127);  // never -128 from updates
  g.add(2, 2, -127);
  EXPECT_EQ(g.at(2, 2), -127);
  // A loaded -128 stays until updated, then saturates back into range.
  ASSERT_TRUE(g.set(3, 3, -128));
  EXPECT_EQ(g.at(3, 3), -128);
  EXPECT_EQ(g.cellClass(3, 3), CellClass::kFree);
  g.add(3, 3, -1);
  EXPECT_EQ(g.at(3, 3), -127);
  g.add(3, 3, 254);
  EXPECT_EQ(g.at(3, 3), 127);
}

TEST(OccupancyGrid, ClassesAndOutside) {
  OccupancyGrid g(3, 2, 0.1, -1.0, 2.0);
  g.set(0, 0, 5);
  g.set(1, 0, -5);
  EXPECT_EQ(g.cellClass(0, 0), CellClass::kOccupied);
  EXPECT_EQ(g.cellClass(1, 0), CellClass::kFree);
  EXPECT_EQ(g.cellClass(2, 0), CellClass::kUnknown);
  EXPECT_EQ(g.at(-1, 0), 0);
  EXPECT_EQ(g.at(3, 0), 0);
  EXPECT_FALSE(g.add(0, 2, 1));
  EXPECT_FALSE(g.set(5, 5, 1));
  EXPECT_EQ(g.count(CellClass::kOccupied), 1u);
  EXPECT_EQ(g.count(CellClass::kFree), 1u);
  EXPECT_EQ(g.count(CellClass::kUnknown), 4u);
}

TEST(OccupancyGrid, WorldToCellUsesFloorAndOrigin) {
  OccupancyGrid g(10, 10, 0.05, -0.25, 0.5);
  int cx, cy;
  EXPECT_TRUE(g.worldToCell(-0.25, 0.5, &cx, &cy));
  EXPECT_EQ(cx, 0);
  EXPECT_EQ(cy, 0);
  EXPECT_TRUE(g.worldToCell(-0.2001, 0.5499, &cx, &cy));
  EXPECT_EQ(cx, 0);
  EXPECT_EQ(cy, 0);
  EXPECT_TRUE(g.worldToCell(-0.1999, 0.5501, &cx, &cy));
  EXPECT_EQ(cx, 1);
  EXPECT_EQ(cy, 1);
  EXPECT_FALSE(g.worldToCell(-0.2501, 0.6, &cx, &cy));
  EXPECT_EQ(cx, -1);
  EXPECT_FALSE(g.worldToCell(1e30, 0.6, &cx, &cy));  // no overflow
  EXPECT_NEAR(g.cellCentreX(0), -0.225, 1e-12);
  EXPECT_NEAR(g.cellCentreY(3), 0.675, 1e-12);
}

TEST(OccupancyGrid, GrowKeepsCellsAtTheirWorldPosition) {
  OccupancyGridOptions o;
  o.width = 10;
  o.height = 10;
  o.resolution = 0.1;
  o.origin_x = 0.0;
  o.origin_y = 0.0;
  o.grow = true;
  o.grow_margin = 2;
  OccupancyGrid g(o);
  int cx, cy;
  ASSERT_TRUE(g.worldToCell(0.55, 0.35, &cx, &cy));
  g.set(cx, cy, 42);
  ASSERT_TRUE(g.ensureCovers(-1.05, -0.5, 2.0, 0.5));
  EXPECT_GT(g.width(), 10);
  EXPECT_LT(g.originX(), -1.05);
  EXPECT_LT(g.originY(), -0.5);
  ASSERT_TRUE(g.worldToCell(0.55, 0.35, &cx, &cy));
  EXPECT_EQ(g.at(cx, cy), 42);
  EXPECT_EQ(g.count(CellClass::kOccupied), 1u);
  ASSERT_TRUE(g.worldToCell(-1.05, -0.5, &cx, &cy));
  ASSERT_TRUE(g.worldToCell(2.0, 0.5, &cx, &cy));
  // Origin stays on the original lattice.
  EXPECT_NEAR(std::remainder(g.originX(), 0.1), 0.0, 1e-9);
}

TEST(OccupancyGrid, FixedGridDoesNotGrowAndMaxCellsIsRespected) {
  OccupancyGrid fixed(10, 10, 0.1, 0.0, 0.0);
  EXPECT_FALSE(fixed.ensureCovers(-1.0, 0.0, 0.5, 0.5));
  EXPECT_EQ(fixed.width(), 10);
  EXPECT_TRUE(fixed.ensureCovers(0.0, 0.0, 0.5, 0.5));
  OccupancyGridOptions o;
  o.width = 10;
  o.height = 10;
  o.resolution = 0.1;
  o.max_cells = 200;
  OccupancyGrid g(o);
  EXPECT_FALSE(g.ensureCovers(-100.0, -100.0, 100.0, 100.0));
  EXPECT_EQ(g.width(), 10);
}

TEST(OccupancyGrid, InvalidOptionsThrow) {
  OccupancyGridOptions o;
  o.resolution = 0.0;
  std::string why;
  EXPECT_FALSE(o.valid(&why));
  EXPECT_NE(why.find("resolution"), std::string::npos);
  EXPECT_THROW(OccupancyGrid{o}, std::invalid_argument);
  o = OccupancyGridOptions();
  o.width = 0;
  EXPECT_THROW(OccupancyGrid{o}, std::invalid_argument);
  o = OccupancyGridOptions();
  o.max_cells = 10;
  EXPECT_THROW(OccupancyGrid{o}, std::invalid_argument);
}

TEST(OccupancyValues, TrinaryAndProbability) {
  EXPECT_EQ(toOccupancyValue(0), -1);
  EXPECT_EQ(toOccupancyValue(1), 100);
  EXPECT_EQ(toOccupancyValue(127), 100);
  EXPECT_EQ(toOccupancyValue(-1), 0);
  EXPECT_EQ(toOccupancyValue(-128), 0);
  OccupancyValueOptions p;
  p.probability = true;
  p.log_odds_scale = 0.1;
  EXPECT_EQ(toOccupancyValue(0, p), -1);
  EXPECT_EQ(toOccupancyValue(10, p), 73);   // 1 / (1 + e^-1) = 0.731
  EXPECT_EQ(toOccupancyValue(-10, p), 27);
  EXPECT_EQ(toOccupancyValue(127, p), 100);
  EXPECT_EQ(toOccupancyValue(-127, p), 0);
  for (int v = -127; v <= 127; ++v) {
    const int8_t o = toOccupancyValue(static_cast<int8_t>(v), p);
    if (v == 0) continue;
    EXPECT_GE(o, 0);
    EXPECT_LE(o, 100);
    if (v > 0) {
      EXPECT_GE(o, 50);
    }
    if (v < 0) {
      EXPECT_LE(o, 50);
    }
  }
}

TEST(OccupancyValues, ArrayLayoutAndInverse) {
  OccupancyGrid g(3, 2, 0.05, 0.0, 0.0);
  g.set(0, 0, 50);
  g.set(2, 1, -50);
  const auto v = toOccupancyValues(g);
  ASSERT_EQ(v.size(), 6u);
  EXPECT_EQ(v[0], 100);       // (0, 0): first value
  EXPECT_EQ(v[1 * 3 + 2], 0);  // (2, 1): row-major from the lowest row
  EXPECT_EQ(v[1], -1);
  const OccupancyGrid back = fromOccupancyValues(v, 3, 2, 0.05, 0.0, 0.0);
  EXPECT_EQ(back.at(0, 0), 127);
  EXPECT_EQ(back.at(2, 1), -127);
  EXPECT_EQ(back.at(1, 0), 0);
  EXPECT_EQ(occupancyValueToLogOdds(50), 0);
  EXPECT_EQ(occupancyValueToLogOdds(73), 10);  // logit(0.73) / 0.1 = 9.95
  EXPECT_THROW(fromOccupancyValues(v, 4, 2, 0.05, 0.0, 0.0), std::invalid_argument);
  std::vector<int8_t> bad(v);
  bad[3] = 101;
  EXPECT_THROW(fromOccupancyValues(bad, 3, 2, 0.05, 0.0, 0.0), std::invalid_argument);
}

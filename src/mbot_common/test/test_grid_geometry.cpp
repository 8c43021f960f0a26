#include <gtest/gtest.h>

#include <cmath>

#include "mbot_common/grid_geometry.h"

using namespace mbot_common;

TEST(GridGeometry, WorldToCellFloorsAndChecksBounds) {
  GridGeometry g;
  g.width = 10;
  g.height = 5;
  g.resolution = 0.1;
  g.origin_x = -0.5;
  g.origin_y = 1.0;
  int cx, cy;
  EXPECT_TRUE(g.worldToCell(-0.5, 1.0, &cx, &cy));
  EXPECT_EQ(cx, 0);
  EXPECT_EQ(cy, 0);
  EXPECT_TRUE(g.worldToCell(0.449, 1.49, &cx, &cy));
  EXPECT_EQ(cx, 9);
  EXPECT_EQ(cy, 4);
  EXPECT_FALSE(g.worldToCell(0.5, 1.2, &cx, &cy));
  EXPECT_EQ(cx, 10);
  EXPECT_FALSE(g.worldToCell(-0.51, 1.2, &cx, &cy));
  EXPECT_EQ(cx, -1);
  EXPECT_FALSE(g.worldToCell(std::nan(""), 1.2, &cx, &cy));
  EXPECT_FALSE(g.worldToCell(1e30, 1.2, &cx, &cy));
  EXPECT_EQ(cx, 1000000000);
  EXPECT_NEAR(g.cellCentreX(0), -0.45, 1e-12);
  EXPECT_NEAR(g.cellCentreY(4), 1.45, 1e-12);
  EXPECT_EQ(g.index(3, 2), 23u);
  EXPECT_EQ(g.size(), 50u);
}

TEST(GridGeometry, ValidRejectsBadValues) {
  GridGeometry g;
  std::string why;
  EXPECT_TRUE(g.valid(&why));
  g.resolution = 0.0;
  EXPECT_FALSE(g.valid(&why));
  EXPECT_NE(why.find("resolution"), std::string::npos);
  g.resolution = 0.05;
  g.origin_x = INFINITY;
  EXPECT_FALSE(g.valid(&why));
  EXPECT_NE(why.find("origin"), std::string::npos);
  g.origin_x = 0;
  g.width = -1;
  EXPECT_FALSE(g.valid(&why));
}

TEST(GridGeometry, ShortestDecimalOfAFloat) {
  EXPECT_EQ(floatToShortestDouble(0.05f), 0.05);
  EXPECT_EQ(floatToShortestDouble(0.025f), 0.025);
  EXPECT_EQ(static_cast<float>(floatToShortestDouble(1.0f / 3.0f)), 1.0f / 3.0f);  // round-trips
  EXPECT_EQ(static_cast<float>(floatToShortestDouble(0.1f)), 0.1f);
}

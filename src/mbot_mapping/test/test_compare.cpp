// Map comparison: IoU, free agreement, class agreement, alignment and resampling.
#include <gtest/gtest.h>

#include <cmath>

#include "mbot_mapping/map_compare.h"

using namespace mbot_mapping;

namespace {

// 20 x 20 cells at 0.05 m: a wall along column 10, free elsewhere in rows 0..9, unknown above.
OccupancyGrid sample(double ox = 0.0, double oy = 0.0) {
  OccupancyGrid g(20, 20, 0.05, ox, oy);
  for (int y = 0; y < 10; ++y) {
    for (int x = 0; x < 20; ++x) g.set(x, y, x == 10 ? 50 : -50);
  }
  return g;
}

}  // namespace

TEST(MapCompare, IdenticalMapsAgreeFully) {
  const auto c = compareMaps(sample(), sample());
  EXPECT_DOUBLE_EQ(c.occupied_iou, 1.0);
  EXPECT_DOUBLE_EQ(c.occupied_iou_observed, 1.0);
  EXPECT_DOUBLE_EQ(c.free_agreement, 1.0);
  EXPECT_DOUBLE_EQ(c.class_agreement, 1.0);
  EXPECT_EQ(c.occupied_a, 10u);
  EXPECT_EQ(c.observed_both, 200u);
  EXPECT_EQ(c.width, 20);
}

TEST(MapCompare, WallShiftedByOneCell) {
  OccupancyGrid b = sample();
  for (int y = 0; y < 10; ++y) {
    b.set(10, y, -50);
    b.set(11, y, 50);
  }
  const auto c = compareMaps(sample(), b);
  EXPECT_DOUBLE_EQ(c.occupied_iou, 0.0);
  EXPECT_NEAR(c.class_agreement, 180.0 / 200.0, 1e-12);
  EXPECT_NEAR(c.free_agreement, 180.0 / 200.0, 1e-12);
}

TEST(MapCompare, UnknownCellsOnlyCountWhereBothObserved) {
  OccupancyGrid b = sample();
  for (int y = 0; y < 5; ++y) {
    for (int x = 0; x < 20; ++x) b.set(x, y, 0);  // B never saw rows 0..4
  }
  const auto c = compareMaps(sample(), b);
  EXPECT_DOUBLE_EQ(c.class_agreement, 1.0);
  EXPECT_EQ(c.observed_both, 100u);
  EXPECT_NEAR(c.occupied_iou, 0.5, 1e-12);  // A's unseen wall half counts against the IoU
  EXPECT_DOUBLE_EQ(c.occupied_iou_observed, 1.0);
  const auto e = compareMaps(OccupancyGrid(5, 5, 0.05, 0, 0), OccupancyGrid(5, 5, 0.05, 0, 0));
  EXPECT_TRUE(std::isnan(e.occupied_iou));
  EXPECT_TRUE(std::isnan(e.class_agreement));
  EXPECT_NE(toJson(e).find("\"occupied_iou\": null"), std::string::npos);
}

TEST(MapCompare, AlignsByOrigin) {
  // The same world content, B's grid starting 5 cells further left and 3 lower.
  OccupancyGrid b(30, 30, 0.05, -0.25, -0.15);
  const OccupancyGrid a = sample();
  for (int y = 0; y < a.height(); ++y) {
    for (int x = 0; x < a.width(); ++x) b.set(x + 5, y + 3, a.at(x, y));
  }
  const auto c = compareMaps(a, b);
  EXPECT_DOUBLE_EQ(c.occupied_iou, 1.0);
  EXPECT_DOUBLE_EQ(c.class_agreement, 1.0);
  EXPECT_EQ(c.observed_both, 200u);
  // Misaligned by one cell, it is no longer the same.
  OccupancyGrid d(30, 30, 0.05, -0.20, -0.15);
  for (int y = 0; y < a.height(); ++y) {
    for (int x = 0; x < a.width(); ++x) d.set(x + 5, y + 3, a.at(x, y));
  }
  EXPECT_DOUBLE_EQ(compareMaps(a, d).occupied_iou, 0.0);
}

TEST(MapCompare, ResamplesAFinerMapOccupiedWins) {
  // A at 0.05 m; B at 0.01 m with the same wall drawn 2 fine cells thick inside A's column 10.
  const OccupancyGrid a = sample();
  OccupancyGrid b(100, 100, 0.01, 0.0, 0.0);
  for (int y = 0; y < 50; ++y) {
    for (int x = 0; x < 100; ++x) b.set(x, y, (x == 51 || x == 52) ? 10 : -10);
  }
  const auto c = compareMaps(a, b);
  EXPECT_DOUBLE_EQ(c.resolution, 0.05);
  EXPECT_EQ(c.width, 20);
  EXPECT_DOUBLE_EQ(c.occupied_iou, 1.0);
  EXPECT_DOUBLE_EQ(c.class_agreement, 1.0);
  // Symmetric: B first.
  EXPECT_DOUBLE_EQ(compareMaps(b, a).occupied_iou, 1.0);
}

TEST(MapCompare, JsonIsOneLineWithEveryMetric) {
  const std::string j = toJson(compareMaps(sample(), sample()));
  EXPECT_EQ(j.find('\n'), std::string::npos);
  for (const char* k : {"occupied_iou", "occupied_iou_observed", "free_agreement", "class_agreement", "observed_both"}) {
    EXPECT_NE(j.find(std::string("\"") + k + "\""), std::string::npos) << k;
  }
  EXPECT_EQ(j.front(), '{');
  EXPECT_EQ(j.back(), '}');
}

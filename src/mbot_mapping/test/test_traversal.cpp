// Ray traversal: which cells Bresenham and divide-and-step-along-ray visit on the same rays.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <utility>

#include "mbot_mapping/ray_traversal.h"

using namespace mbot_mapping;

namespace {

std::vector<Cell> run(const RayTraversal& t, double x0, double y0, double x1, double y1) {
  std::vector<Cell> out;
  t.traverse(x0, y0, x1, y1, &out);
  return out;
}

// Independent reference: every cell whose square the open segment passes through (slab test).
std::set<std::pair<int, int>> crossedCells(double x0, double y0, double x1, double y1) {
  std::set<std::pair<int, int>> s;
  const int xa = static_cast<int>(std::floor(std::min(x0, x1))), xb = static_cast<int>(std::floor(std::max(x0, x1)));
  const int ya = static_cast<int>(std::floor(std::min(y0, y1))), yb = static_cast<int>(std::floor(std::max(y0, y1)));
  for (int cx = xa; cx <= xb; ++cx) {
    for (int cy = ya; cy <= yb; ++cy) {
      double t0 = 0.0, t1 = 1.0;
      auto slab = [&](double p, double d, double lo, double hi) {
        if (std::abs(d) < 1e-15) return p >= lo && p < hi;
        double a = (lo - p) / d, b = (hi - p) / d;
        if (a > b) std::swap(a, b);
        t0 = std::max(t0, a);
        t1 = std::min(t1, b);
        return t0 < t1;
      };
      if (slab(x0, x1 - x0, cx, cx + 1) && slab(y0, y1 - y0, cy, cy + 1)) s.insert({cx, cy});
    }
  }
  return s;
}

bool eightConnected(const std::vector<Cell>& c) {
  for (size_t i = 1; i < c.size(); ++i) {
    const int dx = std::abs(c[i].x - c[i - 1].x), dy = std::abs(c[i].y - c[i - 1].y);
    if (dx > 1 || dy > 1 || (dx == 0 && dy == 0)) return false;
  }
  return true;
}

}  // namespace

// The same shallow ray (grid coordinates) through both methods: Bresenham takes one cell per
// column; stepping along the ray also takes the cells where the ray crosses a row boundary.
TEST(RayTraversal, SameRayBothMethodsCellByCell) {
  BresenhamTraversal bres;
  StepAlongRayTraversal step(0.5);
  const double x0 = 0.5, y0 = 0.5, x1 = 5.5, y1 = 2.5;  // from cell (0,0) to cell (5,2)
  const auto b = run(bres, x0, y0, x1, y1);
  const std::vector<Cell> expect_b = {{0, 0}, {1, 0}, {2, 1}, {3, 1}, {4, 2}, {5, 2}};
  EXPECT_EQ(b, expect_b);
  const auto s = run(step, x0, y0, x1, y1);
  // 0.5-cell samples at t = k / 11 of the 5.39-cell ray: also (1, 1) and (4, 1), where the ray
  // crosses y = 1 and y = 2 before the next column.
  const std::vector<Cell> expect_s = {{0, 0}, {1, 0}, {1, 1}, {2, 1}, {3, 1}, {4, 1}, {4, 2}, {5, 2}};
  EXPECT_EQ(s, expect_s);
}

TEST(RayTraversal, BresenhamProperties) {
  BresenhamTraversal bres;
  const double rays[][4] = {{0.5, 0.5, 17.3, 4.2}, {3.7, 9.1, -6.2, -2.4}, {0.1, 0.9, 0.8, 20.5},
                            {-4.5, 2.5, 6.5, 2.5}, {2.5, -1.5, 2.5, -30.5}, {0.5, 0.5, 10.5, 10.5}};
  for (const auto& r : rays) {
    const auto c = run(bres, r[0], r[1], r[2], r[3]);
    const int x0 = static_cast<int>(std::floor(r[0])), y0 = static_cast<int>(std::floor(r[1]));
    const int x1 = static_cast<int>(std::floor(r[2])), y1 = static_cast<int>(std::floor(r[3]));
    ASSERT_FALSE(c.empty());
    EXPECT_EQ(c.front(), (Cell{x0, y0}));
    EXPECT_EQ(c.back(), (Cell{x1, y1}));
    EXPECT_EQ(c.size(), static_cast<size_t>(std::max(std::abs(x1 - x0), std::abs(y1 - y0)) + 1));
    EXPECT_TRUE(eightConnected(c));
  }
  // Degenerate: start and end in one cell.
  EXPECT_EQ(run(bres, 2.1, 3.1, 2.9, 3.9), (std::vector<Cell>{{2, 3}}));
}

TEST(RayTraversal, FineStepVisitsExactlyTheCrossedCells) {
  StepAlongRayTraversal fine(0.001);
  BresenhamTraversal bres;
  const double rays[][4] = {{0.5, 0.5, 17.3, 4.2}, {3.7, 9.1, -6.2, -2.4}, {0.13, 0.91, 1.8, 20.5}};
  for (const auto& r : rays) {
    const auto c = run(fine, r[0], r[1], r[2], r[3]);
    std::set<std::pair<int, int>> got;
    for (const auto& x : c) got.insert({x.x, x.y});
    EXPECT_EQ(got, crossedCells(r[0], r[1], r[2], r[3]));
    // 4-connected except where the ray passes within a sample of a cell corner.
    const auto b = run(bres, r[0], r[1], r[2], r[3]);
    EXPECT_GT(c.size(), b.size());  // stepping visits the extra row/column crossings
  }
}

TEST(RayTraversal, CoarseStepSkipsCells) {
  StepAlongRayTraversal coarse(2.0);
  const auto c = run(coarse, 0.5, 0.5, 10.5, 0.5);
  // Samples every 2 cells: 0, 2, 4, 6, 8, 10 -- cells 1, 3, ... are never visited.
  EXPECT_EQ(c, (std::vector<Cell>{{0, 0}, {2, 0}, {4, 0}, {6, 0}, {8, 0}, {10, 0}}));
  BresenhamTraversal bres;
  EXPECT_EQ(run(bres, 0.5, 0.5, 10.5, 0.5).size(), 11u);
}

TEST(RayTraversal, FactoryAndNames) {
  RayMethod m;
  ASSERT_TRUE(parseRayMethod("bresenham", &m));
  EXPECT_EQ(makeRayTraversal(m)->method(), RayMethod::kBresenham);
  ASSERT_TRUE(parseRayMethod("step", &m));
  EXPECT_EQ(makeRayTraversal(m, 0.3)->method(), RayMethod::kStepAlongRay);
  EXPECT_FALSE(parseRayMethod("dda", &m));
  EXPECT_STREQ(rayMethodName(RayMethod::kBresenham), "bresenham");
  EXPECT_THROW(StepAlongRayTraversal(0.0), std::invalid_argument);
}

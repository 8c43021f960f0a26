// AStarPlanner::costField against plan() on random grids.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "mbot_planner/astar_planner.h"

using namespace mbot_planner;
using mbot_common::GridGeometry;

namespace {

struct RandomMap {
  GridGeometry g;
  std::vector<int8_t> v;
  RandomMap(int w, int h, std::mt19937* rng, int rects, double unknown_share) : g{w, h, 0.05, -0.3, 0.7} {
    v.assign(g.size(), 0);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    for (int k = 0; k < rects; ++k) {
      const int x = static_cast<int>(u(*rng) * w), y = static_cast<int>(u(*rng) * h);
      const int8_t val = u(*rng) < unknown_share ? -1 : 100;
      const int x1 = x + static_cast<int>(u(*rng) * 8), y1 = y + static_cast<int>(u(*rng) * 8);
      for (int yy = y; yy <= y1; ++yy)
        for (int xx = x; xx <= x1; ++xx)
          if (g.inside(xx, yy)) v[g.index(xx, yy)] = val;
    }
  }
  Point2 centre(int cx, int cy) const { return {g.cellCentreX(cx), g.cellCentreY(cy)}; }
};

}  // namespace

TEST(CostField, EqualsPlanCostOnRandomGrids) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  int reached = 0, unreachable = 0, unsafe = 0;
  for (int trial = 0; trial < 30; ++trial) {
    RandomMap m(30 + trial % 17, 25 + trial % 11, &rng, 10 + trial % 5, 0.3);
    if (trial % 3 == 0) {  // a dividing wall: some goals are unreachable
      for (int y = 0; y < m.g.height; ++y) m.v[m.g.index(m.g.width / 2, y)] = 100;
    }
    ObstacleDistanceGridOptions go;
    go.distance_cap = trial % 2 ? 0.0 : 1.0;
    ObstacleDistanceGrid grid(go);
    grid.build(m.g, m.v);
    AStarOptions o;
    o.max_time_s = 0.0;
    o.cost_factor = trial % 4 == 0 ? 0.0 : 5.0;
    o.cost_exponent = trial % 2 ? 1.0 : 2.0;
    o.landmarks = trial % 5;
    AStarPlanner p(o);
    // Prepared or not: costField uses the prepared data when it is for this grid.
    if (trial % 2) p.prepare(grid);
    for (int s = 0; s < 3; ++s) {
      const Point2 start = m.centre(static_cast<int>(u(rng) * m.g.width), static_cast<int>(u(rng) * m.g.height));
      const CostField f = p.costField(grid, start);
      ASSERT_EQ(f.geometry, m.g);
      const PlanResult probe = p.plan(grid, start, start);
      if (probe.error == PlanError::kStartNotSafe) {
        EXPECT_EQ(f.error, PlanError::kStartNotSafe);
        EXPECT_TRUE(std::isinf(f.at(start.x, start.y)));
        continue;
      }
      ASSERT_EQ(f.error, PlanError::kNone);
      ASSERT_EQ(f.cost.size(), m.g.size());
      EXPECT_EQ(f.start.x, probe.start.x);
      EXPECT_EQ(f.start.y, probe.start.y);
      EXPECT_EQ(f.at(f.start.x, f.start.y), 0.0);
      for (int q = 0; q < 15; ++q) {
        const Point2 goal = m.centre(static_cast<int>(u(rng) * m.g.width), static_cast<int>(u(rng) * m.g.height));
        const PlanResult r = p.plan(grid, start, goal);
        const double c = f.at(goal.x, goal.y);
        if (r.found()) {
          ++reached;
          EXPECT_NEAR(c, r.cost, 1e-6 * std::max(1.0, r.cost)) << "trial " << trial;
        } else {
          EXPECT_TRUE(std::isinf(c)) << "trial " << trial << " " << planErrorName(r.error) << " cost " << c;
          if (r.error == PlanError::kGoalNotSafe) ++unsafe;
          if (r.error == PlanError::kNoPath) ++unreachable;
        }
      }
    }
  }
  EXPECT_GT(reached, 200);
  EXPECT_GT(unreachable, 10);
  EXPECT_GT(unsafe, 50);
}

TEST(CostField, MaxCostBoundsTheField) {
  std::mt19937 rng(8);
  RandomMap m(60, 40, &rng, 12, 0.0);
  ObstacleDistanceGrid grid;
  grid.build(m.g, m.v);
  AStarOptions o;
  o.max_time_s = 0.0;
  AStarPlanner p(o);
  p.prepare(grid);
  Point2 start;
  for (int y = 0; y < m.g.height; ++y)
    for (int x = 0; x < m.g.width; ++x)
      if (p.traversable(grid.at(x, y))) start = m.centre(x, y);
  const CostField full = p.costField(grid, start);
  const double max_cost = 0.8;
  const CostField bounded = p.costField(grid, start, max_cost);
  int kept = 0, cut = 0;
  for (size_t i = 0; i < full.cost.size(); ++i) {
    if (full.cost[i] <= max_cost) {
      EXPECT_EQ(bounded.cost[i], full.cost[i]);
      ++kept;
    } else {
      EXPECT_TRUE(std::isinf(bounded.cost[i]));
      if (std::isfinite(full.cost[i])) ++cut;
    }
  }
  EXPECT_GT(kept, 20);
  EXPECT_GT(cut, 20);
}

TEST(CostField, BadStartsAndOutside) {
  std::mt19937 rng(3);
  RandomMap m(40, 30, &rng, 0, 0.0);
  for (int y = 10; y < 20; ++y)
    for (int x = 10; x < 20; ++x) m.v[m.g.index(x, y)] = 100;  // a 0.5 m block
  ObstacleDistanceGrid grid;
  grid.build(m.g, m.v);
  AStarOptions o;
  AStarPlanner p(o);
  EXPECT_EQ(p.costField(grid, {-10.0, 0.0}).error, PlanError::kStartOutsideMap);
  EXPECT_EQ(p.costField(grid, {NAN, 1.0}).error, PlanError::kStartOutsideMap);
  EXPECT_EQ(p.costField(ObstacleDistanceGrid(), {0.0, 0.0}).error, PlanError::kStartOutsideMap);
  const CostField in_block = p.costField(grid, m.centre(15, 15));  // 0.25 m inside: nothing safe within 0.3 m
  EXPECT_EQ(in_block.error, PlanError::kStartNotSafe);
  EXPECT_TRUE(std::isinf(in_block.at(m.g.cellCentreX(0), m.g.cellCentreY(0))));
  // Start in the inflated zone: adjusted to the nearest safe cell, like plan().
  const Point2 near_block = m.centre(21, 15);
  const CostField adj = p.costField(grid, near_block);
  ASSERT_EQ(adj.error, PlanError::kNone);
  const PlanResult r = p.plan(grid, near_block, m.centre(35, 25));
  ASSERT_TRUE(r.found());
  ASSERT_TRUE(r.start_adjusted);
  EXPECT_EQ(adj.start.x, r.start.x);
  EXPECT_EQ(adj.start.y, r.start.y);
  EXPECT_NEAR(adj.at(m.g.cellCentreX(35), m.g.cellCentreY(25)), r.cost, 1e-6 * r.cost);
  // Outside the map and inside obstacles: +inf.
  EXPECT_TRUE(std::isinf(adj.at(-5.0, 0.0)));
  EXPECT_TRUE(std::isinf(adj.at(m.g.cellCentreX(15), m.g.cellCentreY(15))));
}

// Staging points (staging.h): a goal the planner cannot reach because unknown cells come too
// close to the way there is approached through the reachable cell where a relaxed path leaves
// the safe region.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "grid_helpers.h"
#include "mbot_explore/staging.h"
#include "mbot_explore/target_selector.h"
#include "mbot_planner/astar_planner.h"
#include "mbot_planner/obstacle_distance_grid.h"

using mbot_explore::StagingOptions;
using mbot_explore::StagingPoint;
using mbot_explore::StagingSearch;
using mbot_explore_test::TextGrid;

namespace {

// 3 m x 2 m at 0.05 m: a known room x < 30 (the robot at cell (10, 20)), a wall at x = 30 with a
// door y 15..24, behind it a 4-cell strip y 18..21 of known free cells between unknown cells
// (what the lidar saw through the door) up to x = 45, then a known area x 46..57, y 6..34.
// Everything else behind the wall is unknown; the outer border is occupied.
TextGrid world(bool door_open = true) {
  mbot_explore_test::TextGrid g = mbot_explore_test::filled(60, 40, -1);
  for (int y = 0; y < 40; ++y)
    for (int x = 0; x < 60; ++x) {
      int8_t v = -1;
      if (x < 30) v = 0;
      if (x == 30) v = (door_open && y >= 15 && y <= 24) ? 0 : 100;
      if (x > 30 && x <= 45 && y >= 18 && y <= 21) v = 0;
      if (x >= 46 && x <= 57 && y >= 6 && y <= 34) v = 0;
      if (x == 0 || y == 0 || x == 59 || y == 39) v = 100;
      g.at(x, y) = v;
    }
  return g;
}

// A grid with its planner distance grid, its relaxed one (unknown not an obstacle) and the
// planner's cost field from `start` (default: the room's robot; planner radius 0.1 + margin 0.02).
struct StagingWorld {
  TextGrid g;
  mbot_planner::ObstacleDistanceGrid strict_grid;
  mbot_planner::ObstacleDistanceGrid relaxed_grid;
  mbot_planner::AStarOptions planner;
  mbot_planner::CostField field;
  explicit StagingWorld(TextGrid grid, mbot_planner::Point2 start = {0.525, 1.025},
                        mbot_planner::AStarOptions a = mbot_planner::AStarOptions())
      : g(std::move(grid)), relaxed_grid(relaxedOptions()), planner(a) {
    strict_grid.build(g.geometry, g.values);
    relaxed_grid.build(g.geometry, g.values);
    planner.landmarks = 0;
    field = mbot_planner::AStarPlanner(planner).costField(strict_grid, start);
  }
  StagingOptions stagingOptions() const {
    StagingOptions o;
    o.planner = planner;
    return o;
  }
  static mbot_planner::ObstacleDistanceGridOptions relaxedOptions() {
    mbot_planner::ObstacleDistanceGridOptions o;
    o.unknown_is_obstacle = false;
    return o;
  }
  int32_t index(int x, int y) const { return static_cast<int32_t>(g.geometry.index(x, y)); }
};

}  // namespace

TEST(Staging, GoalBehindAStripOfUnknownGetsAStagingPointInTheReachableRoom) {
  StagingWorld s(world());
  ASSERT_EQ(s.field.error, mbot_planner::PlanError::kNone);
  const int gx = 52, gy = 20;  // the far area's centre: the planner cannot reach it
  ASSERT_FALSE(std::isfinite(s.field.cost[s.index(gx, gy)]));
  StagingSearch search;
  search.compute(s.field, s.relaxed_grid, s.g.values, {s.index(gx, gy)});
  const StagingPoint p = search.find(gx, gy);
  ASSERT_TRUE(p.found);
  // The staging point is a reachable cell of the room, at the door (within 0.3 m of it).
  EXPECT_TRUE(std::isfinite(s.field.cost[s.index(p.sx, p.sy)]));
  EXPECT_LT(p.sx, 30);
  EXPECT_GE(p.sx, 24);
  EXPECT_GE(p.sy, 14);
  EXPECT_LE(p.sy, 25);
  EXPECT_NEAR(p.strict_cost, s.field.cost[s.index(p.sx, p.sy)], 1e-4);
  // The relaxed rest runs through known cells (cost 1 per metre): about the straight distance
  // from the staging point to the goal, no more than 10% longer.
  const double rest = std::hypot(gx - p.sx, gy - p.sy) * 0.05;
  EXPECT_GE(p.cost - p.strict_cost, rest - 1e-3);
  EXPECT_LE(p.cost - p.strict_cost, 1.1 * rest);
  EXPECT_NEAR(p.x, (p.sx + 0.5) * 0.05, 1e-9);
  EXPECT_GT(search.lastSettled(), 0u);
}

// A 5 m corridor crossed by eight unknown bars (0.15 m wide, the shadows of pillars the lidar
// has not seen behind yet) with a gap at the top that the planner's safe region goes round, and
// at its end a 0.35 m door with a strip of unknown right behind it (the wall's shadow), which
// only the relaxed graph passes, with a known area behind. The cheapest
// relaxed path from the robot runs straight through the bars, leaving the safe region for
// about 0.35 m at each: 2.8 m in all, more than staging_max_distance. A relaxed search from the
// robot would prune the goal; one started where the safe region ends (at the door) finds it.
TEST(Staging, ShortcutsOutsideTheSafeRegionDoNotSpendTheRelaxedDistance) {
  TextGrid g = mbot_explore_test::filled(120, 20, 0);
  for (int y = 0; y < 20; ++y)
    for (int x = 0; x < 120; ++x) {
      int8_t v = 0;
      for (int k = 0; k < 8; ++k)
        if (x >= 10 + 11 * k && x <= 12 + 11 * k && y <= 10) v = -1;
      if (x == 100) v = (y >= 3 && y <= 9) ? 0 : 100;
      if (x >= 101 && x <= 103) v = -1;
      if (x == 0 || y == 0 || x == 119 || y == 19) v = 100;
      g.at(x, y) = v;
    }
  const StagingWorld s(std::move(g), mbot_planner::Point2{0.175, 0.275});
  ASSERT_EQ(s.field.error, mbot_planner::PlanError::kNone);
  const int gx = 110, gy = 10;
  ASSERT_FALSE(std::isfinite(s.field.cost[s.index(gx, gy)]));
  ASSERT_TRUE(std::isfinite(s.field.cost[s.index(96, 5)]));  // the corridor's end, before the door
  StagingSearch search(s.stagingOptions());
  search.compute(s.field, s.relaxed_grid, s.g.values, {s.index(gx, gy)});
  const StagingPoint p = search.find(gx, gy);
  ASSERT_TRUE(p.found);
  EXPECT_GE(p.sx, 94);  // at the door
  EXPECT_LT(p.sx, 100);
  EXPECT_NEAR(p.strict_cost, s.field.cost[s.index(p.sx, p.sy)], 1e-4);
  // The relaxed rest runs from the door to the goal: at most twice the straight distance (the
  // door's clearance cost), far below the corridor's length.
  EXPECT_LT(p.cost - p.strict_cost, 2.0 * std::hypot(gx - p.sx, gy - p.sy) * 0.05);
}

// The robot stands 0.2 m right of a wall's end; left of the wall, a known room behind a band of
// unknown (the wall's shadow) that comes up to 0.1 m below the wall's end. The way to a goal in
// the room leads over the wall's end, through the safe region, to where the shadow starts. A
// relaxed graph that relaxed the planner's margin too rounded the wall's end at 0.1 m, right by
// the robot: the staging point was where the robot stood (generated maze 6 ended COMPLETE with
// coverage 0.65). With only unknown cells relaxed, the staging point lies past the wall's end.
TEST(Staging, StagingPointLiesWhereTheUnknownBeginsNotBesideTheRobot) {
  TextGrid g = mbot_explore_test::filled(60, 50, 0);
  for (int y = 0; y < 50; ++y)
    for (int x = 0; x < 60; ++x) {
      int8_t v = 0;
      if (x == 20 && y <= 24) v = 100;                 // the wall, its end at y = 24
      if (x < 20 && y >= 19 && y <= 22) v = -1;        // the shadow band below the wall's end
      if (x == 0 || y == 0 || x == 59 || y == 49) v = 100;
      g.at(x, y) = v;
    }
  mbot_planner::AStarOptions a;
  a.safety_margin = 0.1;  // explore_sim's: clearance 0.2 m
  const double rx = 24.5 * 0.05, ry = 22.5 * 0.05;  // 0.2 m right of the wall, 0.1 m below its end
  const StagingWorld s(std::move(g), mbot_planner::Point2{rx, ry}, a);
  ASSERT_EQ(s.field.error, mbot_planner::PlanError::kNone);
  const int gx = 10, gy = 10;  // in the room below the shadow
  ASSERT_FALSE(std::isfinite(s.field.cost[s.index(gx, gy)]));
  StagingSearch search(s.stagingOptions());
  search.compute(s.field, s.relaxed_grid, s.g.values, {s.index(gx, gy)});
  const StagingPoint p = search.find(gx, gy);
  ASSERT_TRUE(p.found);
  EXPECT_LT(p.sx, 20);  // past the wall's end, on the room's side
  EXPECT_GT(std::hypot(p.x - rx, p.y - ry), 0.3);
}

TEST(Staging, ReachableCellsNeedNoStagingAndClosedWallsHaveNone) {
  StagingWorld open(world());
  StagingSearch search;
  search.compute(open.field, open.relaxed_grid, open.g.values, {open.index(15, 20), open.index(52, 20)});
  EXPECT_FALSE(search.find(15, 20).found);  // reachable: the planner's own cost applies
  EXPECT_TRUE(search.find(52, 20).found);

  StagingWorld closed(world(false));
  search.compute(closed.field, closed.relaxed_grid, closed.g.values, {closed.index(52, 20)});
  EXPECT_FALSE(search.find(52, 20).found);  // no relaxed path through the wall
  EXPECT_FALSE(search.find(-1, 3).found);
}

TEST(Staging, RelaxedDistanceIsBoundedAndUnknownCellsCostMore) {
  StagingWorld s(world());
  StagingOptions near;
  near.staging_max_distance = 0.5;  // the strip alone is 0.8 m
  StagingSearch bounded(near);
  bounded.compute(s.field, s.relaxed_grid, s.g.values, {s.index(52, 20)});
  EXPECT_FALSE(bounded.find(52, 20).found);

  // A target in the unknown (x 40, y 30): reached through unknown cells, at twice the cost per
  // metre of those steps; with unknown cost 1 it is cheaper.
  StagingSearch twice;
  twice.compute(s.field, s.relaxed_grid, s.g.values, {s.index(40, 30)});
  const StagingPoint a = twice.find(40, 30);
  StagingOptions flat;
  flat.staging_unknown_cost = 1.0;
  StagingSearch once(flat);
  once.compute(s.field, s.relaxed_grid, s.g.values, {s.index(40, 30)});
  const StagingPoint b = once.find(40, 30);
  ASSERT_TRUE(a.found);
  ASSERT_TRUE(b.found);
  EXPECT_GT(a.cost - a.strict_cost, (b.cost - b.strict_cost) + 0.2);

  StagingOptions off;
  off.staging = false;
  StagingSearch none(off);
  none.compute(s.field, s.relaxed_grid, s.g.values, {s.index(52, 20)});
  EXPECT_FALSE(none.find(52, 20).found);
}

TEST(Staging, InvalidOptionsAreRefused) {
  StagingOptions o;
  o.staging_unknown_cost = 0.5;
  std::string why;
  EXPECT_FALSE(o.valid(&why));
  EXPECT_NE(why.find("staging_unknown_cost"), std::string::npos);
  EXPECT_THROW(StagingSearch{o}, std::invalid_argument);
}

TEST(Staging, ReachedStagingPointSkipsStagedCandidatesOnly) {
  mbot_explore::TargetSelector sel;
  mbot_explore::Candidate staged;
  staged.found = true;
  staged.frontier_id = 1;
  staged.x = 1.0;
  staged.y = 1.0;
  staged.length_m = 1.0;
  staged.staged = true;
  staged.extra_cost = 2.0;
  auto cost = [](double x, double y) { return std::hypot(x, y); };
  auto d = sel.decide(0.0, 0.0, 0.0, {staged}, cost);
  ASSERT_EQ(d.kind, mbot_explore::Decision::Kind::kTarget);
  EXPECT_TRUE(d.target.staged);
  EXPECT_NEAR(d.target.cost, std::hypot(1.0, 1.0) + 2.0, 1e-9);  // the relaxed rest counts
  // Reached: a staged candidate there waits; a normal goal there is taken at once.
  d = sel.decide(1.0, 1.0, 1.0, {staged}, cost);
  EXPECT_EQ(d.kind, mbot_explore::Decision::Kind::kWaiting);
  mbot_explore::Candidate normal = staged;
  normal.staged = false;
  normal.extra_cost = 0.0;
  normal.frontier_id = 2;
  normal.x = 1.2;
  d = sel.decide(1.5, 1.0, 1.0, {staged, normal}, cost);
  ASSERT_EQ(d.kind, mbot_explore::Decision::Kind::kTarget);
  EXPECT_FALSE(d.target.staged);
  EXPECT_EQ(d.target.frontier_id, 2);
  EXPECT_TRUE(sel.isBlacklisted(1.0, 1.0, 1.5, true));
  EXPECT_FALSE(sel.isBlacklisted(1.0, 1.0, 1.5, false));
}

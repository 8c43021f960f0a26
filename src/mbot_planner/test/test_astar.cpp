// A*: optimality against Dijkstra, constrictions, typed failures, post-processing clearance.
#include <gtest/gtest.h>

#include <cmath>
#include <queue>
#include <random>

#include "mbot_planner/astar_planner.h"

using namespace mbot_planner;
using mbot_common::GridGeometry;

namespace {

struct Map {
  GridGeometry g;
  std::vector<int8_t> v;
  Map(int w, int h, double res = 0.05) : g{w, h, res, 0.0, 0.0}, v(static_cast<size_t>(w) * h, 0) {}
  void fill(int x0, int y0, int x1, int y1, int8_t val = 100) {
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x)
        if (g.inside(x, y)) v[g.index(x, y)] = val;
  }
  ObstacleDistanceGrid grid(bool unknown_obstacle = true) const {
    ObstacleDistanceGridOptions o;
    o.unknown_is_obstacle = unknown_obstacle;
    o.distance_cap = 0.0;  // exact distances everywhere
    ObstacleDistanceGrid d(o);
    d.build(g, v);
    return d;
  }
  Point2 centre(int cx, int cy) const { return {g.cellCentreX(cx), g.cellCentreY(cy)}; }
};

// Reference: Dijkstra on the same graph (8-connected, no corner cutting, same step cost).
double dijkstra(const AStarPlanner& p, const ObstacleDistanceGrid& grid, int sx, int sy, int gx, int gy) {
  const GridGeometry& g = grid.geometry();
  std::vector<double> dist(g.size(), INFINITY);
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> q;
  dist[g.index(sx, sy)] = 0.0;
  q.push({0.0, static_cast<int>(g.index(sx, sy))});
  const int dx[8] = {1, -1, 0, 0, 1, 1, -1, -1}, dy[8] = {0, 0, 1, -1, 1, -1, 1, -1};
  while (!q.empty()) {
    auto [d, i] = q.top();
    q.pop();
    if (d > dist[i]) continue;
    const int x = i % g.width, y = i / g.width;
    if (x == gx && y == gy) return d;
    for (int k = 0; k < 8; ++k) {
      const int nx = x + dx[k], ny = y + dy[k];
      if (!g.inside(nx, ny) || !p.traversable(grid.at(nx, ny))) continue;
      if (k >= 4 && (!p.traversable(grid.at(nx, y)) || !p.traversable(grid.at(x, ny)))) continue;
      const double nd = d + p.stepCost(k >= 4 ? g.resolution * M_SQRT2 : g.resolution, grid.at(nx, ny));
      const size_t ni = g.index(nx, ny);
      if (nd < dist[ni]) {
        dist[ni] = nd;
        q.push({nd, static_cast<int>(ni)});
      }
    }
  }
  return INFINITY;
}

// Distance from a point to the nearest obstacle cell centre, by brute force.
double bruteClearance(const Map& m, double x, double y) {
  double best = INFINITY;
  for (int cy = 0; cy < m.g.height; ++cy)
    for (int cx = 0; cx < m.g.width; ++cx)
      if (m.v[m.g.index(cx, cy)] != 0) best = std::min(best, std::hypot(m.g.cellCentreX(cx) - x, m.g.cellCentreY(cy) - y));
  return best;
}

AStarOptions baseOptions() {
  AStarOptions o;
  o.robot_radius = 0.1;
  o.safety_margin = 0.0;
  o.max_time_s = 0.0;  // no wall-clock budget: results never depend on the machine's load
  return o;
}

}  // namespace

TEST(AStar, OptimalAgainstDijkstraOnRandomGrids) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  int found = 0, not_found = 0;
  for (int trial = 0; trial < 60; ++trial) {
    Map m(40 + trial % 20, 30 + trial % 15);
    // Random rectangles as obstacles.
    for (int k = 0; k < 12; ++k) {
      const int x = static_cast<int>(u(rng) * m.g.width), y = static_cast<int>(u(rng) * m.g.height);
      m.fill(x, y, x + static_cast<int>(u(rng) * 8), y + static_cast<int>(u(rng) * 8));
    }
    if (trial % 4 == 0) m.fill(m.g.width / 2, 0, m.g.width / 2 + 1, m.g.height - 1);  // a dividing wall
    const auto grid = m.grid();
    AStarOptions o = baseOptions();
    o.cost_factor = trial % 3 == 0 ? 0.0 : 8.0;
    o.cost_exponent = trial % 2 ? 1.0 : 2.0;
    o.simplify = trial % 2 == 0;
    o.landmarks = trial % 5 == 0 ? 0 : 1 + trial % 6;  // octile only, or ALT with 1..6 landmarks
    AStarPlanner p(o);
    for (int q = 0; q < 5; ++q) {
      const int sx = static_cast<int>(u(rng) * m.g.width), sy = static_cast<int>(u(rng) * m.g.height);
      const int gx = static_cast<int>(u(rng) * m.g.width), gy = static_cast<int>(u(rng) * m.g.height);
      if (!p.traversable(grid.at(sx, sy)) || !p.traversable(grid.at(gx, gy))) continue;
      const PlanResult r = p.plan(grid, m.centre(sx, sy), m.centre(gx, gy));
      const double ref = dijkstra(p, grid, sx, sy, gx, gy);
      if (std::isinf(ref)) {
        EXPECT_EQ(r.error, PlanError::kNoPath) << "trial " << trial;
        ++not_found;
      } else {
        ASSERT_TRUE(r.found()) << "trial " << trial << " " << r.message;
        EXPECT_NEAR(r.cost, ref, 1e-5) << "trial " << trial;
        EXPECT_GE(r.min_clearance_m, o.safeDistance() - 1e-6);
        ++found;
      }
    }
  }
  EXPECT_GT(found, 100);
  EXPECT_GT(not_found, 3);
}

TEST(AStar, NarrowGapNeverPassedWideGapPassed) {
  // A wall across the map with one gap of k free cells; the gap's width (between the centres
  // of the facing wall cells) is (k + 1) * res. Passing needs a cell >= r from both sides.
  const double r = 0.1, res = 0.05;
  for (double margin : {0.0, 0.02}) {
    for (int k = 1; k <= 9; ++k) {
      Map m(60, 40, res);
      m.fill(30, 0, 31, 39);
      m.fill(30, 15, 31, 15 + k - 1, 0);
      AStarOptions o = baseOptions();
      o.safety_margin = margin;
      AStarPlanner p(o);
      const auto grid = m.grid();
      const PlanResult pr = p.plan(grid, m.centre(10, 20), m.centre(50, 20));
      const double gap = (k + 1) * res;
      const double best_cell = ((k + 1) / 2) * res;  // distance of the gap's most central cell
      if (gap < 2 * r) {
        EXPECT_EQ(pr.error, PlanError::kNoPath) << "gap " << gap;
      }
      if (best_cell >= r + margin - 1e-9) {
        ASSERT_TRUE(pr.found()) << "gap " << gap << " " << pr.message;
        for (size_t i = 1; i < pr.path.size(); ++i) EXPECT_GE(segmentClearance(grid, pr.path[i - 1], pr.path[i]), r + margin - 1e-6);
      } else {
        EXPECT_EQ(pr.error, PlanError::kNoPath) << "gap " << gap;
      }
    }
  }
  // A diagonal constriction: block A (lower left) and block B (upper right) leave the upper-
  // left and lower-right quadrants connected only through the gap between their corners,
  // (sep + 1) * sqrt(2) * res wide (centre to centre).
  for (int sep : {0, 1, 4, 6}) {
    Map m(60, 60, res);
    m.fill(0, 0, 29, 29);
    m.fill(30 + sep, 30 + sep, 59, 59);
    AStarPlanner p(baseOptions());
    const auto grid = m.grid();
    const double gap = (sep + 1) * M_SQRT2 * res;
    const PlanResult pr = p.plan(grid, m.centre(10, 50), m.centre(50, 10));
    if (gap < 2 * r) {
      EXPECT_EQ(pr.error, PlanError::kNoPath) << "diagonal gap " << gap;
    } else {
      ASSERT_TRUE(pr.found()) << "diagonal gap " << gap << " " << pr.message;
      EXPECT_GE(pr.min_clearance_m, r - 1e-6);
    }
  }
}

TEST(AStar, EveryTypedFailure) {
  Map m(40, 40);
  m.fill(20, 0, 21, 39);           // wall splitting the map: the east half is unreachable
  m.fill(5, 5, 12, 12);            // a block
  m.fill(30, 30, 32, 32, -1);      // unknown patch (east side)
  m.fill(3, 30, 4, 31, -1);        // unknown patch (west side)
  const auto grid = m.grid();
  AStarOptions o = baseOptions();
  AStarPlanner p(o);
  const Point2 a = m.centre(2, 20), b = m.centre(15, 35);
  ASSERT_TRUE(p.plan(grid, a, b).found());
  EXPECT_EQ(p.plan(grid, {-0.1, 0.5}, b).error, PlanError::kStartOutsideMap);
  EXPECT_EQ(p.plan(grid, {NAN, 0.5}, b).error, PlanError::kStartOutsideMap);
  EXPECT_EQ(p.plan(grid, a, {0.5, 2.0}).error, PlanError::kGoalOutsideMap);
  EXPECT_EQ(p.plan(grid, a, {0.5, INFINITY}).error, PlanError::kGoalOutsideMap);
  EXPECT_EQ(p.plan(grid, a, m.centre(8, 8)).error, PlanError::kGoalNotSafe);      // in an obstacle
  EXPECT_EQ(p.plan(grid, a, m.centre(3, 30)).error, PlanError::kGoalNotSafe);     // unknown
  EXPECT_EQ(p.plan(grid, a, m.centre(13, 8)).error, PlanError::kGoalNotSafe);     // 0.05 m from the block
  EXPECT_TRUE(p.plan(grid, a, m.centre(14, 8)).found());                           // 0.1 m = r: safe
  EXPECT_EQ(p.plan(grid, a, m.centre(30, 20)).error, PlanError::kNoPath);         // behind the wall
  AStarOptions os = o;
  os.max_start_adjust = 0.15;  // the nearest safe cell is 0.3 m away
  AStarPlanner ps(os);
  EXPECT_EQ(ps.plan(grid, m.centre(8, 8), b).error, PlanError::kStartNotSafe);    // deep inside the block
  // Unknown as free: the unknown patch becomes a valid goal.
  AStarPlanner p2(o);
  EXPECT_TRUE(p2.plan(m.grid(false), a, m.centre(3, 30)).found());
  // Budget.
  AStarOptions ob = o;
  ob.max_expansions = 10;
  AStarPlanner pb(ob);
  const PlanResult t = pb.plan(grid, a, b);
  EXPECT_EQ(t.error, PlanError::kTimeout);
  EXPECT_EQ(t.expansions, 10);
  EXPECT_STREQ(planErrorName(t.error), "Timeout");
  AStarOptions ot = o;
  ot.max_time_s = 1e-9;
  Map big(400, 400);
  AStarPlanner pt(ot);
  EXPECT_EQ(pt.plan(big.grid(), big.centre(3, 3), big.centre(396, 396)).error, PlanError::kTimeout);
}

TEST(AStar, StartInInflatedZoneAndGoalAdjust) {
  Map m(40, 40);
  m.fill(0, 0, 39, 0);  // wall along the bottom row
  m.fill(20, 20, 24, 24);
  const auto grid = m.grid();
  AStarOptions o = baseOptions();
  AStarPlanner p(o);
  // Start 0.05 m from the wall (inside r = 0.1): plans from the nearest safe cell (row 2).
  const PlanResult r = p.plan(grid, m.centre(10, 1), m.centre(10, 30));
  ASSERT_TRUE(r.found()) << r.message;
  EXPECT_TRUE(r.start_adjusted);
  EXPECT_NE(r.message.find("nearest safe cell"), std::string::npos);
  EXPECT_NEAR(r.path.front().x, m.centre(10, 2).x, 1e-9);
  EXPECT_NEAR(r.path.front().y, m.centre(10, 2).y, 1e-9);
  EXPECT_GE(r.min_clearance_m, o.safeDistance() - 1e-6);
  // Goal inside the block: typed failure without, nearest safe cell with allow_goal_adjust.
  EXPECT_EQ(p.plan(grid, m.centre(10, 30), m.centre(22, 22)).error, PlanError::kGoalNotSafe);
  o.allow_goal_adjust = true;
  o.max_goal_adjust = 0.3;
  AStarPlanner pa(o);
  const PlanResult g = pa.plan(grid, m.centre(10, 30), m.centre(22, 25));  // block edge +1
  ASSERT_TRUE(g.found()) << g.message;
  EXPECT_TRUE(g.goal_adjusted);
  EXPECT_GE(grid.atWorld(g.path.back().x, g.path.back().y), o.safeDistance() - 1e-6);
  EXPECT_NEAR(std::hypot(g.path.back().x - m.centre(22, 25).x, g.path.back().y - m.centre(22, 25).y), 0.05, 1e-9);
  // Too deep for the adjust radius: still a typed failure.
  o.max_goal_adjust = 0.05;
  AStarPlanner pn(o);
  EXPECT_EQ(pn.plan(grid, m.centre(10, 30), m.centre(22, 22)).error, PlanError::kGoalNotSafe);
}

TEST(AStar, GoalToleranceReusesThePreparedPlanner) {
  // A per-call goal tolerance gives what a planner built with allow_goal_adjust and
  // max_goal_adjust = tolerance gives, on the planner prepared once (no landmark search redone).
  Map m(60, 50);
  m.fill(0, 0, 59, 0);
  m.fill(20, 10, 26, 40);      // a block: goals inside or next to it are not safe
  m.fill(40, 20, 59, 21);      // a wall from the east edge
  m.fill(45, 35, 47, 37, -1);  // an unknown patch
  const auto grid = m.grid();
  AStarOptions o = baseOptions();
  o.landmarks = 4;
  AStarPlanner p(o);
  p.prepare(grid);
  ASSERT_EQ(p.preparations(), 1u);
  const uint64_t searches = p.landmarkSearches();
  EXPECT_EQ(searches, 5u);  // a seed search and one per landmark
  const Point2 start = m.centre(5, 25);
  const std::vector<Point2> goals{m.centre(23, 25), m.centre(21, 25), m.centre(27, 30), m.centre(46, 36),
                                  m.centre(50, 20), m.centre(10, 45), {2.0, 0.06}};
  int adjusted = 0, failed = 0;
  for (const Point2& goal : goals) {
    for (double tol : {0.0, 0.05, 0.1, 0.2, 0.3, 1.0}) {
      SCOPED_TRACE("goal (" + std::to_string(goal.x) + ", " + std::to_string(goal.y) + ") tolerance " +
                   std::to_string(tol));
      const PlanResult r = p.plan(grid, start, goal, tol);
      AStarOptions ref_opts = o;
      if (tol > 0.0) {
        ref_opts.allow_goal_adjust = true;
        ref_opts.max_goal_adjust = tol;
      }
      AStarPlanner ref(ref_opts);
      const PlanResult e = ref.plan(grid, start, goal);
      EXPECT_EQ(r.error, e.error);
      EXPECT_EQ(r.message, e.message);
      EXPECT_EQ(r.goal_adjusted, e.goal_adjusted);
      EXPECT_EQ(r.start_adjusted, e.start_adjusted);
      EXPECT_EQ(r.expansions, e.expansions);
      EXPECT_DOUBLE_EQ(r.cost, e.cost);
      EXPECT_DOUBLE_EQ(r.length_m, e.length_m);
      EXPECT_DOUBLE_EQ(r.min_clearance_m, e.min_clearance_m);
      EXPECT_DOUBLE_EQ(r.goal.x, e.goal.x);
      EXPECT_DOUBLE_EQ(r.goal.y, e.goal.y);
      ASSERT_EQ(r.path.size(), e.path.size());
      for (size_t i = 0; i < r.path.size(); ++i) {
        EXPECT_DOUBLE_EQ(r.path[i].x, e.path[i].x);
        EXPECT_DOUBLE_EQ(r.path[i].y, e.path[i].y);
      }
      if (tol == 0.0) {
        // No tolerance: the options' own rule (no adjustment), as plan() without one.
        EXPECT_FALSE(r.goal_adjusted);
        EXPECT_EQ(r.error, p.plan(grid, start, goal).error);
      }
      adjusted += r.goal_adjusted;
      failed += !r.found();
    }
  }
  EXPECT_GT(adjusted, 8);  // the comparison covers adjusted goals ...
  EXPECT_GT(failed, 8);    // ... and goals still not safe within the tolerance
  // Non-finite or negative tolerances: the options' own rule.
  EXPECT_EQ(p.plan(grid, start, goals[0], NAN).error, PlanError::kGoalNotSafe);
  EXPECT_EQ(p.plan(grid, start, goals[0], INFINITY).error, PlanError::kGoalNotSafe);
  EXPECT_EQ(p.plan(grid, start, goals[0], -0.3).error, PlanError::kGoalNotSafe);
  // A tolerance far beyond the map still finds the nearest safe cell.
  const PlanResult huge = p.plan(grid, start, goals[0], 1e12);
  EXPECT_TRUE(huge.found()) << huge.message;
  EXPECT_TRUE(huge.goal_adjusted);
  // Nothing was prepared again on the same grid.
  EXPECT_EQ(p.preparations(), 1u);
  EXPECT_EQ(p.landmarkSearches(), searches);
  // A new grid version is prepared once more (on the first query that reaches the search).
  const auto grid2 = m.grid();
  EXPECT_TRUE(p.plan(grid2, start, goals[5], 0.2).found());
  EXPECT_EQ(p.preparations(), 2u);
  EXPECT_EQ(p.landmarkSearches(), 2 * searches);
}

TEST(AStar, StraightPathsAndClearanceCost) {
  Map m(80, 40);
  AStarOptions o = baseOptions();
  o.simplify = false;
  AStarPlanner raw(o);
  const auto grid = m.grid(false);  // no obstacles at all
  const Point2 s = m.centre(5, 10), g = m.centre(65, 31);
  const PlanResult r = raw.plan(grid, s, g);
  ASSERT_TRUE(r.found());
  // The tie-breaker keeps the grid path within a cell of the straight line.
  for (const Point2& p : r.path) {
    const double cross = std::abs((p.x - s.x) * (g.y - s.y) - (p.y - s.y) * (g.x - s.x)) / std::hypot(g.x - s.x, g.y - s.y);
    EXPECT_LE(cross, 0.05 + 1e-9);
  }
  AStarPlanner simp(baseOptions());
  const PlanResult q = simp.plan(grid, s, g);
  ASSERT_EQ(q.path.size(), 2u);
  EXPECT_NEAR(q.length_m, std::hypot(g.x - s.x, g.y - s.y), 1e-9);
  // Corridor of 0.6 m (walls at rows 0 and 13): with the clearance cost the path keeps to
  // the middle; without, it may hug a wall.
  Map c(100, 14);
  c.fill(0, 0, 99, 0);
  c.fill(0, 13, 99, 13);
  AStarOptions oc = baseOptions();
  oc.max_distance_with_cost = 0.4;
  oc.cost_factor = 10.0;
  AStarPlanner pc(oc);
  const auto cg = c.grid();
  const PlanResult cr = pc.plan(cg, c.centre(3, 3), c.centre(96, 3));
  ASSERT_TRUE(cr.found());
  ASSERT_GE(cr.path.size(), 4u);
  EXPECT_NEAR(pathClearance(cg, {cr.path[1], cr.path[2]}), 0.3, 0.03);  // the middle run is centred
}

TEST(AStar, PostProcessingKeepsClearance) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  int paths = 0;
  for (int trial = 0; trial < 40; ++trial) {
    Map m(50, 50);
    for (int k = 0; k < 10; ++k) {
      const int x = static_cast<int>(u(rng) * 50), y = static_cast<int>(u(rng) * 50);
      m.fill(x, y, x + static_cast<int>(u(rng) * 6), y + static_cast<int>(u(rng) * 10));
    }
    const auto grid = m.grid();
    AStarOptions o = baseOptions();
    o.safety_margin = 0.04;  // >= res / sqrt(2): the continuous path keeps the radius too
    o.shortcut_clearance = trial % 2 ? 0.0 : 0.25;
    AStarPlanner p(o);
    AStarOptions oraw = o;
    oraw.simplify = false;
    AStarPlanner praw(oraw);
    for (int q = 0; q < 4; ++q) {
      const Point2 s{u(rng) * 2.5, u(rng) * 2.5}, g{u(rng) * 2.5, u(rng) * 2.5};
      const PlanResult r = p.plan(grid, s, g);
      if (!r.found()) continue;
      ++paths;
      const PlanResult rr = praw.plan(grid, s, g);
      ASSERT_TRUE(rr.found());
      EXPECT_LE(r.length_m, rr.length_m + 1e-9);
      EXPECT_LE(r.path.size(), rr.path.size());
      EXPECT_GE(pathClearance(grid, r.path), o.safeDistance() - 1e-6);
      EXPECT_NEAR(r.min_clearance_m, pathClearance(grid, r.path), 1e-12);
      // Continuous check: dense samples along every segment keep the robot radius.
      for (size_t i = 1; i < r.path.size(); ++i) {
        for (int k = 0; k <= 20; ++k) {
          const double t = k / 20.0;
          const double x = r.path[i - 1].x + t * (r.path[i].x - r.path[i - 1].x);
          const double y = r.path[i - 1].y + t * (r.path[i].y - r.path[i - 1].y);
          ASSERT_GE(bruteClearance(m, x, y), o.robot_radius) << "trial " << trial;
        }
      }
      // No collinear vertex remains.
      for (size_t i = 1; i + 1 < r.path.size(); ++i) {
        const Point2 &a = r.path[i - 1], &b = r.path[i], &c = r.path[i + 1];
        EXPECT_GT(std::abs((b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x)), 1e-12);
      }
      if (!r.start_adjusted) {
        EXPECT_DOUBLE_EQ(r.path.front().x, s.x);
      }
      if (!r.goal_adjusted) {
        EXPECT_DOUBLE_EQ(r.path.back().y, g.y);
      }
    }
  }
  EXPECT_GT(paths, 30);
}

TEST(AStar, ShortcutRespectsPreferredClearance) {
  // An L-shaped corridor: the shortcut across the inner corner keeps min(preferred, original).
  Map m(40, 40);
  m.fill(10, 0, 39, 29);  // block: free band x < 10 and y > 29
  const auto grid = m.grid();
  const std::vector<Point2> path{m.centre(4, 2), m.centre(4, 35), m.centre(36, 35)};
  const double orig = pathClearance(grid, path);
  const auto cut = shortcutPath(grid, path, 0.1, 0.25);
  EXPECT_GE(pathClearance(grid, cut), std::min(0.25, orig) - 1e-6);
  const auto tight = shortcutPath(grid, path, 0.1, 0.0);
  EXPECT_GE(pathClearance(grid, tight), 0.1 - 1e-6);
}

TEST(AStar, RejectsInvalidOptions) {
  AStarOptions o;
  o.robot_radius = 0.0;
  EXPECT_THROW(AStarPlanner{o}, std::invalid_argument);
  o = AStarOptions();
  o.cost_exponent = 0.0;
  EXPECT_THROW(AStarPlanner{o}, std::invalid_argument);
  o = AStarOptions();
  o.max_expansions = -1;
  std::string why;
  EXPECT_FALSE(o.valid(&why));
  EXPECT_NE(why.find("max_expansions"), std::string::npos);
}

// Incremental preparation of AStarPlanner on a changing map: equal to a planner prepared from
// scratch on random edits; the distance grid's change history.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "mbot_planner/astar_planner.h"

using namespace mbot_planner;
using mbot_common::GridGeometry;

namespace {

enum class Edit { kAddObstacle, kRemoveObstacle, kRevealFree, kBecomeUnknown };

struct Box {
  int x0, y0, x1, y1;
};

// Applies one random edit of a patch up to 10 x 10 cells; returns the patch.
Box randomEdit(const GridGeometry& g, std::vector<int8_t>* v, std::mt19937* rng) {
  std::uniform_int_distribution<int> ux(0, g.width - 1), uy(0, g.height - 1), us(0, 9), ue(0, 9);
  const int x0 = ux(*rng), y0 = uy(*rng);
  const Box b{x0, y0, std::min(g.width - 1, x0 + us(*rng)), std::min(g.height - 1, y0 + us(*rng))};
  const int e = ue(*rng);
  // Mostly reveals (what SLAM does while exploring), obstacles added and removed, cells lost.
  const Edit edit = e < 4 ? Edit::kRevealFree : e < 6 ? Edit::kAddObstacle : e < 8 ? Edit::kRemoveObstacle
                                                                                  : Edit::kBecomeUnknown;
  for (int y = b.y0; y <= b.y1; ++y) {
    for (int x = b.x0; x <= b.x1; ++x) {
      int8_t& c = (*v)[g.index(x, y)];
      switch (edit) {
        case Edit::kAddObstacle: c = 100; break;
        case Edit::kRemoveObstacle: if (c == 100) c = 0; break;
        case Edit::kRevealFree: if (c < 0) c = 0; break;
        case Edit::kBecomeUnknown: c = -1; break;
      }
    }
  }
  return b;
}

}  // namespace

TEST(IncrementalPrepare, EqualsFreshPreparationOnRandomEdits) {
  std::mt19937 rng(21);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  int found = 0, not_found = 0, compared_fields = 0;
  uint64_t refreshes = 0, relaxed_seen = 0, with_landmarks = 0;
  for (int trial = 0; trial < 12; ++trial) {
    const GridGeometry g{50 + trial % 7, 40 + trial % 5, 0.05, -1.0, 0.5};
    // Start: a known free band in the middle, unknown around it, some obstacles.
    std::vector<int8_t> v(g.size(), -1);
    for (int y = g.height / 3; y < 2 * g.height / 3; ++y)
      for (int x = 0; x < g.width; ++x) v[g.index(x, y)] = 0;
    for (int k = 0; k < 6; ++k) randomEdit(g, &v, &rng);
    ObstacleDistanceGridOptions go;  // default cap 1 m: updateRegion recomputes only the box
    ObstacleDistanceGrid grid(go);
    grid.build(g, v);
    AStarOptions o;
    o.max_time_s = 0.0;
    o.simplify = trial % 2 == 0;
    o.cost_factor = trial % 3 == 0 ? 0.0 : 5.0;
    o.landmarks = trial % 4 == 0 ? 0 : 1 + trial % 6;
    o.landmark_refresh_plans = trial % 3 == 1 ? 0 : 4;
    AStarPlanner inc(o);
    inc.prepare(grid);
    for (int step = 0; step < 40; ++step) {
      const int edits = 1 + step % 3;  // sometimes several updates between two preparations
      for (int e = 0; e < edits; ++e) {
        const Box b = randomEdit(g, &v, &rng);
        grid.updateRegion(v, b.x0, b.y0, b.x1, b.y1);
      }
      if (step % 2 == 0) inc.prepare(grid);  // else plan() prepares
      relaxed_seen += inc.landmarksRelaxed() ? 1 : 0;
      with_landmarks += inc.numLandmarks() > 0 && inc.landmarksRelaxed() ? 1 : 0;
      AStarPlanner fresh(o);  // prepared from scratch on the same grid
      const int queries = step % 10 == 9 ? 8 : 3;  // a stable stretch: the refresh rule runs
      for (int q = 0; q < queries; ++q) {
        // Goals on safe cells mostly (random cells are mostly unsafe).
        Point2 s{0, 0}, t{0, 0};
        for (int tries = 0; tries < 50; ++tries) {
          s = {g.cellCentreX(static_cast<int>(u(rng) * g.width)), g.cellCentreY(static_cast<int>(u(rng) * g.height))};
          if (inc.traversable(grid.atWorld(s.x, s.y))) break;
        }
        for (int tries = 0; tries < 50; ++tries) {
          t = {g.cellCentreX(static_cast<int>(u(rng) * g.width)), g.cellCentreY(static_cast<int>(u(rng) * g.height))};
          if (inc.traversable(grid.atWorld(t.x, t.y))) break;
        }
        const PlanResult ri = inc.plan(grid, s, t);
        const PlanResult rf = fresh.plan(grid, s, t);
        ASSERT_EQ(ri.error, rf.error) << "trial " << trial << " step " << step << ": " << ri.message << " / "
                                      << rf.message;
        if (rf.found()) {
          EXPECT_NEAR(ri.cost, rf.cost, 1e-9) << "trial " << trial << " step " << step;
          ++found;
        } else if (rf.error == PlanError::kNoPath) {
          ++not_found;
        }
        if (q == 0 && ri.error != PlanError::kStartNotSafe && ri.error != PlanError::kStartOutsideMap) {
          const CostField fi = inc.costField(grid, s), ff = fresh.costField(grid, s);
          ASSERT_EQ(fi.cost.size(), ff.cost.size());
          for (size_t i = 0; i < fi.cost.size(); ++i) ASSERT_EQ(fi.cost[i], ff.cost[i]) << "cell " << i;
          ++compared_fields;
        }
      }
    }
    // One full preparation, then only the changed boxes.
    EXPECT_EQ(inc.preparations(), 1u) << "trial " << trial;
    EXPECT_GE(inc.incrementalPreparations(), 20u) << "trial " << trial;
    refreshes += inc.landmarkRefreshes();
    if (o.landmark_refresh_plans == 0) {
      EXPECT_EQ(inc.landmarkRefreshes(), 0u);
    }
  }
  EXPECT_GT(found, 400);
  EXPECT_GT(not_found, 20);
  EXPECT_GT(compared_fields, 300);
  EXPECT_GT(refreshes, 5u);
  EXPECT_GT(relaxed_seen, 50u);
  EXPECT_GT(with_landmarks, 30u);  // relaxed landmarks in use
}

TEST(IncrementalPrepare, ReconnectingRevealDropsLandmarksUntilStable) {
  // A corridor 10 m x 2 m cut by an unknown band: the landmarks all lie left of it.
  const GridGeometry g{200, 40, 0.05, 0.0, 0.0};
  std::vector<int8_t> v(g.size(), 0);
  for (int y = 0; y < g.height; ++y)
    for (int x = 100; x <= 104; ++x) v[g.index(x, y)] = -1;
  ObstacleDistanceGrid grid;
  grid.build(g, v);
  AStarOptions o;
  o.max_time_s = 0.0;
  o.landmark_refresh_plans = 3;
  AStarPlanner inc(o);
  const Point2 a{0.5, 1.0}, b{9.5, 1.0};
  EXPECT_EQ(inc.plan(grid, a, b).error, PlanError::kNoPath);
  EXPECT_EQ(inc.numLandmarks(), 4);
  auto expectAsFresh = [&](const char* what) {
    AStarPlanner fresh(o);
    const PlanResult ri = inc.plan(grid, a, b), rf = fresh.plan(grid, a, b);
    EXPECT_EQ(ri.error, rf.error) << what;
    EXPECT_NEAR(ri.cost, rf.cost, 1e-9) << what;
    return ri;
  };
  // Revealed: the right half gets distances from every landmark: over budget, dropped.
  for (int y = 0; y < g.height; ++y)
    for (int x = 100; x <= 104; ++x) v[g.index(x, y)] = 0;
  grid.updateRegion(v, 100, 0, 104, g.height - 1);
  inc.prepare(grid);
  EXPECT_EQ(inc.landmarkDrops(), 1u);
  EXPECT_EQ(inc.numLandmarks(), 0);
  EXPECT_TRUE(inc.landmarksRelaxed());
  EXPECT_TRUE(expectAsFresh("dropped").found());
  EXPECT_EQ(inc.landmarkRefreshes(), 0u);
  // Stable for landmark_refresh_plans plans: searched again.
  expectAsFresh("stable 2");
  expectAsFresh("stable 3");
  EXPECT_EQ(inc.landmarkRefreshes(), 1u);
  EXPECT_EQ(inc.numLandmarks(), 4);
  EXPECT_FALSE(inc.landmarksRelaxed());
  const uint64_t searches = inc.landmarkSearches();
  // A block added: increases keep the landmarks (no search, no drop) and plans stay exact.
  for (int y = 0; y < 15; ++y)
    for (int x = 50; x <= 52; ++x) v[g.index(x, y)] = 100;
  grid.updateRegion(v, 50, 0, 52, 14);
  expectAsFresh("block");
  EXPECT_EQ(inc.numLandmarks(), 4);
  EXPECT_TRUE(inc.landmarksRelaxed());
  EXPECT_EQ(inc.landmarkSearches(), searches);
  EXPECT_EQ(inc.landmarkDrops(), 1u);
  EXPECT_EQ(inc.preparations(), 1u);
}

TEST(IncrementalPrepare, DistanceGridChangeHistory) {
  const GridGeometry g{40, 30, 0.05, 0.0, 0.0};
  std::vector<int8_t> v(g.size(), 0);
  ObstacleDistanceGrid grid;  // cap 1 m = 20 cells (+1): the written box is the edit +- 21 cells
  grid.build(g, v);
  int x0, y0, x1, y1;
  const uint64_t v0 = grid.version();
  EXPECT_TRUE(grid.changedSince(v0, &x0, &y0, &x1, &y1));
  EXPECT_GT(x0, x1);  // nothing changed
  v[g.index(5, 6)] = 100;
  grid.updateRegion(v, 5, 6, 5, 6);
  ASSERT_TRUE(grid.changedSince(v0, &x0, &y0, &x1, &y1));
  EXPECT_EQ(x0, 0);
  EXPECT_EQ(y0, 0);
  EXPECT_EQ(x1, 5 + 21);
  EXPECT_EQ(y1, 6 + 21);
  const uint64_t v1 = grid.version();
  v[g.index(38, 28)] = 100;
  grid.updateRegion(v, 38, 28, 38, 28);
  ASSERT_TRUE(grid.changedSince(v1, &x0, &y0, &x1, &y1));
  EXPECT_EQ(x0, 38 - 21);
  EXPECT_EQ(x1, 39);
  ASSERT_TRUE(grid.changedSince(v0, &x0, &y0, &x1, &y1));  // the union of both
  EXPECT_EQ(x0, 0);
  EXPECT_EQ(x1, 39);
  // Another grid's version, a version older than the history, a build(): unknown.
  ObstacleDistanceGrid other;
  other.build(g, v);
  EXPECT_FALSE(grid.changedSince(other.version(), &x0, &y0, &x1, &y1));
  for (size_t k = 0; k < ObstacleDistanceGrid::kHistory; ++k) grid.updateRegion(v, 1, 1, 1, 1);
  EXPECT_FALSE(grid.changedSince(v1, &x0, &y0, &x1, &y1));
  const uint64_t v2 = grid.version();
  grid.build(g, v);
  EXPECT_FALSE(grid.changedSince(v2, &x0, &y0, &x1, &y1));
  // The planner falls back to a full preparation when the history cannot tell.
  AStarPlanner p;
  p.prepare(grid);
  for (size_t k = 0; k <= ObstacleDistanceGrid::kHistory; ++k) grid.updateRegion(v, 1, 1, 1, 1);
  p.prepare(grid);
  EXPECT_EQ(p.preparations(), 2u);
  EXPECT_EQ(p.incrementalPreparations(), 0u);
  grid.updateRegion(v, 1, 1, 1, 1);
  p.prepare(grid);
  EXPECT_EQ(p.preparations(), 2u);
  EXPECT_EQ(p.incrementalPreparations(), 1u);
  p.prepare(other);  // another grid: full
  EXPECT_EQ(p.preparations(), 3u);
}

TEST(Landmarks, PlacedOverTheLargestComponent) {
  // The first safe cell (row-major) lies in a small closed pocket; the rest is a serpentine.
  const GridGeometry g{120, 60, 0.05, 0.0, 0.0};
  std::vector<int8_t> v(g.size(), 0);
  auto wall = [&](int x0, int y0, int x1, int y1) {
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) v[g.index(x, y)] = 100;
  };
  wall(9, 0, 9, 9);
  wall(0, 9, 9, 9);
  wall(0, 20, 100, 20);
  wall(20, 40, 119, 40);
  ObstacleDistanceGrid grid;
  grid.build(g, v);
  AStarOptions o;
  o.max_time_s = 0.0;
  AStarPlanner alt(o);
  o.landmarks = 0;
  AStarPlanner octile(o);
  const Point2 s{g.cellCentreX(110), g.cellCentreY(5)}, t{g.cellCentreX(5), g.cellCentreY(55)};
  const PlanResult ra = alt.plan(grid, s, t), ro = octile.plan(grid, s, t);
  ASSERT_TRUE(ra.found());
  ASSERT_TRUE(ro.found());
  EXPECT_NEAR(ra.cost, ro.cost, 1e-9);
  // Landmarks in the pocket would leave the octile search (the same expansions).
  EXPECT_LT(ra.expansions, ro.expansions * 3 / 4) << ra.expansions << " vs " << ro.expansions;
  // The pocket is still planned in (octile there, pruned from the serpentine).
  const PlanResult rp = alt.plan(grid, {g.cellCentreX(1), g.cellCentreY(1)}, {g.cellCentreX(5), g.cellCentreY(5)});
  EXPECT_TRUE(rp.found());
  EXPECT_EQ(alt.plan(grid, {g.cellCentreX(1), g.cellCentreY(1)}, t).error, PlanError::kNoPath);
}

// ObstacleDistanceGrid: exact against brute force, unknown handling, capped incremental update.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "mbot_planner/obstacle_distance_grid.h"

using namespace mbot_planner;
using mbot_common::GridGeometry;

namespace {

std::vector<int8_t> randomValues(std::mt19937& rng, const GridGeometry& g, double p_occ, double p_unknown) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<int8_t> v(g.size());
  for (auto& c : v) {
    const double r = u(rng);
    c = r < p_occ ? 100 : (r < p_occ + p_unknown ? -1 : 0);
  }
  return v;
}

double bruteForce(const GridGeometry& g, const std::vector<int8_t>& v, int cx, int cy, bool unknown_obstacle) {
  double best = std::numeric_limits<double>::infinity();
  for (int y = 0; y < g.height; ++y) {
    for (int x = 0; x < g.width; ++x) {
      const int8_t c = v[g.index(x, y)];
      const bool obst = c < 0 ? unknown_obstacle : c >= 50;
      if (obst) best = std::min(best, std::hypot(x - cx, y - cy) * g.resolution);
    }
  }
  return best;
}

}  // namespace

TEST(DistanceTransform1d, MatchesDefinition) {
  std::mt19937 rng(3);
  std::uniform_int_distribution<int> u(0, 4);
  for (int trial = 0; trial < 50; ++trial) {
    const int n = 1 + trial % 23;
    std::vector<double> f(n), d(n), z(n + 1);
    std::vector<int> v(n);
    for (auto& x : f) x = u(rng) == 0 ? 0.0 : 1e20;
    distanceTransform1d(f.data(), n, d.data(), v.data(), z.data());
    for (int q = 0; q < n; ++q) {
      double best = 1e20;
      for (int p = 0; p < n; ++p) {
        if (f[p] < 1e20) best = std::min(best, (q - p) * (q - p) + f[p]);
      }
      EXPECT_DOUBLE_EQ(d[q], best) << "n " << n << " q " << q;
    }
  }
}

TEST(ObstacleDistanceGrid, ExactAgainstBruteForceOnRandomGrids) {
  std::mt19937 rng(42);
  const double densities[] = {0.002, 0.02, 0.1, 0.4};
  int checked = 0;
  for (int trial = 0; trial < 24; ++trial) {
    GridGeometry g;
    g.width = 7 + trial * 3 % 41;
    g.height = 5 + trial * 7 % 37;
    g.resolution = trial % 2 ? 0.05 : 0.01;
    g.origin_x = -1.0;
    g.origin_y = 0.5;
    const bool unknown_obstacle = trial % 3 != 0;
    const auto values = randomValues(rng, g, densities[trial % 4], 0.05);
    ObstacleDistanceGridOptions o;
    o.unknown_is_obstacle = unknown_obstacle;
    o.distance_cap = 0.0;  // no cap: exact everywhere
    ObstacleDistanceGrid grid(o);
    grid.build(g, values);
    for (int y = 0; y < g.height; ++y) {
      for (int x = 0; x < g.width; ++x) {
        const double bf = bruteForce(g, values, x, y, unknown_obstacle);
        if (std::isinf(bf)) {
          EXPECT_TRUE(std::isinf(grid.at(x, y)));
        } else {
          ASSERT_NEAR(grid.at(x, y), bf, 1e-5 + 1e-6 * bf) << "trial " << trial << " cell " << x << "," << y;
        }
        ++checked;
      }
    }
  }
  EXPECT_GT(checked, 10000);
}

TEST(ObstacleDistanceGrid, UnknownCellsAreObstaclesByDefault) {
  GridGeometry g{5, 1, 0.1, 0.0, 0.0};
  const std::vector<int8_t> v{-1, 0, 0, 0, 0};
  ObstacleDistanceGrid a;  // default: unknown = obstacle
  a.build(g, v);
  EXPECT_FLOAT_EQ(a.at(0, 0), 0.0f);
  EXPECT_NEAR(a.at(4, 0), 0.4, 1e-6);
  ObstacleDistanceGridOptions o;
  o.unknown_is_obstacle = false;
  o.distance_cap = 0.0;  // no cap: no obstacle at all is +inf
  ObstacleDistanceGrid b(o);
  b.build(g, v);
  EXPECT_TRUE(std::isinf(b.at(4, 0)));
  // Threshold: 49 is free, 50 occupied.
  ObstacleDistanceGrid c;
  c.build(g, {0, 49, 0, 50, 0});
  EXPECT_NEAR(c.at(0, 0), 0.3, 1e-6);
  EXPECT_FLOAT_EQ(c.at(3, 0), 0.0f);
  EXPECT_FLOAT_EQ(c.at(-1, 0), 0.0f);  // outside is never safe
  EXPECT_FLOAT_EQ(c.atWorld(0.35, 0.05), 0.0f);
  EXPECT_NEAR(c.atWorld(0.05, 0.05), 0.3, 1e-6);
}

TEST(ObstacleDistanceGrid, DistanceCap) {
  // Default: capped at distance_cap (1 m); 0 = no cap.
  GridGeometry g{60, 1, 0.05, 0.0, 0.0};
  std::vector<int8_t> v(60, 0);
  v[0] = 100;
  ObstacleDistanceGrid capped;
  EXPECT_DOUBLE_EQ(capped.options().distance_cap, 1.0);
  capped.build(g, v);
  EXPECT_NEAR(capped.at(10, 0), 0.5, 1e-6);
  EXPECT_FLOAT_EQ(capped.at(40, 0), 1.0f);
  ObstacleDistanceGridOptions o;
  o.distance_cap = 0.0;
  ObstacleDistanceGrid exact(o);
  exact.build(g, v);
  EXPECT_NEAR(exact.at(40, 0), 2.0, 1e-6);
  EXPECT_TRUE(std::isinf(exact.options().cap()));
}

TEST(ObstacleDistanceGrid, RejectsBadInput) {
  ObstacleDistanceGrid g;
  EXPECT_THROW(g.build(GridGeometry{3, 3, 0.05, 0, 0}, std::vector<int8_t>(8, 0)), std::invalid_argument);
  ObstacleDistanceGridOptions o;
  o.occupied_threshold = 0;
  EXPECT_THROW(ObstacleDistanceGrid{o}, std::invalid_argument);
  o.occupied_threshold = 50;
  o.distance_cap = -1.0;
  EXPECT_THROW(ObstacleDistanceGrid{o}, std::invalid_argument);
}

TEST(ObstacleDistanceGrid, IncrementalUpdateEqualsRebuildWithCap) {
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> pick(0, 79);
  GridGeometry g{80, 70, 0.05, 0.0, 0.0};
  ObstacleDistanceGridOptions o;
  o.distance_cap = 0.4;
  auto values = randomValues(rng, g, 0.01, 0.0);
  ObstacleDistanceGrid inc(o);
  inc.build(g, values);
  for (int step = 0; step < 30; ++step) {
    // Change a random rectangle: add or remove obstacles.
    const int x0 = pick(rng), y0 = pick(rng) % 70;
    const int x1 = std::min(79, x0 + pick(rng) % 12), y1 = std::min(69, y0 + pick(rng) % 12);
    for (int y = y0; y <= y1; ++y) {
      for (int x = x0; x <= x1; ++x) values[g.index(x, y)] = (step % 2) ? 0 : ((x + y) % 3 == 0 ? 100 : 0);
    }
    inc.updateRegion(values, x0, y0, x1, y1);
    ObstacleDistanceGrid full(o);
    full.build(g, values);
    for (size_t i = 0; i < g.size(); ++i) ASSERT_FLOAT_EQ(inc.distances()[i], full.distances()[i]) << "step " << step;
  }
  // The cap holds and real distances below it are exact.
  for (float d : inc.distances()) EXPECT_LE(d, 0.4f);
}

#include <queue>

#include "mbot_planner/radix_heap.h"

TEST(RadixHeap, PopsInOrderLikeAPriorityQueue) {
  std::mt19937_64 rng(17);
  mbot_planner::RadixHeap h;
  std::priority_queue<uint64_t, std::vector<uint64_t>, std::greater<uint64_t>> ref;
  uint64_t last = 0;
  int popped = 0;
  for (int round = 0; round < 2000; ++round) {
    // Monotone use, as in A*: new keys are >= the last popped key.
    const int pushes = static_cast<int>(rng() % 4);
    for (int k = 0; k < pushes; ++k) {
      const uint64_t key = last + (rng() % (1ull << (rng() % 40)));
      EXPECT_EQ(h.push(key, k), key);
      ref.push(key);
    }
    if (!ref.empty() && rng() % 3 != 0) {
      const auto e = h.pop();
      EXPECT_EQ(e.first, ref.top());
      last = ref.top();
      ref.pop();
      ++popped;
    }
    ASSERT_EQ(h.size(), ref.size());
  }
  EXPECT_GT(popped, 500);
  // A key below the last popped one is raised to it.
  EXPECT_EQ(h.push(0, 1), h.lastKey());
}

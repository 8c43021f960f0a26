// Benchmark (not a test): frontier update, incremental vs full, on a 20 m x 20 m map at 0.05 m
// changing as a robot explores a maze (each step reveals a disc of lidar range around the
// robot, as a map update does), and one decision cycle (frontier update + goal cells + target
// choice with planned path costs). Prints medians and p99. Usage: bench_explore [--steps N]
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "mbot_explore/frontier_finder.h"
#include "mbot_explore/frontier_goals.h"
#include "mbot_explore/target_selector.h"
#include "mbot_planner/astar_planner.h"
#include "mbot_planner/obstacle_distance_grid.h"

using namespace mbot_explore;
using Clock = std::chrono::steady_clock;

namespace {
double ms(Clock::time_point a, Clock::time_point b) { return std::chrono::duration<double, std::milli>(b - a).count(); }

struct Stats {
  double median, p99;
};
Stats stats(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  if (v.empty()) return {0, 0};
  return {v[v.size() / 2], v[std::min(v.size() - 1, static_cast<size_t>(0.99 * v.size()))]};
}

// A maze of `cells` x `cells` corridors (cell size s metres, walls 0.05 m) by randomized DFS.
std::vector<int8_t> maze(const mbot_common::GridGeometry& g, int cells, double s, unsigned seed) {
  std::vector<int8_t> w(g.size(), 0);
  const int k = static_cast<int>(std::lround(s / g.resolution));
  auto wall = [&](int x0, int y0, int x1, int y1) {
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x)
        if (g.inside(x, y)) w[g.index(x, y)] = 100;
  };
  std::vector<int> right(cells * cells, 1), up(cells * cells, 1), seen(cells * cells, 0);
  std::mt19937 rng(seed);
  std::vector<int> st{0};
  seen[0] = 1;
  while (!st.empty()) {
    const int c = st.back(), cx = c % cells, cy = c / cells;
    std::vector<int> nb;
    if (cx + 1 < cells && !seen[c + 1]) nb.push_back(c + 1);
    if (cx > 0 && !seen[c - 1]) nb.push_back(c - 1);
    if (cy + 1 < cells && !seen[c + cells]) nb.push_back(c + cells);
    if (cy > 0 && !seen[c - cells]) nb.push_back(c - cells);
    if (nb.empty()) {
      st.pop_back();
      continue;
    }
    const int n = nb[rng() % nb.size()];
    if (n == c + 1) right[c] = 0;
    if (n == c - 1) right[n] = 0;
    if (n == c + cells) up[c] = 0;
    if (n == c - cells) up[n] = 0;
    seen[n] = 1;
    st.push_back(n);
  }
  for (int cy = 0; cy < cells; ++cy)
    for (int cx = 0; cx < cells; ++cx) {
      const int c = cy * cells + cx;
      if (right[c]) wall((cx + 1) * k, cy * k, (cx + 1) * k, (cy + 1) * k);
      if (up[c]) wall(cx * k, (cy + 1) * k, (cx + 1) * k, (cy + 1) * k);
    }
  wall(0, 0, g.width - 1, 0);
  wall(0, 0, 0, g.height - 1);
  wall(0, g.height - 1, g.width - 1, g.height - 1);
  wall(g.width - 1, 0, g.width - 1, g.height - 1);
  return w;
}

// Reveal the world within `range` of (px, py) by ray casting (walls stop rays); returns the box.
CellBox reveal(const mbot_common::GridGeometry& g, const std::vector<int8_t>& world, std::vector<int8_t>* map,
               double px, double py, double range) {
  CellBox box{g.width, g.height, -1, -1};
  const int rays = 360;
  for (int r = 0; r < rays; ++r) {
    const double a = 2.0 * M_PI * r / rays;
    for (double d = 0.0; d <= range; d += g.resolution * 0.5) {
      int cx, cy;
      if (!g.worldToCell(px + d * std::cos(a), py + d * std::sin(a), &cx, &cy)) break;
      const size_t i = g.index(cx, cy);
      if ((*map)[i] != world[i]) {
        (*map)[i] = world[i];
        box.x0 = std::min(box.x0, cx);
        box.y0 = std::min(box.y0, cy);
        box.x1 = std::max(box.x1, cx);
        box.y1 = std::max(box.y1, cy);
      }
      if (world[i] >= 50) break;
    }
  }
  return box;
}
}  // namespace

int main(int argc, char** argv) {
  int steps = 300;
  for (int i = 1; i + 1 < argc; ++i)
    if (!std::strcmp(argv[i], "--steps")) steps = std::atoi(argv[i + 1]);
  mbot_common::GridGeometry g;
  g.width = g.height = 400;
  g.resolution = 0.05;
  const auto world = maze(g, 20, 1.0, 1);
  std::vector<int8_t> map(g.size(), -1);

  FrontierFinder inc, full;
  mbot_planner::ObstacleDistanceGridOptions dopt;  // the node's: capped, incremental
  mbot_planner::ObstacleDistanceGrid dist(dopt);
  mbot_planner::AStarOptions aopt;
  aopt.max_time_s = 0.0;
  aopt.landmarks = 0;  // the node's cost queries: no per-map landmark preparation
  mbot_planner::AStarPlanner planner(aopt);
  FrontierGoalFinder goals;
  UnknownAreaCounter gain;
  TargetSelector selector;
  // The robot walks the maze's corridor cells in DFS order (cell centres), revealing as it goes.
  std::vector<std::pair<double, double>> route;
  {
    const int cells = 20;
    std::vector<int> seen(cells * cells, 0);
    std::vector<int> st{0};
    seen[0] = 1;
    while (!st.empty() && static_cast<int>(route.size()) < steps) {
      const int c = st.back();
      route.push_back({(c % cells + 0.5) * 1.0, (c / cells + 0.5) * 1.0});
      int next = -1;
      const int cx = c % cells, cy = c / cells;
      const int cand[4] = {cx + 1 < cells ? c + 1 : -1, cx > 0 ? c - 1 : -1, cy + 1 < cells ? c + cells : -1,
                           cy > 0 ? c - cells : -1};
      for (int n : cand) {
        if (n < 0 || seen[n]) continue;
        // Connected when the segment between the two centres has no wall.
        const double ax = (cx + 0.5), ay = (cy + 0.5), bx = (n % cells + 0.5), by = (n / cells + 0.5);
        bool open = true;
        for (double t = 0; t <= 1.0; t += 0.01) {
          int qx, qy;
          g.worldToCell(ax + t * (bx - ax), ay + t * (by - ay), &qx, &qy);
          if (world[g.index(qx, qy)] >= 50) open = false;
        }
        if (open) {
          next = n;
          break;
        }
      }
      if (next < 0) {
        st.pop_back();
      } else {
        seen[next] = 1;
        st.push_back(next);
      }
    }
  }
  std::vector<double> t_inc, t_full, t_cycle, t_dist;
  std::vector<double> n_frontiers;
  reveal(g, world, &map, route[0].first, route[0].second, 3.0);
  inc.compute(g, map);
  dist.build(g, map);
  // The disc counter only serves gain_rays 0; the default gain is ray-cast in find().
  const bool disc_gain = goals.options().gain_rays == 0;
  if (disc_gain) gain.compute(g, map);
  size_t mismatches = 0;
  for (size_t s = 1; s < route.size(); ++s) {
    const CellBox box = reveal(g, world, &map, route[s].first, route[s].second, 3.0);
    if (box.empty()) continue;
    auto a = Clock::now();
    full.compute(g, map);
    auto b = Clock::now();
    t_full.push_back(ms(a, b));
    // The decision cycle: distance grid update, frontier update, gain, goals, costs, choice.
    a = Clock::now();
    dist.updateRegion(map, box.x0, box.y0, box.x1, box.y1);
    auto c = Clock::now();
    inc.update(map, box);
    auto d = Clock::now();
    if (disc_gain) gain.update(map, box);
    std::vector<Candidate> cands;
    for (const Frontier* f : inc.frontiers())
      cands.push_back(goals.find(*f, inc, map, dist, disc_gain ? &gain : nullptr));
    const mbot_planner::Point2 start{route[s].first, route[s].second};
    planner.prepare(dist);  // incremental: the changed box only
    const mbot_planner::CostField field = planner.costField(dist, start);
    auto cost = [&](double x, double y) { return field.at(x, y); };
    selector.decide(static_cast<double>(s), start.x, start.y, cands, cost);
    auto e = Clock::now();
    t_dist.push_back(ms(a, c));
    t_inc.push_back(ms(c, d));
    t_cycle.push_back(ms(a, e));
    n_frontiers.push_back(static_cast<double>(inc.count()));
    if (inc.count() != full.count()) ++mismatches;
  }
  const Stats si = stats(t_inc), sf = stats(t_full), sc = stats(t_cycle), sd = stats(t_dist);
  const Stats nf = stats(n_frontiers);
  std::printf("map 20 m x 20 m at 0.05 m (400 x 400), maze 20 x 20 cells of 1 m, %zu map updates (lidar 3 m)\n",
              t_full.size());
  std::printf("| measurement | median [ms] | p99 [ms] |\n|---|---|---|\n");
  std::printf("| frontiers: full compute | %.3f | %.3f |\n", sf.median, sf.p99);
  std::printf("| frontiers: incremental update | %.3f | %.3f |\n", si.median, si.p99);
  std::printf("| distance grid update (changed box) | %.3f | %.3f |\n", sd.median, sd.p99);
  std::printf("| decision cycle (distance grid + frontiers + gain + goals + planner cost field + choice) | %.3f | %.3f |\n",
              sc.median, sc.p99);
  std::printf("frontiers per update: median %.0f, p99 %.0f; incremental != full group count: %zu\n", nf.median,
              nf.p99, mismatches);
  return mismatches == 0 ? 0 : 1;
}

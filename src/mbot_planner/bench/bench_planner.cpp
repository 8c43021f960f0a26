// Plan-time benchmark (not a test): our A* on the obstacle-distance grid vs MRPT's
// PlannerSimple2D (obstacle growing + wavefront) on the same generated mazes and queries.
//   bench_planner [--min-time S]
// Mazes: square, 0.6 m corridors, 0.05 m walls, 0.05 m cells; sizes 3 m (the course's maze),
// 5 m, 20 m, 50 m. Queries: corner to opposite corner and random cell centres (fixed seed).
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <deque>
#include <random>
#include <string>
#include <vector>

#include <mrpt/maps/COccupancyGridMap2D.h>
#include <mrpt/nav/planners/PlannerSimple2D.h>

#include "mbot_planner/astar_planner.h"
#include "mbot_planner/obstacle_distance_grid.h"

namespace mp = mbot_planner;
using Clock = std::chrono::steady_clock;

namespace {

struct Maze {
  mbot_common::GridGeometry geom;
  std::vector<int8_t> values;
  int cells = 0;           // maze cells per side
  double pitch = 0.6;      // [m]
  mp::Point2 cellCentre(int c, int r) const { return {(c + 0.5) * pitch + 0.05, (r + 0.5) * pitch + 0.05}; }
};

// A perfect maze (depth-first spanning tree) plus a few loops, walls one cell thick.
Maze makeMaze(double side_m, uint32_t seed) {
  Maze m;
  const double res = 0.05;
  m.cells = std::max(2, static_cast<int>(std::lround(side_m / m.pitch)));
  const int pc = static_cast<int>(std::lround(m.pitch / res));  // 12 cells per maze cell
  const int n = m.cells * pc + 1;
  m.geom = {n + 2, n + 2, res, 0.0, 0.0};
  m.values.assign(m.geom.size(), 0);
  auto wall = [&](int x0, int y0, int x1, int y1) {
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) m.values[m.geom.index(x + 1, y + 1)] = 100;
  };
  const int N = m.cells;
  std::vector<char> east(N * N, 1), north(N * N, 1), seen(N * N, 0);
  std::mt19937 rng(seed);
  std::vector<std::pair<int, int>> stack{{0, 0}};
  seen[0] = 1;
  while (!stack.empty()) {
    auto [c, r] = stack.back();
    int dirs[4], k = 0;
    if (c + 1 < N && !seen[(c + 1) * N + r]) dirs[k++] = 0;
    if (c > 0 && !seen[(c - 1) * N + r]) dirs[k++] = 1;
    if (r + 1 < N && !seen[c * N + r + 1]) dirs[k++] = 2;
    if (r > 0 && !seen[c * N + r - 1]) dirs[k++] = 3;
    if (k == 0) {
      stack.pop_back();
      continue;
    }
    const int d = dirs[rng() % k];
    int nc = c, nr = r;
    if (d == 0) east[c * N + r] = 0, nc = c + 1;
    if (d == 1) east[(c - 1) * N + r] = 0, nc = c - 1;
    if (d == 2) north[c * N + r] = 0, nr = r + 1;
    if (d == 3) north[c * N + r - 1] = 0, nr = r - 1;
    seen[nc * N + nr] = 1;
    stack.emplace_back(nc, nr);
  }
  for (int k = 0; k < N * N / 8; ++k) east[rng() % (N * N)] = 0;  // loops
  wall(0, 0, n - 1, 0);
  wall(0, n - 1, n - 1, n - 1);
  wall(0, 0, 0, n - 1);
  wall(n - 1, 0, n - 1, n - 1);
  for (int c = 0; c < N; ++c) {
    for (int r = 0; r < N; ++r) {
      if (c + 1 < N && east[c * N + r]) wall((c + 1) * pc, r * pc, (c + 1) * pc, (r + 1) * pc);
      if (r + 1 < N && north[c * N + r]) wall(c * pc, (r + 1) * pc, (c + 1) * pc, (r + 1) * pc);
    }
  }
  return m;
}

template <typename F>
double timeUs(F&& f, double min_time_s, int* reps) {
  int n = 0;
  const auto t0 = Clock::now();
  double el = 0.0;
  do {
    f();
    ++n;
    el = std::chrono::duration<double>(Clock::now() - t0).count();
  } while (el < min_time_s && n < 100000);
  *reps = n;
  return el / n * 1e6;
}

}  // namespace

int main(int argc, char** argv) {
  double min_time = 0.3;
  for (int i = 1; i < argc; ++i) {
    if (std::string(argv[i]) == "--min-time" && i + 1 < argc) min_time = std::atof(argv[++i]);
  }
  const double radius = 0.1;
  const double sizes[] = {3.0, 5.0, 20.0, 50.0};
  std::printf("Plan time per query (mean over queries; each query repeated for >= %.2f s).\n", min_time);
  std::printf("ours: A* (8-connected, clearance cost, ALT heuristic with 4 landmarks, simplification) on a prebuilt\n");
  std::printf("obstacle-distance grid; once per map: EDT = the distance grid, prep = move masks, costs and landmark\n");
  std::printf("Dijkstras. no clearance cost: cost_factor 0 (the shortest safe path, what MRPT computes); octile only:\n");
  std::printf("landmarks 0. MRPT: PlannerSimple2D::computePath (grows obstacles by the radius and runs a wavefront on\n");
  std::printf("every call; it has no per-map state to keep). Robot radius %.2f m.\n\n", radius);
  std::printf("| maze | grid | queries | EDT [ms] | prep [ms] | ours [ms] | ours, no clearance cost [ms] | ours, octile only [ms] | MRPT [ms] | MRPT/ours | MRPT/ours no cost | MRPT/ours octile | expansions | length ours / MRPT |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  for (double side : sizes) {
    const Maze m = makeMaze(side, 1234u + static_cast<uint32_t>(side));
    std::fprintf(stderr, "maze %.0f m: %dx%d cells ...\n", side, m.geom.width, m.geom.height);
    // Queries: opposite corners, then random maze cells.
    std::vector<std::pair<mp::Point2, mp::Point2>> queries{{m.cellCentre(0, 0), m.cellCentre(m.cells - 1, m.cells - 1)}};
    std::mt19937 rng(99);
    for (int k = 0; k < 4; ++k) {
      queries.push_back({m.cellCentre(rng() % m.cells, rng() % m.cells), m.cellCentre(rng() % m.cells, rng() % m.cells)});
    }
    mp::ObstacleDistanceGridOptions go;
    go.distance_cap = 0.0;  // exact distances everywhere
    mp::ObstacleDistanceGrid grid(go);
    int reps = 0;
    const double edt_us = timeUs([&] { grid.build(m.geom, m.values); }, min_time, &reps);
    mp::AStarOptions ao;
    ao.robot_radius = radius;
    ao.max_time_s = 0.0;  // no wall-clock budget: every query runs to the end
    mp::AStarPlanner planner(ao);
    mp::AStarOptions ao0 = ao;
    ao0.cost_factor = 0.0;  // shortest safe path: the problem MRPT's planner solves
    mp::AStarPlanner planner0(ao0);
    mp::AStarOptions aoo = ao;
    aoo.landmarks = 0;  // octile heuristic only
    mp::AStarPlanner planner_octile(aoo);
    // Per-map preprocessing: move masks, costs, landmark Dijkstras (once per map version).
    const auto tp = Clock::now();
    planner.prepare(grid);
    const double prep_us = std::chrono::duration<double, std::micro>(Clock::now() - tp).count();
    planner0.prepare(grid);
    planner_octile.prepare(grid);
    // MRPT grid: same cells. MRPT cells hold the probability of being free (1 free, 0 occupied).
    mrpt::maps::COccupancyGridMap2D mg;
    mg.setSize(static_cast<float>(m.geom.origin_x), static_cast<float>(m.geom.origin_x + m.geom.width * m.geom.resolution),
               static_cast<float>(m.geom.origin_y), static_cast<float>(m.geom.origin_y + m.geom.height * m.geom.resolution),
               static_cast<float>(m.geom.resolution), 1.0f);
    if (static_cast<int>(mg.getSizeX()) != m.geom.width || static_cast<int>(mg.getSizeY()) != m.geom.height) {
      std::fprintf(stderr, "MRPT grid size mismatch (%u x %u)\n", mg.getSizeX(), mg.getSizeY());
      return 1;
    }
    for (int y = 0; y < m.geom.height; ++y)
      for (int x = 0; x < m.geom.width; ++x) mg.setCell(x, y, m.values[m.geom.index(x, y)] >= 50 ? 0.0f : 1.0f);
    mrpt::nav::PlannerSimple2D mrpt_planner;
    mrpt_planner.robotRadius = static_cast<float>(radius);
    mrpt_planner.minStepInReturnedPath = 0.05f;

    double ours = 0.0, ours0 = 0.0, oursoct = 0.0, theirs = 0.0, len_ours = 0.0, len_theirs = 0.0;
    long expansions = 0;
    int ok = 0;
    for (const auto& q : queries) {
      mp::PlanResult r;
      ours += timeUs([&] { r = planner.plan(grid, q.first, q.second); }, min_time, &reps);
      mp::PlanResult r0;
      ours0 += timeUs([&] { r0 = planner0.plan(grid, q.first, q.second); }, min_time, &reps);
      oursoct += timeUs([&] { r0 = planner_octile.plan(grid, q.first, q.second); }, min_time, &reps);
      std::deque<mrpt::math::TPoint2D> path;
      bool not_found = true;
      theirs += timeUs([&] {
        path.clear();
        mrpt_planner.computePath(mg, mrpt::poses::CPose2D(q.first.x, q.first.y, 0), mrpt::poses::CPose2D(q.second.x, q.second.y, 0),
                                 path, not_found);
      }, min_time, &reps);
      if (!r.found() || not_found) {
        std::fprintf(stderr, "  query (%.2f, %.2f) -> (%.2f, %.2f): ours %s, MRPT %s\n", q.first.x, q.first.y, q.second.x,
                     q.second.y, r.found() ? "found" : mp::planErrorName(r.error), not_found ? "not found" : "found");
        continue;
      }
      ++ok;
      expansions += r.expansions;
      len_ours += r.length_m;
      double l = 0.0;
      for (size_t i = 1; i < path.size(); ++i) l += std::hypot(path[i].x - path[i - 1].x, path[i].y - path[i - 1].y);
      len_theirs += l;
    }
    const double nq = static_cast<double>(queries.size());
    const double o = ours / nq / 1e3, o0 = ours0 / nq / 1e3, oo = oursoct / nq / 1e3, t = theirs / nq / 1e3;
    const double e = edt_us / 1e3, pp = prep_us / 1e3;
    std::printf("| %.0f m | %dx%d | %d/%zu | %.3f | %.3f | %.3f | %.3f | %.3f | %.3f | **%.1fx** | %.1fx | %.1fx | %ld | %.2f / %.2f m |\n",
                side, m.geom.width, m.geom.height, ok, queries.size(), e, pp, o, o0, oo, t, t / o, t / o0, t / oo,
                ok ? expansions / ok : 0, ok ? len_ours / ok : 0.0, ok ? len_theirs / ok : 0.0);
    std::fflush(stdout);
  }
  std::printf("\nqueries found by both / total; length = mean path length of the queries found by both.\n");
  return 0;
}

// Plan-time benchmark (not a test): our A* on the obstacle-distance grid vs MRPT's
// PlannerSimple2D (obstacle growing + wavefront) on the same generated mazes and queries.
//   bench_planner [--min-time S]
// Mazes: square, 0.6 m corridors, 0.05 m walls, 0.05 m cells; sizes 3 m (the course's maze),
// 5 m, 20 m, 50 m. Queries: corner to opposite corner and random cell centres (fixed seed).
#include <algorithm>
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

struct Patch {
  int x0, y0, x1, y1;
  std::vector<int8_t> values;  // the patch's new values, row-major
};

// The changing-map sequence, as SLAM produces it while exploring: the maze starts with 1 m x 1 m
// patches unknown (as many as cycles, random); each cycle either reveals one (its true cells, mostly
// free: cells get cheaper) or adds / removes a 0.3 m obstacle box in a random 1 m patch (an
// object seen, then seen gone).
// Queries: per cycle a pair of random maze cells connected on the map after that cycle's edit
// (up to 50 tries; the planner plans within the known part of the map, as an explorer does).
std::vector<Patch> makeEdits(const Maze& m, int cycles, uint32_t seed, double radius, std::vector<int8_t>* initial,
                             std::vector<std::pair<mp::Point2, mp::Point2>>* queries) {
  const size_t n_hidden = static_cast<size_t>(cycles);  // half of them revealed during the run
  const mbot_common::GridGeometry& g = m.geom;
  const int p = 20;  // 1 m at 0.05 m
  std::mt19937 rng(seed);
  *initial = m.values;
  std::vector<std::pair<int, int>> hidden;
  for (int py = 0; py + p <= g.height; py += p)
    for (int px = 0; px + p <= g.width; px += p)
      hidden.emplace_back(px, py);
  std::shuffle(hidden.begin(), hidden.end(), rng);
  if (hidden.size() > n_hidden) hidden.resize(n_hidden);
  for (const auto& h : hidden)
    for (int y = h.second; y < h.second + p; ++y)
      for (int x = h.first; x < h.first + p; ++x) (*initial)[g.index(x, y)] = -1;
  std::vector<Patch> edits;
  std::vector<int8_t> cur = *initial;
  std::vector<Patch> boxes;  // obstacle boxes added and not yet removed
  size_t next_hidden = 0;
  mp::ObstacleDistanceGrid ref_grid;
  ref_grid.build(g, cur);
  mp::AStarOptions ro;
  ro.robot_radius = radius;
  ro.max_time_s = 0.0;
  ro.landmarks = 0;
  ro.simplify = false;
  mp::AStarPlanner ref(ro);
  for (int c = 0; c < cycles; ++c) {
    Patch e;
    if (c % 2 == 0 && next_hidden < hidden.size()) {
      const auto h = hidden[next_hidden++];
      e = {h.first, h.second, h.first + p - 1, h.second + p - 1, {}};
      for (int y = e.y0; y <= e.y1; ++y)
        for (int x = e.x0; x <= e.x1; ++x) e.values.push_back(m.values[g.index(x, y)]);
    } else if (c % 4 == 1 || boxes.empty()) {
      const int x0 = static_cast<int>(rng() % (g.width - 6)), y0 = static_cast<int>(rng() % (g.height - 6));
      e = {x0, y0, x0 + 5, y0 + 5, std::vector<int8_t>(36, 100)};
      Patch undo{x0, y0, x0 + 5, y0 + 5, {}};
      for (int y = y0; y <= y0 + 5; ++y)
        for (int x = x0; x <= x0 + 5; ++x) undo.values.push_back(cur[g.index(x, y)]);
      boxes.push_back(undo);
    } else {
      e = boxes.back();
      boxes.pop_back();
    }
    size_t k = 0;
    for (int y = e.y0; y <= e.y1; ++y)
      for (int x = e.x0; x <= e.x1; ++x) cur[g.index(x, y)] = e.values[k++];
    ref_grid.updateRegion(cur, e.x0, e.y0, e.x1, e.y1);
    std::pair<mp::Point2, mp::Point2> q;
    for (int t = 0; t < 50; ++t) {
      q = {m.cellCentre(rng() % m.cells, rng() % m.cells), m.cellCentre(rng() % m.cells, rng() % m.cells)};
      if (ref.plan(ref_grid, q.first, q.second).found()) break;
    }
    queries->push_back(q);
    edits.push_back(std::move(e));
  }
  return edits;
}

void applyPatch(const mbot_common::GridGeometry& g, const Patch& e, std::vector<int8_t>* v) {
  size_t k = 0;
  for (int y = e.y0; y <= e.y1; ++y)
    for (int x = e.x0; x <= e.x1; ++x) (*v)[g.index(x, y)] = e.values[k++];
}

void setMrptCells(mrpt::maps::COccupancyGridMap2D* mg, const mbot_common::GridGeometry& g,
                  const std::vector<int8_t>& v, int x0, int y0, int x1, int y1) {
  // MRPT cells hold the probability of being free; unknown counts as an obstacle for both.
  for (int y = y0; y <= y1; ++y)
    for (int x = x0; x <= x1; ++x) {
      const int8_t c = v[g.index(x, y)];
      mg->setCell(x, y, (c < 0 || c >= 50) ? 0.0f : 1.0f);
    }
}

// One changing-map row: per cycle (edit, update, one query) ours vs MRPT on the same sequence.
// The variants run in lockstep (each cycle: ours, octile, from scratch, MRPT) so that a change of
// the machine's load affects all of them alike.
struct OursState {
  mp::ObstacleDistanceGrid grid;  // the node's default cap (1 m): updateRegion is local
  std::vector<int8_t> v;
  mp::AStarOptions o;
  mp::AStarPlanner planner;
  bool from_scratch;
  double upd_ms = 0.0, prep_ms = 0.0, plan_ms = 0.0;
  int found = 0, with_lm = 0, cycles = 0;
  long expansions = 0;
  OursState(const mbot_common::GridGeometry& g, const std::vector<int8_t>& initial, const mp::AStarOptions& opts,
            bool scratch)
      : v(initial), o(opts), planner(opts), from_scratch(scratch) {
    grid.build(g, v);
    planner.prepare(grid);
  }
  void cycle(const mbot_common::GridGeometry& g, const Patch& e, const std::pair<mp::Point2, mp::Point2>& q) {
    applyPatch(g, e, &v);
    const auto t0 = Clock::now();
    if (from_scratch) {
      grid.build(g, v);
      planner = mp::AStarPlanner(o);
    } else {
      grid.updateRegion(v, e.x0, e.y0, e.x1, e.y1);
    }
    const auto t1 = Clock::now();
    planner.prepare(grid);
    const auto t2 = Clock::now();
    const mp::PlanResult r = planner.plan(grid, q.first, q.second);
    const auto t3 = Clock::now();
    with_lm += planner.numLandmarks() > 0 ? 1 : 0;
    upd_ms += std::chrono::duration<double, std::milli>(t1 - t0).count();
    prep_ms += std::chrono::duration<double, std::milli>(t2 - t1).count();
    plan_ms += std::chrono::duration<double, std::milli>(t3 - t2).count();
    ++cycles;
    if (r.found()) ++found, expansions += r.expansions;
  }
  double total() const { return (upd_ms + prep_ms + plan_ms) / std::max(1, cycles); }
};

void changingMapRow(double side, int cycles, double radius) {
  const Maze m = makeMaze(side, 1234u + static_cast<uint32_t>(side));
  const mbot_common::GridGeometry& g = m.geom;
  std::vector<int8_t> initial;
  std::vector<std::pair<mp::Point2, mp::Point2>> queries;
  const std::vector<Patch> edits = makeEdits(m, cycles, 7u, radius, &initial, &queries);
  mp::AStarOptions ao;
  ao.robot_radius = radius;
  ao.max_time_s = 0.0;
  mp::AStarOptions aoo = ao;
  aoo.landmarks = 0;
  OursState ours(g, initial, ao, false), octile(g, initial, aoo, false), scratch(g, initial, ao, true);
  const int scratch_cycles = std::min(cycles, 10);  // build + full preparation: slow, fewer cycles
  // MRPT: the same edits on its grid, one computePath per cycle.
  mrpt::maps::COccupancyGridMap2D mg;
  mg.setSize(static_cast<float>(g.origin_x), static_cast<float>(g.origin_x + g.width * g.resolution),
             static_cast<float>(g.origin_y), static_cast<float>(g.origin_y + g.height * g.resolution),
             static_cast<float>(g.resolution), 1.0f);
  std::vector<int8_t> v = initial;
  setMrptCells(&mg, g, v, 0, 0, g.width - 1, g.height - 1);
  mrpt::nav::PlannerSimple2D mrpt_planner;
  mrpt_planner.robotRadius = static_cast<float>(radius);
  mrpt_planner.minStepInReturnedPath = 0.05f;
  double t_mrpt = 0.0;
  int f_mrpt = 0;
  for (int c = 0; c < cycles; ++c) {
    const Patch& e = edits[c];
    ours.cycle(g, e, queries[c]);
    octile.cycle(g, e, queries[c]);
    if (c < scratch_cycles) {
      scratch.cycle(g, e, queries[c]);
    } else {
      applyPatch(g, e, &scratch.v);
    }
    applyPatch(g, e, &v);
    const auto t0 = Clock::now();
    setMrptCells(&mg, g, v, e.x0, e.y0, e.x1, e.y1);
    std::deque<mrpt::math::TPoint2D> path;
    bool not_found = true;
    mrpt_planner.computePath(mg, mrpt::poses::CPose2D(queries[c].first.x, queries[c].first.y, 0),
                             mrpt::poses::CPose2D(queries[c].second.x, queries[c].second.y, 0), path, not_found);
    t_mrpt += std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
    if (!not_found) ++f_mrpt;
  }
  t_mrpt /= cycles;
  const double n = cycles;
  std::printf("| %.0f m | %dx%d | %d | %.3f | %.3f | %.3f | **%.3f** | %.3f | %.1f | %.3f | **%.1fx** | %.1fx | %d / %d / %d | %ld / %ld | %d |\n",
              side, g.width, g.height, cycles, ours.upd_ms / n, ours.prep_ms / n, ours.plan_ms / n, ours.total(),
              octile.total(), scratch.total(), t_mrpt, t_mrpt / ours.total(), t_mrpt / octile.total(), ours.found,
              octile.found, f_mrpt, ours.found ? ours.expansions / ours.found : 0,
              octile.found ? octile.expansions / octile.found : 0, ours.with_lm);
  std::fflush(stdout);
}

// costField from a corner of the maze: the whole field, and bounded at 10 m-equivalent.
void costFieldRow(double side, double radius, double min_time) {
  const Maze m = makeMaze(side, 1234u + static_cast<uint32_t>(side));
  mp::ObstacleDistanceGrid grid;
  grid.build(m.geom, m.values);
  mp::AStarOptions ao;
  ao.robot_radius = radius;
  ao.max_time_s = 0.0;
  mp::AStarPlanner planner(ao);
  planner.prepare(grid);
  const mp::Point2 start = m.cellCentre(0, 0);
  int reps = 0;
  mp::CostField f;
  const double full_us = timeUs([&] { f = planner.costField(grid, start); }, min_time, &reps);
  size_t reached = 0;
  for (float c : f.cost) reached += std::isfinite(c) ? 1 : 0;
  mp::CostField b;
  const double bounded_us = timeUs([&] { b = planner.costField(grid, start, 10.0); }, min_time, &reps);
  size_t reached_b = 0;
  for (float c : b.cost) reached_b += std::isfinite(c) ? 1 : 0;
  const mp::Point2 goal = m.cellCentre(m.cells - 1, m.cells - 1);
  mp::PlanResult r;
  const double plan_us = timeUs([&] { r = planner.plan(grid, start, goal); }, min_time, &reps);
  std::printf("| %.0f m | %dx%d | %.3f | %zu | %.3f | %zu | %.3f | %.6f / %.6f |\n", side, m.geom.width, m.geom.height,
              full_us / 1e3, reached, bounded_us / 1e3, reached_b, plan_us / 1e3, f.at(goal.x, goal.y), r.cost);
  std::fflush(stdout);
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

  std::printf("\nChanging map (per cycle: edit one patch as SLAM would -- reveal a 1 m x 1 m unknown patch, or add /\n");
  std::printf("remove a 0.3 m box --, update, plan one random query; ms per cycle, mean over the cycles). ours: distance\n");
  std::printf("grid updateRegion (cap 1 m, the node's default) + incremental prepare + plan (4 landmarks kept exact on\n");
  std::printf("the relaxed graph); octile: the same with landmarks 0; from scratch: build + full prepare + plan (the\n");
  std::printf("old behaviour, first 10 cycles); MRPT: set the patch's cells + PlannerSimple2D::computePath. All in\n");
  std::printf("lockstep: every cycle runs each variant once.\n\n");
  std::printf("| maze | grid | cycles | update [ms] | prep [ms] | plan [ms] | ours [ms] | ours octile [ms] | from scratch [ms] | MRPT [ms] | MRPT/ours | MRPT/octile | found ours / octile / MRPT | expansions ours / octile | cycles with landmarks |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  changingMapRow(20.0, 60, radius);
  changingMapRow(50.0, 30, radius);

  std::printf("\nCost field (AStarPlanner::costField from a corner; whole map, and bounded at max_cost 10) vs one plan\n");
  std::printf("corner to corner; the field's cost at the far corner equals the plan's cost.\n\n");
  std::printf("| maze | grid | costField [ms] | cells reached | costField max_cost 10 [ms] | cells reached | plan [ms] | field / plan cost at the far corner |\n");
  std::printf("|---|---|---|---|---|---|---|---|\n");
  costFieldRow(20.0, radius, min_time);
  return 0;
}

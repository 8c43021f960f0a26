#include "mbot_planner/astar_planner.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace mbot_planner {

using mbot_common::GridGeometry;

namespace {
// A minimal string builder (std::ostringstream costs a locale per plan).
struct MessageBuilder {
  std::string s;
  MessageBuilder& operator<<(const char* t) {
    s += t;
    return *this;
  }
  MessageBuilder& operator<<(double v) {
    char b[32];
    std::snprintf(b, sizeof(b), "%.3g", v);
    s += b;
    return *this;
  }
  MessageBuilder& operator<<(int v) {
    s += std::to_string(v);
    return *this;
  }
  const std::string& str() const { return s; }
};
}  // namespace

const char* planErrorName(PlanError e) {
  switch (e) {
    case PlanError::kNone: return "";
    case PlanError::kStartOutsideMap: return "StartOutsideMap";
    case PlanError::kGoalOutsideMap: return "GoalOutsideMap";
    case PlanError::kStartNotSafe: return "StartNotSafe";
    case PlanError::kGoalNotSafe: return "GoalNotSafe";
    case PlanError::kNoPath: return "NoPath";
    case PlanError::kTimeout: return "Timeout";
  }
  return "Unknown";
}

bool AStarOptions::valid(std::string* why) const {
  auto fail = [why](const char* s) {
    if (why) *why = s;
    return false;
  };
  if (!(robot_radius > 0.0 && robot_radius < 10.0)) return fail("robot_radius must be in (0, 10) m");
  if (!(safety_margin >= 0.0 && safety_margin < 10.0)) return fail("safety_margin must be in [0, 10) m");
  if (!(max_distance_with_cost >= 0.0 && max_distance_with_cost < 100.0))
    return fail("max_distance_with_cost must be in [0, 100) m");
  if (!(cost_factor >= 0.0 && cost_factor < 1e6)) return fail("cost_factor must be in [0, 1e6)");
  if (!(cost_exponent > 0.0 && cost_exponent <= 10.0)) return fail("cost_exponent must be in (0, 10]");
  if (max_expansions < 0) return fail("max_expansions must be >= 0 (0 = unlimited)");
  if (!(max_time_s >= 0.0 && std::isfinite(max_time_s))) return fail("max_time_s must be >= 0 s (0 = unlimited)");
  if (!(max_start_adjust >= 0.0 && max_start_adjust < 100.0)) return fail("max_start_adjust must be in [0, 100) m");
  if (!(max_goal_adjust >= 0.0 && max_goal_adjust < 100.0)) return fail("max_goal_adjust must be in [0, 100) m");
  if (!(shortcut_clearance >= 0.0 && shortcut_clearance < 100.0))
    return fail("shortcut_clearance must be in [0, 100) m");
  if (landmarks < 0 || landmarks > 16) return fail("landmarks must be in 0..16");
  if (landmark_refresh_plans < 0) return fail("landmark_refresh_plans must be >= 0 (0 = never)");
  return true;
}

double pathLength(const std::vector<Point2>& path) {
  double len = 0.0;
  for (size_t i = 1; i < path.size(); ++i) len += std::hypot(path[i].x - path[i - 1].x, path[i].y - path[i - 1].y);
  return len;
}

double segmentClearance(const ObstacleDistanceGrid& grid, const Point2& a, const Point2& b, double need) {
  const GridGeometry& g = grid.geometry();
  const double gx0 = (a.x - g.origin_x) / g.resolution, gy0 = (a.y - g.origin_y) / g.resolution;
  const double gx1 = (b.x - g.origin_x) / g.resolution, gy1 = (b.y - g.origin_y) / g.resolution;
  if (!std::isfinite(gx0) || !std::isfinite(gy0) || !std::isfinite(gx1) || !std::isfinite(gy1)) return 0.0;
  int cx, cy, ex, ey;
  if (!g.worldToCell(a.x, a.y, &cx, &cy) || !g.worldToCell(b.x, b.y, &ex, &ey)) return 0.0;
  double m = grid.at(cx, cy);
  if (m < need) return m;
  // Amanatides & Woo: every cell the segment passes through, |ex - cx| + |ey - cy| steps.
  const double dx = gx1 - gx0, dy = gy1 - gy0;
  const int sx = dx > 0 ? 1 : -1, sy = dy > 0 ? 1 : -1;
  const double tdx = dx != 0.0 ? 1.0 / std::abs(dx) : INFINITY;
  const double tdy = dy != 0.0 ? 1.0 / std::abs(dy) : INFINITY;
  double tmx = dx > 0 ? (cx + 1 - gx0) * tdx : (dx < 0 ? (gx0 - cx) * tdx : INFINITY);
  double tmy = dy > 0 ? (cy + 1 - gy0) * tdy : (dy < 0 ? (gy0 - cy) * tdy : INFINITY);
  const int n = std::abs(ex - cx) + std::abs(ey - cy);
  for (int k = 0; k < n; ++k) {
    if (tmx < tmy) {
      cx += sx;
      tmx += tdx;
    } else {
      cy += sy;
      tmy += tdy;
    }
    m = std::min<double>(m, grid.at(cx, cy));
    if (m < need) return m;
  }
  return m;
}

double segmentClearance(const ObstacleDistanceGrid& grid, const Point2& a, const Point2& b) {
  return segmentClearance(grid, a, b, -INFINITY);
}

double pathClearance(const ObstacleDistanceGrid& grid, const std::vector<Point2>& path) {
  if (path.empty()) return 0.0;
  double m = grid.atWorld(path[0].x, path[0].y);
  for (size_t i = 1; i < path.size(); ++i) m = std::min(m, segmentClearance(grid, path[i - 1], path[i]));
  return m;
}

std::vector<Point2> dropCollinear(const std::vector<Point2>& path) {
  if (path.size() < 3) return path;
  std::vector<Point2> out{path.front()};
  for (size_t i = 1; i + 1 < path.size(); ++i) {
    const Point2& a = out.back();
    const Point2& b = path[i];
    const Point2& c = path[i + 1];
    const double abx = b.x - a.x, aby = b.y - a.y, acx = c.x - a.x, acy = c.y - a.y;
    const double cross = abx * acy - aby * acx;
    const double lac = std::hypot(acx, acy);
    const bool between = abx * acx + aby * acy >= 0.0 && std::hypot(abx, aby) <= lac + 1e-12;
    // Distance of b from the line a-c below 1e-9 m and b between a and c: drop b.
    if (lac > 0.0 && std::abs(cross) / lac < 1e-9 && between) continue;
    out.push_back(b);
  }
  out.push_back(path.back());
  return out;
}

std::vector<Point2> shortcutPath(const ObstacleDistanceGrid& grid, const std::vector<Point2>& path, double safe,
                                 double preferred) {
  if (path.size() < 3) return path;
  std::vector<double> vc(path.size());
  for (size_t i = 0; i < path.size(); ++i) vc[i] = grid.atWorld(path[i].x, path[i].y);
  std::vector<Point2> out{path.front()};
  size_t i = 0;
  while (i + 1 < path.size()) {
    size_t best = i + 1;
    double interior = INFINITY;  // clearance of the vertices the shortcut would skip
    for (size_t j = i + 2; j < path.size(); ++j) {
      interior = std::min(interior, vc[j - 1]);
      const double need = std::max(safe, std::min(preferred, interior));
      if (segmentClearance(grid, path[i], path[j], need) >= need) {
        best = j;
      } else {
        break;
      }
    }
    out.push_back(path[best]);
    i = best;
  }
  return out;
}

AStarPlanner::AStarPlanner(const AStarOptions& opts) : opts_(opts) {
  std::string why;
  if (!opts_.valid(&why)) throw std::invalid_argument("AStarPlanner: " + why);
  safe_ = static_cast<float>(opts_.safeDistance());
}

const int kMoveDx[8] = {1, -1, 0, 0, 1, 1, -1, -1};
const int kMoveDy[8] = {0, 0, 1, -1, 1, -1, 1, -1};

void AStarPlanner::fillCosts(const ObstacleDistanceGrid& grid, int x0, int y0, int x1, int y1,
                             std::vector<float>* cost) const {
  const GridGeometry& g = grid.geometry();
  const auto& d = grid.distances();
  x0 = std::max(0, x0), y0 = std::max(0, y0), x1 = std::min(g.width - 1, x1), y1 = std::min(g.height - 1, y1);
  for (int y = y0; y <= y1; ++y) {
    for (int x = x0; x <= x1; ++x) {
      const size_t i = g.index(x, y);
      (*cost)[i] = traversable(d[i]) ? static_cast<float>(stepCost(1.0, d[i])) : -1.0f;
    }
  }
}

void AStarPlanner::fillMoves(const GridGeometry& g, const std::vector<float>& cost, int x0, int y0, int x1, int y1,
                             std::vector<uint8_t>* moves) {
  x0 = std::max(0, x0), y0 = std::max(0, y0), x1 = std::min(g.width - 1, x1), y1 = std::min(g.height - 1, y1);
  auto ok = [&](int cx, int cy) { return g.inside(cx, cy) && cost[g.index(cx, cy)] >= 0.0f; };
  for (int y = y0; y <= y1; ++y) {
    for (int x = x0; x <= x1; ++x) {
      uint8_t m = 0;
      for (int k = 0; k < 8; ++k) {
        const int nx = x + kMoveDx[k], ny = y + kMoveDy[k];
        if (!ok(nx, ny)) continue;
        if (k >= 4 && (!ok(nx, y) || !ok(x, ny))) continue;
        m |= static_cast<uint8_t>(1u << k);
      }
      (*moves)[g.index(x, y)] = m;
    }
  }
}

void AStarPlanner::prepare(const ObstacleDistanceGrid& grid) {
  const GridGeometry& g = grid.geometry();
  if (cost_version_ == grid.version() && cost_.size() == g.size()) return;
  int x0, y0, x1, y1;
  if (cost_version_ != 0 && cost_.size() == g.size() && grid.changedSince(cost_version_, &x0, &y0, &x1, &y1)) {
    updatePrepared(grid, x0, y0, x1, y1);
    cost_version_ = grid.version();
    ++incremental_preparations_;
    return;
  }
  cost_.assign(g.size(), -1.0f);
  fillCosts(grid, 0, 0, g.width - 1, g.height - 1, &cost_);
  moves_.assign(g.size(), 0);
  fillMoves(g, cost_, 0, 0, g.width - 1, g.height - 1, &moves_);
  buildLandmarks(g);
  cost_version_ = grid.version();
  ++preparations_;
}

void AStarPlanner::buildLandmarks(const GridGeometry& g) {
  // Landmarks: farthest-point placement over the largest component of the safe cells.
  num_landmarks_ = 0;
  lm_usable_ = false;
  lm_.clear();
  lmd_.clear();
  rcost_.clear();
  rmoves_.clear();
  lm_relaxed_ = false;
  plans_since_change_ = 0;
  // Seed: the first cell (row-major) of the largest connected component of the safe cells (the
  // moves are symmetric), so the landmarks cover most of the map even when the first safe cell
  // lies in a small pocket; on a connected map that is the first safe cell.
  int32_t seed = -1;
  if (opts_.landmarks > 0) {
    const size_t n = cost_.size();
    const int W = g.width;
    const int32_t off[8] = {1, -1, W, -W, W + 1, -W + 1, W - 1, -W - 1};
    std::vector<uint8_t> seen(n, 0);
    std::vector<int32_t> queue;
    size_t best = 0;
    for (size_t i = 0; i < n; ++i) {
      if (seen[i] || cost_[i] < 0.0f) continue;
      queue.assign(1, static_cast<int32_t>(i));
      seen[i] = 1;
      for (size_t h = 0; h < queue.size(); ++h) {
        for (unsigned mk = moves_[queue[h]]; mk != 0; mk &= mk - 1) {
          const int32_t ni = queue[h] + off[__builtin_ctz(mk)];
          if (!seen[ni]) seen[ni] = 1, queue.push_back(ni);
        }
      }
      if (queue.size() > best) best = queue.size(), seed = static_cast<int32_t>(i);
    }
  }
  if (opts_.landmarks > 0 && seed < 0) lm_relaxed_ = true;  // missing: searched once a cell is safe
  if (opts_.landmarks > 0 && seed >= 0) {
    const size_t n = cost_.size();
    const int k = opts_.landmarks;
    std::vector<double> d, nearest(n, INFINITY);
    dijkstra(seed, g.width, g.resolution, &d);
    auto farthest = [&](const std::vector<double>& v) {
      int32_t best = seed;
      double bv = -1.0;
      for (size_t i = 0; i < n; ++i) {
        if (std::isfinite(v[i]) && v[i] > bv) bv = v[i], best = static_cast<int32_t>(i);
      }
      return best;
    };
    int32_t lm = farthest(d);
    lm_.assign(n * k, INFINITY);
    lmd_.assign(n * k, INFINITY);
    for (int j = 0; j < k; ++j) {
      dijkstra(lm, g.width, g.resolution, &d);
      for (size_t i = 0; i < n; ++i) {
        lm_[i * k + j] = static_cast<float>(d[i]);
        lmd_[i * k + j] = d[i];
        nearest[i] = std::min(nearest[i], d[i]);
      }
      lm = farthest(nearest);
    }
    num_landmarks_ = k;
    lm_usable_ = true;
    rcost_ = cost_;
    rmoves_ = moves_;
    landmark_searches_ += static_cast<uint64_t>(k) + 1;
  }
}

void AStarPlanner::updatePrepared(const ObstacleDistanceGrid& grid, int x0, int y0, int x1, int y1) {
  const GridGeometry& g = grid.geometry();
  x0 = std::max(0, x0), y0 = std::max(0, y0), x1 = std::min(g.width - 1, x1), y1 = std::min(g.height - 1, y1);
  if (x0 > x1 || y0 > y1) return;  // nothing changed
  plans_since_change_ = 0;
  fillCosts(grid, x0, y0, x1, y1, &cost_);
  fillMoves(g, cost_, x0 - 1, y0 - 1, x1 + 1, y1 + 1, &moves_);
  if (num_landmarks_ == 0 || !lm_usable_) {
    if (opts_.landmarks > 0) lm_relaxed_ = true;  // missing or dropped: refreshed once stable
    return;
  }
  // Relaxed graph: lowest cost per cell, union of the moves. Any lowering = a decreased edge.
  const int bx0 = std::max(0, x0 - 1), by0 = std::max(0, y0 - 1);
  const int bx1 = std::min(g.width - 1, x1 + 1), by1 = std::min(g.height - 1, y1 + 1);
  bool decreased = false;
  for (int y = by0; y <= by1; ++y) {
    for (int x = bx0; x <= bx1; ++x) {
      const size_t i = g.index(x, y);
      const float c = cost_[i];
      float& rc = rcost_[i];
      if (c >= 0.0f && (rc < 0.0f || c < rc)) rc = c, decreased = true;
      const uint8_t m = rmoves_[i] | moves_[i];
      if (m != rmoves_[i]) rmoves_[i] = m, decreased = true;
      if (rc != c || rmoves_[i] != moves_[i]) lm_relaxed_ = true;
    }
  }
  if (!decreased) return;  // every edge as expensive or more: the distances stay a lower bound
  // Decreased edges end in cells of the box + 2 (into a cheaper cell of the box, or a new move
  // from a cell of the box + 1): seed each such cell with its best in-edge, then a decrease-only
  // Dijkstra per landmark.
  const int K = num_landmarks_;
  const int W = g.width;
  const double res = g.resolution;
  const int32_t off[8] = {1, -1, W, -W, W + 1, -W + 1, W - 1, -W - 1};
  const double len[8] = {res, res, res, res, res * M_SQRT2, res * M_SQRT2, res * M_SQRT2, res * M_SQRT2};
  const int sx0 = std::max(0, x0 - 2), sy0 = std::max(0, y0 - 2);
  const int sx1 = std::min(g.width - 1, x1 + 2), sy1 = std::min(g.height - 1, y1 + 2);
  auto key = [](double v) { return static_cast<uint64_t>(v * 1e6 + 0.5); };
  const size_t budget =
      static_cast<size_t>(kLandmarkUpdateBudget) * static_cast<size_t>(sx1 - sx0 + 1) * (sy1 - sy0 + 1) + 256;
  RadixHeap q;
  for (int j = 0; j < K; ++j) {
    q.clear();
    size_t settled = 0;
    for (int y = sy0; y <= sy1; ++y) {
      for (int x = sx0; x <= sx1; ++x) {
        const int32_t t = static_cast<int32_t>(g.index(x, y));
        if (rcost_[t] < 0.0f) continue;
        double best = lmd_[static_cast<size_t>(t) * K + j];
        for (int k = 0; k < 8; ++k) {
          const int px = x - kMoveDx[k], py = y - kMoveDy[k];
          if (!g.inside(px, py)) continue;
          const int32_t s = t - off[k];
          if (!(rmoves_[s] >> k & 1u)) continue;
          const double v = lmd_[static_cast<size_t>(s) * K + j] + len[k] * rcost_[t];
          if (v < best) best = v;
        }
        if (best < lmd_[static_cast<size_t>(t) * K + j]) {
          lmd_[static_cast<size_t>(t) * K + j] = best;
          lm_[static_cast<size_t>(t) * K + j] = static_cast<float>(best);
          q.push(key(best), t);
        }
      }
    }
    while (!q.empty()) {
      const auto e = q.pop();
      const int32_t c = e.second;
      const double dc = lmd_[static_cast<size_t>(c) * K + j];
      if (key(dc) < e.first) continue;  // stale entry
      if (++settled > budget) {  // too much changed: octile only until the map is stable again
        lm_usable_ = false;
        lm_relaxed_ = true;
        ++landmark_drops_;
        return;
      }
      for (unsigned mk = rmoves_[c]; mk != 0; mk &= mk - 1) {
        const int k = __builtin_ctz(mk);
        const int32_t ni = c + off[k];
        const double nd = dc + len[k] * rcost_[ni];
        double& dn = lmd_[static_cast<size_t>(ni) * K + j];
        if (nd < dn) {
          dn = nd;
          lm_[static_cast<size_t>(ni) * K + j] = static_cast<float>(nd);
          q.push(key(nd), ni);
        }
      }
    }
  }
}

void AStarPlanner::dijkstra(int32_t src, int width, double res, std::vector<double>* out) {
  std::vector<double>& d = *out;
  d.assign(cost_.size(), INFINITY);
  const int32_t off[8] = {1, -1, width, -width, width + 1, -width + 1, width - 1, -width - 1};
  const double len[8] = {res, res, res, res, res * M_SQRT2, res * M_SQRT2, res * M_SQRT2, res * M_SQRT2};
  RadixHeap q;
  d[src] = 0.0;
  q.push(0, src);
  while (!q.empty()) {
    const auto e = q.pop();
    const int32_t c = e.second;
    const double dc = d[c];
    if (static_cast<uint64_t>(dc * 1e6 + 0.5) < e.first) continue;  // stale entry
    for (unsigned mk = moves_[c]; mk != 0; mk &= mk - 1) {
      const int k = __builtin_ctz(mk);
      const int32_t ni = c + off[k];
      const double nd = dc + len[k] * cost_[ni];
      if (nd < d[ni]) {
        d[ni] = nd;
        q.push(static_cast<uint64_t>(nd * 1e6 + 0.5), ni);
      }
    }
  }
}

double CostField::at(double x, double y) const {
  int cx, cy;
  if (cost.size() != geometry.size() || !std::isfinite(x) || !std::isfinite(y) || !geometry.worldToCell(x, y, &cx, &cy)) {
    return std::numeric_limits<double>::infinity();
  }
  return cost[geometry.index(cx, cy)];
}

CostField AStarPlanner::costField(const ObstacleDistanceGrid& grid, const Point2& start, double max_cost) const {
  CostField f;
  f.geometry = grid.geometry();
  f.start = start;
  const GridGeometry& g = f.geometry;
  int sx, sy;
  if (grid.empty() || !std::isfinite(start.x) || !std::isfinite(start.y) || !g.worldToCell(start.x, start.y, &sx, &sy)) {
    f.error = PlanError::kStartOutsideMap;
    return f;
  }
  if (!traversable(grid.at(sx, sy))) {
    int ax, ay;
    if (!nearestSafeCell(grid, sx, sy, opts_.max_start_adjust, &ax, &ay)) {
      f.error = PlanError::kStartNotSafe;
      return f;
    }
    f.start = {g.cellCentreX(ax), g.cellCentreY(ay)};
    sx = ax;
    sy = ay;
  }
  // The prepared costs and moves when they are this grid's, else this call's own.
  const size_t n = g.size();
  std::vector<float> own_cost;
  std::vector<uint8_t> own_moves;
  const std::vector<float>* costp = &cost_;
  const std::vector<uint8_t>* movesp = &moves_;
  if (cost_version_ != grid.version() || cost_.size() != n) {
    own_cost.assign(n, -1.0f);
    fillCosts(grid, 0, 0, g.width - 1, g.height - 1, &own_cost);
    own_moves.assign(n, 0);
    fillMoves(g, own_cost, 0, 0, g.width - 1, g.height - 1, &own_moves);
    costp = &own_cost;
    movesp = &own_moves;
  }
  const float* cost = costp->data();
  const uint8_t* moves = movesp->data();
  const int W = g.width;
  const double res = g.resolution;
  const int32_t off[8] = {1, -1, W, -W, W + 1, -W + 1, W - 1, -W - 1};
  const double len[8] = {res, res, res, res, res * M_SQRT2, res * M_SQRT2, res * M_SQRT2, res * M_SQRT2};
  f.cost.assign(n, std::numeric_limits<float>::infinity());
  std::vector<double> d(n, INFINITY);
  std::vector<uint8_t> done(n, 0);
  RadixHeap q;
  const int32_t s = static_cast<int32_t>(g.index(sx, sy));
  d[s] = 0.0;
  q.push(0, s);
  // Keys in micrometres: every move costs >= one cell (>> 1 um), so cells settle in exact order.
  while (!q.empty()) {
    const int32_t c = q.pop().second;
    if (done[c]) continue;
    const double dc = d[c];
    if (dc > max_cost) break;
    done[c] = 1;
    f.cost[c] = static_cast<float>(dc);
    for (unsigned mk = moves[c]; mk != 0; mk &= mk - 1) {
      const int k = __builtin_ctz(mk);
      const int32_t ni = c + off[k];
      const double nd = dc + len[k] * cost[ni];
      if (nd < d[ni]) {
        d[ni] = nd;
        q.push(static_cast<uint64_t>(nd * 1e6 + 0.5), ni);
      }
    }
  }
  return f;
}

bool AStarPlanner::nearestSafeCell(const ObstacleDistanceGrid& grid, int cx, int cy, double radius_m, int* ox,
                                   int* oy) const {
  const GridGeometry& g = grid.geometry();
  // No cell of the grid is farther than its diagonal (keeps a huge radius from overflowing).
  radius_m = std::min(radius_m, std::hypot(g.width + 1.0, g.height + 1.0) * g.resolution);
  const double r_cells = radius_m / g.resolution;
  const int kmax = static_cast<int>(std::floor(r_cells));
  long best = -1;
  for (int k = 0; k <= kmax; ++k) {
    for (int dy = -k; dy <= k; ++dy) {
      const bool edge_row = (dy == -k || dy == k);
      for (int dx = -k; dx <= k; dx += edge_row ? 1 : 2 * k) {
        const int x = cx + dx, y = cy + dy;
        const long d2 = static_cast<long>(dx) * dx + static_cast<long>(dy) * dy;
        if (d2 > r_cells * r_cells + 1e-9) {
          if (k == 0) break;
          continue;
        }
        if (g.inside(x, y) && traversable(grid.at(x, y)) && (best < 0 || d2 < best)) {
          best = d2;
          *ox = x;
          *oy = y;
        }
        if (k == 0) break;
      }
    }
    if (best >= 0 && best <= static_cast<long>(k + 1) * (k + 1)) return true;
  }
  return best >= 0;
}

PlanResult AStarPlanner::plan(const ObstacleDistanceGrid& grid, const Point2& start, const Point2& goal) {
  return planWithGoalRule(grid, start, goal, opts_.allow_goal_adjust, opts_.max_goal_adjust);
}

PlanResult AStarPlanner::plan(const ObstacleDistanceGrid& grid, const Point2& start, const Point2& goal,
                              double goal_tolerance) {
  if (goal_tolerance > 0.0 && std::isfinite(goal_tolerance)) {
    return planWithGoalRule(grid, start, goal, true, goal_tolerance);
  }
  return plan(grid, start, goal);
}

PlanResult AStarPlanner::planWithGoalRule(const ObstacleDistanceGrid& grid, const Point2& start, const Point2& goal,
                                          bool allow_goal_adjust, double max_goal_adjust) {
  using Clock = std::chrono::steady_clock;
  auto t0 = Clock::now();
  PlanResult r;
  r.start = start;
  r.goal = goal;
  const GridGeometry& g = grid.geometry();
  int sx, sy, gx, gy;
  if (grid.empty() || !std::isfinite(start.x) || !std::isfinite(start.y) || !g.worldToCell(start.x, start.y, &sx, &sy)) {
    r.error = PlanError::kStartOutsideMap;
    r.message = "start is outside the map (or not finite)";
    return r;
  }
  if (!std::isfinite(goal.x) || !std::isfinite(goal.y) || !g.worldToCell(goal.x, goal.y, &gx, &gy)) {
    r.error = PlanError::kGoalOutsideMap;
    r.message = "goal is outside the map (or not finite)";
    return r;
  }
  MessageBuilder msg;
  if (!traversable(grid.at(sx, sy))) {
    int ax, ay;
    if (!nearestSafeCell(grid, sx, sy, opts_.max_start_adjust, &ax, &ay)) {
      r.error = PlanError::kStartNotSafe;
      msg << "start is " << grid.at(sx, sy) << " m from an obstacle (< " << opts_.safeDistance()
          << " m) and no safe cell is within " << opts_.max_start_adjust << " m";
      r.message = msg.str();
      return r;
    }
    r.start_adjusted = true;
    r.start = {g.cellCentreX(ax), g.cellCentreY(ay)};
    msg << "start is " << grid.at(sx, sy) << " m from an obstacle: planning from the nearest safe cell ("
        << r.start.x << ", " << r.start.y << "), " << std::hypot(r.start.x - start.x, r.start.y - start.y)
        << " m away; ";
    sx = ax;
    sy = ay;
  }
  if (!traversable(grid.at(gx, gy))) {
    const bool obstacle = grid.isObstacle(gx, gy);
    int ax, ay;
    if (!allow_goal_adjust || !nearestSafeCell(grid, gx, gy, max_goal_adjust, &ax, &ay)) {
      r.error = PlanError::kGoalNotSafe;
      if (obstacle) {
        msg << "goal is in an obstacle or unknown cell";
      } else {
        msg << "goal is " << grid.at(gx, gy) << " m from an obstacle (< " << opts_.safeDistance() << " m)";
      }
      if (allow_goal_adjust) msg << " and no safe cell is within " << max_goal_adjust << " m";
      r.message = msg.str();
      return r;
    }
    r.goal_adjusted = true;
    r.goal = {g.cellCentreX(ax), g.cellCentreY(ay)};
    msg << "goal not safe: using the nearest safe cell (" << r.goal.x << ", " << r.goal.y << "); ";
    gx = ax;
    gy = ay;
  }

  const size_t n = g.size();
  if (cells_.size() != n) {
    cells_.assign(n, CellState{0.0, -1, 0});
    stamp_ = 0;
  }
  if (++stamp_ >= (1u << 31)) {  // wrapped: clear once every 2^31 plans
    for (auto& c : cells_) c.mark = 0;
    stamp_ = 1;
  }
  prepare(grid);
  if (lm_relaxed_ && opts_.landmark_refresh_plans > 0 && ++plans_since_change_ >= opts_.landmark_refresh_plans) {
    buildLandmarks(g);  // the map was stable long enough: landmarks of the current graph again
    ++landmark_refreshes_;
    t0 = Clock::now();  // the time budget is the search's, not the refresh's
  }
  const double res = g.resolution;
  const int W = g.width;
  const int32_t start_i = static_cast<int32_t>(g.index(sx, sy));
  const int32_t goal_i = static_cast<int32_t>(g.index(gx, gy));
  const double ddx = sx - gx, ddy = sy - gy;
  const double inv_dlen = 1.0 / std::max(1.0, std::hypot(ddx, ddy));
  // Priority: f in micrometres, then the deviation from the straight start-goal line (cells/64)
  // so that among equal-cost paths the straightest is expanded first.
  const int nl = lm_usable_ ? num_landmarks_ : 0;
  const float* lm = lm_.data();
  float lm_goal[16];
  for (int j = 0; j < nl; ++j) lm_goal[j] = lm[static_cast<size_t>(goal_i) * nl + j];
  const bool goal_reached_by_lm = nl > 0 && std::isfinite(lm_goal[0]);
  // Returns false when the cell cannot reach the goal (another connected component).
  auto heuristic = [&](int x, int y, int32_t cell, double* h) {
    const double ax = std::abs(x - gx), ay = std::abs(y - gy);
    *h = res * (std::max(ax, ay) + (M_SQRT2 - 1.0) * std::min(ax, ay));
    if (nl == 0) return true;
    const float* lc = lm + static_cast<size_t>(cell) * nl;
    if (std::isfinite(lc[0]) != goal_reached_by_lm) return false;
    if (!goal_reached_by_lm) return true;
    for (int j = 0; j < nl; ++j) {
      // d(n, goal) >= d(L, goal) - d(L, n); less the float rounding of both.
      const double v = static_cast<double>(lm_goal[j]) - lc[j] - 2.5e-7 * (lm_goal[j] + lc[j]);
      if (v > *h) *h = v;
    }
    return true;
  };
  auto key = [&](int x, int y, double gc, double h) {
    const double tie = std::abs((x - gx) * ddy - (y - gy) * ddx) * inv_dlen;
    const double fq = std::min((gc + h) * 1e6 + 0.5, 7.0e13);
    return (static_cast<uint64_t>(fq) << 16) | static_cast<uint64_t>(std::min(65535.0, tie * 64.0));
  };
  const float* cost = cost_.data();
  open_.clear();
  const uint32_t open_mark = 2 * stamp_, closed_mark = 2 * stamp_ + 1;
  CellState* st = cells_.data();
  st[start_i] = {0.0, -1, open_mark};
  bool disconnected = false;
  {
    double h0;
    if (heuristic(sx, sy, start_i, &h0)) {
      open_.push(key(sx, sy, 0.0, h0), start_i);
    } else {
      disconnected = true;
    }
  }
  const int* kDx = kMoveDx;
  const int* kDy = kMoveDy;
  const uint8_t* moves = moves_.data();
  const int32_t off[8] = {1, -1, W, -W, W + 1, -W + 1, W - 1, -W - 1};
  const double len[8] = {res, res, res, res, res * M_SQRT2, res * M_SQRT2, res * M_SQRT2, res * M_SQRT2};
  bool found = false, budget = false;
  int expansions = 0;
  while (!open_.empty()) {
    const int32_t c = open_.pop().second;
    if (st[c].mark == closed_mark) continue;
    st[c].mark = closed_mark;
    if (c == goal_i) {
      found = true;
      break;
    }
    ++expansions;
    if ((opts_.max_expansions > 0 && expansions >= opts_.max_expansions) ||
        (opts_.max_time_s > 0.0 && (expansions & 255) == 0 &&
         std::chrono::duration<double>(Clock::now() - t0).count() > opts_.max_time_s)) {
      budget = true;
      break;
    }
    const int x = c % W, y = c / W;
    const double gc = st[c].g;
    for (unsigned mk = moves[c]; mk != 0; mk &= mk - 1) {
      const int k = __builtin_ctz(mk);
      const int32_t ni = c + off[k];
      CellState& ns = st[ni];
      if (ns.mark == closed_mark) continue;
      const double ng = gc + len[k] * cost[ni];
      if (ns.mark == open_mark && ng >= ns.g) continue;
      double h;
      if (!heuristic(x + kDx[k], y + kDy[k], ni, &h)) {
        ns.mark = closed_mark;  // cannot reach the goal
        continue;
      }
      ns = {ng, c, open_mark};
      open_.push(key(x + kDx[k], y + kDy[k], ng, h), ni);
    }
  }
  r.expansions = expansions;
  if (!found) {
    r.error = budget ? PlanError::kTimeout : PlanError::kNoPath;
    if (disconnected) {
      msg << "no safe path: start and goal are in different connected components of the safe cells";
    } else {
      msg << (budget ? "search budget exhausted after " : "no safe path; explored ") << expansions << " cells";
    }
    r.message = msg.str();
    return r;
  }
  r.cost = st[goal_i].g;
  std::vector<Point2> cells;
  for (int32_t c = goal_i; c >= 0; c = st[c].parent) cells.push_back({g.cellCentreX(c % W), g.cellCentreY(c / W)});
  std::reverse(cells.begin(), cells.end());
  if (!r.start_adjusted) cells.front() = start;
  if (!r.goal_adjusted) cells.back() = goal;
  if (cells.size() == 1) cells.push_back(cells.front());
  if (opts_.simplify) {
    cells = dropCollinear(cells);
    cells = dropCollinear(shortcutPath(grid, cells, opts_.safeDistance(), opts_.shortcut_clearance));
  }
  r.path = std::move(cells);
  if (r.path.size() == 1) r.path.push_back(r.path.front());
  r.length_m = pathLength(r.path);
  r.min_clearance_m = pathClearance(grid, r.path);
  r.message = msg.str();
  if (r.message.size() >= 2 && r.message.compare(r.message.size() - 2, 2, "; ") == 0) {
    r.message.resize(r.message.size() - 2);
  }
  return r;
}

}  // namespace mbot_planner

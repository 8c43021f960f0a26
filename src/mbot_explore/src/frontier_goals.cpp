#include "mbot_explore/frontier_goals.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <queue>
#include <stdexcept>
#include <utility>

#include "mbot_common/params.h"

namespace mbot_explore {

bool FrontierGoalOptions::valid(std::string* why) const {
  mbot_common::ParamCheck c(why);
  c.rangeOpenLow("robot_radius", robot_radius, 0.0, 10.0, "m")
      .range("safety_margin", safety_margin, 0.0, 10.0, "m")
      .rangeOpenLow("lidar_range", lidar_range, 0.0, 100.0, "m")
      .rangeOpenLow("goal_search_radius", goal_search_radius, 0.0, 100.0, "m")
      .range("max_view_checks", max_view_checks, 1, 100000)
      .range("goal_clearance", goal_clearance, 0.0, 10.0, "m")
      .range("gain_rays", gain_rays, 0, 100000);
  return c.ok();
}

void UnknownAreaCounter::compute(const mbot_common::GridGeometry& g, const std::vector<int8_t>& values) {
  geom_ = g;
  prefix_.assign(static_cast<size_t>(g.width + 1) * g.height, 0);
  update(values, CellBox{0, 0, g.width - 1, g.height - 1});
}

void UnknownAreaCounter::update(const std::vector<int8_t>& values, const CellBox& changed) {
  if (values.size() != geom_.size()) throw std::invalid_argument("UnknownAreaCounter: wrong number of values");
  const int y0 = std::max(0, changed.y0), y1 = std::min(geom_.height - 1, changed.y1);
  const size_t w1 = static_cast<size_t>(geom_.width) + 1;
  for (int cy = y0; cy <= y1; ++cy) {
    int32_t* p = &prefix_[cy * w1];
    const int8_t* v = values.data() + geom_.index(0, cy);
    p[0] = 0;
    for (int cx = 0; cx < geom_.width; ++cx) p[cx + 1] = p[cx] + (v[cx] < 0 ? 1 : 0);
  }
}

double UnknownAreaCounter::unknownArea(int cx, int cy, double radius_m) const {
  if (!geom_.inside(cx, cy)) return 0.0;
  const double r = radius_m / geom_.resolution + 1e-9;  // 0.6 / 0.05 is 11.999...
  const int ri = static_cast<int>(std::floor(r));
  const size_t w1 = static_cast<size_t>(geom_.width) + 1;
  int64_t n = 0;
  for (int dy = -ri; dy <= ri; ++dy) {
    const int y = cy + dy;
    if (y < 0 || y >= geom_.height) continue;
    const int hw = static_cast<int>(std::floor(std::sqrt(std::max(0.0, r * r - double(dy) * dy))));
    const int x0 = std::max(0, cx - hw), x1 = std::min(geom_.width - 1, cx + hw);
    if (x0 > x1) continue;
    n += prefix_[y * w1 + x1 + 1] - prefix_[y * w1 + x0];
  }
  return static_cast<double>(n) * geom_.resolution * geom_.resolution;
}

double visibleUnknownArea(const mbot_common::GridGeometry& g, const std::vector<int8_t>& values, int occupied_threshold,
                          int cx, int cy, double range_m, int rays) {
  if (!g.inside(cx, cy) || rays < 1 || values.size() != g.size()) return 0.0;
  const double x0 = g.cellCentreX(cx), y0 = g.cellCentreY(cy);
  const double step = 0.5 * g.resolution;
  const double dtheta = 2.0 * M_PI / rays;
  double area = 0.0;
  for (int k = 0; k < rays; ++k) {
    const double c = std::cos(k * dtheta), s = std::sin(k * dtheta);
    for (double r = step; r <= range_m; r += step) {
      int x, y;
      if (!g.worldToCell(x0 + r * c, y0 + r * s, &x, &y)) break;
      const int8_t v = values[g.index(x, y)];
      if (v >= occupied_threshold) break;
      if (v < 0) area += r * dtheta * step;
    }
  }
  return area;
}

bool lineOfSight(const mbot_common::GridGeometry& g, const std::vector<int8_t>& values, int occupied_threshold,
                 int ax, int ay, int bx, int by) {
  // Supercover traversal of the segment between the two cell centres (Amanatides & Woo on the
  // cell lattice; at an exact corner both side cells are checked).
  auto occ = [&](int x, int y) { return !g.inside(x, y) || values[g.index(x, y)] >= occupied_threshold; };
  int x = ax, y = ay;
  const int dx = std::abs(bx - ax), dy = std::abs(by - ay);
  const int sx = bx > ax ? 1 : -1, sy = by > ay ? 1 : -1;
  if (occ(x, y)) return false;
  int ix = 0, iy = 0;
  while (ix < dx || iy < dy) {
    // Compare (0.5 + ix) / dx with (0.5 + iy) / dy.
    const int64_t lhs = static_cast<int64_t>(2 * ix + 1) * dy, rhs = static_cast<int64_t>(2 * iy + 1) * dx;
    if (lhs == rhs) {
      if (occ(x + sx, y) || occ(x, y + sy)) return false;
      x += sx;
      y += sy;
      ++ix;
      ++iy;
    } else if (lhs < rhs) {
      x += sx;
      ++ix;
    } else {
      y += sy;
      ++iy;
    }
    if (occ(x, y)) return false;
  }
  return true;
}

FrontierGoalFinder::FrontierGoalFinder(const FrontierGoalOptions& opts) : opts_(opts) {
  std::string why;
  if (!opts_.valid(&why)) throw std::invalid_argument("FrontierGoalOptions: " + why);
}

FrontierGoal FrontierGoalFinder::find(const Frontier& f, const FrontierFinder& finder, const std::vector<int8_t>& values,
                                      const mbot_planner::ObstacleDistanceGrid& grid,
                                      const UnknownAreaCounter* gain) const {
  FrontierGoal out;
  out.frontier_id = f.id;
  out.length_m = f.length_m;
  const auto& g = finder.geometry();
  if (grid.geometry() != g || values.size() != g.size() || f.cells.empty()) return out;
  if (dist_.size() != g.size()) {
    dist_.assign(g.size(), 0.0f);
    stamp_.assign(g.size(), 0);
    source_.assign(g.size(), -1);
    counter_ = 0;
  }
  if (++counter_ == 0) {
    std::fill(stamp_.begin(), stamp_.end(), 0);
    counter_ = 1;
  }
  const float safe = static_cast<float>(opts_.goalDistance());
  const double res = g.resolution;
  const double max_d = opts_.goal_search_radius;
  const double range_cells2 = std::pow(opts_.lidar_range / res, 2);
  using Item = std::pair<float, int32_t>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> open;
  for (int32_t c : f.cells) {
    stamp_[c] = counter_;
    dist_[c] = 0.0f;
    source_[c] = c;
    open.push({0.0f, c});
  }
  const int w = g.width;
  // Evenly spread group cells for the view check.
  const size_t n = f.cells.size();
  const size_t checks = std::min<size_t>(n, static_cast<size_t>(opts_.max_view_checks));
  while (!open.empty()) {
    const Item it = open.top();
    open.pop();
    const int32_t i = it.second;
    if (it.first > dist_[i]) continue;
    const int cx = i % w, cy = i / w;
    if (grid.at(cx, cy) >= safe) {
      auto sees = [&](int32_t t) {
        const int tx = t % w, ty = t / w;
        const double ddx = tx - cx, ddy = ty - cy;
        return ddx * ddx + ddy * ddy <= range_cells2 &&
               lineOfSight(g, values, grid.options().occupied_threshold, cx, cy, tx, ty);
      };
      bool seen = sees(source_[i]);
      for (size_t k = 0; !seen && k < checks; ++k) seen = sees(f.cells[k * n / checks]);
      if (seen) {
        out.found = true;
        out.cx = cx;
        out.cy = cy;
        out.x = g.cellCentreX(cx);
        out.y = g.cellCentreY(cy);
        out.offset_m = it.first * res;
        if (opts_.gain_rays > 0) {
          out.gain_m2 = visibleUnknownArea(g, values, grid.options().occupied_threshold, cx, cy, opts_.lidar_range,
                                           opts_.gain_rays);
        } else if (gain) {
          out.gain_m2 = gain->unknownArea(cx, cy, opts_.lidar_range);
        }
        return out;
      }
    }
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        if (dx == 0 && dy == 0) continue;
        const int nx = cx + dx, ny = cy + dy;
        if (!g.inside(nx, ny) || !finder.isFree(values[g.index(nx, ny)])) continue;
        if (dx != 0 && dy != 0 &&
            (!finder.isFree(values[g.index(cx + dx, cy)]) || !finder.isFree(values[g.index(cx, cy + dy)])))
          continue;  // no corner cutting between walls
        const float nd = it.first + ((dx != 0 && dy != 0) ? 1.41421356f : 1.0f);
        if (nd * res > max_d) continue;
        const int32_t j = static_cast<int32_t>(g.index(nx, ny));
        if (stamp_[j] != counter_ || nd < dist_[j]) {
          stamp_[j] = counter_;
          dist_[j] = nd;
          source_[j] = source_[i];
          open.push({nd, j});
        }
      }
    }
  }
  return out;
}

}  // namespace mbot_explore

#include "mbot_explore/staging.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <queue>
#include <stdexcept>
#include <utility>

#include "mbot_common/params.h"

namespace mbot_explore {

bool StagingOptions::valid(std::string* why) const {
  mbot_common::ParamCheck c(why);
  std::string planner_why;
  c.require(planner.valid(&planner_why), planner_why)
      .range("staging_unknown_cost", staging_unknown_cost, 1.0, 1000.0)
      .rangeOpenLow("staging_max_distance", staging_max_distance, 0.0, 100.0, "m");
  return c.ok();
}

StagingSearch::StagingSearch(const StagingOptions& opts) : opts_(opts) {
  std::string why;
  if (!opts_.valid(&why)) throw std::invalid_argument("StagingOptions: " + why);
}

void StagingSearch::compute(const mbot_planner::CostField& strict, const mbot_planner::ObstacleDistanceGrid& relaxed,
                            const std::vector<int8_t>& values, const std::vector<int32_t>& targets) {
  settled_ = 0;
  const auto& g = relaxed.geometry();
  int sx, sy;
  if (!opts_.staging || strict.geometry != g || strict.cost.size() != g.size() || values.size() != g.size() ||
      !g.worldToCell(strict.start.x, strict.start.y, &sx, &sy)) {
    geom_ = mbot_common::GridGeometry();
    return;
  }
  if (geom_ != g || stamp_.size() != g.size()) {
    geom_ = g;
    cost_.assign(g.size(), 0.0f);
    outside_.assign(g.size(), 0.0f);
    parent_.assign(g.size(), -1);
    stamp_.assign(g.size(), 0);
    counter_ = 0;
  }
  strict_ = strict.cost;
  if (++counter_ == 0) {
    std::fill(stamp_.begin(), stamp_.end(), 0);
    counter_ = 1;
  }
  const int w = g.width, h = g.height;
  // The planner's own clearance from occupied cells: only unknown cells are relaxed. (With
  // robot_radius alone, the cheapest relaxed path rounded a wall end at 0.1 m right by the
  // robot, so the staging point was where the robot stood, while the way to the goal led on
  // through the safe region to a gap narrowed by the wall end's unknown shadow: generated maze 6
  // ended COMPLETE at coverage 0.65.)
  const float radius = static_cast<float>(opts_.planner.safeDistance());
  auto reached = [&](int32_t i) { return std::isfinite(strict_[i]); };
  auto passable = [&](int x, int y) {
    return x >= 0 && y >= 0 && x < w && y < h && relaxed.distances()[g.index(x, y)] >= radius;
  };
  // The targets still to settle: those the strict field misses.
  std::vector<uint8_t> is_target;
  size_t open_targets = 0;
  int bx0 = w, by0 = h, bx1 = -1, by1 = -1;  // the targets' bounding box
  for (int32_t t : targets) {
    if (t < 0 || static_cast<size_t>(t) >= g.size() || reached(t)) continue;
    if (is_target.empty()) is_target.assign(g.size(), 0);
    if (!is_target[t]) ++open_targets;
    is_target[t] = 1;
    bx0 = std::min(bx0, t % w);
    bx1 = std::max(bx1, t % w);
    by0 = std::min(by0, t / w);
    by1 = std::max(by1, t / w);
  }
  if (open_targets == 0) return;
  // A seed farther than staging_max_distance from every target cannot reach one: its path would
  // run longer than that outside the reached cells.
  const int reach = static_cast<int>(std::ceil(opts_.staging_max_distance / g.resolution)) + 1;
  bx0 = std::max(0, bx0 - reach);
  by0 = std::max(0, by0 - reach);
  bx1 = std::min(w - 1, bx1 + reach);
  by1 = std::min(h - 1, by1 + reach);

  // Multi-source: every reached cell next to a passable unreached one starts at the planner's
  // cost; only unreached cells get relaxed labels. (One search from the robot over the relaxed
  // graph would let the shortest relaxed path hug walls outside the safe region on its way to the
  // safe region's edge, and spend staging_max_distance before it leaves it.)
  using Item = std::pair<float, int32_t>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> open;
  for (int y = by0; y <= by1; ++y)
    for (int x = bx0; x <= bx1; ++x) {
      const int32_t i = static_cast<int32_t>(g.index(x, y));
      if (!reached(i)) continue;
      bool edge = false;
      for (int dy = -1; dy <= 1 && !edge; ++dy)
        for (int dx = -1; dx <= 1 && !edge; ++dx)
          edge = (dx || dy) && passable(x + dx, y + dy) && !reached(static_cast<int32_t>(g.index(x + dx, y + dy)));
      if (!edge) continue;
      stamp_[i] = counter_;
      cost_[i] = strict_[i];
      outside_[i] = 0.0f;
      parent_[i] = -1;
      open.push({cost_[i], i});
    }
  const double res = g.resolution;
  const float unknown_cost = static_cast<float>(opts_.staging_unknown_cost);
  const float max_outside = static_cast<float>(opts_.staging_max_distance);
  while (!open.empty() && open_targets > 0) {
    const Item it = open.top();
    open.pop();
    const int32_t i = it.second;
    if (it.first > cost_[i]) continue;
    ++settled_;
    if (!is_target.empty() && is_target[i]) {
      is_target[i] = 0;
      --open_targets;
    }
    const int cx = i % w, cy = i / w;
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        if (dx == 0 && dy == 0) continue;
        const int nx = cx + dx, ny = cy + dy;
        if (!passable(nx, ny)) continue;
        if (dx != 0 && dy != 0 && (!passable(cx + dx, cy) || !passable(cx, cy + dy))) continue;
        const int32_t j = static_cast<int32_t>(g.index(nx, ny));
        if (reached(j)) continue;  // the planner's own cost holds there
        const float step = static_cast<float>(((dx != 0 && dy != 0) ? M_SQRT2 : 1.0) * res);
        const float no = outside_[i] + step;
        if (no > max_outside) continue;
        const float nc = it.first + static_cast<float>(mbot_planner::clearanceStepCost(opts_.planner, step, relaxed.distances()[j])) *
                                        (values[j] < 0 ? unknown_cost : 1.0f);
        if (stamp_[j] != counter_ || nc < cost_[j]) {
          stamp_[j] = counter_;
          cost_[j] = nc;
          outside_[j] = no;
          parent_[j] = i;
          open.push({nc, j});
        }
      }
    }
  }
}

StagingPoint StagingSearch::find(int cx, int cy) const {
  StagingPoint p;
  if (!geom_.inside(cx, cy) || stamp_.size() != geom_.size()) return p;
  const int32_t goal = static_cast<int32_t>(geom_.index(cx, cy));
  if (stamp_[goal] != counter_ || std::isfinite(strict_[goal])) return p;
  int32_t s = goal;
  while (s >= 0 && !std::isfinite(strict_[s])) s = parent_[s];
  if (s < 0) return p;  // the start itself is not reachable (cannot happen with a valid field)
  p.found = true;
  p.sx = s % geom_.width;
  p.sy = s / geom_.width;
  p.x = geom_.cellCentreX(p.sx);
  p.y = geom_.cellCentreY(p.sy);
  p.strict_cost = strict_[s];
  p.cost = p.strict_cost + (cost_[goal] - cost_[s]);
  return p;
}

}  // namespace mbot_explore

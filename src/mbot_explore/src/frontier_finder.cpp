#include "mbot_explore/frontier_finder.h"

#include <algorithm>
#include <stdexcept>

#include "mbot_common/params.h"

namespace mbot_explore {

bool FrontierFinderOptions::valid(std::string* why) const {
  mbot_common::ParamCheck c(why);
  c.range("occupied_threshold", occupied_threshold, 1, 100);
  return c.ok();
}

FrontierFinder::FrontierFinder(const FrontierFinderOptions& opts) : opts_(opts) {
  std::string why;
  if (!opts_.valid(&why)) throw std::invalid_argument("FrontierFinderOptions: " + why);
}

void FrontierFinder::checkSize(const std::vector<int8_t>& values) const {
  if (values.size() != geom_.size())
    throw std::invalid_argument("FrontierFinder: " + std::to_string(values.size()) + " values for a " +
                                std::to_string(geom_.width) + " x " + std::to_string(geom_.height) + " grid");
}

bool FrontierFinder::frontierAt(const std::vector<int8_t>& v, int cx, int cy) const {
  if (!isFree(v[geom_.index(cx, cy)])) return false;
  static const int kDx[4] = {1, -1, 0, 0};
  static const int kDy[4] = {0, 0, 1, -1};
  for (int k = 0; k < 4; ++k) {
    const int nx = cx + kDx[k], ny = cy + kDy[k];
    if (geom_.inside(nx, ny) && v[geom_.index(nx, ny)] < 0) return true;
  }
  return false;
}

void FrontierFinder::grow(int32_t seed) {
  Frontier f;
  f.id = next_id_++;
  stack_.clear();
  stack_.push_back(seed);
  label_[seed] = f.id;
  double sx = 0.0, sy = 0.0;
  while (!stack_.empty()) {
    const int32_t i = stack_.back();
    stack_.pop_back();
    f.cells.push_back(i);
    const int cx = i % geom_.width, cy = i / geom_.width;
    sx += geom_.cellCentreX(cx);
    sy += geom_.cellCentreY(cy);
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        const int nx = cx + dx, ny = cy + dy;
        if ((dx == 0 && dy == 0) || !geom_.inside(nx, ny)) continue;
        const int32_t j = static_cast<int32_t>(geom_.index(nx, ny));
        if (flag_[j] && label_[j] < 0) {
          label_[j] = f.id;
          stack_.push_back(j);
        }
      }
    }
  }
  std::sort(f.cells.begin(), f.cells.end());
  const double n = static_cast<double>(f.cells.size());
  f.centroid_x = sx / n;
  f.centroid_y = sy / n;
  f.length_m = n * geom_.resolution;
  created_.push_back(f.id);
  groups_.emplace(f.id, std::move(f));
}

void FrontierFinder::compute(const mbot_common::GridGeometry& geometry, const std::vector<int8_t>& values) {
  std::string why;
  if (!geometry.valid(&why)) throw std::invalid_argument("FrontierFinder: invalid geometry: " + why);
  geom_ = geometry;
  checkSize(values);
  removed_.clear();
  created_.clear();
  for (const auto& g : groups_) removed_.push_back(g.first);
  groups_.clear();
  flag_.assign(geom_.size(), 0);
  label_.assign(geom_.size(), -1);
  for (int cy = 0; cy < geom_.height; ++cy)
    for (int cx = 0; cx < geom_.width; ++cx) flag_[geom_.index(cx, cy)] = frontierAt(values, cx, cy) ? 1 : 0;
  for (size_t i = 0; i < flag_.size(); ++i)
    if (flag_[i] && label_[i] < 0) grow(static_cast<int32_t>(i));
  last_visited_ = geom_.size();
}

void FrontierFinder::update(const std::vector<int8_t>& values, const CellBox& changed) {
  checkSize(values);
  removed_.clear();
  created_.clear();
  last_visited_ = 0;
  // R: cells whose flag may change (the box + 1); groups touching R + 1 are regrouped.
  const int rx0 = std::max(0, changed.x0 - 1), ry0 = std::max(0, changed.y0 - 1);
  const int rx1 = std::min(geom_.width - 1, changed.x1 + 1), ry1 = std::min(geom_.height - 1, changed.y1 + 1);
  if (changed.empty() || rx0 > rx1 || ry0 > ry1) return;
  for (int cy = ry0; cy <= ry1; ++cy)
    for (int cx = rx0; cx <= rx1; ++cx) flag_[geom_.index(cx, cy)] = frontierAt(values, cx, cy) ? 1 : 0;
  last_visited_ = static_cast<size_t>(rx1 - rx0 + 1) * (ry1 - ry0 + 1);
  const int ax0 = std::max(0, rx0 - 1), ay0 = std::max(0, ry0 - 1);
  const int ax1 = std::min(geom_.width - 1, rx1 + 1), ay1 = std::min(geom_.height - 1, ry1 + 1);
  std::vector<int32_t> seeds;
  for (int cy = ay0; cy <= ay1; ++cy) {
    for (int cx = ax0; cx <= ax1; ++cx) {
      const size_t i = geom_.index(cx, cy);
      const int id = label_[i];
      if (id >= 0) {
        auto it = groups_.find(id);
        for (int32_t c : it->second.cells) {
          label_[c] = -1;
          seeds.push_back(c);
        }
        removed_.push_back(id);
        groups_.erase(it);
      }
      if (flag_[i]) seeds.push_back(static_cast<int32_t>(i));
    }
  }
  for (int32_t s : seeds)
    if (flag_[s] && label_[s] < 0) grow(s);
}

std::vector<const Frontier*> FrontierFinder::frontiers() const {
  std::vector<const Frontier*> out;
  out.reserve(groups_.size());
  for (const auto& g : groups_) out.push_back(&g.second);
  std::sort(out.begin(), out.end(), [](const Frontier* a, const Frontier* b) { return a->id < b->id; });
  return out;
}

const Frontier* FrontierFinder::find(int id) const {
  auto it = groups_.find(id);
  return it == groups_.end() ? nullptr : &it->second;
}

CellBox FrontierFinder::diffBox(const mbot_common::GridGeometry& g, const std::vector<int8_t>& a,
                                const std::vector<int8_t>& b) {
  CellBox box{g.width, g.height, -1, -1};
  if (a.size() != g.size() || b.size() != g.size()) return CellBox{0, 0, g.width - 1, g.height - 1};
  for (int cy = 0; cy < g.height; ++cy) {
    const int8_t* ra = a.data() + g.index(0, cy);
    const int8_t* rb = b.data() + g.index(0, cy);
    int lo = -1, hi = -1;
    for (int cx = 0; cx < g.width; ++cx) {
      if (ra[cx] != rb[cx]) {
        if (lo < 0) lo = cx;
        hi = cx;
      }
    }
    if (lo < 0) continue;
    box.x0 = std::min(box.x0, lo);
    box.x1 = std::max(box.x1, hi);
    box.y0 = std::min(box.y0, cy);
    box.y1 = std::max(box.y1, cy);
  }
  if (box.x1 < 0) return CellBox{};
  return box;
}

}  // namespace mbot_explore

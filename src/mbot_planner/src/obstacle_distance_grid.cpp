#include "mbot_planner/obstacle_distance_grid.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <stdexcept>

namespace mbot_planner {

using mbot_common::GridGeometry;

namespace {
constexpr double kFar = 1e20;  // "no obstacle" in the squared transform
std::atomic<uint64_t> g_version{0};
}

bool ObstacleDistanceGridOptions::valid(std::string* why) const {
  if (occupied_threshold < 1 || occupied_threshold > 100) {
    if (why) *why = "occupied_threshold must be in 1..100";
    return false;
  }
  if (!(distance_cap >= 0.0)) {
    if (why) *why = "distance_cap must be >= 0 m (0 = no cap)";
    return false;
  }
  return true;
}

void distanceTransform1d(const double* f, int n, double* d, int* v, double* z) {
  // Lower envelope of the parabolas y = (q - p)^2 + f[p] for p with finite f.
  int k = -1;
  for (int q = 0; q < n; ++q) {
    if (f[q] >= kFar) continue;
    const double fq = f[q] + static_cast<double>(q) * q;
    double s = 0.0;
    while (k >= 0) {
      const int p = v[k];
      s = (fq - (f[p] + static_cast<double>(p) * p)) / (2.0 * (q - p));
      if (s > z[k]) break;
      --k;
    }
    ++k;
    v[k] = q;
    z[k] = k == 0 ? -kFar : s;
    z[k + 1] = kFar;
  }
  if (k < 0) {
    for (int q = 0; q < n; ++q) d[q] = kFar;
    return;
  }
  int j = 0;
  for (int q = 0; q < n; ++q) {
    while (z[j + 1] < q) ++j;
    const double dq = q - v[j];
    d[q] = dq * dq + f[v[j]];
  }
}

ObstacleDistanceGrid::ObstacleDistanceGrid(const ObstacleDistanceGridOptions& opts) : opts_(opts) {
  std::string why;
  if (!opts_.valid(&why)) throw std::invalid_argument("ObstacleDistanceGrid: " + why);
}

float ObstacleDistanceGrid::atWorld(double x, double y) const {
  int cx, cy;
  if (!geom_.worldToCell(x, y, &cx, &cy)) return 0.0f;
  return dist_[geom_.index(cx, cy)];
}

void ObstacleDistanceGrid::build(const GridGeometry& geometry, const std::vector<int8_t>& values) {
  if (geometry.width < 0 || geometry.height < 0 || !(geometry.resolution > 0.0) ||
      values.size() != geometry.size()) {
    throw std::invalid_argument("ObstacleDistanceGrid::build: bad geometry or values.size() != width*height");
  }
  geom_ = geometry;
  obstacle_.resize(geom_.size());
  for (size_t i = 0; i < values.size(); ++i) obstacle_[i] = isObstacleValue(values[i]) ? 1 : 0;
  dist_.assign(geom_.size(), 0.0f);
  version_ = ++g_version;
  history_.clear();
  if (geom_.size() == 0) return;
  transformWindow(0, 0, geom_.width - 1, geom_.height - 1, 0, 0, geom_.width - 1, geom_.height - 1);
}

void ObstacleDistanceGrid::updateRegion(const std::vector<int8_t>& values, int x0, int y0, int x1, int y1) {
  if (values.size() != geom_.size()) {
    throw std::invalid_argument("ObstacleDistanceGrid::updateRegion: values.size() != width*height");
  }
  if (!std::isfinite(opts_.cap())) {
    build(geom_, values);
    return;
  }
  x0 = std::max(0, x0);
  y0 = std::max(0, y0);
  x1 = std::min(geom_.width - 1, x1);
  y1 = std::min(geom_.height - 1, y1);
  if (x0 > x1 || y0 > y1) return;
  for (int y = y0; y <= y1; ++y) {
    for (int x = x0; x <= x1; ++x) {
      const size_t i = geom_.index(x, y);
      obstacle_[i] = isObstacleValue(values[i]) ? 1 : 0;
    }
  }
  const int c = static_cast<int>(std::ceil(opts_.cap() / geom_.resolution)) + 1;
  const int wx0 = std::max(0, x0 - c), wy0 = std::max(0, y0 - c);
  const int wx1 = std::min(geom_.width - 1, x1 + c), wy1 = std::min(geom_.height - 1, y1 + c);
  const uint64_t before = version_;
  transformWindow(std::max(0, x0 - 2 * c), std::max(0, y0 - 2 * c), std::min(geom_.width - 1, x1 + 2 * c),
                  std::min(geom_.height - 1, y1 + 2 * c), wx0, wy0, wx1, wy1);
  if (history_.size() >= kHistory) history_.erase(history_.begin());
  history_.push_back({before, version_, wx0, wy0, wx1, wy1});
}

bool ObstacleDistanceGrid::changedSince(uint64_t version, int* x0, int* y0, int* x1, int* y1) const {
  *x0 = geom_.width, *y0 = geom_.height, *x1 = -1, *y1 = -1;
  if (version == version_) return true;
  for (auto it = history_.rbegin(); it != history_.rend(); ++it) {
    *x0 = std::min(*x0, it->x0), *y0 = std::min(*y0, it->y0), *x1 = std::max(*x1, it->x1), *y1 = std::max(*y1, it->y1);
    if (it->from == version) return true;
  }
  return false;
}

void ObstacleDistanceGrid::transformWindow(int x0, int y0, int x1, int y1, int wx0, int wy0, int wx1,
                                           int wy1) {
  version_ = ++g_version;
  const int w = x1 - x0 + 1, h = y1 - y0 + 1;
  const int n = std::max(w, h);
  f_.resize(n);
  d_.resize(n);
  v_.resize(n);
  z_.resize(n + 1);
  col_.assign(static_cast<size_t>(w) * h, kFar);  // squared distances of the window, row-major
  // Columns.
  for (int x = 0; x < w; ++x) {
    for (int y = 0; y < h; ++y) f_[y] = obstacle_[geom_.index(x0 + x, y0 + y)] ? 0.0 : kFar;
    distanceTransform1d(f_.data(), h, d_.data(), v_.data(), z_.data());
    for (int y = 0; y < h; ++y) col_[static_cast<size_t>(y) * w + x] = d_[y];
  }
  // Rows (only the rows written back are needed).
  const double res = geom_.resolution;
  const float cap = static_cast<float>(opts_.cap());
  for (int y = wy0 - y0; y <= wy1 - y0; ++y) {
    double* row = &col_[static_cast<size_t>(y) * w];
    distanceTransform1d(row, w, d_.data(), v_.data(), z_.data());
    for (int x = wx0 - x0; x <= wx1 - x0; ++x) {
      const double d2 = d_[x];
      const float dm = d2 >= kFar ? std::numeric_limits<float>::infinity()
                                  : static_cast<float>(std::sqrt(d2) * res);
      dist_[geom_.index(x0 + x, y0 + y)] = std::min(dm, cap);
    }
  }
}

}  // namespace mbot_planner

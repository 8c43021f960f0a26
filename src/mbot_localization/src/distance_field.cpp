#include "mbot_localization/distance_field.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace mbot_localization {

namespace {
constexpr double kBig = 1e12;  // "no obstacle" squared distance (finite: keeps the envelope exact)

// 1D squared distance transform of f (Felzenszwalb & Huttenlocher 2012). Points at kBig are left
// out of the lower envelope: with n below 10^6 a finite parabola lies under every kBig one
// everywhere on the line, so they never form it (unless all are kBig: then d is kBig too).
void edt1d(const std::vector<double>& f, int n, std::vector<double>* d, std::vector<int>* v, std::vector<double>* z) {
  int k = -1;
  for (int q = 0; q < n; ++q) {
    if (f[q] >= kBig) continue;
    if (k < 0) {
      k = 0;
      (*v)[0] = q;
      (*z)[0] = -std::numeric_limits<double>::infinity();
      (*z)[1] = std::numeric_limits<double>::infinity();
      continue;
    }
    double s;
    while (true) {
      const int p = (*v)[k];
      s = ((f[q] + double(q) * q) - (f[p] + double(p) * p)) / (2.0 * q - 2.0 * p);
      if (s <= (*z)[k] && k > 0) {
        --k;
      } else {
        break;
      }
    }
    ++k;
    (*v)[k] = q;
    (*z)[k] = s;
    (*z)[k + 1] = std::numeric_limits<double>::infinity();
  }
  if (k < 0) {
    std::fill(d->begin(), d->begin() + n, kBig);
    return;
  }
  k = 0;
  for (int q = 0; q < n; ++q) {
    while ((*z)[k + 1] < q) ++k;
    const double dq = q - (*v)[k];
    (*d)[q] = dq * dq + f[(*v)[k]];
  }
}
}  // namespace

ObstacleDistanceField::ObstacleDistanceField(const mbot_mapping::OccupancyGrid& grid, double max_distance)
    : width_(grid.width()),
      height_(grid.height()),
      origin_x_(grid.originX()),
      origin_y_(grid.originY()),
      inv_res_(1.0 / grid.resolution()),
      max_distance_(max_distance) {
  if (!(max_distance > 0.0)) throw std::invalid_argument("distance field max_distance must be > 0 m");
  const int n = std::max(width_, height_);
  std::vector<double> sq(static_cast<size_t>(width_) * height_);
  const auto& cells = grid.cells();
  for (size_t i = 0; i < sq.size(); ++i) sq[i] = cells[i] > 0 ? 0.0 : kBig;
  std::vector<double> f(n), d(n), z(n + 1);
  std::vector<int> v(n);
  // Squared distances beyond the cap (in cells, rounded up) cannot make a capped distance:
  // they count as "no obstacle", which keeps most of the envelope work away.
  const double cap_cells = std::ceil(max_distance * inv_res_) + 1.0, cap_sq = cap_cells * cap_cells;
  for (int x = 0; x < width_; ++x) {  // columns: the nearest occupied cell above or below, two sweeps
    double last = -kBig;
    for (int y = 0; y < height_; ++y) {
      const size_t i = static_cast<size_t>(y) * width_ + x;
      if (sq[i] == 0.0) last = y;
      d[y] = y - last;
    }
    last = kBig;
    for (int y = height_ - 1; y >= 0; --y) {
      const size_t i = static_cast<size_t>(y) * width_ + x;
      if (sq[i] == 0.0) last = y;
      const double g = std::min(d[y], last - y);
      sq[i] = g * g <= cap_sq ? g * g : kBig;
    }
  }
  for (int y = 0; y < height_; ++y) {  // rows
    for (int x = 0; x < width_; ++x) f[x] = sq[static_cast<size_t>(y) * width_ + x];
    edt1d(f, width_, &d, &v, &z);
    for (int x = 0; x < width_; ++x) sq[static_cast<size_t>(y) * width_ + x] = d[x];
  }
  dist_.resize(sq.size());
  const double res = grid.resolution();
  for (size_t i = 0; i < sq.size(); ++i) {
    const double m = sq[i] < kBig / 2 ? std::sqrt(sq[i]) * res : max_distance_;
    dist_[i] = static_cast<float>(std::min(m, max_distance_));
  }
}

}  // namespace mbot_localization

#include "mbot_localization/distance_field.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace mbot_localization {

namespace {
constexpr double kBig = 1e12;  // "no obstacle" squared distance (finite: keeps the envelope exact)

// 1D squared distance transform of f (Felzenszwalb & Huttenlocher 2012).
void edt1d(const std::vector<double>& f, int n, std::vector<double>* d, std::vector<int>* v, std::vector<double>* z) {
  int k = 0;
  (*v)[0] = 0;
  (*z)[0] = -std::numeric_limits<double>::infinity();
  (*z)[1] = std::numeric_limits<double>::infinity();
  for (int q = 1; q < n; ++q) {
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
  for (int x = 0; x < width_; ++x) {  // columns
    for (int y = 0; y < height_; ++y) f[y] = sq[static_cast<size_t>(y) * width_ + x];
    edt1d(f, height_, &d, &v, &z);
    for (int y = 0; y < height_; ++y) sq[static_cast<size_t>(y) * width_ + x] = d[y];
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

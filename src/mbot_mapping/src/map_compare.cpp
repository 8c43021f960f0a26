#include "mbot_mapping/map_compare.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <vector>

namespace mbot_mapping {

namespace {

// Common-grid classes, ordered so that max() gives the aggregation rule.
constexpr uint8_t kUnknown = 0, kFree = 1, kOcc = 2;

struct Frame {
  double res, ox, oy;
  int w, h;
};

void rasterize(const OccupancyGrid& g, const Frame& f, std::vector<uint8_t>* out) {
  out->assign(static_cast<size_t>(f.w) * f.h, kUnknown);
  const auto& cells = g.cells();
  for (int cy = 0; cy < g.height(); ++cy) {
    const double y = g.cellCentreY(cy);
    const int ty = static_cast<int>(std::floor((y - f.oy) / f.res));
    if (ty < 0 || ty >= f.h) continue;
    for (int cx = 0; cx < g.width(); ++cx) {
      const int8_t v = cells[static_cast<size_t>(cy) * g.width() + cx];
      if (v == 0) continue;
      const int tx = static_cast<int>(std::floor((g.cellCentreX(cx) - f.ox) / f.res));
      if (tx < 0 || tx >= f.w) continue;
      uint8_t& t = (*out)[static_cast<size_t>(ty) * f.w + tx];
      t = std::max(t, v > 0 ? kOcc : kFree);
    }
  }
}

double ratio(size_t num, size_t den) {
  return den == 0 ? std::numeric_limits<double>::quiet_NaN() : static_cast<double>(num) / static_cast<double>(den);
}

}  // namespace

MapComparison compareMaps(const OccupancyGrid& a, const OccupancyGrid& b) {
  Frame f;
  f.res = std::max(a.resolution(), b.resolution());
  const double minx = std::min(a.originX(), b.originX()), miny = std::min(a.originY(), b.originY());
  const double maxx = std::max(a.originX() + a.width() * a.resolution(), b.originX() + b.width() * b.resolution());
  const double maxy = std::max(a.originY() + a.height() * a.resolution(), b.originY() + b.height() * b.resolution());
  // Origin on A's lattice at the common resolution, at or below both maps' lower-left corners.
  f.ox = a.originX() - std::ceil((a.originX() - minx) / f.res - 1e-9) * f.res;
  f.oy = a.originY() - std::ceil((a.originY() - miny) / f.res - 1e-9) * f.res;
  f.w = static_cast<int>(std::ceil((maxx - f.ox) / f.res - 1e-9));
  f.h = static_cast<int>(std::ceil((maxy - f.oy) / f.res - 1e-9));
  f.w = std::max(f.w, 1);
  f.h = std::max(f.h, 1);

  std::vector<uint8_t> ca, cb;
  rasterize(a, f, &ca);
  rasterize(b, f, &cb);
  MapComparison c;
  c.resolution = f.res;
  c.width = f.w;
  c.height = f.h;
  size_t occ_union = 0, free_union = 0, occ_both_observed = 0;
  for (size_t i = 0; i < ca.size(); ++i) {
    const uint8_t x = ca[i], y = cb[i];
    c.occupied_a += x == kOcc;
    c.occupied_b += y == kOcc;
    c.free_a += x == kFree;
    c.free_b += y == kFree;
    c.occupied_both += (x == kOcc && y == kOcc);
    c.free_both += (x == kFree && y == kFree);
    occ_union += (x == kOcc || y == kOcc);
    free_union += (x == kFree || y == kFree);
    if (x != kUnknown && y != kUnknown) {
      ++c.observed_both;
      c.class_agree += x == y;
      c.occupied_observed_union += (x == kOcc || y == kOcc);
      occ_both_observed += (x == kOcc && y == kOcc);
    }
  }
  c.occupied_iou = ratio(c.occupied_both, occ_union);
  c.occupied_iou_observed = ratio(occ_both_observed, c.occupied_observed_union);
  c.free_agreement = ratio(c.free_both, free_union);
  c.class_agreement = ratio(c.class_agree, c.observed_both);
  return c;
}

std::string toJson(const MapComparison& c) {
  std::ostringstream s;
  s.precision(6);
  auto num = [&s](double v) {
    if (std::isfinite(v)) {
      s << v;
    } else {
      s << "null";
    }
  };
  s << "{\"occupied_iou\": ";
  num(c.occupied_iou);
  s << ", \"occupied_iou_observed\": ";
  num(c.occupied_iou_observed);
  s << ", \"free_agreement\": ";
  num(c.free_agreement);
  s << ", \"class_agreement\": ";
  num(c.class_agreement);
  s << ", \"occupied_a\": " << c.occupied_a << ", \"occupied_b\": " << c.occupied_b
    << ", \"occupied_both\": " << c.occupied_both << ", \"free_a\": " << c.free_a << ", \"free_b\": " << c.free_b
    << ", \"free_both\": " << c.free_both << ", \"observed_both\": " << c.observed_both
    << ", \"class_agree\": " << c.class_agree << ", \"resolution\": ";
  num(c.resolution);
  s << ", \"width\": " << c.width << ", \"height\": " << c.height << "}";
  return s.str();
}

}  // namespace mbot_mapping

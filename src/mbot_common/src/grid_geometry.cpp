#include "mbot_common/grid_geometry.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace mbot_common {

bool GridGeometry::valid(std::string* why) const {
  std::string err;
  if (width < 0 || height < 0) {
    err = "grid size must be >= 0 (got " + std::to_string(width) + " x " + std::to_string(height) + ")";
  } else if (!(std::isfinite(resolution) && resolution > 0.0)) {
    err = "grid resolution must be finite and > 0 m";
  } else if (!std::isfinite(origin_x) || !std::isfinite(origin_y)) {
    err = "grid origin must be finite";
  }
  if (err.empty()) return true;
  if (why) *why = err;
  return false;
}

double floatToShortestDouble(float f) {
  char buf[32];
  for (int p = 1; p <= 9; ++p) {
    std::snprintf(buf, sizeof(buf), "%.*g", p, static_cast<double>(f));
    const double d = std::strtod(buf, nullptr);
    if (static_cast<float>(d) == f) return d;
  }
  return f;
}

}  // namespace mbot_common

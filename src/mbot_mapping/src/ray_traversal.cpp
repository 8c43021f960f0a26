#include "mbot_mapping/ray_traversal.h"

#include <cmath>
#include <cstdlib>
#include <stdexcept>

namespace mbot_mapping {

bool parseRayMethod(const std::string& name, RayMethod* method) {
  if (name == "bresenham") {
    *method = RayMethod::kBresenham;
  } else if (name == "step") {
    *method = RayMethod::kStepAlongRay;
  } else {
    return false;
  }
  return true;
}

const char* rayMethodName(RayMethod method) {
  return method == RayMethod::kBresenham ? "bresenham" : "step";
}

void BresenhamTraversal::traverse(double gx0, double gy0, double gx1, double gy1, std::vector<Cell>* out) const {
  out->clear();
  int x0 = static_cast<int>(std::floor(gx0)), y0 = static_cast<int>(std::floor(gy0));
  const int x1 = static_cast<int>(std::floor(gx1)), y1 = static_cast<int>(std::floor(gy1));
  const int dx = std::abs(x1 - x0), dy = -std::abs(y1 - y0);
  const int sx = x0 < x1 ? 1 : -1, sy = y0 < y1 ? 1 : -1;
  int err = dx + dy;
  out->reserve(static_cast<size_t>(std::max(dx, -dy)) + 1);
  while (true) {
    out->push_back({x0, y0});
    if (x0 == x1 && y0 == y1) break;
    const int e2 = 2 * err;
    if (e2 >= dy) {
      err += dy;
      x0 += sx;
    }
    if (e2 <= dx) {
      err += dx;
      y0 += sy;
    }
  }
}

StepAlongRayTraversal::StepAlongRayTraversal(double step_cells) : step_(step_cells) {
  if (!(step_cells > 0.0 && step_cells <= 10.0)) {
    throw std::invalid_argument("StepAlongRayTraversal: step must be in (0, 10] cells");
  }
}

void StepAlongRayTraversal::traverse(double gx0, double gy0, double gx1, double gy1, std::vector<Cell>* out) const {
  out->clear();
  const double dx = gx1 - gx0, dy = gy1 - gy0;
  const double len = std::sqrt(dx * dx + dy * dy);
  const int n = std::max(1, static_cast<int>(std::ceil(len / step_)));
  out->reserve(static_cast<size_t>(n) + 1);
  for (int i = 0; i <= n; ++i) {
    const double s = static_cast<double>(i) / n;
    const Cell c{static_cast<int>(std::floor(gx0 + s * dx)), static_cast<int>(std::floor(gy0 + s * dy))};
    if (out->empty() || out->back() != c) out->push_back(c);
  }
}

std::unique_ptr<RayTraversal> makeRayTraversal(RayMethod method, double step_cells) {
  if (method == RayMethod::kBresenham) return std::make_unique<BresenhamTraversal>();
  return std::make_unique<StepAlongRayTraversal>(step_cells);
}

}  // namespace mbot_mapping

// Ray traversal on a grid: which cells a ray from one point to another visits. Two methods
// behind one interface: Bresenham (integer line between the two end cells) and
// divide-and-step-along-ray (sample the segment every `step` cells). Core library: no ROS.
#pragma once

#include <memory>
#include <string>
#include <vector>

namespace mbot_mapping {

struct Cell {
  int x = 0;
  int y = 0;
  bool operator==(const Cell& o) const { return x == o.x && y == o.y; }
  bool operator!=(const Cell& o) const { return !(*this == o); }
};

enum class RayMethod { kBresenham, kStepAlongRay };

/// Parses "bresenham" / "step"; false for anything else.
bool parseRayMethod(const std::string& name, RayMethod* method);
const char* rayMethodName(RayMethod method);

class RayTraversal {
 public:
  virtual ~RayTraversal() = default;
  /// Appends to `out` (cleared first) the cells from the one containing (gx0, gy0) to the one
  /// containing (gx1, gy1), in order from the start; the last cell is the end cell. The points
  /// are in continuous grid coordinates (cell (i, j) spans [i, i+1) x [j, j+1)).
  virtual void traverse(double gx0, double gy0, double gx1, double gy1, std::vector<Cell>* out) const = 0;
  virtual RayMethod method() const = 0;
};

/// Bresenham's line between the two end cells: max(|dx|, |dy|) + 1 cells, 8-connected, one cell
/// per step of the major axis.
class BresenhamTraversal final : public RayTraversal {
 public:
  void traverse(double gx0, double gy0, double gx1, double gy1, std::vector<Cell>* out) const override;
  RayMethod method() const override { return RayMethod::kBresenham; }
};

/// Divide-and-step-along-ray: the segment is cut into ceil(length / step) equal steps and the
/// cell under each sample point is visited (consecutive duplicates removed). With step >= 1 cell
/// it can skip cells; with small steps it visits the 4-connected cells the segment crosses
/// (corner cuts included), so it visits more cells than Bresenham.
class StepAlongRayTraversal final : public RayTraversal {
 public:
  /// `step_cells` in (0, 10]; throws std::invalid_argument otherwise.
  explicit StepAlongRayTraversal(double step_cells = 0.5);
  void traverse(double gx0, double gy0, double gx1, double gy1, std::vector<Cell>* out) const override;
  RayMethod method() const override { return RayMethod::kStepAlongRay; }
  double stepCells() const { return step_; }

 private:
  double step_;
};

std::unique_ptr<RayTraversal> makeRayTraversal(RayMethod method, double step_cells = 0.5);

}  // namespace mbot_mapping

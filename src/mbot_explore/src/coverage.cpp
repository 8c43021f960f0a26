#include "mbot_explore/coverage.h"

#include <cmath>
#include <memory>

#include "mbot_planner/obstacle_distance_grid.h"

namespace mbot_explore {

std::vector<uint8_t> reachableArea(const mbot_common::GridGeometry& g, const std::vector<int8_t>& world, double sx,
                                   double sy, double robot_radius, int thr, std::string* error) {
  std::vector<uint8_t> out;
  if (world.size() != g.size() || g.size() == 0) {
    if (error) *error = "world values do not match its geometry";
    return out;
  }
  mbot_planner::ObstacleDistanceGridOptions o;
  o.occupied_threshold = thr;
  o.unknown_is_obstacle = true;
  o.distance_cap = 0.0;
  mbot_planner::ObstacleDistanceGrid walls(o);
  walls.build(g, world);
  const float need = static_cast<float>(robot_radius) - 1e-6f;
  int cx, cy;
  if (!g.worldToCell(sx, sy, &cx, &cy) || walls.at(cx, cy) < need) {
    if (error) *error = "the start is not on reachable floor (outside, in a wall or closer than the robot radius)";
    return out;
  }
  std::vector<uint8_t> centre(g.size(), 0);
  std::vector<int32_t> stack{static_cast<int32_t>(g.index(cx, cy))};
  centre[stack.back()] = 1;
  while (!stack.empty()) {
    const int32_t i = stack.back();
    stack.pop_back();
    const int x = i % g.width, y = i / g.width;
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        const int nx = x + dx, ny = y + dy;
        if (!g.inside(nx, ny)) continue;
        const int32_t j = static_cast<int32_t>(g.index(nx, ny));
        if (!centre[j] && walls.at(nx, ny) >= need) {
          centre[j] = 1;
          stack.push_back(j);
        }
      }
  }
  // Dilate by one robot radius: distance to the nearest reachable centre cell.
  std::vector<int8_t> marks(g.size(), 0);
  for (size_t i = 0; i < g.size(); ++i) marks[i] = centre[i] ? 100 : 0;
  mbot_planner::ObstacleDistanceGridOptions od;
  od.distance_cap = robot_radius + 2.0 * g.resolution;
  mbot_planner::ObstacleDistanceGrid near(od);
  near.build(g, marks);
  out.assign(g.size(), 0);
  for (int y = 0; y < g.height; ++y)
    for (int x = 0; x < g.width; ++x) {
      const size_t i = g.index(x, y);
      const int8_t v = world[i];
      if (v >= 0 && v < thr && near.at(x, y) <= robot_radius + 1e-6) out[i] = 1;
    }
  return out;
}

CoverageResult coverage(const mbot_common::GridGeometry& g, const std::vector<int8_t>& world, double sx, double sy,
                        const mbot_common::GridGeometry& mg, const std::vector<int8_t>& map, double robot_radius,
                        int thr, double wall_tolerance) {
  CoverageResult r;
  if (map.size() != mg.size()) {
    r.error = "map values do not match its geometry";
    return r;
  }
  const auto area = reachableArea(g, world, sx, sy, robot_radius, thr, &r.error);
  if (area.empty()) return r;
  std::unique_ptr<mbot_planner::ObstacleDistanceGrid> walls;
  if (wall_tolerance > 0.0) {
    mbot_planner::ObstacleDistanceGridOptions o;
    o.occupied_threshold = thr;
    o.unknown_is_obstacle = true;
    o.distance_cap = wall_tolerance + 2.0 * g.resolution;
    walls = std::make_unique<mbot_planner::ObstacleDistanceGrid>(o);
    walls->build(g, world);
  }
  for (int y = 0; y < g.height; ++y)
    for (int x = 0; x < g.width; ++x) {
      if (!area[g.index(x, y)]) continue;
      if (walls && walls->at(x, y) < wall_tolerance - 1e-6) {
        ++r.band_cells;
        continue;
      }
      ++r.reachable_cells;
      int mx, my;
      if (mg.worldToCell(g.cellCentreX(x), g.cellCentreY(y), &mx, &my)) {
        const int8_t v = map[mg.index(mx, my)];
        if (v >= 0 && v < thr) ++r.covered_cells;
        if (v >= 0) ++r.known_cells;
      }
    }
  r.ok = true;
  r.reachable_area_m2 = r.reachable_cells * g.resolution * g.resolution;
  r.coverage = r.reachable_cells ? static_cast<double>(r.covered_cells) / r.reachable_cells : 0.0;
  return r;
}

}  // namespace mbot_explore

// A small synthetic world for the core tests: a 4 m x 3 m room with an L-shaped obstacle
// (not symmetric, so one pose explains a scan), free inside, unknown outside the walls.
#pragma once

#include <cmath>
#include <vector>

#include "mbot_common/laser_scan.h"
#include "mbot_common/pose2d.h"
#include "mbot_mapping/occupancy_grid.h"

namespace test_world {

inline mbot_mapping::OccupancyGrid room(double res = 0.05) {
  // Grid 5 m x 4 m, origin (-0.5, -0.5); the room is [0, 4] x [0, 3].
  const int w = static_cast<int>(std::lround(5.0 / res)), h = static_cast<int>(std::lround(4.0 / res));
  mbot_mapping::OccupancyGrid g(w, h, res, -0.5, -0.5);
  for (int cy = 0; cy < h; ++cy) {
    for (int cx = 0; cx < w; ++cx) {
      const double x = g.cellCentreX(cx), y = g.cellCentreY(cy);
      const bool inside = x > 0.0 && x < 4.0 && y > 0.0 && y < 3.0;
      const bool wall = (x > -0.1 && x < 4.1 && y > -0.1 && y < 3.1) && !inside;
      const bool obstacle = (x > 2.5 && x < 2.7 && y > 0.8 && y < 2.2) || (x > 2.5 && x < 3.4 && y > 2.0 && y < 2.2) ||
                            (x > 0.6 && x < 1.0 && y > 0.4 && y < 0.8);
      if (wall || obstacle) {
        g.set(cx, cy, 60);
      } else if (inside) {
        g.set(cx, cy, -60);
      }
    }
  }
  return g;
}

/// An independent ray caster (small fixed steps) for synthetic scans.
inline double trueRange(const mbot_mapping::OccupancyGrid& g, double x, double y, double a, double max_range) {
  const double step = g.resolution() / 20.0;
  for (double r = 0.0; r <= max_range; r += step) {
    int cx, cy;
    if (!g.worldToCell(x + r * std::cos(a), y + r * std::sin(a), &cx, &cy)) return max_range + 1.0;
    if (g.at(cx, cy) > 0) return r;
  }
  return max_range + 1.0;
}

/// A 360-beam scan from `pose` (laser at the base origin); beyond max_range -> +Inf.
inline mbot_common::LaserScanData scanFrom(const mbot_mapping::OccupancyGrid& g, const mbot_common::Pose2D& pose,
                                            double max_range = 5.5, int beams = 360) {
  mbot_common::LaserScanData s;
  s.angle_min = -M_PI;
  s.angle_increment = 2.0 * M_PI / beams;
  s.range_min = 0.05;
  s.range_max = 12.0;
  for (int i = 0; i < beams; ++i) {
    const double r = trueRange(g, pose.x, pose.y, pose.theta + s.angle_min + i * s.angle_increment, max_range);
    s.ranges.push_back(r > max_range ? std::numeric_limits<float>::infinity() : static_cast<float>(r));
  }
  return s;
}

}  // namespace test_world

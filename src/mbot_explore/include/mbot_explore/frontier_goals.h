// Goal cells of frontiers (where the robot should stand to see a frontier) and the expected
// information gain there (unknown area within lidar range). Core: no ROS.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "mbot_explore/frontier_finder.h"
#include "mbot_planner/obstacle_distance_grid.h"

namespace mbot_explore {

struct FrontierGoalOptions {
  double robot_radius = 0.1;        ///< [m] > 0; the planner's
  double safety_margin = 0.02;      ///< [m] >= 0; a goal cell needs distance >= radius + margin
  double lidar_range = 3.0;         ///< [m] > 0; a goal sees a frontier cell within this range, gain radius
  double goal_search_radius = 1.5;  ///< [m] > 0; how far (through free cells) from the group a goal may be
  int max_view_checks = 16;         ///< >= 1; frontier cells tried per candidate goal for the line of sight
  /// [m] >= 0; a goal needs distance >= max(radius + margin, this): the robot stops and turns
  /// there, so it should not stand next to a door jamb (corridor centres have ~0.27 m in the maze)
  double goal_clearance = 0.2;
  /// >= 0: the gain is the unknown area *visible* from the goal within lidar_range (this many
  /// rays; occupied cells block them), so unknown space behind a known wall — outside the maze —
  /// does not count; 0: every unknown cell within lidar_range counts (UnknownAreaCounter)
  int gain_rays = 72;
  bool valid(std::string* why) const;
  double safeDistance() const { return robot_radius + safety_margin; }
  double goalDistance() const { return goal_clearance > safeDistance() ? goal_clearance : safeDistance(); }
};

struct FrontierGoal {
  int frontier_id = -1;
  bool found = false;
  int cx = -1, cy = -1;       ///< goal cell
  double x = 0.0, y = 0.0;    ///< its centre [m]
  double offset_m = 0.0;      ///< distance from the group through free cells [m]
  double gain_m2 = 0.0;       ///< unknown area within lidar_range of the goal [m^2]
  double length_m = 0.0;      ///< the group's length [m]
  /// (x, y) is a staging point on the way to the goal cell (staging.h): the goal is not reachable
  /// yet; goal_x, goal_y keep the goal cell's centre, extra_cost the relaxed rest of the path.
  bool staged = false;
  double goal_x = 0.0, goal_y = 0.0;
  double extra_cost = 0.0;    ///< cost beyond (x, y), added to the planned cost to (x, y)
};

/// Unknown area in discs, from per-row prefix counts (exact disc of cell centres); update()
/// recomputes only the rows of a changed box.
class UnknownAreaCounter {
 public:
  void compute(const mbot_common::GridGeometry& g, const std::vector<int8_t>& values);
  void update(const std::vector<int8_t>& values, const CellBox& changed);
  /// Unknown cells whose centre is within `radius_m` of cell (cx, cy)'s centre, times the cell area.
  double unknownArea(int cx, int cy, double radius_m) const;

 private:
  mbot_common::GridGeometry geom_;
  std::vector<int32_t> prefix_;  ///< per row, width + 1 entries
};

/// The unknown area [m^2] visible from cell (cx, cy)'s centre within range_m: `rays` rays at
/// equal angles, each marched in steps of half a cell until an occupied cell, the grid's edge
/// or range_m; every unknown sample at distance r adds r * (2 pi / rays) * step (the polar
/// area element). 0 for a cell outside the grid or rays < 1.
double visibleUnknownArea(const mbot_common::GridGeometry& g, const std::vector<int8_t>& values, int occupied_threshold,
                          int cx, int cy, double range_m, int rays);

/// True when the segment between the centres of two cells crosses no occupied cell
/// (supercover traversal; the end cells included).
bool lineOfSight(const mbot_common::GridGeometry& g, const std::vector<int8_t>& values, int occupied_threshold,
                 int ax, int ay, int bx, int by);

class FrontierGoalFinder {
 public:
  explicit FrontierGoalFinder(const FrontierGoalOptions& opts = FrontierGoalOptions());
  const FrontierGoalOptions& options() const { return opts_; }
  /// The nearest cell to the group (Dijkstra from its cells through known-free cells, within
  /// goal_search_radius) whose obstacle distance is >= radius + margin and from which some cell
  /// of the group is within lidar_range with a clear line of sight. found = false when none.
  /// `grid` has the geometry of the finder (else found = false).
  FrontierGoal find(const Frontier& f, const FrontierFinder& finder, const std::vector<int8_t>& values,
                    const mbot_planner::ObstacleDistanceGrid& grid, const UnknownAreaCounter* gain) const;

 private:
  FrontierGoalOptions opts_;
  mutable std::vector<float> dist_;
  mutable std::vector<uint32_t> stamp_;
  mutable std::vector<int32_t> source_;
  mutable uint32_t counter_ = 0;
};

}  // namespace mbot_explore

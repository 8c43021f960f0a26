// Staging points for frontier goals the planner cannot reach yet. Core: no ROS.
//
// The planner treats unknown cells as obstacles, so a goal can be out of reach only because
// unknown cells come too close to the way there: the shadow of a wall corner next to a door, or
// a strip the lidar saw through a gap. Those cells are seen as soon as the robot comes closer,
// but with no reachable goal the robot never does, and exploration ends early. A staging point
// is where the robot should go instead: on a relaxed shortest path from the robot to the goal,
// the last cell of the planner's safe, reachable region. The relaxed path keeps the planner's
// clearance (robot_radius + safety_margin) from occupied cells and may cross unknown cells
// (at a higher cost per metre); the robot
// itself only ever drives to the staging point, on a normal, safe plan. (SLAM inserts scans
// only while the robot moves, so standing still where the goal became unreachable shows
// nothing new: the staging point is ahead, towards the goal.)
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "mbot_common/grid_geometry.h"
#include "mbot_planner/astar_planner.h"
#include "mbot_planner/obstacle_distance_grid.h"

namespace mbot_explore {

struct StagingOptions {
  bool staging = true;                 ///< false: unreachable goals are simply unreachable
  /// The planner's options (explore_node copies its own): the relaxed path keeps safeDistance()
  /// from occupied cells and its steps cost what the planner's do (clearanceStepCost, from the
  /// distance to occupied cells), so a relaxed path is no cheaper than a safe one where both exist
  mbot_planner::AStarOptions planner;
  double staging_unknown_cost = 2.0;   ///< cost per metre of a relaxed step through an unknown cell, >= 1
  double staging_max_distance = 2.0;   ///< [m] > 0; the relaxed part of a path (outside the safe region) is at most this
  bool valid(std::string* why) const;
};

/// One staging point: the cell (sx, sy) of the planner's safe, reachable region and the cost of
/// the relaxed path (the planner's cost to the staging point + the relaxed rest).
struct StagingPoint {
  bool found = false;
  int sx = -1, sy = -1;
  double x = 0.0, y = 0.0;        ///< the staging cell's centre [m]
  double cost = 0.0;              ///< the planner's cost to the staging point + the relaxed rest to the goal
  double strict_cost = 0.0;       ///< the planner's cost to the staging point
};

class StagingSearch {
 public:
  explicit StagingSearch(const StagingOptions& opts = StagingOptions());
  const StagingOptions& options() const { return opts_; }

  /// One Dijkstra over the relaxed graph outside the cells `strict` (the planner's cost field
  /// from the robot) reaches, started from every reached cell at its edge with the planner's
  /// cost there: a cell is passable when `relaxed` (a distance grid of occupied cells only,
  /// unknown not an obstacle) gives it at least safeDistance(); diagonal steps need both side cells
  /// passable; a step costs what the planner's step with that clearance costs, times
  /// staging_unknown_cost into an unknown cell. A path
  /// leaves the reached cells once and runs at most staging_max_distance outside them. Stops once
  /// every cell of `targets` (cell indices) is settled. The geometries must be equal (else
  /// nothing is found).
  void compute(const mbot_planner::CostField& strict, const mbot_planner::ObstacleDistanceGrid& relaxed,
               const std::vector<int8_t>& values, const std::vector<int32_t>& targets);
  /// The staging point of a cell the strict field does not reach: walking back from the cell
  /// along its relaxed path, the first cell the strict field reaches; cost = the planner's cost
  /// there + the relaxed rest. found = false when the relaxed search did not reach the cell, or
  /// the strict field does (no staging needed).
  StagingPoint find(int cx, int cy) const;
  /// Cells settled by the last compute (work measure).
  size_t lastSettled() const { return settled_; }

 private:
  StagingOptions opts_;
  mbot_common::GridGeometry geom_;
  std::vector<float> strict_;    ///< the planner's costs (copied from the last compute)
  std::vector<float> cost_;      ///< relaxed path cost from the robot
  std::vector<float> outside_;   ///< length of the relaxed path outside the strict region [m]
  std::vector<int32_t> parent_;  ///< previous cell on the relaxed path (-1 at the start)
  std::vector<uint32_t> stamp_;
  uint32_t counter_ = 0;
  size_t settled_ = 0;
};

}  // namespace mbot_explore

// planner_node's options and their parameter table (mbot_common/params.h): the core options'
// tables plus the node's own fields. No ROS, so the config test reads the shipped YAML with it.
#pragma once

#include <string>

#include "mbot_common/params.h"
#include "mbot_planner/params.h"

namespace mbot_planner {

struct PlannerNodeOptions {
  AStarOptions astar;
  ObstacleDistanceGridOptions grid;
  std::string map_frame = "map";
  std::string base_frame = "base_link";
  bool publish_distance_grid = true;
  bool publish_inflated_zone = true;
  double distance_grid_display_max = 0.5;  ///< [m] > 0
  double tf_timeout = 0.5;                 ///< [s] wait for the robot pose this long, [0, 10]

  /// The node's own fields, and the distance cap against the distances the planner looks at.
  bool valid(std::string* why) const {
    const double cap = grid.cap();
    mbot_common::ParamCheck c(why);
    c.require(cap >= astar.max_distance_with_cost && cap >= astar.shortcut_clearance && cap >= astar.safeDistance(),
              "distance_cap (" + mbot_common::ParamRecorder::number(grid.distance_cap) +
                  " m) must be 0 or >= max_distance_with_cost, shortcut_clearance and robot_radius + safety_margin")
        .above("distance_grid_display_max", distance_grid_display_max, 0.0, "m")
        .range("tf_timeout", tf_timeout, 0.0, 10.0, "s")
        .notEmpty("map_frame", map_frame)
        .notEmpty("base_frame", base_frame);
    return c.ok();
  }
};

template <typename Get>
bool readPlannerNodeOptions(Get&& get, PlannerNodeOptions* o, std::string* why) {
  if (!readAStarOptions(get, &o->astar, why)) return false;
  if (!readObstacleDistanceGridOptions(get, &o->grid, why)) return false;
  get("map_frame", &o->map_frame);
  get("base_frame", &o->base_frame);
  get("tf_timeout", &o->tf_timeout);
  get("publish_distance_grid", &o->publish_distance_grid);
  get("publish_inflated_zone", &o->publish_inflated_zone);
  get("distance_grid_display_max", &o->distance_grid_display_max);
  return o->valid(why);
}

}  // namespace mbot_planner

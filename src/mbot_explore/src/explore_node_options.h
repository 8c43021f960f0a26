// explore_node's options and their one parameter table (mbot_common/params.h): the core
// options' tables (the planner's A* and distance-grid tables for the costs and the clearance,
// which must equal planner_node's) plus the node's own fields. No ROS: the config gtest reads the
// shipped YAML with it.
#pragma once

#include <string>

#include "mbot_common/params.h"
#include "mbot_explore/frontier_finder.h"
#include "mbot_explore/params.h"
#include "mbot_planner/params.h"

namespace mbot_explore {

struct ExploreNodeOptions {
  mbot_planner::AStarOptions astar;               ///< planner_node's: costs, robot_radius, safety_margin (landmarks 0)
  mbot_planner::ObstacleDistanceGridOptions grid;  ///< planner_node's: occupied_threshold, unknown, cap
  FrontierGoalOptions goals;
  StagingOptions staging;
  TargetSelectorOptions selector;
  ExplorerOptions explorer;
  std::string map_frame = "map";
  std::string base_frame = "base_link";
  double rate = 4.0;                 ///< [Hz] decision cycles, (0, 100]
  double status_rate = 1.0;          ///< [Hz] exploration_status and frontiers (also on every change), (0, 100]
  bool autostart = true;             ///< start as soon as a map and the robot's pose exist
  std::string save_map_to;           ///< map_server YAML path written on COMPLETE (empty: none)
  double recovery_after = 8.0;       ///< [s] no progress towards the target this long: back up, turn, replan, > 0
  double backup_distance = 0.1;      ///< [m] recovery: drive back this far (when the space behind is safe), >= 0
  double backup_speed = 0.08;        ///< [m/s] recovery: backing speed, > 0
  double turn_angle = 1.57;          ///< [rad] recovery: turn in place by this, >= 0
  double turn_speed = 1.0;           ///< [rad/s] recovery: turning speed, > 0
  double home_retry_period = 2.0;    ///< [s] between two plans home after a failure, > 0
  double completion_delay = 3.0;     ///< [s] no target left for this long before returning home, >= 0
  double pose_timeout = 2.0;         ///< [s] a robot pose (tf map -> base_link) older than this is stale: stop, > 0

  ExploreNodeOptions() { astar.landmarks = 0; }  // cost fields need no landmarks

  bool valid(std::string* why) const {
    mbot_common::ParamCheck c(why);
    c.rangeOpenLow("rate", rate, 0.0, 100.0, "Hz")
        .rangeOpenLow("status_rate", status_rate, 0.0, 100.0, "Hz")
        .above("recovery_after", recovery_after, 0.0, "s")
        .atLeast("backup_distance", backup_distance, 0.0, "m")
        .above("backup_speed", backup_speed, 0.0, "m/s")
        .atLeast("turn_angle", turn_angle, 0.0, "rad")
        .above("turn_speed", turn_speed, 0.0, "rad/s")
        .above("home_retry_period", home_retry_period, 0.0, "s")
        .range("completion_delay", completion_delay, 0.0, 600.0, "s")
        .above("pose_timeout", pose_timeout, 0.0, "s")
        .notEmpty("map_frame", map_frame)
        .notEmpty("base_frame", base_frame)
        .require(grid.cap() >= astar.safeDistance(),
                 "distance_cap (" + mbot_common::ParamRecorder::number(grid.distance_cap) +
                     " m) must be 0 or >= robot_radius + safety_margin");
    return c.ok();
  }
};

template <typename Get>
bool readExploreNodeOptions(Get&& get, ExploreNodeOptions* o, std::string* why) {
  // The planner's options that shape the costs and the clearance (same names and defaults as
  // planner_node's; set them to the same values). The rest of AStarOptions does not apply to a
  // cost field.
  get("robot_radius", &o->astar.robot_radius);
  get("safety_margin", &o->astar.safety_margin);
  get("max_distance_with_cost", &o->astar.max_distance_with_cost);
  get("cost_factor", &o->astar.cost_factor);
  get("cost_exponent", &o->astar.cost_exponent);
  get("max_start_adjust", &o->astar.max_start_adjust);
  if (!o->astar.valid(why)) return false;
  if (!mbot_planner::readObstacleDistanceGridOptions(get, &o->grid, why)) return false;
  o->goals.robot_radius = o->astar.robot_radius;
  o->goals.safety_margin = o->astar.safety_margin;
  if (!readFrontierGoalOptions(get, &o->goals, why)) return false;
  o->staging.planner = o->astar;
  if (!readStagingOptions(get, &o->staging, why)) return false;
  if (!readTargetSelectorOptions(get, &o->selector, why)) return false;
  if (!readExplorerOptions(get, &o->explorer, why)) return false;
  get("map_frame", &o->map_frame);
  get("base_frame", &o->base_frame);
  get("rate", &o->rate);
  get("status_rate", &o->status_rate);
  get("autostart", &o->autostart);
  get("save_map_to", &o->save_map_to);
  get("recovery_after", &o->recovery_after);
  get("backup_distance", &o->backup_distance);
  get("backup_speed", &o->backup_speed);
  get("turn_angle", &o->turn_angle);
  get("turn_speed", &o->turn_speed);
  get("home_retry_period", &o->home_retry_period);
  get("completion_delay", &o->completion_delay);
  get("pose_timeout", &o->pose_timeout);
  return o->valid(why);
}

/// The frontier finder uses the distance grid's occupied_threshold.
inline FrontierFinderOptions frontierOptions(const ExploreNodeOptions& o) {
  FrontierFinderOptions f;
  f.occupied_threshold = o.grid.occupied_threshold;
  return f;
}

}  // namespace mbot_explore

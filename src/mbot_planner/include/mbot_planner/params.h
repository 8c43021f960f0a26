// The parameter tables of the core options (the convention of mbot_common/params.h): every
// parameter is named once, its name is the field's name and its default is the field's initial
// value. Fed by ROS private parameters in the nodes (mbot_common::readRosParams), by a YAML file
// (mbot_common::YamlParams) and by mbot_common::ParamRecorder in the config test. Core library:
// no ROS.
#pragma once

#include <string>

#include "mbot_planner/astar_planner.h"
#include "mbot_planner/obstacle_distance_grid.h"
#include "mbot_planner/pure_pursuit.h"

namespace mbot_planner {

template <typename Get>
bool readAStarOptions(Get&& get, AStarOptions* o, std::string* why) {
  get("robot_radius", &o->robot_radius);
  get("safety_margin", &o->safety_margin);
  get("max_distance_with_cost", &o->max_distance_with_cost);
  get("cost_factor", &o->cost_factor);
  get("cost_exponent", &o->cost_exponent);
  get("max_expansions", &o->max_expansions);
  get("max_time_s", &o->max_time_s);
  get("max_start_adjust", &o->max_start_adjust);
  get("allow_goal_adjust", &o->allow_goal_adjust);
  get("max_goal_adjust", &o->max_goal_adjust);
  get("simplify", &o->simplify);
  get("landmarks", &o->landmarks);
  get("landmark_refresh_plans", &o->landmark_refresh_plans);
  get("shortcut_clearance", &o->shortcut_clearance);
  return o->valid(why);
}

template <typename Get>
bool readObstacleDistanceGridOptions(Get&& get, ObstacleDistanceGridOptions* o, std::string* why) {
  get("occupied_threshold", &o->occupied_threshold);
  get("unknown_is_obstacle", &o->unknown_is_obstacle);
  get("distance_cap", &o->distance_cap);
  return o->valid(why);
}

template <typename Get>
bool readPurePursuitOptions(Get&& get, PurePursuitOptions* o, std::string* why) {
  get("lookahead", &o->lookahead);
  get("linear_gain", &o->linear_gain);
  get("angular_gain", &o->angular_gain);
  get("max_linear", &o->max_linear);
  get("min_linear", &o->min_linear);
  get("max_angular", &o->max_angular);
  get("max_linear_accel", &o->max_linear_accel);
  get("max_angular_accel", &o->max_angular_accel);
  get("turn_in_place_angle", &o->turn_in_place_angle);
  get("turn_in_place_exit", &o->turn_in_place_exit);
  get("turn_gain", &o->turn_gain);
  get("goal_tolerance", &o->goal_tolerance);
  get("search_window", &o->search_window);
  get("max_corner_cut", &o->max_corner_cut);
  get("min_lookahead", &o->min_lookahead);
  return o->valid(why);
}

}  // namespace mbot_planner

// The parameter tables of the core options (the convention of mbot_common/params.h): every
// parameter is named once, its name is the field's name, its default the field's initial value.
// robot_radius, safety_margin and occupied_threshold are the planner's (read once, in the node's
// table, through mbot_planner's tables). Core: no ROS.
#pragma once

#include <string>

#include "mbot_explore/explorer.h"
#include "mbot_explore/frontier_goals.h"
#include "mbot_explore/staging.h"
#include "mbot_explore/target_selector.h"

namespace mbot_explore {

/// lidar_range, goal_search_radius, max_view_checks, goal_clearance, gain_rays (robot_radius and safety_margin come from
/// the planner's table).
template <typename Get>
bool readFrontierGoalOptions(Get&& get, FrontierGoalOptions* o, std::string* why) {
  get("lidar_range", &o->lidar_range);
  get("goal_search_radius", &o->goal_search_radius);
  get("max_view_checks", &o->max_view_checks);
  get("goal_clearance", &o->goal_clearance);
  get("gain_rays", &o->gain_rays);
  return o->valid(why);
}

/// staging, staging_unknown_cost, staging_max_distance (robot_radius comes from the planner's table).
template <typename Get>
bool readStagingOptions(Get&& get, StagingOptions* o, std::string* why) {
  get("staging", &o->staging);
  get("staging_unknown_cost", &o->staging_unknown_cost);
  get("staging_max_distance", &o->staging_max_distance);
  return o->valid(why);
}

template <typename Get>
bool readTargetSelectorOptions(Get&& get, TargetSelectorOptions* o, std::string* why) {
  get("cost_weight", &o->cost_weight);
  get("gain_weight", &o->gain_weight);
  get("min_frontier_length", &o->min_frontier_length);
  get("replan_period", &o->replan_period);
  get("hysteresis", &o->hysteresis);
  get("reached_distance", &o->reached_distance);
  get("progress_timeout", &o->progress_timeout);
  get("progress_distance", &o->progress_distance);
  get("blacklist_radius", &o->blacklist_radius);
  get("match_radius", &o->match_radius);
  get("revisit_delay", &o->revisit_delay);
  get("keep_target_when_seen", &o->keep_target_when_seen);
  return o->valid(why);
}

template <typename Get>
bool readExplorerOptions(Get&& get, ExplorerOptions* o, std::string* why) {
  get("stuck_timeout", &o->stuck_timeout);
  get("stuck_distance", &o->stuck_distance);
  get("localization_grace", &o->localization_grace);
  get("home_tolerance", &o->home_tolerance);
  get("home_plan_attempts", &o->home_plan_attempts);
  get("min_free_area", &o->min_free_area);
  return o->valid(why);
}

}  // namespace mbot_explore

// The parameter names of SLAM (the filter's, see filter_params.h, plus these), in one place.
#pragma once

#include <string>

#include "filter_params.h"
#include "mbot_localization/slam.h"

namespace mbot_localization {

template <typename Get>
bool readSlamOptions(Get&& get, SlamOptions* o, std::string* why) {
  if (!readFilterOptions(get, &o->filter, why)) return false;
  std::string mode = slamModeName(o->mode);
  get("mode", &mode);
  if (!parseSlamMode(mode, &o->mode)) {
    *why = "mode must be 'full', 'mapping_only' or 'localization_only', not '" + mode + "'";
    return false;
  }
  get("refine", &o->refine);
  get("refine_iterations", &o->refine_iterations);
  get("refine_step_xy", &o->refine_step_xy);
  get("refine_step_theta", &o->refine_step_theta);
  get("refine_min_step_xy", &o->refine_min_step_xy);
  get("field_update_interval", &o->field_update_interval);
  get("map_resolution", &o->mapper.grid.resolution);
  get("map_max_range", &o->mapper.insert.max_range);
  get("hit_odds", &o->mapper.insert.hit_odds);
  get("miss_odds", &o->mapper.insert.miss_odds);
  get("inf_clears", &o->mapper.insert.inf_clears);
  get("deskew", &o->mapper.deskew);
  return o->valid(why);
}

}  // namespace mbot_localization

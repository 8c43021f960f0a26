// The parameter names of SLAM (the filter's, see filter_params.h, plus these), in one place.
#pragma once

#include <string>

#include "filter_params.h"
#include "mbot_localization/slam.h"

namespace mbot_localization {

template <typename Get>
bool readSlamOptions(Get&& get, SlamOptions* o, std::string* why) {
  // Not validated alone: SLAM derives max_range, sigma_hit and beam_stride from the laser
  // when they are 0 (SlamOptions::valid checks the rest).
  if (!readFilterOptionsUnchecked(get, &o->filter, why)) return false;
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
  get("graph", &o->graph);
  get("node_distance", &o->node_distance);
  get("node_angle", &o->node_angle);
  get("local_map_nodes", &o->local_map_nodes);
  get("local_map_rebuild_nodes", &o->local_map_rebuild_nodes);
  get("polish", &o->polish);
  get("polish_sigma", &o->polish_sigma);
  get("weak_match_score", &o->weak_match_score);
  get("frontend_odom_fusion", &o->frontend_odom_fusion);
  get("frontend_degenerate_std", &o->frontend_degenerate_std);
  get("polish_step_xy", &o->polish_step_xy);
  get("polish_step_theta", &o->polish_step_theta);
  get("odom_sigma_xy", &o->odom_sigma_xy);
  get("odom_sigma_theta", &o->odom_sigma_theta);
  get("odom_sigma_scaled", &o->odom_sigma_scaled);
  get("match_covariance", &o->match_covariance);
  get("match_cov_step_xy", &o->match_cov_step_xy);
  get("match_cov_step_theta", &o->match_cov_step_theta);
  get("match_cov_half", &o->match_cov_half);
  get("match_cov_points", &o->match_cov_points);
  get("loop_window_sigmas", &o->loop_window_sigmas);
  get("loop_closure", &o->loop_closure);
  get("loop_search_radius", &o->loop_search_radius);
  get("loop_min_path", &o->loop_min_path);
  get("loop_submap_nodes", &o->loop_submap_nodes);
  get("loop_every", &o->loop_every);
  get("loop_min_score", &o->loop_min_score);
  get("loop_short_path", &o->loop_short_path);
  get("loop_short_min_score", &o->loop_short_min_score);
  get("loop_sigma_xy", &o->loop_sigma_xy);
  get("loop_sigma_theta", &o->loop_sigma_theta);
  get("loop_max_chi2", &o->loop_max_chi2);
  get("loop_max_chi2_increase", &o->loop_max_chi2_increase);
  get("loop_window_base", &o->loop_window_base);
  get("loop_window_per_m", &o->loop_window_per_m);
  get("loop_window_xy", &o->matcher.window_xy);
  get("loop_window_theta", &o->matcher.window_theta);
  get("loop_coarse_sigma", &o->matcher.coarse_sigma);
  get("loop_fine_sigma", &o->matcher.fine_sigma);
  get("loop_coarse_step_cells", &o->matcher.coarse_step_cells);
  get("loop_coarse_step_theta", &o->matcher.coarse_step_theta);
  get("loop_candidates", &o->matcher.candidates);
  get("loop_max_points", &o->matcher.max_points);
  get("loop_ambiguity_distance", &o->matcher.ambiguity_distance);
  get("loop_ambiguity_ratio", &o->matcher.ambiguity_ratio);
  get("graph_max_iterations", &o->pose_graph.max_iterations);
  get("graph_stop_step", &o->pose_graph.stop_step);
  get("loop_cauchy_scale", &o->pose_graph.cauchy_scale);
  return o->valid(why);
}

}  // namespace mbot_localization

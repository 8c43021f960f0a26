// The parameter names of the particle filter, in one place: read from ROS private parameters
// (nodes) or from a YAML file (offline tools) through the same table.
#pragma once

#include <string>
#include <type_traits>

#include "mbot_localization/particle_filter.h"

namespace mbot_localization {

/// Calls get(name, &value) for every filter parameter; `get` leaves the value unchanged when
/// the parameter is not set. The sensor model type is read as the string "sensor_model".
/// Returns false (with `why`) when sensor_model is not "beam" or "likelihood".
template <typename Get>
bool readFilterOptionsUnchecked(Get&& get, ParticleFilterOptions* o, std::string* why) {
  get("num_particles", &o->num_particles);
  get("global_particles", &o->global_particles);
  get("resample_ess_fraction", &o->resample_ess_fraction);
  get("alpha_slow", &o->alpha_slow);
  get("alpha_fast", &o->alpha_fast);
  get("max_injection", &o->max_injection);
  get("refine_keep", &o->refine_keep);
  get("refine_spawn", &o->refine_spawn);
  get("refine_xy", &o->refine_xy);
  get("refine_heading", &o->refine_heading);
  get("global_seed", &o->global_seed);
  get("global_seed_std_xy", &o->global_seed_std_xy);
  get("global_seed_std_theta", &o->global_seed_std_theta);
  get("global_candidates", &o->global_matcher.candidates);
  get("global_match_sigma", &o->global_matcher.sigma);
  get("global_likelihood_scale", &o->global_likelihood_scale);
  get("localized_std_xy", &o->localized_std_xy);
  get("localized_std_theta", &o->localized_std_theta);
  get("localized_cluster_weight", &o->localized_cluster_weight);
  get("lost_fast_slow_ratio", &o->lost_fast_slow_ratio);
  get("lost_fit_drop", &o->lost_fit_drop);
  get("lost_mean_fit_drop", &o->lost_mean_fit_drop);
  get("lost_fit_sigmas", &o->lost_fit_sigmas);
  get("lost_hold_time", &o->lost_hold_time);
  get("lost_long_sigmas", &o->lost_long_sigmas);
  get("lost_long_time", &o->lost_long_time);
  get("global_confirm_travel", &o->global_confirm_travel);
  get("recovery_radius", &o->recovery_radius);
  get("recovery_growth", &o->recovery_growth);
  get("recovery_delay", &o->recovery_delay);
  int seed = static_cast<int>(o->seed);
  get("seed", &seed);
  if (seed < 0) {
    *why = "seed must be >= 0 (0: random)";
    return false;
  }
  o->seed = static_cast<unsigned>(seed);
  get("k1", &o->action.k1);
  get("k2", &o->action.k2);
  get("rot_floor", &o->action.rot_floor);
  get("trans_floor", &o->action.trans_floor);
  get("cross_terms", &o->action.cross_terms);
  get("k_rot_from_trans", &o->action.k_rot_from_trans);
  get("k_trans_from_rot", &o->action.k_trans_from_rot);
  get("min_trans", &o->action.min_trans);
  get("min_rot", &o->action.min_rot);
  std::string model = sensorModelTypeName(o->sensor.type);
  get("sensor_model", &model);
  if (!parseSensorModelType(model, &o->sensor.type)) {
    *why = "sensor_model must be 'beam' or 'likelihood', not '" + model + "'";
    return false;
  }
  get("beam_stride", &o->sensor.beam_stride);
  get("max_range", &o->sensor.max_range);
  get("use_max_range", &o->sensor.use_max_range);
  get("sigma_hit", &o->sensor.sigma_hit);
  get("z_hit", &o->sensor.z_hit);
  get("z_rand", &o->sensor.z_rand);
  get("z_max", &o->sensor.z_max);
  get("field_max_distance", &o->sensor.field_max_distance);
  get("beam_on_tolerance", &o->sensor.beam_on_tolerance);
  get("beam_z_on", &o->sensor.beam_z_on);
  get("beam_z_before", &o->sensor.beam_z_before);
  get("beam_z_after", &o->sensor.beam_z_after);
  get("log_likelihood_scale", &o->sensor.log_likelihood_scale);
  get("cluster_cell_size", &o->cluster.cell_size);
  get("kld_sampling", &o->kld_sampling);
  get("kld_epsilon", &o->kld_epsilon);
  get("kld_z", &o->kld_z);
  get("kld_bin_xy", &o->kld_bin_xy);
  get("kld_bin_theta", &o->kld_bin_theta);
  get("min_particles", &o->min_particles);
  get("max_particles", &o->max_particles);
  return true;
}

/// The table above, then the options validated.
template <typename Get>
bool readFilterOptions(Get&& get, ParticleFilterOptions* o, std::string* why) {
  return readFilterOptionsUnchecked(get, o, why) && o->valid(why);
}

}  // namespace mbot_localization

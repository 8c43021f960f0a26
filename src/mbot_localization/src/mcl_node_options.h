// mcl_node's own parameters (the filter's are in filter_params.h) and the table of everything
// the node reads. No ROS headers: the config test reads the shipped YAML through the same tables.
#pragma once

#include <string>

#include "filter_params.h"
#include "mbot_common/params.h"

namespace mbot_localization {

struct MclNodeOptions {
  std::string map_file;              ///< empty: subscribe to `map`
  std::string global_frame = "map";
  std::string odom_frame = "odom";
  std::string base_frame = "base_link";
  double transform_tolerance = 0.1;  ///< map -> odom is stamped scan time + this [s], [0, 10]
  double tf_timeout = 0.5;           ///< a scan waits this long after its last beam for odometry tf [s], [0, 5]
  bool use_initial_pose = true;      ///< start at initial_pose_*; false: global localization
  double initial_pose_x = 0.0, initial_pose_y = 0.0, initial_pose_a = 0.0;  ///< [m, m, rad]
  double initial_std_xy = 0.05;      ///< [m], >= 0
  double initial_std_theta = 0.05;   ///< [rad], >= 0
  int cloud_every = 1;               ///< publish particlecloud every n sensor updates, >= 1
  double time_jump_tolerance = 1.0;  ///< a scan older than the last by more than this resets [s], > 0
  bool valid(std::string* why) const {
    mbot_common::ParamCheck c(why);
    c.notEmpty("global_frame", global_frame).notEmpty("odom_frame", odom_frame).notEmpty("base_frame", base_frame);
    c.range("transform_tolerance", transform_tolerance, 0.0, 10.0, "s").range("tf_timeout", tf_timeout, 0.0, 5.0, "s");
    c.finite("initial_pose_x", initial_pose_x, "m").finite("initial_pose_y", initial_pose_y, "m");
    c.finite("initial_pose_a", initial_pose_a, "rad");
    c.atLeast("initial_std_xy", initial_std_xy, 0.0, "m").atLeast("initial_std_theta", initial_std_theta, 0.0, "rad");
    c.atLeast("cloud_every", cloud_every, 1).above("time_jump_tolerance", time_jump_tolerance, 0.0, "s");
    return c.ok();
  }
};

template <typename Get>
bool readMclNodeOptions(Get&& get, MclNodeOptions* o, std::string* why) {
  get("map_file", &o->map_file);
  get("global_frame", &o->global_frame);
  get("odom_frame", &o->odom_frame);
  get("base_frame", &o->base_frame);
  get("transform_tolerance", &o->transform_tolerance);
  get("tf_timeout", &o->tf_timeout);
  get("use_initial_pose", &o->use_initial_pose);
  get("initial_pose_x", &o->initial_pose_x);
  get("initial_pose_y", &o->initial_pose_y);
  get("initial_pose_a", &o->initial_pose_a);
  get("initial_std_xy", &o->initial_std_xy);
  get("initial_std_theta", &o->initial_std_theta);
  get("cloud_every", &o->cloud_every);
  get("time_jump_tolerance", &o->time_jump_tolerance);
  return o->valid(why);
}

/// Everything mcl_node reads from its private namespace: its own parameters and the filter's.
struct MclNodeParams {
  MclNodeOptions node;
  ParticleFilterOptions filter;
};

template <typename Get>
bool readMclNodeParams(Get&& get, MclNodeParams* p, std::string* why) {
  if (!readMclNodeOptions(get, &p->node, why) || !readFilterOptions(get, &p->filter, why)) return false;
  if (!p->node.use_initial_pose && !globalLocalizationSupported(p->filter, why)) {
    *why = "use_initial_pose is false but " + *why;
    return false;
  }
  return true;
}

}  // namespace mbot_localization

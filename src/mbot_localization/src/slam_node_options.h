// slam_node's own parameters (SLAM's are in slam_params.h) and the table of everything the node
// reads. No ROS headers.
#pragma once

#include <string>

#include "mbot_common/params.h"
#include "slam_params.h"

namespace mbot_localization {

struct SlamNodeOptions {
  std::string global_frame = "map";
  std::string odom_frame = "odom";
  std::string base_frame = "base_link";
  std::string map_file;              ///< localization_only mode: the map (map_server YAML or BotLab .map)
  std::string save_path = "slam_map.yaml";  ///< save_map writes here (relative to the node's cwd)
  double map_publish_rate = 1.0;     ///< [Hz], (0, 100]
  double transform_tolerance = 0.1;  ///< map -> odom is stamped scan time + this [s], [0, 10]
  double tf_timeout = 0.5;           ///< a scan waits this long after its last beam for odometry tf [s], [0, 5]
  double time_jump_tolerance = 1.0;  ///< [s], > 0
  double initial_std_xy = 0.05;     ///< set_slam_mode with an initial_pose: the cloud's spread [m], [0, 1]
  double initial_std_theta = 0.05;  ///< ... [rad], [0, 1]
  bool valid(std::string* why) const {
    mbot_common::ParamCheck c(why);
    c.notEmpty("global_frame", global_frame).notEmpty("odom_frame", odom_frame).notEmpty("base_frame", base_frame);
    c.notEmpty("save_path", save_path).rangeOpenLow("map_publish_rate", map_publish_rate, 0.0, 100.0, "Hz");
    c.range("transform_tolerance", transform_tolerance, 0.0, 10.0, "s").range("tf_timeout", tf_timeout, 0.0, 5.0, "s");
    c.above("time_jump_tolerance", time_jump_tolerance, 0.0, "s");
    c.range("initial_std_xy", initial_std_xy, 0.0, 1.0, "m").range("initial_std_theta", initial_std_theta, 0.0, 1.0, "rad");
    return c.ok();
  }
};

template <typename Get>
bool readSlamNodeOptions(Get&& get, SlamNodeOptions* o, std::string* why) {
  get("global_frame", &o->global_frame);
  get("odom_frame", &o->odom_frame);
  get("base_frame", &o->base_frame);
  get("map_file", &o->map_file);
  get("save_path", &o->save_path);
  get("map_publish_rate", &o->map_publish_rate);
  get("transform_tolerance", &o->transform_tolerance);
  get("tf_timeout", &o->tf_timeout);
  get("time_jump_tolerance", &o->time_jump_tolerance);
  get("initial_std_xy", &o->initial_std_xy);
  get("initial_std_theta", &o->initial_std_theta);
  return o->valid(why);
}

/// Everything slam_node reads from its private namespace: its own parameters and SLAM's (whose
/// defaults are defaultSlamOptions(), not the filter's).
struct SlamNodeParams {
  SlamNodeOptions node;
  SlamOptions slam = defaultSlamOptions();
};

template <typename Get>
bool readSlamNodeParams(Get&& get, SlamNodeParams* p, std::string* why) {
  return readSlamNodeOptions(get, &p->node, why) && readSlamOptions(get, &p->slam, why);
}

}  // namespace mbot_localization

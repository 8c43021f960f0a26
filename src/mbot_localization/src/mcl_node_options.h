// mcl_node's own parameters (the filter's are in filter_params.h). No ROS headers: the config
// test reads the shipped YAML through the same table.
#pragma once

#include <cmath>
#include <string>

namespace mbot_localization {

struct MclNodeOptions {
  std::string map_file;              ///< empty: subscribe to `map`
  std::string global_frame = "map";
  std::string odom_frame = "odom";
  std::string base_frame = "base_link";
  double transform_tolerance = 0.1;  ///< map -> odom is stamped scan time + this [s], [0, 10]
  double tf_timeout = 0.1;           ///< wait for odometry tf at a scan's time [s], [0, 5]
  bool use_initial_pose = true;      ///< start at initial_pose_*; false: global localization
  double initial_pose_x = 0.0, initial_pose_y = 0.0, initial_pose_a = 0.0;  ///< [m, m, rad]
  double initial_std_xy = 0.05;      ///< [m], >= 0
  double initial_std_theta = 0.05;   ///< [rad], >= 0
  int cloud_every = 1;               ///< publish particlecloud every n sensor updates, >= 1
  double time_jump_tolerance = 1.0;  ///< a scan older than the last by more than this resets [s], > 0
  bool valid(std::string* why) const {
    auto bad = [&](const std::string& m) {
      *why = m;
      return false;
    };
    if (global_frame.empty() || odom_frame.empty() || base_frame.empty()) return bad("global_frame, odom_frame and base_frame must not be empty");
    if (!(transform_tolerance >= 0.0 && transform_tolerance <= 10.0)) return bad("transform_tolerance must be in [0, 10] s");
    if (!(tf_timeout >= 0.0 && tf_timeout <= 5.0)) return bad("tf_timeout must be in [0, 5] s");
    if (!std::isfinite(initial_pose_x) || !std::isfinite(initial_pose_y) || !std::isfinite(initial_pose_a))
      return bad("initial_pose_x, initial_pose_y and initial_pose_a must be finite");
    if (!(initial_std_xy >= 0.0)) return bad("initial_std_xy must be >= 0 m");
    if (!(initial_std_theta >= 0.0)) return bad("initial_std_theta must be >= 0 rad");
    if (cloud_every < 1) return bad("cloud_every must be >= 1");
    if (!(time_jump_tolerance > 0.0)) return bad("time_jump_tolerance must be > 0 s");
    return true;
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

}  // namespace mbot_localization

// slam_node's own parameters (SLAM's are in slam_params.h). No ROS headers.
#pragma once

#include <string>

namespace mbot_localization {

struct SlamNodeOptions {
  std::string global_frame = "map";
  std::string odom_frame = "odom";
  std::string base_frame = "base_link";
  std::string map_file;              ///< localization_only mode: the map (map_server YAML or BotLab .map)
  std::string save_path = "slam_map.yaml";  ///< save_map writes here (relative to the node's cwd)
  double map_publish_rate = 1.0;     ///< [Hz], (0, 100]
  double transform_tolerance = 0.1;  ///< map -> odom is stamped scan time + this [s], [0, 10]
  double tf_timeout = 0.1;           ///< [s], [0, 5]
  double time_jump_tolerance = 1.0;  ///< [s], > 0
  bool valid(std::string* why) const {
    auto bad = [&](const std::string& m) {
      *why = m;
      return false;
    };
    if (global_frame.empty() || odom_frame.empty() || base_frame.empty()) return bad("global_frame, odom_frame and base_frame must not be empty");
    if (save_path.empty()) return bad("save_path must not be empty");
    if (!(map_publish_rate > 0.0 && map_publish_rate <= 100.0)) return bad("map_publish_rate must be in (0, 100] Hz");
    if (!(transform_tolerance >= 0.0 && transform_tolerance <= 10.0)) return bad("transform_tolerance must be in [0, 10] s");
    if (!(tf_timeout >= 0.0 && tf_timeout <= 5.0)) return bad("tf_timeout must be in [0, 5] s");
    if (!(time_jump_tolerance > 0.0)) return bad("time_jump_tolerance must be > 0 s");
    return true;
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
  return o->valid(why);
}

}  // namespace mbot_localization

// map_server's options and their parameter table (private parameters, config/map_server.yaml).
// No ROS: the config test uses it too.
#pragma once

#include <string>

#include "mbot_common/params.h"

namespace mbot_mapping {

struct MapServerNodeOptions {
  std::string map_file;          ///< .yaml (map_server) or .map (BotLab); required (see complete())
  std::string frame_id = "map";  ///< frame of the published map

  bool valid(std::string* why) const {
    mbot_common::ParamCheck c(why);
    c.require(!frame_id.empty(), "frame_id must be a non-empty frame name");
    return c.ok();
  }
  /// The required parameter is set. Kept out of valid(): the shipped config (and so the
  /// defaults the config test checks) leaves map_file empty for the launch file to set.
  bool complete(std::string* why) const {
    mbot_common::ParamCheck c(why);
    c.require(!map_file.empty(), "map_file is required (a map_server .yaml or a BotLab .map file)");
    return c.ok();
  }
};

template <typename Get>
bool readMapServerNodeOptions(Get&& get, MapServerNodeOptions* o, std::string* why) {
  get("map_file", &o->map_file);
  get("frame_id", &o->frame_id);
  return o->valid(why);
}

}  // namespace mbot_mapping

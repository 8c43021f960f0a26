// map_saver's options and their parameter table (private parameters, config/map_saver.yaml,
// convert_map's --params file). No ROS: the config test uses it too.
#pragma once

#include <string>

#include "mbot_common/params.h"
#include "mbot_mapping/map_io.h"
#include "mbot_mapping/params.h"

namespace mbot_mapping {

struct MapSaverNodeOptions {
  std::string file = "map.yaml";  ///< output: .yaml (+ .pgm next to it) or .map
  MapServerSaveOptions save;      ///< mode and thresholds (map_server files)
  double timeout = 0.0;           ///< give up after this many seconds without a map; 0 = wait forever

  bool valid(std::string* why) const {
    if (!save.valid(why)) return false;
    const auto ends = [this](const std::string& e) {
      return file.size() > e.size() && file.compare(file.size() - e.size(), e.size(), e) == 0;
    };
    mbot_common::ParamCheck c(why);
    c.require(timeout >= 0.0, "timeout must be >= 0 s, got " + mbot_common::ParamRecorder::number(timeout))
        .require(ends(".yaml") || ends(".yml") || ends(".map"), "file must end in .yaml, .yml or .map, got '" + file + "'");
    return c.ok();
  }
  bool botlab() const { return file.size() > 4 && file.compare(file.size() - 4, 4, ".map") == 0; }
};

template <typename Get>
bool readMapSaverNodeOptions(Get&& get, MapSaverNodeOptions* o, std::string* why) {
  get("file", &o->file);
  if (!readMapServerSaveOptions(get, &o->save, why)) return false;
  get("timeout", &o->timeout);
  return o->valid(why);
}

}  // namespace mbot_mapping

// mapping_node's options and their parameter table (private parameters, config/mapping_node.yaml,
// the bag tools' --params file). No ROS: the config test uses it too.
#pragma once

#include <string>

#include "mbot_common/params.h"
#include "mbot_mapping/mapper.h"
#include "mbot_mapping/occupancy_grid.h"
#include "mbot_mapping/params.h"

namespace mbot_mapping {

struct MappingNodeOptions {
  MapperOptions mapper;
  std::string pose_source = "tf";                 ///< "tf" (map_frame -> base_frame) or "topic"
  std::string pose_topic = "ground_truth/odom";   ///< nav_msgs/Odometry, when pose_source = topic
  std::string map_frame = "map";
  std::string base_frame = "base_link";
  double publish_rate = 1.0;       ///< map publications per second [Hz], (0, 100]
  double pose_wait = 0.5;          ///< how long a scan may wait for poses covering it [s], [0, 10]
  double pose_tolerance = 0.05;    ///< pose data may end this much before a beam [s], [0, 1]
  OccupancyValueOptions values;    ///< published values: trinary or probability scale
  std::string save_path = "mbot_map.yaml";  ///< where save_map writes (.yaml or .map); read at each call

  /// The mapper options first, then the node's own; false with the parameter and its range.
  bool valid(std::string* why) const {
    if (!mapper.valid(why)) return false;
    mbot_common::ParamCheck c(why);
    c.require(pose_source == "tf" || pose_source == "topic", "pose_source must be tf or topic, got '" + pose_source + "'")
        .require(pose_source != "topic" || !pose_topic.empty(),
                 "pose_topic must be a topic name when pose_source is topic")
        .require(!map_frame.empty() && !base_frame.empty(), "map_frame and base_frame must be non-empty frame names")
        .rangeOpenLow("publish_rate", publish_rate, 0.0, 100.0, "Hz")
        .range("pose_wait", pose_wait, 0.0, 10.0, "s")
        .range("pose_tolerance", pose_tolerance, 0.0, 1.0, "s")
        .rangeOpenLow("log_odds_scale", values.log_odds_scale, 0.0, 10.0);
    return c.ok();
  }
};

/// mapping_node's parameter table: the mapper's (readMapperOptions), then the node's.
template <typename Get>
bool readMappingNodeOptions(Get&& get, MappingNodeOptions* o, std::string* why) {
  if (!readMapperOptions(get, &o->mapper, why)) return false;
  get("pose_source", &o->pose_source);
  get("pose_topic", &o->pose_topic);
  get("map_frame", &o->map_frame);
  get("base_frame", &o->base_frame);
  get("pose_wait", &o->pose_wait);
  get("pose_tolerance", &o->pose_tolerance);
  get("publish_rate", &o->publish_rate);
  get("probability", &o->values.probability);
  get("log_odds_scale", &o->values.log_odds_scale);
  get("save_path", &o->save_path);
  return o->valid(why);
}

}  // namespace mbot_mapping

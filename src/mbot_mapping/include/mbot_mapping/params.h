// The parameter tables of mbot_mapping's core options (see mbot_common/params.h): each names
// every parameter once, the parameter's name is the field's name and its default is the
// field's initial value. Fed by ROS private parameters in the nodes, by YAML files and
// command-line flags in the offline tools and by ParamRecorder in the config test.
// Core library: no ROS.
#pragma once

#include <string>

#include "mbot_mapping/map_io.h"
#include "mbot_mapping/mapper.h"
#include "mbot_mapping/ray_traversal.h"

namespace mbot_mapping {

/// The grid, insertion and de-skew options of a Mapper (mapping_node's mapping parameters and
/// the bag tools' mapping flags). `ray_method` is read as the string "bresenham" or "step".
template <typename Get>
bool readMapperOptions(Get&& get, MapperOptions* o, std::string* why) {
  OccupancyGridOptions& g = o->grid;
  ScanInserterOptions& in = o->insert;
  get("resolution", &g.resolution);
  get("width", &g.width);
  get("height", &g.height);
  get("origin_x", &g.origin_x);
  get("origin_y", &g.origin_y);
  get("grow", &g.grow);
  get("grow_margin", &g.grow_margin);
  get("max_cells", &g.max_cells);
  get("hit_odds", &in.hit_odds);
  get("miss_odds", &in.miss_odds);
  get("max_range", &in.max_range);
  get("inf_clears", &in.inf_clears);
  std::string ray = rayMethodName(in.ray_method);
  get("ray_method", &ray);
  if (!parseRayMethod(ray, &in.ray_method)) {
    if (why) *why = "ray_method must be bresenham or step, got '" + ray + "'";
    return false;
  }
  get("step_cells", &in.step_cells);
  get("deskew", &o->deskew);
  return o->valid(why);
}

/// How a map_server map is written (map_saver's and convert_map's): `mode` is read as the
/// string "trinary", "scale" or "raw".
template <typename Get>
bool readMapServerSaveOptions(Get&& get, MapServerSaveOptions* o, std::string* why) {
  std::string mode = mapModeName(o->mode);
  get("mode", &mode);
  if (!parseMapMode(mode, &o->mode)) {
    if (why) *why = "mode must be trinary, scale or raw, got '" + mode + "'";
    return false;
  }
  get("occupied_thresh", &o->occupied_thresh);
  get("free_thresh", &o->free_thresh);
  return o->valid(why);
}

}  // namespace mbot_mapping

// The options of the offline tools, read through the nodes' parameter tables: `--params FILE`
// (YamlParams, a node's config file; unknown keys are an error), then `--<parameter> VALUE`
// flags with the parameters' names (--resolution 0.05 --hit_odds 3 --ray_method step
// --deskew false ...). Header only, no ROS.
#pragma once

#include <string>

#include "map_saver_options.h"
#include "mapping_node_options.h"
#include "mbot_common/params.h"
#include "mbot_common/tool_args.h"
#include "mbot_common/tool_params.h"
#include "mbot_common/yaml_params.h"
#include "mbot_mapping/params.h"

namespace mbot_mapping {

using mbot_common::expectNoMoreArgs;
using mbot_common::FlagParams;

/// The bag tools' options: mapping_node's table from --params (config/mapping_node.yaml is
/// accepted as is; the tools use its mapper options, base_frame and pose_tolerance), then the
/// mapper's parameters as flags. Unless width or height is given (file or flag), the initial grid
/// is 10 m square around the origin at any resolution (width = height = 10 m / resolution).
inline MappingNodeOptions mappingToolOptions(mbot_common::ToolArgs& args) {
  MappingNodeOptions o;
  const mbot_common::YamlParams file =
      mbot_common::readParamsFile(args.take("--params"), &o, readMappingNodeOptions<mbot_common::YamlParams&>);
  const bool sized = file.has("width") || file.has("height") || args.has("--width") || args.has("--height");
  FlagParams flags(&args);
  std::string why;
  if (!readMapperOptions(flags, &o.mapper, &why)) throw mbot_common::ArgError("invalid mapping option: " + why);
  if (!sized) {
    o.mapper.grid.width = static_cast<int>(10.0 / o.mapper.grid.resolution);
    o.mapper.grid.height = o.mapper.grid.width;
  }
  if (!o.valid(&why)) throw mbot_common::ArgError("invalid mapping option: " + why);
  return o;
}

/// convert_map's options: map_saver's table from --params (config/map_saver.yaml is accepted;
/// the tool uses mode and the thresholds), then --mode, --occupied_thresh, --free_thresh.
inline MapServerSaveOptions saveToolOptions(mbot_common::ToolArgs& args) {
  MapSaverNodeOptions o;
  mbot_common::readParamsFile(args.take("--params"), &o, readMapSaverNodeOptions<mbot_common::YamlParams&>);
  FlagParams flags(&args);
  std::string why;
  if (!readMapServerSaveOptions(flags, &o.save, &why)) throw mbot_common::ArgError("invalid option: " + why);
  return o.save;
}

}  // namespace mbot_mapping

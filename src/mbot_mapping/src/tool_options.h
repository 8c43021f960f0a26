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
#include "mbot_common/yaml_params.h"
#include "mbot_mapping/params.h"

namespace mbot_mapping {

/// A getter for the parameter tables over command-line flags: get("name", &v) takes
/// "--name VALUE" when present (numbers and integers parsed strictly, bools true / false);
/// absent flags leave the value unchanged. Errors are mbot_common::ArgError naming the flag.
class FlagParams {
 public:
  explicit FlagParams(mbot_common::ToolArgs* args) : args_(args) {}
  void operator()(const std::string& name, double* v) { *v = args_->number("--" + name, *v); }
  void operator()(const std::string& name, int* v) { *v = args_->integer("--" + name, *v); }
  void operator()(const std::string& name, std::string* v) { *v = args_->take("--" + name, *v); }
  void operator()(const std::string& name, bool* v) {
    if (!args_->has("--" + name)) return;
    const std::string s = args_->take("--" + name);
    if (s == "true" || s == "1") {
      *v = true;
    } else if (s == "false" || s == "0") {
      *v = false;
    } else {
      throw mbot_common::ArgError("--" + name + ": expected true or false, got '" + s + "'");
    }
  }

 private:
  mbot_common::ToolArgs* args_;
};

/// Throws mbot_common::ArgError for anything left on the command line ("unknown option --x" for
/// an option no table or tool asked for).
inline void expectNoMoreArgs(const mbot_common::ToolArgs& args) {
  args.positional();
  args.done();
}

/// Reads `--params FILE` (if given) through `read`, the whole table of a node, rejecting keys
/// the table does not know; true when a file was read. Throws mbot_common::ParamError.
template <typename Options, typename Read>
bool readParamsFile(mbot_common::ToolArgs& args, Options* o, Read&& read, mbot_common::YamlParams* file) {
  const std::string path = args.take("--params");
  if (path.empty()) return false;
  *file = mbot_common::YamlParams(path);
  std::string why;
  if (!read(*file, o, &why)) throw mbot_common::ParamError(path + ": invalid parameter: " + why);
  file->checkAllUsed();
  return true;
}

/// The bag tools' options: mapping_node's table from --params (config/mapping_node.yaml is
/// accepted as is; the tools use its mapper options, base_frame and pose_tolerance), then the
/// mapper's parameters as flags. Unless width or height is given (file or flag), the initial grid
/// is 10 m square around the origin at any resolution (width = height = 10 m / resolution).
inline MappingNodeOptions mappingToolOptions(mbot_common::ToolArgs& args) {
  MappingNodeOptions o;
  mbot_common::YamlParams file;
  const bool from_file = readParamsFile(args, &o, readMappingNodeOptions<mbot_common::YamlParams&>, &file);
  const bool sized = (from_file && (file.has("width") || file.has("height"))) || args.has("--width") ||
                     args.has("--height");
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
  mbot_common::YamlParams file;
  readParamsFile(args, &o, readMapSaverNodeOptions<mbot_common::YamlParams&>, &file);
  FlagParams flags(&args);
  std::string why;
  if (!readMapServerSaveOptions(flags, &o.save, &why)) throw mbot_common::ArgError("invalid option: " + why);
  return o.save;
}

}  // namespace mbot_mapping

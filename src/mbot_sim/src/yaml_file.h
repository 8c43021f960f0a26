// Reading a YAML file that must hold a mapping, with one set of error messages for every
// file the simulator reads (map files, scene keys, camera_info files). Internal header.
#pragma once

#include <yaml-cpp/yaml.h>

#include <string>

namespace mbot_sim {

/// The root mapping of the YAML file at `path`; throws `Error` ("<what> '<path>': cannot open
/// the file" / "not valid YAML (...)" / "expected a YAML mapping").
template <typename Error>
YAML::Node loadYamlMapping(const std::string& path, const std::string& what) {
  const std::string ctx = what + " '" + path + "': ";
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    throw Error(ctx + "cannot open the file");
  } catch (const YAML::Exception& e) {
    throw Error(ctx + "not valid YAML (" + e.msg + ")");
  }
  if (!root.IsMap()) throw Error(ctx + "expected a YAML mapping");
  return root;
}

}  // namespace mbot_sim

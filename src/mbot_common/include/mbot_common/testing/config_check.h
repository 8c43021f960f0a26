// gtest helpers for the config tests every node has (header only; link gtest): the shipped
// YAML is read by the node's parameter tables with no unknown key, equals the code defaults,
// passes validation, and every parameter is in the package README's tables.
//
//   TEST(Config, PlannerNodeYaml) {
//     mbot_common::config_check::expectYamlMatchesDefaults<PlannerNodeOptions>(
//         PACKAGE_DIR "/config/planner_node.yaml", readPlannerNodeOptions<...>);
//   }
#pragma once

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>

#include "mbot_common/params.h"
#include "mbot_common/yaml_params.h"

namespace mbot_common {
namespace config_check {

inline std::string readTextFile(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// `read(get, &options, &why)` is the node's whole parameter table (a generic lambda that
/// accepts any getter). Reads the YAML into a default `Options`, and compares every parameter
/// with the defaults.
template <typename Options, typename Read>
void expectYamlMatchesDefaults(const std::string& yaml_file, Read read, const Options& defaults = Options()) {
  SCOPED_TRACE(yaml_file);
  Options d = defaults, loaded = defaults;
  ParamRecorder rd, rl;
  std::string why;
  ASSERT_TRUE(read(rd, &d, &why)) << "defaults invalid: " << why;
  YamlParams yp(yaml_file);
  ASSERT_TRUE(read(yp, &loaded, &why)) << why;
  const auto unused = yp.unusedKeys();
  EXPECT_TRUE(unused.empty()) << "unknown key in the yaml: " << (unused.empty() ? "" : unused.front());
  ASSERT_TRUE(read(rl, &loaded, &why)) << why;
  ASSERT_EQ(rd.values().size(), rl.values().size());
  for (const auto& kv : rd.values()) {
    EXPECT_EQ(kv.second, rl.values().at(kv.first)) << "parameter " << kv.first << ": yaml differs from the code default";
    EXPECT_TRUE(yp.has(kv.first)) << "parameter " << kv.first << " is missing from " << yaml_file;
  }
}

/// Every parameter that `read` asks for is a row "| `name` |" of the README.
template <typename Options, typename Read>
void expectReadmeDocuments(const std::string& readme_file, Read read, const Options& defaults = Options()) {
  SCOPED_TRACE(readme_file);
  const std::string readme = readTextFile(readme_file);
  ASSERT_FALSE(readme.empty()) << "cannot read " << readme_file;
  Options o = defaults;
  ParamRecorder r;
  std::string why;
  ASSERT_TRUE(read(r, &o, &why)) << why;
  for (const auto& n : undocumentedParameters(readme, r.names())) {
    ADD_FAILURE() << "parameter " << n << " is not in the README's parameter table";
  }
}

}  // namespace config_check
}  // namespace mbot_common

// The shipped config/forklift_node.yaml: every key is read by the node's table (no unknown key),
// every value equals the code default, the values pass validation, and every parameter is a
// row of the README's parameter tables; invalid node values name the parameter.
#include <gtest/gtest.h>

#include <string>
#include <utility>
#include <vector>

#include "../src/forklift_node_options.h"
#include "mbot_common/testing/config_check.h"
#include "mbot_common/yaml_params.h"

using namespace mbot_forklift;
namespace cc = mbot_common::config_check;

namespace {
const auto kNodeTable = [](auto& get, ForkliftNodeOptions* o, std::string* why) {
  return readForkliftNodeOptions(get, o, why);
};
const std::string kDir = PACKAGE_DIR;
}  // namespace

TEST(Config, ForkliftNodeYamlMatchesDefaults) {
  cc::expectYamlMatchesDefaults<ForkliftNodeOptions>(kDir + "/config/forklift_node.yaml", kNodeTable);
}

TEST(Config, ReadmeDocumentsEveryNodeParameter) {
  cc::expectReadmeDocuments<ForkliftNodeOptions>(kDir + "/README.md", kNodeTable);
}

TEST(Config, NodeTableHasTheCoreAndTheNodeParameters) {
  ForkliftNodeOptions o;
  mbot_common::ParamRecorder r;
  std::string why;
  ASSERT_TRUE(readForkliftNodeOptions(r, &o, &why)) << why;
  EXPECT_EQ(r.names().size(), 28u + 18u + 28u + 14u);
}

TEST(Config, InvalidNodeValuesNameTheParameter) {
  const std::vector<std::pair<std::string, std::string>> cases{
      {"rate", "rate: 0.0"},
      {"state_rate", "state_rate: 200.0"},
      {"map_frame", "map_frame: ''"},
      {"encoder_timeout", "encoder_timeout: 0.0"},
      {"duty_check_time", "duty_check_time: -1.0"},
      {"tf_timeout", "tf_timeout: 10.0"},
      {"plan_tolerance", "plan_tolerance: -0.1"},
      {"follow_start_timeout", "follow_start_timeout: 0.0"},
      {"lift/max_speed", "lift:\n  max_speed: 0.0"},
      {"standoff", "standoff: -0.25"},
      {"pallet_depth", "pallet_depth: 0.0"}};
  for (const auto& c : cases) {
    ForkliftNodeOptions o;
    std::string why;
    auto get = mbot_common::YamlParams::fromString(c.second);
    EXPECT_FALSE(kNodeTable(get, &o, &why)) << c.second;
    EXPECT_NE(why.find(c.first), std::string::npos) << c.second << " -> " << why;
  }
}

// The shipped config/explore_node.yaml: every key is read by the node's table (no unknown key),
// every value equals the code default, the values pass validation, and every parameter is a
// row of the README's parameter table; invalid values name the parameter.
#include <gtest/gtest.h>

#include <string>
#include <utility>
#include <vector>

#include "../src/explore_node_options.h"
#include "mbot_common/testing/config_check.h"
#include "mbot_common/yaml_params.h"

using namespace mbot_explore;
namespace cc = mbot_common::config_check;

namespace {
const auto kTable = [](auto& get, ExploreNodeOptions* o, std::string* why) { return readExploreNodeOptions(get, o, why); };
const std::string kDir = PACKAGE_DIR;
}  // namespace

TEST(Config, ExploreNodeYamlMatchesDefaults) {
  cc::expectYamlMatchesDefaults<ExploreNodeOptions>(kDir + "/config/explore_node.yaml", kTable);
}

TEST(Config, ReadmeDocumentsEveryParameter) {
  cc::expectReadmeDocuments<ExploreNodeOptions>(kDir + "/README.md", kTable);
}

TEST(Config, TableNamesEveryFieldOnceAndSharesThePlannersValues) {
  ExploreNodeOptions o;
  mbot_common::ParamRecorder r;
  std::string why;
  ASSERT_TRUE(readExploreNodeOptions(r, &o, &why)) << why;
  EXPECT_EQ(r.names().size(), 49u);
  // robot_radius and safety_margin are read once and reach the goal finder.
  auto get = mbot_common::YamlParams::fromString("robot_radius: 0.15\nsafety_margin: 0.05\noccupied_threshold: 65\n");
  ExploreNodeOptions p;
  ASSERT_TRUE(readExploreNodeOptions(get, &p, &why)) << why;
  EXPECT_DOUBLE_EQ(p.goals.robot_radius, 0.15);
  EXPECT_DOUBLE_EQ(p.goals.safeDistance(), 0.2);
  EXPECT_EQ(frontierOptions(p).occupied_threshold, 65);
  EXPECT_EQ(p.astar.landmarks, 0);
}

TEST(Config, InvalidValuesNameTheParameter) {
  const std::vector<std::pair<std::string, std::string>> cases{
      {"robot_radius", "robot_radius: -0.1"},     {"lidar_range", "lidar_range: 0.0"},
      {"replan_period", "replan_period: 0.0"},    {"hysteresis", "hysteresis: -1.0"},
      {"stuck_timeout", "stuck_timeout: 0.0"},    {"home_plan_attempts", "home_plan_attempts: 0"},
      {"rate", "rate: 0.0"},                      {"map_frame", "map_frame: ''"},
      {"distance_cap", "distance_cap: 0.05"},     {"max_view_checks", "max_view_checks: 0"},
      {"backup_speed", "backup_speed: 0.0"},      {"occupied_threshold", "occupied_threshold: 0"},
      {"min_free_area", "min_free_area: -1.0"}};
  for (const auto& c : cases) {
    ExploreNodeOptions o;
    std::string why;
    auto get = mbot_common::YamlParams::fromString(c.second);
    EXPECT_FALSE(kTable(get, &o, &why)) << c.second;
    EXPECT_NE(why.find(c.first), std::string::npos) << c.second << " -> " << why;
  }
}

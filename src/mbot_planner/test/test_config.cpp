// The shipped config/*.yaml of both nodes: every key is read by the node's parameter table (no
// unknown key), every value equals the code default, the values pass validation, and every
// parameter is a row of the README's parameter tables.
#include <gtest/gtest.h>

#include <string>
#include <utility>
#include <vector>

#include "../src/motion_controller_node_options.h"
#include "../src/planner_node_options.h"
#include "mbot_common/testing/config_check.h"

using namespace mbot_planner;
namespace cc = mbot_common::config_check;

namespace {
const auto kPlannerTable = [](auto& get, PlannerNodeOptions* o, std::string* why) {
  return readPlannerNodeOptions(get, o, why);
};
const auto kControllerTable = [](auto& get, MotionControllerNodeOptions* o, std::string* why) {
  return readMotionControllerNodeOptions(get, o, why);
};
const std::string kDir = PACKAGE_DIR;
}  // namespace

TEST(Config, PlannerNodeYamlMatchesDefaults) {
  cc::expectYamlMatchesDefaults<PlannerNodeOptions>(kDir + "/config/planner_node.yaml", kPlannerTable);
}

TEST(Config, MotionControllerNodeYamlMatchesDefaults) {
  cc::expectYamlMatchesDefaults<MotionControllerNodeOptions>(kDir + "/config/motion_controller_node.yaml",
                                                             kControllerTable);
}

TEST(Config, ReadmeDocumentsEveryParameter) {
  cc::expectReadmeDocuments<PlannerNodeOptions>(kDir + "/README.md", kPlannerTable);
  cc::expectReadmeDocuments<MotionControllerNodeOptions>(kDir + "/README.md", kControllerTable);
}

TEST(Config, TablesNameEveryFieldOnce) {
  // The parameter names are the fields' names, and the renamed ones are gone.
  PlannerNodeOptions p;
  mbot_common::ParamRecorder r;
  std::string why;
  ASSERT_TRUE(readPlannerNodeOptions(r, &p, &why)) << why;
  EXPECT_EQ(r.names().size(), 23u);
  EXPECT_EQ(r.values().at("publish_inflated_zone"), "true");
  EXPECT_EQ(r.values().at("landmark_refresh_plans"), "20");
  EXPECT_EQ(r.values().count("max_time_s"), 1u);
  EXPECT_EQ(r.values().at("max_time_s"), "0.5");
  EXPECT_EQ(r.values().count("max_planning_time"), 0u);
  EXPECT_EQ(r.values().at("distance_cap"), "1");
  MotionControllerNodeOptions m;
  mbot_common::ParamRecorder rm;
  ASSERT_TRUE(readMotionControllerNodeOptions(rm, &m, &why)) << why;
  EXPECT_EQ(rm.names().size(), 21u);
}

namespace {
// The reason `read` gives for the YAML text (which must be invalid).
template <typename Options, typename Read>
std::string whyInvalid(Read read, const std::string& yaml) {
  Options o;
  std::string why;
  auto get = mbot_common::YamlParams::fromString(yaml);
  EXPECT_FALSE(read(get, &o, &why)) << yaml;
  return why;
}
}  // namespace

TEST(Config, InvalidValuesNameTheParameter) {
  const std::vector<std::pair<std::string, std::string>> planner{
      {"robot_radius", "robot_radius: -0.1"},  {"max_time_s", "max_time_s: -1.0"},
      {"distance_cap", "distance_cap: 0.05"},  {"distance_cap", "distance_cap: -1.0"},
      {"tf_timeout", "tf_timeout: 11.0"},      {"map_frame", "map_frame: ''"},
      {"distance_grid_display_max", "distance_grid_display_max: 0.0"},
      {"landmark_refresh_plans", "landmark_refresh_plans: -1"}};
  for (const auto& c : planner) {
    EXPECT_NE(whyInvalid<PlannerNodeOptions>(kPlannerTable, c.second).find(c.first), std::string::npos) << c.second;
  }
  const std::vector<std::pair<std::string, std::string>> controller{
      {"lookahead", "lookahead: 0.0"}, {"turn_in_place_exit", "turn_in_place_exit: 3.0"}, {"rate", "rate: 0.5"},
      {"min_lookahead", "min_lookahead: 0.5"}, {"max_corner_cut", "max_corner_cut: -1.0"},
      {"pose_timeout", "pose_timeout: 0.0"}, {"base_frame", "base_frame: ''"},
      {"correction_timeout", "correction_timeout: 0.0"}};
  for (const auto& c : controller) {
    EXPECT_NE(whyInvalid<MotionControllerNodeOptions>(kControllerTable, c.second).find(c.first), std::string::npos)
        << c.second;
  }
  // distance_cap 0 = no cap: valid with any planner distances.
  PlannerNodeOptions o;
  std::string why;
  auto get = mbot_common::YamlParams::fromString("distance_cap: 0.0\nmax_distance_with_cost: 5.0");
  EXPECT_TRUE(readPlannerNodeOptions(get, &o, &why)) << why;
}

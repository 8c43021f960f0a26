// The shipped config/*.yaml of both nodes: every key is read by the node's parameter table (no
// unknown key), every value equals the code default, the values pass validation, and every
// parameter is a row of the README's parameter tables.
#include <gtest/gtest.h>

#include <string>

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
  EXPECT_EQ(r.names().size(), 21u);
  EXPECT_EQ(r.values().count("max_time_s"), 1u);
  EXPECT_EQ(r.values().at("max_time_s"), "0.5");
  EXPECT_EQ(r.values().count("max_planning_time"), 0u);
  EXPECT_EQ(r.values().at("distance_cap"), "1");
  MotionControllerNodeOptions m;
  mbot_common::ParamRecorder rm;
  ASSERT_TRUE(readMotionControllerNodeOptions(rm, &m, &why)) << why;
  EXPECT_EQ(rm.names().size(), 17u);
}

TEST(Config, InvalidValuesNameTheParameter) {
  auto planner = [](const std::string& yaml) {
    PlannerNodeOptions o;
    std::string why;
    auto get = mbot_common::YamlParams::fromString(yaml);
    EXPECT_FALSE(readPlannerNodeOptions(get, &o, &why)) << yaml;
    return why;
  };
  EXPECT_NE(planner("robot_radius: -0.1").find("robot_radius"), std::string::npos);
  EXPECT_NE(planner("max_time_s: -1.0").find("max_time_s"), std::string::npos);
  EXPECT_NE(planner("distance_cap: 0.05").find("distance_cap"), std::string::npos);
  EXPECT_NE(planner("distance_cap: -1.0").find("distance_cap"), std::string::npos);
  EXPECT_NE(planner("tf_timeout: 11.0").find("tf_timeout"), std::string::npos);
  EXPECT_NE(planner("map_frame: ''").find("map_frame"), std::string::npos);
  EXPECT_NE(planner("distance_grid_display_max: 0.0").find("distance_grid_display_max"), std::string::npos);
  auto controller = [](const std::string& yaml) {
    MotionControllerNodeOptions o;
    std::string why;
    auto get = mbot_common::YamlParams::fromString(yaml);
    EXPECT_FALSE(readMotionControllerNodeOptions(get, &o, &why)) << yaml;
    return why;
  };
  EXPECT_NE(controller("lookahead: 0.0").find("lookahead"), std::string::npos);
  EXPECT_NE(controller("turn_in_place_exit: 3.0").find("turn_in_place_exit"), std::string::npos);
  EXPECT_NE(controller("rate: 0.5").find("rate"), std::string::npos);
  EXPECT_NE(controller("pose_timeout: 0.0").find("pose_timeout"), std::string::npos);
  EXPECT_NE(controller("base_frame: ''").find("base_frame"), std::string::npos);
  // distance_cap 0 = no cap: valid with any planner distances.
  PlannerNodeOptions o;
  std::string why;
  auto get = mbot_common::YamlParams::fromString("distance_cap: 0.0\nmax_distance_with_cost: 5.0");
  EXPECT_TRUE(readPlannerNodeOptions(get, &o, &why)) << why;
}

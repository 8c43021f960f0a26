// The shipped config yaml files: every key is read by the node's parameter table (no unknown
// key), every value equals the code default, the values pass validation, and every parameter
// is documented in the README's parameter table (mbot_common/testing/config_check.h).
#include <gtest/gtest.h>

#include <string>

#include "../src/filter_params.h"
#include "../src/mcl_node_options.h"
#include "../src/slam_node_options.h"
#include "../src/slam_params.h"
#include "mbot_common/params.h"
#include "mbot_common/testing/config_check.h"
#include "mbot_common/yaml_params.h"

using namespace mbot_localization;
namespace config_check = mbot_common::config_check;

namespace {
// The nodes' whole tables, for any getter.
const auto kMclNodeTable = [](auto& get, MclNodeParams* p, std::string* why) { return readMclNodeParams(get, p, why); };
const auto kSlamNodeTable = [](auto& get, SlamNodeParams* p, std::string* why) { return readSlamNodeParams(get, p, why); };
}  // namespace

TEST(Config, McLNodeYamlMatchesDefaults) {
  config_check::expectYamlMatchesDefaults<MclNodeParams>(PACKAGE_DIR "/config/mcl_node.yaml", kMclNodeTable);
}

TEST(Config, SlamNodeYamlMatchesDefaults) {
  config_check::expectYamlMatchesDefaults<SlamNodeParams>(PACKAGE_DIR "/config/slam_node.yaml", kSlamNodeTable);
}

TEST(Config, OfflineParamsFileLoads) {
  SlamOptions o = defaultSlamOptions();
  std::string why;
  mbot_common::YamlParams yp(PACKAGE_DIR "/config/slam_kuemmerle2009.yaml");
  ASSERT_TRUE(readSlamOptions(yp, &o, &why)) << why;
  EXPECT_NO_THROW(yp.checkAllUsed());
  EXPECT_DOUBLE_EQ(o.filter.sensor.max_range, 15.0);
  EXPECT_DOUBLE_EQ(o.mapper.insert.max_range, 15.0);
  EXPECT_DOUBLE_EQ(o.matcher.window_xy, 1.0);
  EXPECT_DOUBLE_EQ(o.loop_window_per_m, 0.05);
  EXPECT_TRUE(o.graph);
  EXPECT_DOUBLE_EQ(o.filter.sensor.sigma_hit, 0.03);
}

TEST(Config, EveryParameterInReadme) {
  config_check::expectReadmeDocuments<MclNodeParams>(PACKAGE_DIR "/README.md", kMclNodeTable);
  config_check::expectReadmeDocuments<SlamNodeParams>(PACKAGE_DIR "/README.md", kSlamNodeTable);
}

TEST(Config, UnknownKeyAndBadValueAreErrors) {
  ParticleFilterOptions o;
  std::string why;
  auto yp = mbot_common::YamlParams::fromString("num_particles: 10\nnum_partcles: 20\n", "bad_params.yaml");
  ASSERT_TRUE(readFilterOptions(yp, &o, &why));
  EXPECT_EQ(o.num_particles, 10);
  EXPECT_THROW(yp.checkAllUsed(), mbot_common::ParamError);
  auto y2 = mbot_common::YamlParams::fromString("sensor_model: sonar\n", "bad_params.yaml");
  EXPECT_FALSE(readFilterOptions(y2, &o, &why));
  EXPECT_NE(why.find("sensor_model"), std::string::npos);
  ParticleFilterOptions o3;
  auto y3 = mbot_common::YamlParams::fromString("resample_ess_fraction: 2.0\n", "bad_params.yaml");
  EXPECT_FALSE(readFilterOptions(y3, &o3, &why));
  EXPECT_NE(why.find("resample_ess_fraction"), std::string::npos);
}

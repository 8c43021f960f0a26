// The parameter tables: every field once, the defaults valid, the README documents each name, a
// YAML file is read through them (unknown keys rejected, bad values named).
#include <gtest/gtest.h>

#include <set>
#include <string>

#include "mbot_common/testing/config_check.h"
#include "mbot_common/tool_params.h"
#include "mbot_common/yaml_params.h"
#include "mbot_forklift/params.h"

using namespace mbot_forklift;
namespace cc = mbot_common::config_check;

namespace {
const auto kTable = [](auto& get, ForkliftOptions* o, std::string* why) { return readForkliftOptions(get, o, why); };
}  // namespace

TEST(Params, TablesNameEveryParameterOnceWithValidDefaults) {
  ForkliftOptions o;
  mbot_common::ParamRecorder r;
  std::string why;
  ASSERT_TRUE(readForkliftOptions(r, &o, &why)) << why;
  EXPECT_EQ(r.names().size(), 28u + 18u + 28u);
  EXPECT_EQ(std::set<std::string>(r.names().begin(), r.names().end()).size(), r.names().size());
  EXPECT_EQ(r.values().at("standoff"), "0.25");
  EXPECT_EQ(r.values().at("tag_timeout"), "2");
  EXPECT_EQ(r.values().at("max_retries"), "3");
  EXPECT_EQ(r.values().at("lift/meters_per_tick"), "1e-05");
}

TEST(Params, ReadmeDocumentsEveryParameter) {
  cc::expectReadmeDocuments<ForkliftOptions>(std::string(PACKAGE_DIR) + "/README.md", kTable);
}

TEST(Params, YamlIsReadThroughTheTables) {
  ForkliftOptions o;
  auto y = mbot_common::YamlParams::fromString("standoff: 0.3\nmax_retries: 1\nlift:\n  kp: 80.0\n");
  std::string why;
  ASSERT_TRUE(readForkliftOptions(y, &o, &why)) << why;
  EXPECT_EQ(o.approach.standoff, 0.3);
  EXPECT_EQ(o.pick_place.max_retries, 1);
  EXPECT_EQ(o.lift.kp, 80.0);
  EXPECT_TRUE(y.unusedKeys().empty());

  ForkliftOptions bad;
  auto yb = mbot_common::YamlParams::fromString("lift:\n  max_speed: -1.0\n");
  EXPECT_FALSE(readForkliftOptions(yb, &bad, &why));
  EXPECT_NE(why.find("lift/max_speed"), std::string::npos) << why;

  ForkliftOptions u;
  auto yu = mbot_common::YamlParams::fromString("standof: 0.3\n");
  ASSERT_TRUE(readForkliftOptions(yu, &u, &why));
  ASSERT_EQ(yu.unusedKeys().size(), 1u);
  EXPECT_EQ(yu.unusedKeys().front(), "standof");
}

#include <gtest/gtest-spi.h>
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "mbot_common/params.h"
#include "mbot_common/testing/config_check.h"
#include "mbot_common/yaml_params.h"

using namespace mbot_common;

namespace {
struct DemoOptions {
  double speed = 0.3;  ///< [m/s]
  int count = 4;
  bool enabled = true;
  std::string frame = "map";
  std::array<double, 2> pair{{1.0, -1.0}};
  double sub_gain = 2.0;  ///< nested as sub/gain
  bool valid(std::string* why) const {
    ParamCheck c(why);
    c.above("speed", speed, 0.0, "m/s").range("count", count, 1, 10).notEmpty("frame", frame);
    return c.ok();
  }
};

template <typename Get>
bool readDemo(Get&& get, DemoOptions* o, std::string* why) {
  get("speed", &o->speed);
  get("count", &o->count);
  get("enabled", &o->enabled);
  get("frame", &o->frame);
  get("pair", &o->pair);
  get("sub/gain", &o->sub_gain);
  return o->valid(why);
}

const auto kRead = [](auto& get, DemoOptions* o, std::string* why) { return readDemo(get, o, why); };
}  // namespace

TEST(ParamCheck, FirstFailureNamesParameterRangeAndValue) {
  std::string why;
  ParamCheck c(&why);
  c.range("a", 0.5, 0.0, 1.0).above("b", -1.0, 0.0, "m").atLeast("c", -5.0, 0.0);
  EXPECT_FALSE(c.ok());
  EXPECT_EQ(why, "b must be > 0 m, got -1");
  std::string w2;
  ParamCheck d(&w2);
  d.finite("x", std::nan(""));
  EXPECT_FALSE(d.ok());
  EXPECT_NE(w2.find("x must be finite"), std::string::npos);
  std::string w3;
  EXPECT_TRUE(ParamCheck(&w3).range("a", 1.0, 0.0, 1.0).rangeOpenLow("b", 1.0, 0.0, 1.0).ok());
  EXPECT_FALSE(ParamCheck(&w3).rangeOpenLow("b", 0.0, 0.0, 1.0).ok());
  EXPECT_FALSE(ParamCheck(&w3).range("nan", std::nan(""), 0.0, 1.0).ok());
}

TEST(YamlParams, ReadsNestedKeysAndKeepsAbsentValues) {
  auto y = YamlParams::fromString("speed: 0.5\ncount: 3\nframe: odom\npair: [2, 3]\nsub:\n  gain: 7\n");
  DemoOptions o;
  std::string why;
  ASSERT_TRUE(readDemo(y, &o, &why)) << why;
  EXPECT_DOUBLE_EQ(o.speed, 0.5);
  EXPECT_EQ(o.count, 3);
  EXPECT_TRUE(o.enabled);  // absent: unchanged
  EXPECT_EQ(o.frame, "odom");
  EXPECT_DOUBLE_EQ(o.pair[1], 3.0);
  EXPECT_DOUBLE_EQ(o.sub_gain, 7.0);
  EXPECT_TRUE(y.unusedKeys().empty());
  EXPECT_NO_THROW(y.checkAllUsed());
  EXPECT_TRUE(y.has("sub/gain"));
  EXPECT_FALSE(y.has("sub/gian"));
}

TEST(YamlParams, UnknownKeysAndWrongTypesAreErrors) {
  auto y = YamlParams::fromString("speed: 0.5\nsped: 1\nsub:\n  gian: 1\n");
  DemoOptions o;
  std::string why;
  ASSERT_TRUE(readDemo(y, &o, &why));
  const auto unused = y.unusedKeys();
  ASSERT_EQ(unused.size(), 2u);
  EXPECT_EQ(unused[0], "sped");
  EXPECT_EQ(unused[1], "sub/gian");
  EXPECT_THROW(y.checkAllUsed(), ParamError);

  for (const char* text : {"count: 2.5\n", "count: many\n", "pair: [1]\n", "pair: 3\n", "speed: fast\n", "enabled: maybe\n",
                           "frame: [a, b]\n"}) {
    auto bad = YamlParams::fromString(text, "bad.yaml");
    DemoOptions b;
    try {
      readDemo(bad, &b, &why);
      ADD_FAILURE() << "no error for " << text;
    } catch (const ParamError& e) {
      EXPECT_NE(std::string(e.what()).find("bad.yaml"), std::string::npos) << e.what();
    }
  }
  auto invalid = YamlParams::fromString("speed: -1\n");
  DemoOptions b;
  EXPECT_FALSE(readDemo(invalid, &b, &why));
  EXPECT_NE(why.find("speed"), std::string::npos);
  EXPECT_THROW(YamlParams::fromString("[1, 2]"), ParamError);
  EXPECT_THROW(YamlParams::fromString("a: [1, 2"), ParamError);
  EXPECT_THROW(YamlParams("/nonexistent/params.yaml"), ParamError);
}

TEST(YamlParams, ReadingDoesNotChangeTheTree) {
  // Reading nested keys twice gives the same values (yaml-cpp's assignment rebinds nodes).
  auto y = YamlParams::fromString("sub:\n  gain: 7\nspeed: 0.5\n");
  for (int i = 0; i < 2; ++i) {
    DemoOptions o;
    std::string why;
    ASSERT_TRUE(readDemo(y, &o, &why));
    EXPECT_DOUBLE_EQ(o.sub_gain, 7.0);
    EXPECT_DOUBLE_EQ(o.speed, 0.5);
  }
}

TEST(ParamRecorder, RecordsNamesInOrderAndCanonicalValues) {
  ParamRecorder r;
  DemoOptions o;
  std::string why;
  ASSERT_TRUE(readDemo(r, &o, &why));
  ASSERT_EQ(r.names().size(), 6u);
  EXPECT_EQ(r.names()[0], "speed");
  EXPECT_EQ(r.values().at("speed"), "0.3");
  EXPECT_EQ(r.values().at("pair"), "[1, -1]");
  EXPECT_EQ(r.values().at("enabled"), "true");
  const auto missing = undocumentedParameters("| `speed` | double |\n| `count` | int |", r.names());
  EXPECT_EQ(missing.size(), 4u);
  EXPECT_EQ(missing[0], "enabled");
}

TEST(ConfigCheck, MatchingYamlPasses) {
  const std::string path = ::testing::TempDir() + "/demo_params.yaml";
  {
    std::ofstream f(path);
    f << "speed: 0.3\ncount: 4\nenabled: true\nframe: map\npair: [1.0, -1.0]\nsub:\n  gain: 2.0\n";
  }
  config_check::expectYamlMatchesDefaults<DemoOptions>(path, kRead);
}

TEST(ConfigCheck, DifferingYamlFails) {
  const std::string path = ::testing::TempDir() + "/demo_params_bad.yaml";
  {
    std::ofstream f(path);
    f << "speed: 0.4\ncount: 4\nenabled: true\nframe: map\npair: [1.0, -1.0]\nsub:\n  gain: 2.0\n";
  }
  EXPECT_NONFATAL_FAILURE((config_check::expectYamlMatchesDefaults<DemoOptions>(path, kRead)), "speed");
  {
    std::ofstream f(path);
    f << "speed: 0.3\ncount: 4\nenabled: true\nframe: map\npair: [1.0, -1.0]\n";
  }
  EXPECT_NONFATAL_FAILURE((config_check::expectYamlMatchesDefaults<DemoOptions>(path, kRead)), "sub/gain is missing");
}

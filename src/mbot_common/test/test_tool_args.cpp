#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "mbot_common/tool_args.h"
#include "mbot_common/tool_params.h"

using namespace mbot_common;

TEST(ToolArgs, OptionsFlagsAndPositionals) {
  ToolArgs a({"in.bag", "--resolution", "0.025", "--quiet", "--init=1", "2", "3", "--count", "7", "out.yaml"});
  EXPECT_TRUE(a.flag("--quiet"));
  EXPECT_FALSE(a.flag("--quiet"));
  EXPECT_DOUBLE_EQ(a.number("--resolution", 0.05), 0.025);
  EXPECT_DOUBLE_EQ(a.number("--absent", 0.05), 0.05);
  EXPECT_EQ(a.integer("--count", 1), 7);
  const auto init = a.numbers("--init", 3);
  ASSERT_EQ(init.size(), 3u);
  EXPECT_DOUBLE_EQ(init[2], 3.0);
  EXPECT_TRUE(a.numbers("--init", 3).empty());
  const auto pos = a.positional();
  ASSERT_EQ(pos.size(), 2u);
  EXPECT_EQ(pos[0], "in.bag");
  EXPECT_EQ(pos[1], "out.yaml");
  EXPECT_THROW(a.done(), ArgError);
}

TEST(ToolArgs, BadValuesAreClearErrors) {
  ToolArgs a({"--resolution", "abc", "--count", "2.5", "--init", "1", "x", "--left"});
  EXPECT_THROW(a.number("--resolution", 0.0), ArgError);
  EXPECT_THROW(a.integer("--count", 0), ArgError);
  EXPECT_THROW(a.numbers("--init", 2), ArgError);
  ToolArgs b({"--bag"});
  EXPECT_THROW(b.take("--bag"), ArgError);
  ToolArgs c({"file", "--unknown"});
  EXPECT_THROW(c.positional(), ArgError);
  try {
    ToolArgs d({"--max-range", "5m"});
    d.number("--max-range", 1.0);
    FAIL();
  } catch (const ArgError& e) {
    EXPECT_NE(std::string(e.what()).find("--max-range"), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("5m"), std::string::npos);
  }
  ToolArgs e({"--x", "nan"});
  EXPECT_TRUE(std::isnan(e.number("--x", 0.0)));  // parsed; validation is the options' job
  ToolArgs f({});
  EXPECT_NO_THROW(f.done());
}

namespace {
struct ToolOptions {
  double range = 5.5;
  int hits = 3;
  bool deskew = true;
  std::string ray = "bresenham";
  std::array<double, 2> pair{{0.0, 0.0}};
  bool valid(std::string* why) const {
    ParamCheck c(why);
    c.above("range", range, 0.0, "m");
    return c.ok();
  }
};
template <typename Get>
bool readToolOptions(Get&& get, ToolOptions* o, std::string* why) {
  get("range", &o->range);
  get("hits", &o->hits);
  get("deskew", &o->deskew);
  get("ray", &o->ray);
  get("pair", &o->pair);
  return o->valid(why);
}
}  // namespace

TEST(FlagParams, FlagsNamedLikeTheParameters) {
  ToolArgs a({"--range", "7", "--deskew", "false", "--ray", "step", "--pair", "1", "2", "--hits", "4"});
  FlagParams flags(&a);
  ToolOptions o;
  std::string why;
  ASSERT_TRUE(readToolOptions(flags, &o, &why)) << why;
  EXPECT_DOUBLE_EQ(o.range, 7.0);
  EXPECT_EQ(o.hits, 4);
  EXPECT_FALSE(o.deskew);
  EXPECT_EQ(o.ray, "step");
  EXPECT_DOUBLE_EQ(o.pair[1], 2.0);
  EXPECT_NO_THROW(expectNoMoreArgs(a));
  ToolArgs b({"--deskew", "maybe"});
  FlagParams fb(&b);
  EXPECT_THROW(readToolOptions(fb, &o, &why), ArgError);
  ToolArgs c({"--hits", "3.5"});
  FlagParams fc(&c);
  EXPECT_THROW(readToolOptions(fc, &o, &why), ArgError);
  ToolArgs d({"--rnage", "3"});
  FlagParams fd(&d);
  ToolOptions od;
  ASSERT_TRUE(readToolOptions(fd, &od, &why));
  EXPECT_THROW(expectNoMoreArgs(d), ArgError);  // a typo is an unknown option
}

TEST(FlagParams, ParamsFileThroughTheTable) {
  const std::string path = ::testing::TempDir() + "/tool_params.yaml";
  {
    std::ofstream f(path);
    f << "range: 9\nray: step\n";
  }
  ToolOptions o;
  const YamlParams file = readParamsFile(path, &o, [](auto& g, ToolOptions* p, std::string* w) { return readToolOptions(g, p, w); });
  EXPECT_DOUBLE_EQ(o.range, 9.0);
  EXPECT_TRUE(file.has("ray"));
  {
    std::ofstream f(path);
    f << "range: 9\nrnage: 3\n";
  }
  EXPECT_THROW(readParamsFile(path, &o, [](auto& g, ToolOptions* p, std::string* w) { return readToolOptions(g, p, w); }),
               ParamError);
  {
    std::ofstream f(path);
    f << "range: -1\n";
  }
  try {
    readParamsFile(path, &o, [](auto& g, ToolOptions* p, std::string* w) { return readToolOptions(g, p, w); });
    FAIL();
  } catch (const ParamError& e) {
    EXPECT_NE(std::string(e.what()).find("range must be > 0"), std::string::npos) << e.what();
  }
  ToolOptions d;
  EXPECT_NO_THROW(readParamsFile("", &d, [](auto& g, ToolOptions* p, std::string* w) { return readToolOptions(g, p, w); }));
}

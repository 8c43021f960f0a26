#include <gtest/gtest.h>

#include <cmath>

#include "mbot_common/tool_args.h"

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

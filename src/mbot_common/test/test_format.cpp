#include <gtest/gtest.h>

#include <string>

#include "mbot_common/format.h"

using mbot_common::formatString;

TEST(Format, FormatsLikePrintf) {
  EXPECT_EQ(formatString("tag %d lost for %.1f s", 3, 2.0), "tag 3 lost for 2.0 s");
  EXPECT_EQ(formatString("%s", ""), "");
}

TEST(Format, HasNoLengthLimit) {
  const std::string long_text(5000, 'x');
  const std::string s = formatString("[%s] %d", long_text.c_str(), 7);
  EXPECT_EQ(s.size(), 5000u + 4u);
  EXPECT_EQ(s.substr(0, 2), "[x");
  EXPECT_EQ(s.substr(s.size() - 3), "] 7");
}

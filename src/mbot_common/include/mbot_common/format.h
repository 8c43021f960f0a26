// printf-style formatting into a std::string (messages, failure reasons, summaries). Core
// library: no ROS.
#pragma once

#include <string>

namespace mbot_common {

/// The printf-formatted string of any length.
std::string formatString(const char* fmt, ...) __attribute__((format(printf, 1, 2)));

}  // namespace mbot_common

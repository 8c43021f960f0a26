#include "mbot_common/tool_args.h"

#include <cmath>
#include <cstdlib>

namespace mbot_common {

ToolArgs::ToolArgs(int argc, char** argv) : ToolArgs(std::vector<std::string>(argv + (argc > 0 ? 1 : 0), argv + argc)) {}

ToolArgs::ToolArgs(std::vector<std::string> args) {
  for (auto& a : args) {
    const size_t eq = a.find('=');
    if (a.size() > 2 && a[0] == '-' && a[1] == '-' && eq != std::string::npos && eq > 2) {
      args_.push_back(a.substr(0, eq));
      args_.push_back(a.substr(eq + 1));
    } else {
      args_.push_back(std::move(a));
    }
  }
}

long ToolArgs::find(const std::string& name) const {
  for (size_t i = 0; i < args_.size(); ++i) {
    if (args_[i] == name) return static_cast<long>(i);
  }
  return -1;
}

bool ToolArgs::flag(const std::string& name) {
  const long i = find(name);
  if (i < 0) return false;
  args_.erase(args_.begin() + i);
  return true;
}

bool ToolArgs::has(const std::string& name) const { return find(name) >= 0; }

std::string ToolArgs::take(const std::string& name, const std::string& def) {
  const long i = find(name);
  if (i < 0) return def;
  if (static_cast<size_t>(i) + 1 >= args_.size()) throw ArgError(name + " needs a value");
  const std::string v = args_[static_cast<size_t>(i) + 1];
  args_.erase(args_.begin() + i, args_.begin() + i + 2);
  return v;
}

double ToolArgs::parseNumber(const std::string& text, const std::string& what) {
  char* end = nullptr;
  const double d = std::strtod(text.c_str(), &end);
  if (text.empty() || end == text.c_str() || *end != '\0') {
    throw ArgError(what + ": expected a number, got '" + text + "'");
  }
  return d;
}

double ToolArgs::number(const std::string& name, double def) {
  if (!has(name)) return def;
  return parseNumber(take(name), name);
}

int ToolArgs::integer(const std::string& name, int def) {
  if (!has(name)) return def;
  const std::string v = take(name);
  char* end = nullptr;
  const long n = std::strtol(v.c_str(), &end, 10);
  if (v.empty() || *end != '\0' || n < -2147483647L || n > 2147483647L) {
    throw ArgError(name + ": expected an integer, got '" + v + "'");
  }
  return static_cast<int>(n);
}

std::vector<double> ToolArgs::numbers(const std::string& name, size_t n) {
  const long i = find(name);
  if (i < 0) return {};
  if (static_cast<size_t>(i) + n >= args_.size()) throw ArgError(name + " needs " + std::to_string(n) + " values");
  std::vector<double> out;
  for (size_t k = 1; k <= n; ++k) out.push_back(parseNumber(args_[static_cast<size_t>(i) + k], name));
  args_.erase(args_.begin() + i, args_.begin() + i + static_cast<long>(n) + 1);
  return out;
}

std::vector<std::string> ToolArgs::positional() const {
  for (const auto& a : args_) {
    if (a.size() > 2 && a[0] == '-' && a[1] == '-') throw ArgError("unknown option " + a);
  }
  return args_;
}

void ToolArgs::done() const {
  if (!args_.empty()) throw ArgError("unexpected argument '" + args_.front() + "'");
}

}  // namespace mbot_common

// A small command-line parser for the offline tools: --name value pairs and flags.
#pragma once

#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace mbot_localization {

class ToolArgs {
 public:
  ToolArgs(int argc, char** argv) {
    for (int i = 1; i < argc; ++i) args_.emplace_back(argv[i]);
  }
  bool flag(const std::string& name) {
    for (size_t i = 0; i < args_.size(); ++i) {
      if (args_[i] == name) {
        args_.erase(args_.begin() + i);
        return true;
      }
    }
    return false;
  }
  std::string take(const std::string& name, const std::string& def = "") {
    for (size_t i = 0; i < args_.size(); ++i) {
      if (args_[i] == name) {
        if (i + 1 >= args_.size()) throw std::invalid_argument(name + " needs a value");
        const std::string v = args_[i + 1];
        args_.erase(args_.begin() + i, args_.begin() + i + 2);
        return v;
      }
    }
    return def;
  }
  double number(const std::string& name, double def) {
    const std::string v = take(name);
    if (v.empty()) return def;
    size_t pos = 0;
    const double d = std::stod(v, &pos);
    if (pos != v.size()) throw std::invalid_argument(name + ": not a number: " + v);
    return d;
  }
  /// `n` numbers after name (e.g. --init X Y THETA); empty when absent.
  std::vector<double> numbers(const std::string& name, size_t n) {
    for (size_t i = 0; i < args_.size(); ++i) {
      if (args_[i] == name) {
        if (i + n >= args_.size()) throw std::invalid_argument(name + " needs " + std::to_string(n) + " values");
        std::vector<double> out;
        for (size_t k = 1; k <= n; ++k) out.push_back(std::stod(args_[i + k]));
        args_.erase(args_.begin() + i, args_.begin() + i + n + 1);
        return out;
      }
    }
    return {};
  }
  /// Throws when anything was not consumed.
  void done() const {
    if (!args_.empty()) throw std::invalid_argument("unexpected argument '" + args_.front() + "'");
  }

 private:
  std::vector<std::string> args_;
};

}  // namespace mbot_localization

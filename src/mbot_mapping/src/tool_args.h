// Small command-line helpers shared by the offline tools (header only).
#pragma once

#include <cstdlib>
#include <stdexcept>
#include <string>
#include <vector>

#include "mbot_mapping/mapper.h"

namespace mbot_mapping {

class ToolArgs {
 public:
  ToolArgs(int argc, char** argv) : args_(argv + 1, argv + argc) {}
  /// Removes "--name value" and returns the value; `def` when absent.
  std::string take(const std::string& name, const std::string& def = "") {
    for (size_t i = 0; i < args_.size(); ++i) {
      if (args_[i] == name) {
        if (i + 1 >= args_.size()) throw std::invalid_argument(name + " needs a value");
        const std::string v = args_[i + 1];
        args_.erase(args_.begin() + static_cast<long>(i), args_.begin() + static_cast<long>(i) + 2);
        return v;
      }
    }
    return def;
  }
  double takeNumber(const std::string& name, double def) {
    const std::string v = take(name);
    if (v.empty()) return def;
    char* end = nullptr;
    const double d = std::strtod(v.c_str(), &end);
    if (end == v.c_str() || *end != '\0') throw std::invalid_argument(name + ": expected a number, got '" + v + "'");
    return d;
  }
  /// Removes a flag; true when it was present.
  bool flag(const std::string& name) {
    for (size_t i = 0; i < args_.size(); ++i) {
      if (args_[i] == name) {
        args_.erase(args_.begin() + static_cast<long>(i));
        return true;
      }
    }
    return false;
  }
  /// What is left (positional arguments); throws on a leftover option.
  std::vector<std::string> positional() const {
    for (const auto& a : args_) {
      if (a.size() > 1 && a[0] == '-' && a[1] == '-') throw std::invalid_argument("unknown option " + a);
    }
    return args_;
  }

  /// The mapping options every tool shares: --resolution M --max-range M --hit N --miss N
  /// --ray bresenham|step --step CELLS --no-deskew --inf-clears.
  MapperOptions mapperOptions() {
    MapperOptions o;
    o.grid.resolution = takeNumber("--resolution", o.grid.resolution);
    o.grid.width = static_cast<int>(10.0 / o.grid.resolution);
    o.grid.height = o.grid.width;
    o.grid.origin_x = o.grid.origin_y = -5.0;
    o.insert.max_range = takeNumber("--max-range", o.insert.max_range);
    o.insert.hit_odds = static_cast<int>(takeNumber("--hit", o.insert.hit_odds));
    o.insert.miss_odds = static_cast<int>(takeNumber("--miss", o.insert.miss_odds));
    o.insert.step_cells = takeNumber("--step", o.insert.step_cells);
    const std::string ray = take("--ray", "bresenham");
    if (!parseRayMethod(ray, &o.insert.ray_method)) throw std::invalid_argument("--ray: expected bresenham or step, got '" + ray + "'");
    o.deskew = !flag("--no-deskew");
    o.insert.inf_clears = flag("--inf-clears");
    std::string why;
    if (!o.valid(&why)) throw std::invalid_argument(why);
    return o;
  }

 private:
  std::vector<std::string> args_;
};

}  // namespace mbot_mapping

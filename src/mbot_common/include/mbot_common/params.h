// The parameter layer shared by every node and offline tool. Core library: no ROS.
//
// Each options struct has a table, a function template
//
//   template <typename Get> bool readFooOptions(Get&& get, FooOptions* o, std::string* why);
//
// that calls get("name", &o->name) for every parameter (the parameter's name is the field's
// name; its default is the field's initial value, nowhere else) and ends with o->valid(why).
// The same table is fed by ROS private parameters in a node (mbot_common/ros/ros_params.h), by
// a YAML file in an offline tool (YamlParams) and by ParamRecorder in the config tests, which
// check that the shipped YAML equals the code defaults and that the README documents every key.
//
// A getter leaves the value unchanged when the parameter is not set and throws ParamError when
// it is set with the wrong type. Supported types: bool, int, double, std::string,
// std::vector<double>, std::array<double, 2> (a [left, right] pair). Names may contain '/' for
// a sub-namespace ("slip/base").
#pragma once

#include <array>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace mbot_common {

/// A parameter set with the wrong type, or a file that cannot be read.
class ParamError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Helpers for options' valid(why) methods: each check records the first failure as a message
/// that names the parameter, the allowed range and unit, and the value found.
///
///   bool valid(std::string* why) const {
///     ParamCheck c(why);
///     c.above("lookahead", lookahead, 0.0, "m").range("min_linear", min_linear, 0.0, max_linear, "m/s");
///     return c.ok();
///   }
class ParamCheck {
 public:
  explicit ParamCheck(std::string* why) : why_(why) {}
  /// lo <= v <= hi
  ParamCheck& range(const std::string& name, double v, double lo, double hi, const std::string& unit = "");
  /// lo < v <= hi
  ParamCheck& rangeOpenLow(const std::string& name, double v, double lo, double hi, const std::string& unit = "");
  /// v > lo (and finite)
  ParamCheck& above(const std::string& name, double v, double lo, const std::string& unit = "");
  /// v >= lo (and finite)
  ParamCheck& atLeast(const std::string& name, double v, double lo, const std::string& unit = "");
  /// v is finite
  ParamCheck& finite(const std::string& name, double v, const std::string& unit = "");
  ParamCheck& notEmpty(const std::string& name, const std::string& v);
  /// Records `message` when `condition` is false.
  ParamCheck& require(bool condition, const std::string& message);
  bool ok() const { return ok_; }

 private:
  ParamCheck& fail(const std::string& message);
  std::string* why_;
  bool ok_ = true;
};

/// A getter that records every parameter's value as text (numbers in a canonical form), in
/// the order asked; used to compare parameter sets and to list the names a table reads.
class ParamRecorder {
 public:
  void operator()(const std::string& name, std::string* v) { put(name, *v); }
  void operator()(const std::string& name, bool* v) { put(name, *v ? "true" : "false"); }
  void operator()(const std::string& name, int* v) { put(name, std::to_string(*v)); }
  void operator()(const std::string& name, double* v) { put(name, number(*v)); }
  void operator()(const std::string& name, std::vector<double>* v);
  void operator()(const std::string& name, std::array<double, 2>* v);
  const std::map<std::string, std::string>& values() const { return values_; }
  const std::vector<std::string>& names() const { return names_; }
  static std::string number(double v);

 private:
  void put(const std::string& name, const std::string& v);
  std::map<std::string, std::string> values_;
  std::vector<std::string> names_;
};

/// The names (of `names`) that the README text does not document as a table row starting with
/// "| `name` |".
std::vector<std::string> undocumentedParameters(const std::string& readme_text, const std::vector<std::string>& names);

}  // namespace mbot_common

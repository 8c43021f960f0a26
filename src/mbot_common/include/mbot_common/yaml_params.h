// Parameters from a YAML file, for the offline tools and the config tests: the same names as
// the nodes' private parameters, read through the same tables (see params.h). A key that no
// table asked for is an error (checkAllUsed), so a typo does not go unnoticed. Core library:
// no ROS.
#pragma once

#include <array>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "mbot_common/params.h"

namespace YAML {
class Node;
}

namespace mbot_common {

class YamlParams {
 public:
  /// No parameters at all (every getter leaves its value unchanged).
  YamlParams();
  /// Throws ParamError when the file cannot be read or parsed, or is not a map.
  explicit YamlParams(const std::string& path);
  /// From YAML text; `name` is used in error messages.
  static YamlParams fromString(const std::string& text, const std::string& name = "<string>");
  ~YamlParams();
  YamlParams(YamlParams&&) noexcept;
  YamlParams& operator=(YamlParams&&) noexcept;

  /// get(name, &value): sets value when the key exists ('/' separates nested maps); throws
  /// ParamError naming the file and key when the value has the wrong type.
  void operator()(const std::string& name, bool* value);
  void operator()(const std::string& name, int* value);
  void operator()(const std::string& name, double* value);
  void operator()(const std::string& name, std::string* value);
  void operator()(const std::string& name, std::vector<double>* value);
  void operator()(const std::string& name, std::array<double, 2>* value);

  bool has(const std::string& name) const;
  /// Keys (leaf paths, '/'-joined) of the file that no getter asked for.
  std::vector<std::string> unusedKeys() const;
  /// Throws ParamError naming the first unknown key.
  void checkAllUsed() const;
  const std::string& source() const { return source_; }

 private:
  bool find(const std::string& name, YAML::Node* out);
  std::string source_;
  std::unique_ptr<YAML::Node> root_;
  std::set<std::string> used_;
};

}  // namespace mbot_common

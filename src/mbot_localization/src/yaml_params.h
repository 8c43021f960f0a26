// Reading parameters from a YAML file for the offline tools (same names as the nodes' private
// parameters). Unknown keys are an error, so a typo does not go unnoticed.
#pragma once

#include <yaml-cpp/yaml.h>

#include <set>
#include <stdexcept>
#include <string>

namespace mbot_localization {

class YamlParams {
 public:
  YamlParams() = default;
  /// Throws std::runtime_error when the file cannot be parsed or is not a map.
  explicit YamlParams(const std::string& path) : path_(path) {
    try {
      node_ = YAML::LoadFile(path);
    } catch (const std::exception& e) {
      throw std::runtime_error("cannot read parameters '" + path + "': " + e.what());
    }
    if (!node_.IsNull() && !node_.IsMap()) throw std::runtime_error("parameters '" + path + "' must be a YAML map");
  }
  /// get(name, &value): sets value when the key exists.
  template <typename T>
  void operator()(const std::string& name, T* value) {
    used_.insert(name);
    if (!node_.IsMap() || !node_[name]) return;
    try {
      *value = node_[name].as<T>();
    } catch (const std::exception& e) {
      throw std::runtime_error(path_ + ": parameter '" + name + "' has the wrong type");
    }
  }
  /// Throws when the file has a key no reader asked for.
  void checkAllUsed() const {
    if (!node_.IsMap()) return;
    for (const auto& kv : node_) {
      const std::string k = kv.first.as<std::string>();
      if (!used_.count(k)) throw std::runtime_error(path_ + ": unknown parameter '" + k + "'");
    }
  }

 private:
  std::string path_;
  YAML::Node node_;
  std::set<std::string> used_;
};

}  // namespace mbot_localization

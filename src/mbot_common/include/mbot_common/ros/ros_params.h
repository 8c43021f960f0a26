// ROS private parameters as a getter for the parameter tables of mbot_common/params.h. ROS
// glue (library mbot_common_ros).
//
//   FooOptions opts;
//   if (!mbot_common::readRosParams(pnh, "foo_node", &opts, readFooOptions<mbot_common::RosParams&>)) return false;
#pragma once

#include <ros/console.h>
#include <ros/node_handle.h>

#include <array>
#include <set>
#include <string>
#include <vector>

#include "mbot_common/params.h"

namespace mbot_common {

/// get(name, &value) from a node handle (a node's private one): absent keeps the value; a
/// value of the wrong type throws ParamError naming the resolved parameter.
class RosParams {
 public:
  explicit RosParams(const ros::NodeHandle& nh) : nh_(nh) {}
  void operator()(const std::string& name, bool* v) { read(name, v, "true or false"); }
  void operator()(const std::string& name, int* v) { read(name, v, "an integer"); }
  void operator()(const std::string& name, double* v) { read(name, v, "a number"); }
  void operator()(const std::string& name, std::string* v) { read(name, v, "a string"); }
  void operator()(const std::string& name, std::vector<double>* v) { read(name, v, "a list of numbers"); }
  void operator()(const std::string& name, std::array<double, 2>* v);
  /// Private parameters that are set but that no getter asked for (typos), as resolved names.
  std::vector<std::string> unusedKeys() const;

 private:
  template <typename T>
  void read(const std::string& name, T* v, const char* what) {
    used_.insert(name);
    if (!nh_.hasParam(name)) return;
    T tmp;
    if (!nh_.getParam(name, tmp)) throw ParamError("parameter '" + nh_.resolveName(name) + "' must be " + what);
    *v = tmp;
  }
  ros::NodeHandle nh_;
  std::set<std::string> used_;
};

/// Runs the table `read(get, options, why)` on the private parameters of `pnh`; on an invalid
/// value logs ROS_FATAL "<node>: invalid parameter: ~<why>", on a mistyped one "<node>: invalid
/// parameter '/<node>/<name>' must be ...", and returns false.
/// Set but unknown private parameters get one warning each.
template <typename Options, typename Read>
bool readRosParams(const ros::NodeHandle& pnh, const std::string& node, Options* options, Read&& read) {
  RosParams get(pnh);
  std::string why;
  try {
    if (!read(get, options, &why)) {
      ROS_FATAL("%s: invalid parameter: ~%s", node.c_str(), why.c_str());
      return false;
    }
  } catch (const ParamError& e) {  // a mistyped value: the message names the resolved parameter
    ROS_FATAL("%s: invalid %s", node.c_str(), e.what());
    return false;
  }
  for (const auto& k : get.unusedKeys()) ROS_WARN("%s: unknown parameter %s (ignored)", node.c_str(), k.c_str());
  return true;
}

}  // namespace mbot_common

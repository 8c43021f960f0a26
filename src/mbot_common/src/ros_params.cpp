#include "mbot_common/ros/ros_params.h"

#include <cmath>

namespace mbot_common {

void RosParams::operator()(const std::string& name, std::array<double, 2>* v) {
  used_.insert(name);
  if (!nh_.hasParam(name)) return;
  std::vector<double> tmp;
  if (!nh_.getParam(name, tmp) || tmp.size() != 2 || !std::isfinite(tmp[0]) || !std::isfinite(tmp[1])) {
    throw ParamError("parameter '" + nh_.resolveName(name) + "' must be a list of two numbers [left, right]");
  }
  (*v)[0] = tmp[0];
  (*v)[1] = tmp[1];
}

std::vector<std::string> RosParams::unusedKeys() const {
  std::vector<std::string> all, unused;
  if (!nh_.getParamNames(all)) return unused;
  const std::string ns = nh_.getNamespace() == "/" ? "/" : nh_.getNamespace() + "/";
  std::set<std::string> used_resolved;
  for (const auto& u : used_) used_resolved.insert(nh_.resolveName(u));
  for (const auto& k : all) {
    if (k.compare(0, ns.size(), ns) != 0) continue;  // not a private parameter of this node
    if (!used_resolved.count(k)) unused.push_back(k);
  }
  return unused;
}

}  // namespace mbot_common

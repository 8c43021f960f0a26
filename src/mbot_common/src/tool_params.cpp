#include "mbot_common/tool_params.h"

namespace mbot_common {

void FlagParams::operator()(const std::string& name, bool* v) {
  if (!args_->has("--" + name)) return;
  const std::string s = args_->take("--" + name);
  if (s == "true" || s == "1") {
    *v = true;
  } else if (s == "false" || s == "0") {
    *v = false;
  } else {
    throw ArgError("--" + name + ": expected true or false, got '" + s + "'");
  }
}

void FlagParams::operator()(const std::string& name, std::array<double, 2>* v) {
  const auto n = args_->numbers("--" + name, 2);
  if (n.size() == 2) *v = {{n[0], n[1]}};
}

}  // namespace mbot_common

// The offline tools' options through the nodes' parameter tables: `--params FILE` (a node's
// YAML, unknown keys rejected) and `--<parameter> VALUE` flags named like the parameters.
// Core library: no ROS.
#pragma once

#include <array>
#include <string>

#include "mbot_common/params.h"
#include "mbot_common/tool_args.h"
#include "mbot_common/yaml_params.h"

namespace mbot_common {

/// A getter for the parameter tables over command-line flags: get("name", &v) takes
/// "--name VALUE" when present (numbers and integers parsed strictly, bools true / false / 1 / 0,
/// a pair as two numbers); absent flags leave the value unchanged. Errors are ArgError naming
/// the flag.
class FlagParams {
 public:
  explicit FlagParams(ToolArgs* args) : args_(args) {}
  void operator()(const std::string& name, double* v) { *v = args_->number("--" + name, *v); }
  void operator()(const std::string& name, int* v) { *v = args_->integer("--" + name, *v); }
  void operator()(const std::string& name, std::string* v) { *v = args_->take("--" + name, *v); }
  void operator()(const std::string& name, bool* v);
  void operator()(const std::string& name, std::array<double, 2>* v);

 private:
  ToolArgs* args_;
};

/// Runs the table `read(get, options, why)` on the YAML file `path` (empty: on no parameters,
/// which only validates the options as they are). An invalid value, a wrong type or a key the
/// table does not know throws ParamError naming the file. Returns the file's parameters (for
/// has()).
template <typename Options, typename Read>
YamlParams readParamsFile(const std::string& path, Options* options, Read&& read) {
  YamlParams file = path.empty() ? YamlParams() : YamlParams(path);
  std::string why;
  if (!read(file, options, &why)) throw ParamError((path.empty() ? "options" : path) + ": invalid parameter: " + why);
  file.checkAllUsed();
  return file;
}

/// Throws ArgError for anything left on the command line ("unknown option --x" for an option
/// no table or tool asked for, "unexpected argument" for a stray word).
inline void expectNoMoreArgs(const ToolArgs& args) {
  args.positional();
  args.done();
}

}  // namespace mbot_common

#include "mbot_common/yaml_params.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <functional>

namespace mbot_common {

namespace {
std::vector<std::string> splitPath(const std::string& name) {
  std::vector<std::string> parts;
  size_t start = 0;
  while (true) {
    const size_t slash = name.find('/', start);
    parts.push_back(name.substr(start, slash == std::string::npos ? std::string::npos : slash - start));
    if (slash == std::string::npos) break;
    start = slash + 1;
  }
  return parts;
}

void collectLeaves(const YAML::Node& node, const std::string& prefix, std::vector<std::string>* out) {
  for (const auto& kv : node) {
    const std::string key = prefix.empty() ? kv.first.as<std::string>() : prefix + "/" + kv.first.as<std::string>();
    if (kv.second.IsMap()) {
      collectLeaves(kv.second, key, out);
    } else {
      out->push_back(key);
    }
  }
}

// The node at a '/'-separated path. Only const access and copy-construction: assigning to a
// bound YAML::Node would overwrite the tree it refers to.
bool lookupRec(const YAML::Node& n, const std::vector<std::string>& parts, size_t i, YAML::Node* out) {
  if (i == parts.size()) {
    *out = n;  // `out` is unbound: this binds it
    return true;
  }
  if (!n.IsMap()) return false;
  const YAML::Node child = n[parts[i]];
  if (!child) return false;
  return lookupRec(child, parts, i + 1, out);
}

bool lookup(const YAML::Node& root, const std::string& name, YAML::Node* out) {
  return lookupRec(root, splitPath(name), 0, out);
}

template <typename T>
T convert(const YAML::Node& n, const std::string& source, const std::string& name, const char* what) {
  try {
    return n.as<T>();
  } catch (const std::exception&) {
    throw ParamError(source + ": parameter '" + name + "' must be " + what);
  }
}
}  // namespace

YamlParams::YamlParams() : source_("<none>"), root_(std::make_unique<YAML::Node>()) {}

YamlParams::YamlParams(const std::string& path) : source_(path), root_(std::make_unique<YAML::Node>()) {
  try {
    *root_ = YAML::LoadFile(path);
  } catch (const std::exception& e) {
    throw ParamError("cannot read parameters '" + path + "': " + e.what());
  }
  if (!root_->IsNull() && !root_->IsMap()) throw ParamError("parameters '" + path + "' must be a YAML map");
}

YamlParams YamlParams::fromString(const std::string& text, const std::string& name) {
  YamlParams p;
  p.source_ = name;
  try {
    *p.root_ = YAML::Load(text);
  } catch (const std::exception& e) {
    throw ParamError("cannot parse parameters '" + name + "': " + e.what());
  }
  if (!p.root_->IsNull() && !p.root_->IsMap()) throw ParamError("parameters '" + name + "' must be a YAML map");
  return p;
}

YamlParams::~YamlParams() = default;
YamlParams::YamlParams(YamlParams&&) noexcept = default;
YamlParams& YamlParams::operator=(YamlParams&&) noexcept = default;

bool YamlParams::find(const std::string& name, YAML::Node* out) {
  used_.insert(name);
  return lookup(*root_, name, out);
}

bool YamlParams::has(const std::string& name) const {
  YAML::Node n;
  return lookup(*root_, name, &n);
}

void YamlParams::operator()(const std::string& name, bool* value) {
  YAML::Node n;
  if (find(name, &n)) *value = convert<bool>(n, source_, name, "true or false");
}

void YamlParams::operator()(const std::string& name, int* value) {
  YAML::Node n;
  if (find(name, &n)) *value = convert<int>(n, source_, name, "an integer");
}

void YamlParams::operator()(const std::string& name, double* value) {
  YAML::Node n;
  if (find(name, &n)) *value = convert<double>(n, source_, name, "a number");
}

void YamlParams::operator()(const std::string& name, std::string* value) {
  YAML::Node n;
  if (!find(name, &n)) return;
  if (!n.IsScalar()) throw ParamError(source_ + ": parameter '" + name + "' must be a string");
  *value = n.as<std::string>();
}

void YamlParams::operator()(const std::string& name, std::vector<double>* value) {
  YAML::Node n;
  if (!find(name, &n)) return;
  if (!n.IsSequence()) throw ParamError(source_ + ": parameter '" + name + "' must be a list of numbers");
  *value = convert<std::vector<double>>(n, source_, name, "a list of numbers");
}

void YamlParams::operator()(const std::string& name, std::array<double, 2>* value) {
  YAML::Node n;
  if (!find(name, &n)) return;
  const char* what = "a list of two numbers [left, right]";
  if (!n.IsSequence() || n.size() != 2) throw ParamError(source_ + ": parameter '" + name + "' must be " + what);
  const auto v = convert<std::vector<double>>(n, source_, name, what);
  (*value)[0] = v[0];
  (*value)[1] = v[1];
}

std::vector<std::string> YamlParams::unusedKeys() const {
  std::vector<std::string> leaves, unused;
  if (root_->IsMap()) collectLeaves(*root_, "", &leaves);
  for (const auto& k : leaves) {
    if (!used_.count(k)) unused.push_back(k);
  }
  return unused;
}

void YamlParams::checkAllUsed() const {
  const auto unused = unusedKeys();
  if (!unused.empty()) throw ParamError(source_ + ": unknown parameter '" + unused.front() + "'");
}

}  // namespace mbot_common

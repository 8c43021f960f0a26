#include "mbot_common/params.h"

#include <cmath>
#include <cstdio>

namespace mbot_common {

namespace {
std::string withUnit(const std::string& unit) { return unit.empty() ? "" : " " + unit; }
}  // namespace

ParamCheck& ParamCheck::fail(const std::string& message) {
  if (ok_) {
    ok_ = false;
    if (why_) *why_ = message;
  }
  return *this;
}

ParamCheck& ParamCheck::range(const std::string& name, double v, double lo, double hi, const std::string& unit) {
  if (v >= lo && v <= hi) return *this;
  return fail(name + " must be in [" + ParamRecorder::number(lo) + ", " + ParamRecorder::number(hi) + "]" +
              withUnit(unit) + ", got " + ParamRecorder::number(v));
}

ParamCheck& ParamCheck::rangeOpenLow(const std::string& name, double v, double lo, double hi, const std::string& unit) {
  if (v > lo && v <= hi) return *this;
  return fail(name + " must be in (" + ParamRecorder::number(lo) + ", " + ParamRecorder::number(hi) + "]" +
              withUnit(unit) + ", got " + ParamRecorder::number(v));
}

ParamCheck& ParamCheck::above(const std::string& name, double v, double lo, const std::string& unit) {
  if (v > lo && std::isfinite(v)) return *this;
  return fail(name + " must be > " + ParamRecorder::number(lo) + withUnit(unit) + ", got " + ParamRecorder::number(v));
}

ParamCheck& ParamCheck::atLeast(const std::string& name, double v, double lo, const std::string& unit) {
  if (v >= lo && std::isfinite(v)) return *this;
  return fail(name + " must be >= " + ParamRecorder::number(lo) + withUnit(unit) + ", got " + ParamRecorder::number(v));
}

ParamCheck& ParamCheck::finite(const std::string& name, double v, const std::string& unit) {
  if (std::isfinite(v)) return *this;
  return fail(name + " must be finite" + (unit.empty() ? "" : " (" + unit + ")") + ", got " + ParamRecorder::number(v));
}

ParamCheck& ParamCheck::notEmpty(const std::string& name, const std::string& v) {
  if (!v.empty()) return *this;
  return fail(name + " must not be empty");
}

ParamCheck& ParamCheck::require(bool condition, const std::string& message) {
  return condition ? *this : fail(message);
}

std::string ParamRecorder::number(double v) {
  std::ostringstream s;
  s.precision(12);
  s << v;
  return s.str();
}

void ParamRecorder::put(const std::string& name, const std::string& v) {
  if (!values_.count(name)) names_.push_back(name);
  values_[name] = v;
}

void ParamRecorder::operator()(const std::string& name, std::vector<double>* v) {
  std::string s = "[";
  for (size_t i = 0; i < v->size(); ++i) s += (i ? ", " : "") + number((*v)[i]);
  put(name, s + "]");
}

void ParamRecorder::operator()(const std::string& name, std::array<double, 2>* v) {
  put(name, "[" + number((*v)[0]) + ", " + number((*v)[1]) + "]");
}

std::vector<std::string> undocumentedParameters(const std::string& readme_text, const std::vector<std::string>& names) {
  std::vector<std::string> missing;
  for (const auto& n : names) {
    if (readme_text.find("| `" + n + "` |") == std::string::npos) missing.push_back(n);
  }
  return missing;
}

}  // namespace mbot_common

#include "mbot_firmware_bridge/ros_params.h"

#include <iomanip>
#include <sstream>
#include <vector>

namespace mbot_firmware_bridge {
namespace {

std::string key(const std::string& ns, const std::string& name) {
  return ns.empty() ? name : ns + "/" + name;
}

// Reads a two-element list of numbers into (left, right); false with `why` on a bad value.
template <typename T>
bool readPair(const ros::NodeHandle& nh, const std::string& k, T* left, T* right,
              std::string* why) {
  if (!nh.hasParam(k)) return true;
  std::vector<double> v;
  if (!nh.getParam(k, v) || v.size() != 2) {
    *why = "parameter '" + nh.resolveName(k) + "' must be a list of two numbers [left, right]";
    return false;
  }
  *left = static_cast<T>(v[0]);
  *right = static_cast<T>(v[1]);
  return true;
}

}  // namespace

bool readCalibration(const ros::NodeHandle& nh, const std::string& ns, RobotCalibration* cal,
                     std::string* why) {
  std::string err;
  WheelCalibration& l = (*cal)[kLeft];
  WheelCalibration& r = (*cal)[kRight];
  const bool ok = readPair(nh, key(ns, "motor_polarity"), &l.motor_polarity, &r.motor_polarity, &err) &&
                  readPair(nh, key(ns, "encoder_polarity"), &l.encoder_polarity, &r.encoder_polarity, &err) &&
                  readPair(nh, key(ns, "slope_pos"), &l.slope_pos, &r.slope_pos, &err) &&
                  readPair(nh, key(ns, "intercept_pos"), &l.intercept_pos, &r.intercept_pos, &err) &&
                  readPair(nh, key(ns, "slope_neg"), &l.slope_neg, &r.slope_neg, &err) &&
                  readPair(nh, key(ns, "intercept_neg"), &l.intercept_neg, &r.intercept_neg, &err);
  if (!ok) {
    if (why) *why = err;
    return false;
  }
  if (!calibrationValid(*cal, &err)) {
    if (why) *why = "calibration under '" + nh.resolveName(ns) + "': " + err;
    return false;
  }
  return true;
}

bool readControllerOptions(const ros::NodeHandle& nh, const std::string& ns,
                           WheelControllerOptions* o, std::string* why) {
  nh.param(key(ns, "wheel_radius"), o->wheel_radius, o->wheel_radius);
  nh.param(key(ns, "track"), o->track, o->track);
  nh.param(key(ns, "wheel_kp"), o->wheel_pid.kp, o->wheel_pid.kp);
  nh.param(key(ns, "wheel_ki"), o->wheel_pid.ki, o->wheel_pid.ki);
  nh.param(key(ns, "wheel_kd"), o->wheel_pid.kd, o->wheel_pid.kd);
  nh.param(key(ns, "wheel_integral_limit"), o->wheel_pid.integral_limit, o->wheel_pid.integral_limit);
  nh.param(key(ns, "yaw_kp"), o->yaw_pid.kp, o->yaw_pid.kp);
  nh.param(key(ns, "yaw_ki"), o->yaw_pid.ki, o->yaw_pid.ki);
  nh.param(key(ns, "yaw_kd"), o->yaw_pid.kd, o->yaw_pid.kd);
  nh.param(key(ns, "wheel_speed_filter_tau"), o->wheel_speed_filter_tau, o->wheel_speed_filter_tau);
  nh.param(key(ns, "yaw_rate_filter_tau"), o->yaw_rate_filter_tau, o->yaw_rate_filter_tau);
  nh.param(key(ns, "use_yaw_loop"), o->use_yaw_loop, o->use_yaw_loop);
  nh.param(key(ns, "use_feedback"), o->use_feedback, o->use_feedback);
  nh.param(key(ns, "max_duty"), o->max_duty, o->max_duty);
  o->wheel_pid.output_limit = o->max_duty;
  std::string err;
  if (!o->valid(&err)) {
    if (why) *why = "controller parameters under '" + nh.resolveName(ns) + "': " + err;
    return false;
  }
  return true;
}

std::string calibrationToYaml(const RobotCalibration& cal, const std::string& comment) {
  std::ostringstream out;
  std::istringstream lines(comment);
  for (std::string line; std::getline(lines, line);) out << "# " << line << "\n";
  out << std::setprecision(6);
  auto pair = [&](const char* name, double l, double r) {
    out << name << ": [" << l << ", " << r << "]\n";
  };
  pair("motor_polarity", cal[kLeft].motor_polarity, cal[kRight].motor_polarity);
  pair("encoder_polarity", cal[kLeft].encoder_polarity, cal[kRight].encoder_polarity);
  pair("slope_pos", cal[kLeft].slope_pos, cal[kRight].slope_pos);
  pair("intercept_pos", cal[kLeft].intercept_pos, cal[kRight].intercept_pos);
  pair("slope_neg", cal[kLeft].slope_neg, cal[kRight].slope_neg);
  pair("intercept_neg", cal[kLeft].intercept_neg, cal[kRight].intercept_neg);
  return out.str();
}

}  // namespace mbot_firmware_bridge

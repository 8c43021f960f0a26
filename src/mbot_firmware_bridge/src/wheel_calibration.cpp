#include "mbot_firmware_bridge/wheel_calibration.h"

#include <cmath>
#include <iomanip>
#include <sstream>

namespace mbot_firmware_bridge {

double WheelCalibration::feedforward(double w) const {
  if (w > 0.0) return slope_pos * w + intercept_pos;
  if (w < 0.0) return slope_neg * w + intercept_neg;
  return 0.0;
}

double WheelCalibration::speedForDuty(double duty) const {
  if (duty > intercept_pos) return (duty - intercept_pos) / slope_pos;
  if (duty < intercept_neg) return (duty - intercept_neg) / slope_neg;
  return 0.0;
}

bool WheelCalibration::valid(std::string* why) const {
  std::ostringstream msg;
  if (motor_polarity != 1 && motor_polarity != -1) {
    msg << "motor_polarity must be 1 or -1, got " << motor_polarity;
  } else if (encoder_polarity != 1 && encoder_polarity != -1) {
    msg << "encoder_polarity must be 1 or -1, got " << encoder_polarity;
  } else if (!(std::isfinite(slope_pos) && slope_pos > 0.0)) {
    msg << "slope_pos must be > 0, got " << slope_pos;
  } else if (!(std::isfinite(slope_neg) && slope_neg > 0.0)) {
    msg << "slope_neg must be > 0, got " << slope_neg;
  } else if (!(std::isfinite(intercept_pos) && intercept_pos >= 0.0 && intercept_pos < 1.0)) {
    msg << "intercept_pos must be in [0, 1), got " << intercept_pos;
  } else if (!(std::isfinite(intercept_neg) && intercept_neg <= 0.0 && intercept_neg > -1.0)) {
    msg << "intercept_neg must be in (-1, 0], got " << intercept_neg;
  } else {
    return true;
  }
  if (why) *why = msg.str();
  return false;
}

bool calibrationValid(const RobotCalibration& cal, std::string* why) {
  static const char* kNames[2] = {"left", "right"};
  for (int i = 0; i < 2; ++i) {
    std::string w;
    if (!cal[i].valid(&w)) {
      if (why) *why = std::string(kNames[i]) + " wheel: " + w;
      return false;
    }
  }
  return true;
}

bool KinematicCalibration::valid(std::string* why) const {
  std::ostringstream msg;
  const double l = wheel_radius[kLeft], r = wheel_radius[kRight];
  if (hasWheelRadius() && !(l > 0.0 && l < 1.0 && r > 0.0 && r < 1.0)) {
    msg << "wheel_radius must be [left, right], each in (0, 1) m (or both 0: nominal), got [" << l << ", " << r << "]";
  } else if (hasWheelRadius() && !(r / l >= 0.8 && r / l <= 1.25)) {
    msg << "wheel_radius: the ratio right / left must be in [0.8, 1.25], got " << r / l;
  } else if (hasTrack() && !(track > 0.0 && track < 10.0)) {
    msg << "track must be in (0, 10) m (or 0: nominal), got " << track;
  } else {
    return true;
  }
  if (why) *why = msg.str();
  return false;
}

std::string calibrationToYaml(const RobotCalibration& cal, const std::string& comment,
                              const KinematicCalibration& kin) {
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
  out << std::setprecision(7);
  if (kin.hasWheelRadius()) pair("wheel_radius", kin.wheel_radius[kLeft], kin.wheel_radius[kRight]);
  if (kin.hasTrack()) out << "track: " << kin.track << "\n";
  return out.str();
}

}  // namespace mbot_firmware_bridge

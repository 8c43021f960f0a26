// Per-wheel motor calibration of the MBot Classic: polarities and the linear PWM-vs-speed fit.
// Core library: no ROS headers.
#pragma once

#include <array>
#include <string>

namespace mbot_firmware_bridge {

/// Index of a wheel in every two-element array of this package (as in mbot_msgs/WheelState).
enum Wheel : int { kLeft = 0, kRight = 1 };

/// Calibration of one wheel. Speeds are wheel angular velocities in rad/s and duties are PWM
/// duty cycles in [-1, 1], both positive when the wheel drives the robot forward.
struct WheelCalibration {
  /// Sign from our forward duty to the duty sent to the firmware (folds in the mirrored motor).
  int motor_polarity = 1;
  /// Sign from the firmware's encoder counts to our forward counts.
  int encoder_polarity = 1;
  double slope_pos = 0.068;       ///< duty per rad/s when turning forward
  double intercept_pos = 0.050;   ///< duty at the start of forward motion (>= 0)
  double slope_neg = 0.064;       ///< duty per rad/s when turning backward
  double intercept_neg = -0.065;  ///< duty at the start of backward motion (<= 0)

  /// Feedforward duty for wheel speed `w` [rad/s]: slope * w + intercept on w's side, 0 at 0.
  double feedforward(double w) const;
  /// Wheel speed [rad/s] the fit predicts for `duty` (inverse of feedforward; 0 in the dead-band).
  double speedForDuty(double duty) const;
  /// True when the values are usable (polarities +-1, slopes > 0, intercept signs as the
  /// firmware requires); otherwise false and `why` names the offending value.
  bool valid(std::string* why = nullptr) const;
};

/// Calibration of both wheels (index with Wheel).
using RobotCalibration = std::array<WheelCalibration, 2>;

/// The odometry's kinematic calibration (UMBmark, Borenstein & Feng 1996: mbot_bringup's
/// umbmark / umbmark_fit write it): effective per-wheel radii and the effective track. Keys
/// `wheel_radius` ([left, right]) and `track` of a calibration file, both optional; 0 (absent)
/// = not calibrated, the odometry's nominal `wheel_radius` / `track` (config/odometry.yaml).
struct KinematicCalibration {
  std::array<double, 2> wheel_radius{{0.0, 0.0}};  ///< [left, right] [m]; 0 = nominal
  double track = 0.0;                              ///< [m]; 0 = nominal

  bool hasWheelRadius() const { return wheel_radius[kLeft] != 0.0 || wheel_radius[kRight] != 0.0; }
  bool hasTrack() const { return track != 0.0; }
  /// Each value absent (0) or usable: both radii in (0, 1) m with a ratio within [0.8, 1.25]
  /// (a larger one is a typo, not a tyre), the track in (0, 10) m; `why` names the key.
  bool valid(std::string* why = nullptr) const;
};

/// The kinematic part of a calibration file's table (`ns` as in readCalibration); ends with
/// KinematicCalibration::valid.
template <typename Get>
bool readKinematicCalibration(Get&& get, KinematicCalibration* k, std::string* why, const std::string& ns = "") {
  const std::string p = ns.empty() ? "" : ns + "/";
  get(p + "wheel_radius", &k->wheel_radius);
  get(p + "track", &k->track);
  std::string err;
  if (k->valid(&err)) return true;
  if (why) *why = (ns.empty() ? std::string("calibration") : ns) + ": " + err;
  return false;
}

/// True when both wheels are valid; `why` names the wheel and the value otherwise.
bool calibrationValid(const RobotCalibration& cal, std::string* why = nullptr);

/// Reads the parameter `name`, a [left, right] pair, into `field` of both wheels' structs
/// (absent: unchanged; integer fields are truncated like the pair's numbers).
template <typename Get, typename S, typename T>
void readPerWheel(Get&& get, const std::string& name, std::array<S, 2>* wheels, T S::*field) {
  std::array<double, 2> v{{static_cast<double>((*wheels)[kLeft].*field), static_cast<double>((*wheels)[kRight].*field)}};
  get(name, &v);
  (*wheels)[kLeft].*field = static_cast<T>(v[0]);
  (*wheels)[kRight].*field = static_cast<T>(v[1]);
}

/// The calibration's parameter table (mbot_common/params.h) under the namespace `ns`
/// ("calibration" in the nodes; "" in a calibration YAML): the keys of a calibration file,
/// the motor keys each a [left, right] pair; with `kin` also the optional kinematic ones
/// (readKinematicCalibration): the odometry, the bridge and calibrate_wheels read them, the
/// readers that pass no `kin` (the simulator, lcm_to_bag) know only the motor keys.
/// Ends with calibrationValid (and KinematicCalibration::valid).
template <typename Get>
bool readCalibration(Get&& get, RobotCalibration* cal, std::string* why, const std::string& ns = "",
                     KinematicCalibration* kin = nullptr) {
  const std::string p = ns.empty() ? "" : ns + "/";
  readPerWheel(get, p + "motor_polarity", cal, &WheelCalibration::motor_polarity);
  readPerWheel(get, p + "encoder_polarity", cal, &WheelCalibration::encoder_polarity);
  readPerWheel(get, p + "slope_pos", cal, &WheelCalibration::slope_pos);
  readPerWheel(get, p + "intercept_pos", cal, &WheelCalibration::intercept_pos);
  readPerWheel(get, p + "slope_neg", cal, &WheelCalibration::slope_neg);
  readPerWheel(get, p + "intercept_neg", cal, &WheelCalibration::intercept_neg);
  std::string err;
  if (!calibrationValid(*cal, &err)) {
    if (why) *why = (ns.empty() ? std::string("calibration") : ns) + ": " + err;
    return false;
  }
  return kin == nullptr || readKinematicCalibration(get, kin, why, ns);
}

/// A calibration as YAML text in the format readCalibration reads (the comment's lines as a
/// header, then one key per line; the kinematic keys only when set).
std::string calibrationToYaml(const RobotCalibration& cal, const std::string& comment,
                              const KinematicCalibration& kin = KinematicCalibration());

}  // namespace mbot_firmware_bridge

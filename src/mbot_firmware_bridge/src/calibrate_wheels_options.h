// Parameters of calibrate_wheels: its options struct and the parameter tables (no ROS, so the
// config test reads config/calibrate_wheels.yaml through the same tables).
#pragma once

#include <cstdlib>
#include <sstream>
#include <string>

#include "mbot_firmware_bridge/wheel_calibration.h"

namespace mbot_firmware_bridge {

struct CalibrateWheelsOptions {
  int runs = 3;                   ///< repeated sweeps
  double step_duration = 0.5;     ///< [s] per duty step
  double duty_step = 0.05;        ///< sweep increment [duty]
  double max_duty = 1.0;          ///< sweep end [duty]
  double polarity_duty = 0.4;     ///< duty for the polarity test [duty]
  double polarity_duration = 1.0; ///< [s] per wheel
  double pause = 0.5;             ///< [s] stopped between phases
  double min_speed = 0.1;         ///< points slower than this are dead-band [rad/s]
  double min_yaw_rate = 0.05;     ///< polarity test needs at least this turn rate [rad/s]
  double command_rate = 50.0;     ///< motor_pwm_cmd rate [Hz]
  double data_timeout = 10.0;     ///< wait this long for wheel_state and imu [s]
  int ticks_per_rev = 3744;
  /// Calibration YAML to write; empty: $ROS_HOME/mbot_calibration.yaml (ROS_HOME defaults to
  /// ~/.ros), see outputPath().
  std::string output;

  /// The file to write: `output`, or the default when it is empty.
  std::string outputPath() const {
    if (!output.empty()) return output;
    const char* home = std::getenv("ROS_HOME");
    const char* user_home = std::getenv("HOME");
    return std::string(home ? home : (user_home ? std::string(user_home) + "/.ros" : "/tmp")) +
           "/mbot_calibration.yaml";
  }

  bool valid(std::string* why) const {
    std::ostringstream m;
    if (runs < 1 || runs > 100) m << "runs must be in [1, 100], got " << runs;
    else if (!(step_duration >= 0.1)) m << "step_duration must be >= 0.1 s, got " << step_duration;
    else if (!(duty_step > 0.0 && duty_step <= 0.5)) m << "duty_step must be in (0, 0.5], got " << duty_step;
    else if (!(max_duty > 0.0 && max_duty <= 1.0)) m << "max_duty must be in (0, 1], got " << max_duty;
    else if (!(polarity_duty > 0.0 && polarity_duty <= 1.0)) m << "polarity_duty must be in (0, 1], got " << polarity_duty;
    else if (!(polarity_duration >= 0.2)) m << "polarity_duration must be >= 0.2 s, got " << polarity_duration;
    else if (!(pause >= 0.0)) m << "pause must be >= 0 s, got " << pause;
    else if (!(min_speed > 0.0)) m << "min_speed must be > 0 rad/s, got " << min_speed;
    else if (!(min_yaw_rate > 0.0)) m << "min_yaw_rate must be > 0 rad/s, got " << min_yaw_rate;
    else if (!(command_rate >= 5.0 && command_rate <= 1000.0)) m << "command_rate must be in [5, 1000] Hz, got " << command_rate;
    else if (!(data_timeout > 0.0)) m << "data_timeout must be > 0 s, got " << data_timeout;
    else if (ticks_per_rev <= 0) m << "ticks_per_rev must be > 0, got " << ticks_per_rev;
    else return true;
    if (why) *why = m.str();
    return false;
  }
};

template <typename Get>
bool readCalibrateWheelsOptions(Get&& get, CalibrateWheelsOptions* o, std::string* why) {
  get("runs", &o->runs);
  get("step_duration", &o->step_duration);
  get("duty_step", &o->duty_step);
  get("max_duty", &o->max_duty);
  get("polarity_duty", &o->polarity_duty);
  get("polarity_duration", &o->polarity_duration);
  get("pause", &o->pause);
  get("min_speed", &o->min_speed);
  get("min_yaw_rate", &o->min_yaw_rate);
  get("command_rate", &o->command_rate);
  get("data_timeout", &o->data_timeout);
  get("ticks_per_rev", &o->ticks_per_rev);
  get("output", &o->output);
  return o->valid(why);
}

/// Everything calibrate_wheels reads: its options and the starting calibration in
/// ~calibration/* (loaded from a calibration file; config/calibrate_wheels.yaml holds the rest).
struct CalibrateWheelsConfig {
  CalibrateWheelsOptions tool;
  RobotCalibration calibration;
  KinematicCalibration kinematics;  ///< the starting file's odometry calibration, written back unchanged
};

template <typename Get>
bool readCalibrateWheelsConfig(Get&& get, CalibrateWheelsConfig* c, std::string* why) {
  return readCalibrateWheelsOptions(get, &c->tool, why) &&
         readCalibration(get, &c->calibration, why, "calibration", &c->kinematics);
}

}  // namespace mbot_firmware_bridge

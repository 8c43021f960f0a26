// Wheel calibration maths: least-squares fit of PWM duty against wheel speed, statistics over
// repeated runs, and the polarity logic of the stock procedure. Core library: no ROS headers.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "mbot_firmware_bridge/wheel_calibration.h"

namespace mbot_firmware_bridge {

/// One step of a duty sweep: the duty applied and the steady wheel speed measured.
struct SweepPoint {
  double duty = 0.0;   ///< forward duty [-1, 1]
  double speed = 0.0;  ///< measured wheel speed [rad/s], forward positive
};

/// duty = slope * speed + intercept.
struct LineFit {
  bool ok = false;       ///< false: fewer than 2 usable points or all speeds equal
  double slope = 0.0;
  double intercept = 0.0;
  int points = 0;        ///< points used
  double rms = 0.0;      ///< RMS duty residual
};

/// Least-squares fit of duty against speed over the points on one side: `forward` uses
/// points with duty > 0 and speed >= min_speed, backward duty < 0 and speed <= -min_speed
/// (zero-speed points in the dead-band are skipped, as in the stock procedure).
LineFit fitDutyVsSpeed(const std::vector<SweepPoint>& points, bool forward,
                       double min_speed = 0.1);

/// Fits both sides of one wheel into `cal` (slopes and intercepts; polarities untouched).
/// False with the reason when a side cannot be fitted or the result is not valid.
bool fitWheel(const std::vector<SweepPoint>& points, WheelCalibration* cal, std::string* why,
              double min_speed = 0.1);

/// Mean and unbiased sample variance (0 for fewer than 2 values).
struct MeanVariance {
  double mean = 0.0;
  double variance = 0.0;
  int n = 0;
};
MeanVariance meanVariance(const std::vector<double>& values);

/// Result of driving one wheel alone forward (with the calibration's polarities applied).
struct PolarityCheck {
  bool ok = false;          ///< false: the robot did not turn (|yaw rate| below the minimum)
  int motor_correction = 1;    ///< multiply motor_polarity by this
  int encoder_correction = 1;  ///< multiply encoder_polarity by this
  std::string why;
};

/// Driving the left wheel forward alone turns the robot clockwise (yaw rate < 0), the right
/// wheel counter-clockwise (> 0). A wrong gyro sign means the motor polarity is wrong (the
/// wheel turned backwards); then the counts must have the sign of the physical rotation.
PolarityCheck checkPolarity(Wheel wheel, double yaw_rate, double delta_ticks,
                            double min_yaw_rate = 0.05);

}  // namespace mbot_firmware_bridge

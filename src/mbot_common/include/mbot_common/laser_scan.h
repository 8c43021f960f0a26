// A laser scan without ROS: the fields of sensor_msgs/LaserScan that the algorithms use.
// Core library: no ROS.
#pragma once

#include <cmath>
#include <cstddef>
#include <vector>

namespace mbot_common {

struct LaserScanData {
  double stamp = 0.0;            ///< time of the first beam [s]
  double angle_min = 0.0;        ///< angle of the first beam in the laser frame [rad]
  double angle_increment = 0.0;  ///< [rad]
  double time_increment = 0.0;   ///< time between beams [s]; 0 = all at once
  double scan_time = 0.0;        ///< time between scans [s]
  double range_min = 0.0;        ///< [m]
  double range_max = 0.0;        ///< [m]
  std::vector<float> ranges;     ///< [m]; NaN, +-Inf as in REP 117
  /// Time of beam i [s].
  double beamTime(size_t i) const { return stamp + static_cast<double>(i) * time_increment; }
  /// Time of the last beam [s].
  double endTime() const { return ranges.empty() ? stamp : beamTime(ranges.size() - 1); }
  /// Angle of beam i in the laser frame [rad].
  double beamAngle(size_t i) const { return angle_min + static_cast<double>(i) * angle_increment; }
  /// True when beam i is a usable return: finite and within [range_min, range_max].
  bool validRange(size_t i) const {
    const float r = ranges[i];
    return std::isfinite(r) && r >= range_min && r <= range_max;
  }
};

}  // namespace mbot_common

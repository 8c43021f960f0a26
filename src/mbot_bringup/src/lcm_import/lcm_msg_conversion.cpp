#include "lcm_msg_conversion.h"

#include <cmath>

#include "mbot_common/ros/msg_conversion.h"
#include "mbot_firmware_bridge/firmware_conversions.h"
#include "mbot_firmware_bridge/ros/msg_conversion.h"
#include "mbot_firmware_bridge/serial_protocol.h"

namespace mbot_bringup {

namespace {

bool fail(std::string* why, const std::string& w) {
  if (why) *why = w;
  return false;
}

bool stamp(int64_t us, ros::Time* t, std::string* why) {
  if (rosTimeFromMicros(us, t)) return true;
  return fail(why, "stamp " + std::to_string(us) + " us is not a time after the epoch");
}

bool finitePose(const mbot_lcm_msgs::pose2D_t& m, std::string* why) {
  if (std::isfinite(m.x) && std::isfinite(m.y) && std::isfinite(m.theta)) return true;
  return fail(why, "non-finite pose");
}

}  // namespace

bool rosTimeFromMicros(int64_t us, ros::Time* t) {
  uint32_t sec = 0, nsec = 0;
  if (!stampFromMicros(us, &sec, &nsec)) return false;
  *t = ros::Time(sec, nsec);
  return true;
}

bool lidarToScan(const mbot_lcm_msgs::lidar_t& m, int64_t stamp_us, const LcmImportOptions& opts,
                 sensor_msgs::LaserScan* scan, BeamSpacing* spacing, std::string* why) {
  if (m.num_ranges < 0 || static_cast<size_t>(m.num_ranges) != m.ranges.size()) {
    return fail(why, "num_ranges " + std::to_string(m.num_ranges) + " does not match its arrays");
  }
  mbot_common::LaserScanData d;
  if (!scanFromBeams(stamp_us, m.utime, m.ranges, m.thetas, m.times, opts, &d, spacing, why)) return false;
  const int64_t first_us = opts.scan_stamp == ScanStamp::kFirstBeam && !m.times.empty() ? m.times[0] - m.utime : 0;
  sensor_msgs::LaserScan s;
  if (!stamp(stamp_us + first_us, &s.header.stamp, why)) return false;
  s.header.frame_id = opts.laser_frame;
  s.angle_min = static_cast<float>(d.angle_min);
  s.angle_increment = static_cast<float>(d.angle_increment);
  s.angle_max = static_cast<float>(d.beamAngle(d.ranges.empty() ? 0 : d.ranges.size() - 1));
  s.time_increment = static_cast<float>(d.time_increment);
  s.scan_time = static_cast<float>(d.scan_time);
  s.range_min = static_cast<float>(d.range_min);
  s.range_max = static_cast<float>(d.range_max);
  s.ranges = std::move(d.ranges);
  if (m.intensities.size() == s.ranges.size()) s.intensities = m.intensities;
  *scan = std::move(s);
  return true;
}

bool poseToOdometry(const mbot_lcm_msgs::pose2D_t& m, int64_t stamp_us, const std::string& frame,
                    const std::string& child, double v, double w, double variance, nav_msgs::Odometry* odom,
                    std::string* why) {
  ros::Time t;
  if (!finitePose(m, why) || !stamp(stamp_us, &t, why)) return false;
  *odom = mbot_firmware_bridge::odometryToMsg(t, frame, child, {m.x, m.y, m.theta}, std::isfinite(v) ? v : 0.0,
                                              std::isfinite(w) ? w : 0.0);
  mbot_firmware_bridge::setDiagonalCovariance(variance, variance, odom);
  return true;
}

bool poseToPoseStamped(const mbot_lcm_msgs::pose2D_t& m, int64_t stamp_us, const std::string& frame,
                       geometry_msgs::PoseStamped* pose, std::string* why) {
  geometry_msgs::PoseStamped p;
  if (!finitePose(m, why) || !stamp(stamp_us, &p.header.stamp, why)) return false;
  p.header.frame_id = frame;
  p.pose = mbot_common::poseToRos({m.x, m.y, m.theta});
  *pose = p;
  return true;
}

bool imuToRos(const mbot_lcm_msgs::mbot_imu_t& m, int64_t stamp_us, const LcmImportOptions& opts, sensor_msgs::Imu* imu,
              std::string* why) {
  for (int i = 0; i < 3; ++i) {
    if (!std::isfinite(m.gyro[i]) || !std::isfinite(m.accel[i])) return fail(why, "non-finite gyro or accel");
  }
  ros::Time t;
  if (!stamp(stamp_us, &t, why)) return false;
  sensor_msgs::Imu out = mbot_firmware_bridge::imuToMsg(t, opts.imu_frame, {{m.gyro[0], m.gyro[1], m.gyro[2]}},
                                                         {{m.accel[0], m.accel[1], m.accel[2]}}, opts.gyro_variance,
                                                         opts.accel_variance);
  mbot_firmware_bridge::setImuOrientationWxyz({{m.angles_quat[0], m.angles_quat[1], m.angles_quat[2], m.angles_quat[3]}},
                                              opts.orientation_variance, &out);
  *imu = out;
  return true;
}

bool encodersToWheelState(const mbot_lcm_msgs::mbot_encoders_t& m, int64_t stamp_us, const LcmImportOptions& opts,
                          mbot_msgs::WheelState* state, std::string* why) {
  ros::Time t;
  if (!stamp(stamp_us, &t, why)) return false;
  mbot_firmware_bridge::serial::Encoders enc;
  enc.utime = m.utime;
  for (int i = 0; i < 3; ++i) {
    enc.ticks[i] = m.ticks[i];
    enc.delta_ticks[i] = m.delta_ticks[i];
  }
  enc.delta_time_us = m.delta_time;
  mbot_firmware_bridge::WheelTelemetry w = mbot_firmware_bridge::toWheelTelemetry(enc, nullptr, nullptr, opts.calibration);
  for (int i = 0; i < 2; ++i) {
    w.velocity[i] = mbot_firmware_bridge::wheelSpeed(w.delta_ticks[i], w.delta_time, opts.ticks_per_rev);
  }
  *state = mbot_firmware_bridge::wheelStateToMsg(w, t);
  return true;
}

}  // namespace mbot_bringup

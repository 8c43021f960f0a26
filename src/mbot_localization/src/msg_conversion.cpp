#include "msg_conversion.h"

#include <cmath>
#include <stdexcept>

namespace mbot_localization {

mbot_mapping::LaserScanData scanFromRos(const sensor_msgs::LaserScan& s) {
  mbot_mapping::LaserScanData d;
  d.stamp = s.header.stamp.toSec();
  d.angle_min = s.angle_min;
  d.angle_increment = s.angle_increment;
  d.time_increment = s.time_increment;
  d.scan_time = s.scan_time;
  d.range_min = s.range_min;
  d.range_max = s.range_max;
  d.ranges = s.ranges;
  return d;
}

double yawFromQuaternion(const geometry_msgs::Quaternion& q) {
  const double n = q.x * q.x + q.y * q.y + q.z * q.z + q.w * q.w;
  if (!(n > 1e-12) || !std::isfinite(n)) return std::nan("");
  return std::atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z));
}

geometry_msgs::Quaternion quaternionFromYaw(double yaw) {
  geometry_msgs::Quaternion q;
  q.z = std::sin(0.5 * yaw);
  q.w = std::cos(0.5 * yaw);
  return q;
}

mbot_mapping::Pose2D poseFromRos(const geometry_msgs::Pose& p) {
  return {p.position.x, p.position.y, yawFromQuaternion(p.orientation)};
}

mbot_mapping::Pose2D poseFromRos(const geometry_msgs::Transform& t) {
  return {t.translation.x, t.translation.y, yawFromQuaternion(t.rotation)};
}

geometry_msgs::Pose poseToRos(const mbot_mapping::Pose2D& p) {
  geometry_msgs::Pose m;
  m.position.x = p.x;
  m.position.y = p.y;
  m.orientation = quaternionFromYaw(p.theta);
  return m;
}

geometry_msgs::Transform transformToRos(const mbot_mapping::Pose2D& p) {
  geometry_msgs::Transform t;
  t.translation.x = p.x;
  t.translation.y = p.y;
  t.rotation = quaternionFromYaw(p.theta);
  return t;
}

mbot_mapping::OccupancyGrid gridFromRos(const nav_msgs::OccupancyGrid& msg) {
  const double yaw = yawFromQuaternion(msg.info.origin.orientation);
  if (std::isfinite(yaw) && std::fabs(yaw) > 1e-6) throw std::invalid_argument("map origin has a yaw; only axis-aligned maps are supported");
  if (!(msg.info.resolution > 0.0f)) throw std::invalid_argument("map resolution must be > 0");
  return mbot_mapping::fromOccupancyValues(msg.data, static_cast<int>(msg.info.width), static_cast<int>(msg.info.height),
                                           msg.info.resolution, msg.info.origin.position.x, msg.info.origin.position.y);
}

}  // namespace mbot_localization

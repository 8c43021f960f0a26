#include "mbot_mapping/msg_conversion.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>

namespace mbot_mapping {

namespace {
double yawOf(double x, double y, double z, double w) {
  const double n = x * x + y * y + z * z + w * w;
  if (!(n > 1e-12) || !std::isfinite(n)) return std::numeric_limits<double>::quiet_NaN();
  return std::atan2(2.0 * (w * z + x * y), 1.0 - 2.0 * (y * y + z * z)) ;
}
}  // namespace

double floatToShortestDouble(float f) {
  char buf[32];
  for (int p = 1; p <= 9; ++p) {
    std::snprintf(buf, sizeof(buf), "%.*g", p, static_cast<double>(f));
    const double d = std::strtod(buf, nullptr);
    if (static_cast<float>(d) == f) return d;
  }
  return f;
}

LaserScanData fromRos(const sensor_msgs::LaserScan& m) {
  LaserScanData s;
  s.stamp = m.header.stamp.toSec();
  s.angle_min = m.angle_min;
  s.angle_increment = m.angle_increment;
  s.time_increment = m.time_increment;
  s.scan_time = m.scan_time;
  s.range_min = m.range_min;
  s.range_max = m.range_max;
  s.ranges = m.ranges;
  return s;
}

Pose2D poseFromRos(const geometry_msgs::Pose& p) {
  const auto& q = p.orientation;
  const double n = std::sqrt(q.x * q.x + q.y * q.y + q.z * q.z + q.w * q.w);
  return {p.position.x, p.position.y, n > 0 ? yawOf(q.x / n, q.y / n, q.z / n, q.w / n) : yawOf(0, 0, 0, 0)};
}

Pose2D poseFromRos(const geometry_msgs::Transform& t) {
  const auto& q = t.rotation;
  const double n = std::sqrt(q.x * q.x + q.y * q.y + q.z * q.z + q.w * q.w);
  return {t.translation.x, t.translation.y, n > 0 ? yawOf(q.x / n, q.y / n, q.z / n, q.w / n) : yawOf(0, 0, 0, 0)};
}

nav_msgs::OccupancyGrid toRos(const OccupancyMap& map, const std::string& frame_id) {
  nav_msgs::OccupancyGrid g;
  g.header.frame_id = frame_id;
  g.info.resolution = static_cast<float>(map.resolution);
  g.info.width = static_cast<uint32_t>(map.width);
  g.info.height = static_cast<uint32_t>(map.height);
  g.info.origin.position.x = map.origin_x;
  g.info.origin.position.y = map.origin_y;
  g.info.origin.orientation.z = std::sin(0.5 * map.origin_yaw);
  g.info.origin.orientation.w = std::cos(0.5 * map.origin_yaw);
  g.data = map.data;
  return g;
}

OccupancyMap fromRos(const nav_msgs::OccupancyGrid& msg) {
  OccupancyMap m;
  m.width = static_cast<int>(msg.info.width);
  m.height = static_cast<int>(msg.info.height);
  m.resolution = floatToShortestDouble(msg.info.resolution);
  m.origin_x = msg.info.origin.position.x;
  m.origin_y = msg.info.origin.position.y;
  m.origin_yaw = poseFromRos(msg.info.origin).theta;
  if (!std::isfinite(m.origin_yaw)) m.origin_yaw = 0.0;
  m.data = msg.data;
  return m;
}

}  // namespace mbot_mapping

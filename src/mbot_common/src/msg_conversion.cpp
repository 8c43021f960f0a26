#include "mbot_common/ros/msg_conversion.h"

#include <cmath>
#include <limits>

namespace mbot_common {

std::string stripSlash(const std::string& f) { return !f.empty() && f[0] == '/' ? f.substr(1) : f; }

double yawFromQuaternion(const geometry_msgs::Quaternion& q) {
  const double n2 = q.x * q.x + q.y * q.y + q.z * q.z + q.w * q.w;
  if (!(n2 > 1e-12) || !std::isfinite(n2)) return std::numeric_limits<double>::quiet_NaN();
  // atan2 is scale-invariant in its two arguments when both scale with n2.
  return std::atan2(2.0 * (q.w * q.z + q.x * q.y), n2 - 2.0 * (q.y * q.y + q.z * q.z));
}

geometry_msgs::Quaternion quaternionFromYaw(double yaw) {
  geometry_msgs::Quaternion q;
  q.x = 0.0;
  q.y = 0.0;
  q.z = std::sin(0.5 * yaw);
  q.w = std::cos(0.5 * yaw);
  return q;
}

bool orientationUnset(const geometry_msgs::Quaternion& q) {
  return q.x == 0.0 && q.y == 0.0 && q.z == 0.0 && q.w == 0.0;
}

Pose2D poseFromRos(const geometry_msgs::Pose& p) {
  return {p.position.x, p.position.y, yawFromQuaternion(p.orientation)};
}

Pose2D poseFromRos(const geometry_msgs::Transform& t) {
  return {t.translation.x, t.translation.y, yawFromQuaternion(t.rotation)};
}

geometry_msgs::Pose poseToRos(const Pose2D& p) {
  geometry_msgs::Pose m;
  m.position.x = p.x;
  m.position.y = p.y;
  m.orientation = quaternionFromYaw(p.theta);
  return m;
}

geometry_msgs::Transform transformToRos(const Pose2D& p) {
  geometry_msgs::Transform t;
  t.translation.x = p.x;
  t.translation.y = p.y;
  t.rotation = quaternionFromYaw(p.theta);
  return t;
}

geometry_msgs::TransformStamped transformStampedToRos(const Pose2D& p, const std::string& parent,
                                                      const std::string& child, const ros::Time& stamp) {
  geometry_msgs::TransformStamped t;
  t.header.frame_id = parent;
  t.header.stamp = stamp;
  t.child_frame_id = child;
  t.transform = transformToRos(p);
  return t;
}

LaserScanData scanFromRos(const sensor_msgs::LaserScan& m) {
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

bool gridGeometryFromRos(const nav_msgs::OccupancyGrid& msg, GridGeometry* g, std::string* why) {
  const auto& info = msg.info;
  auto bad = [&](const std::string& m) {
    if (why) *why = m;
    return false;
  };
  if (!(info.resolution > 0.0f) || !std::isfinite(info.resolution)) return bad("map resolution must be finite and > 0");
  if (!std::isfinite(info.origin.position.x) || !std::isfinite(info.origin.position.y)) {
    return bad("map origin is not finite");
  }
  const auto& q = info.origin.orientation;
  if (!orientationUnset(q)) {
    const double yaw = yawFromQuaternion(q);
    if (!std::isfinite(yaw)) return bad("map origin orientation is not a finite quaternion");
    const double n = std::sqrt(q.x * q.x + q.y * q.y + q.z * q.z + q.w * q.w);
    if (std::fabs(yaw) > 1e-6 || std::fabs(q.x / n) > 1e-6 || std::fabs(q.y / n) > 1e-6) {
      return bad("map origin is rotated; only axis-aligned maps are supported");
    }
  }
  if (msg.data.size() != static_cast<size_t>(info.width) * info.height) {
    return bad("map data size " + std::to_string(msg.data.size()) + " != width * height (" +
               std::to_string(info.width) + " x " + std::to_string(info.height) + ")");
  }
  if (info.width > 0x7fffffffu || info.height > 0x7fffffffu) return bad("map is too large");
  g->width = static_cast<int>(info.width);
  g->height = static_cast<int>(info.height);
  g->resolution = floatToShortestDouble(info.resolution);
  g->origin_x = info.origin.position.x;
  g->origin_y = info.origin.position.y;
  return true;
}

GridGeometry gridGeometryFromRos(const nav_msgs::OccupancyGrid& msg) {
  GridGeometry g;
  std::string why;
  if (!gridGeometryFromRos(msg, &g, &why)) throw GridConversionError(why);
  return g;
}

nav_msgs::OccupancyGrid gridToRos(const GridGeometry& g, const std::vector<int8_t>& data, const std::string& frame_id,
                                  const ros::Time& stamp) {
  if (data.size() != g.size()) throw GridConversionError("grid data size does not match its geometry");
  nav_msgs::OccupancyGrid m;
  m.header.frame_id = frame_id;
  m.header.stamp = stamp;
  m.info.map_load_time = stamp;
  m.info.resolution = static_cast<float>(g.resolution);
  m.info.width = static_cast<uint32_t>(g.width);
  m.info.height = static_cast<uint32_t>(g.height);
  m.info.origin.position.x = g.origin_x;
  m.info.origin.position.y = g.origin_y;
  m.info.origin.orientation.w = 1.0;
  m.data = data;
  return m;
}

}  // namespace mbot_common

#include "msg_conversion.h"

#include <cmath>
#include <stdexcept>

#include <ros/console.h>

namespace mbot_localization {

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

bool lookupPose2D(const tf2_ros::Buffer& buffer, const std::string& target, const std::string& source,
                  const ros::Time& t, double timeout, const char* node, mbot_mapping::Pose2D* p) {
  try {
    const auto tf = buffer.lookupTransform(target, source, t, ros::Duration(timeout));
    *p = poseFromRos(tf.transform);
    return std::isfinite(p->x) && std::isfinite(p->y) && std::isfinite(p->theta);
  } catch (const tf2::TransformException& e) {
    ROS_WARN_THROTTLE(5.0, "%s: no tf %s -> %s at %.3f: %s", node, target.c_str(), source.c_str(), t.toSec(),
                      e.what());
    return false;
  }
}

}  // namespace mbot_localization

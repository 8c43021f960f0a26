#include "ros_glue.h"

#include <cmath>

#include <ros/ros.h>
#include <tf2/LinearMath/Quaternion.h>
#include <tf2/utils.h>

namespace mbot_planner {

bool gridGeometryFromMsg(const nav_msgs::OccupancyGrid& msg, GridGeometry* g, std::string* why) {
  const auto& info = msg.info;
  const double yaw = yawFromQuaternion(info.origin.orientation);
  if (!(info.resolution > 0.0f) || !std::isfinite(info.resolution)) {
    *why = "resolution must be > 0";
    return false;
  }
  if (std::abs(yaw) > 1e-6) {
    *why = "maps with a rotated origin are not supported";
    return false;
  }
  if (msg.data.size() != static_cast<size_t>(info.width) * info.height) {
    *why = "data size " + std::to_string(msg.data.size()) + " != width * height";
    return false;
  }
  if (!std::isfinite(info.origin.position.x) || !std::isfinite(info.origin.position.y)) {
    *why = "origin is not finite";
    return false;
  }
  g->width = static_cast<int>(info.width);
  g->height = static_cast<int>(info.height);
  g->resolution = info.resolution;
  g->origin_x = info.origin.position.x;
  g->origin_y = info.origin.position.y;
  return true;
}

nav_msgs::Path pathToMsg(const std::vector<Point2>& path, const std::string& frame, const ros::Time& stamp) {
  nav_msgs::Path msg;
  msg.header.frame_id = frame;
  msg.header.stamp = stamp;
  double yaw = 0.0;
  for (size_t i = 0; i < path.size(); ++i) {
    if (i + 1 < path.size()) {
      const double dx = path[i + 1].x - path[i].x, dy = path[i + 1].y - path[i].y;
      if (std::hypot(dx, dy) > 1e-9) yaw = std::atan2(dy, dx);
    }
    geometry_msgs::PoseStamped p;
    p.header = msg.header;
    p.pose.position.x = path[i].x;
    p.pose.position.y = path[i].y;
    tf2::Quaternion q;
    q.setRPY(0.0, 0.0, yaw);
    p.pose.orientation.x = q.x();
    p.pose.orientation.y = q.y();
    p.pose.orientation.z = q.z();
    p.pose.orientation.w = q.w();
    msg.poses.push_back(p);
  }
  return msg;
}

bool pathFromMsg(const nav_msgs::Path& msg, std::vector<Point2>* path, std::string* why) {
  path->clear();
  for (size_t i = 0; i < msg.poses.size(); ++i) {
    const auto& p = msg.poses[i].pose.position;
    if (!std::isfinite(p.x) || !std::isfinite(p.y)) {
      *why = "pose " + std::to_string(i) + " is not finite";
      path->clear();
      return false;
    }
    path->push_back({p.x, p.y});
  }
  return true;
}

nav_msgs::OccupancyGrid distanceGridToMsg(const ObstacleDistanceGrid& grid, double display_max,
                                          const std::string& frame, const ros::Time& stamp) {
  const GridGeometry& g = grid.geometry();
  nav_msgs::OccupancyGrid msg;
  msg.header.frame_id = frame;
  msg.header.stamp = stamp;
  msg.info.map_load_time = stamp;
  msg.info.resolution = static_cast<float>(g.resolution);
  msg.info.width = static_cast<uint32_t>(g.width);
  msg.info.height = static_cast<uint32_t>(g.height);
  msg.info.origin.position.x = g.origin_x;
  msg.info.origin.position.y = g.origin_y;
  msg.info.origin.orientation.w = 1.0;
  msg.data.resize(g.size());
  const auto& d = grid.distances();
  for (size_t i = 0; i < d.size(); ++i) {
    const double v = 100.0 * (1.0 - std::min(1.0, d[i] / display_max));
    msg.data[i] = static_cast<int8_t>(std::lround(v));
  }
  return msg;
}

double yawFromQuaternion(const geometry_msgs::Quaternion& q) {
  const double n = q.x * q.x + q.y * q.y + q.z * q.z + q.w * q.w;
  if (!(n > 1e-12) || !std::isfinite(n)) return 0.0;
  return std::atan2(2.0 * (q.w * q.z + q.x * q.y), q.w * q.w + q.x * q.x - q.y * q.y - q.z * q.z);
}

bool lookupPose(const tf2_ros::Buffer& tf, const std::string& fixed, const std::string& base, const ros::Time& stamp,
                Pose2* pose, ros::Time* pose_stamp, const ros::Duration& timeout) {
  try {
    const geometry_msgs::TransformStamped t = tf.lookupTransform(fixed, base, stamp, timeout);
    pose->x = t.transform.translation.x;
    pose->y = t.transform.translation.y;
    pose->theta = tf2::getYaw(t.transform.rotation);
    if (pose_stamp) *pose_stamp = t.header.stamp;
    return std::isfinite(pose->x) && std::isfinite(pose->y) && std::isfinite(pose->theta);
  } catch (const tf2::TransformException& e) {
    ROS_WARN_STREAM_THROTTLE(2.0, "no transform " << fixed << " -> " << base << " at " << stamp << ": " << e.what());
    return false;
  }
}

}  // namespace mbot_planner

#include "msg_conversion.h"

#include <cmath>

namespace mbot_sim {
namespace {
void yawToQuaternion(double yaw, geometry_msgs::Quaternion* q) {
  q->x = 0.0;
  q->y = 0.0;
  q->z = std::sin(0.5 * yaw);
  q->w = std::cos(0.5 * yaw);
}
}  // namespace

ros::Time toRosTime(double t) {
  ros::Time r;
  r.fromNSec(static_cast<uint64_t>(std::llround(std::max(0.0, t) * 1e9)));
  return r;
}

mbot_msgs::WheelState toMsg(const WheelStateSample& s) {
  mbot_msgs::WheelState m;
  m.header.stamp = toRosTime(s.stamp);
  for (int i = 0; i < 2; ++i) {
    m.ticks[i] = s.ticks[i];
    m.delta_ticks[i] = s.delta_ticks[i];
    m.velocity[i] = static_cast<float>(s.velocity[i]);
    m.command_velocity[i] = static_cast<float>(s.command_velocity[i]);
    m.pwm[i] = static_cast<float>(s.pwm[i]);
  }
  m.delta_time = static_cast<float>(s.delta_time);
  return m;
}

sensor_msgs::Imu toMsg(const ImuSample& s, const std::string& frame) {
  sensor_msgs::Imu m;
  m.header.stamp = toRosTime(s.stamp);
  m.header.frame_id = frame;
  if (s.has_orientation) {
    yawToQuaternion(s.yaw, &m.orientation);
    m.orientation_covariance[0] = 1e-4;  // roll, pitch: the robot stays level
    m.orientation_covariance[4] = 1e-4;
    m.orientation_covariance[8] = s.yaw_variance;
  } else {
    m.orientation.w = 1.0;
    m.orientation_covariance[0] = -1.0;  // not provided (sensor_msgs/Imu convention)
  }
  m.angular_velocity.x = s.gyro[0];
  m.angular_velocity.y = s.gyro[1];
  m.angular_velocity.z = s.gyro[2];
  m.linear_acceleration.x = s.accel[0];
  m.linear_acceleration.y = s.accel[1];
  m.linear_acceleration.z = s.accel[2];
  for (int i = 0; i < 3; ++i) {
    m.angular_velocity_covariance[4 * i] = s.gyro_variance;
    m.linear_acceleration_covariance[4 * i] = s.accel_variance;
  }
  return m;
}

sensor_msgs::LaserScan toMsg(const LidarScan& s, const std::string& frame) {
  sensor_msgs::LaserScan m;
  m.header.stamp = toRosTime(s.stamp);
  m.header.frame_id = frame;
  m.angle_min = static_cast<float>(s.angle_min);
  m.angle_increment = static_cast<float>(s.angle_increment);
  m.angle_max = static_cast<float>(s.angle_min + (s.ranges.size() - 1) * s.angle_increment);
  m.time_increment = static_cast<float>(s.time_increment);
  m.scan_time = static_cast<float>(s.scan_time);
  m.range_min = static_cast<float>(s.range_min);
  m.range_max = static_cast<float>(s.range_max);
  m.ranges = s.ranges;
  return m;
}

nav_msgs::Odometry toMsg(const GroundTruthSample& s, const std::string& frame,
                         const std::string& child_frame) {
  nav_msgs::Odometry m;
  m.header.stamp = toRosTime(s.stamp);
  m.header.frame_id = frame;
  m.child_frame_id = child_frame;
  m.pose.pose.position.x = s.pose.x;
  m.pose.pose.position.y = s.pose.y;
  yawToQuaternion(s.pose.yaw, &m.pose.pose.orientation);
  m.twist.twist.linear.x = s.v;
  m.twist.twist.angular.z = s.w;
  // Ground truth: exact; a tiny diagonal keeps consumers that invert it happy.
  for (int i = 0; i < 6; ++i) {
    m.pose.covariance[7 * i] = 1e-9;
    m.twist.covariance[7 * i] = 1e-9;
  }
  return m;
}

nav_msgs::OccupancyGrid toMsg(const GridWorld& world, const std::string& frame) {
  nav_msgs::OccupancyGrid m;
  m.header.frame_id = frame;
  m.info.resolution = static_cast<float>(world.resolution());
  m.info.width = static_cast<uint32_t>(world.width());
  m.info.height = static_cast<uint32_t>(world.height());
  m.info.origin.position.x = world.originX();
  m.info.origin.position.y = world.originY();
  m.info.origin.orientation.w = 1.0;
  m.data.resize(static_cast<size_t>(world.width()) * world.height());
  for (int cy = 0; cy < world.height(); ++cy) {
    for (int cx = 0; cx < world.width(); ++cx) {
      m.data[static_cast<size_t>(cy) * world.width() + cx] = world.occupied(cx, cy) ? 100 : 0;
    }
  }
  return m;
}

}  // namespace mbot_sim

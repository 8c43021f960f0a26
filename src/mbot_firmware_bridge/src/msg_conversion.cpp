#include "mbot_firmware_bridge/ros/msg_conversion.h"

#include <cmath>

#include "mbot_common/ros/msg_conversion.h"

namespace mbot_firmware_bridge {

mbot_msgs::WheelState wheelStateToMsg(const WheelTelemetry& t, const ros::Time& stamp) {
  mbot_msgs::WheelState w;
  w.header.stamp = stamp;
  for (int i = 0; i < 2; ++i) {
    w.ticks[i] = t.ticks[i];
    w.delta_ticks[i] = static_cast<int32_t>(t.delta_ticks[i]);
    w.velocity[i] = static_cast<float>(t.velocity[i]);
    w.command_velocity[i] = static_cast<float>(t.command_velocity[i]);
    w.pwm[i] = static_cast<float>(t.pwm[i]);
  }
  w.delta_time = static_cast<float>(t.delta_time);
  return w;
}

mbot_msgs::LiftEncoder liftEncoderToMsg(const LiftTelemetry& t, const ros::Time& stamp) {
  mbot_msgs::LiftEncoder m;
  m.header.stamp = stamp;
  m.ticks = t.ticks;
  m.delta_ticks = static_cast<int32_t>(t.delta_ticks);
  m.delta_time = static_cast<float>(t.delta_time);
  m.duty = static_cast<float>(t.duty);
  return m;
}

sensor_msgs::Imu imuToMsg(const ros::Time& stamp, const std::string& frame, const std::array<double, 3>& gyro,
                          const std::array<double, 3>& accel, double gyro_variance, double accel_variance) {
  sensor_msgs::Imu m;
  m.header.stamp = stamp;
  m.header.frame_id = frame;
  m.orientation.w = 1.0;
  m.orientation_covariance[0] = -1.0;  // REP 145: no orientation estimate
  m.angular_velocity.x = gyro[0];
  m.angular_velocity.y = gyro[1];
  m.angular_velocity.z = gyro[2];
  m.linear_acceleration.x = accel[0];
  m.linear_acceleration.y = accel[1];
  m.linear_acceleration.z = accel[2];
  for (int i = 0; i < 3; ++i) {
    m.angular_velocity_covariance[4 * i] = gyro_variance;
    m.linear_acceleration_covariance[4 * i] = accel_variance;
  }
  return m;
}

void setImuOrientation(const geometry_msgs::Quaternion& q, const std::array<double, 3>& variance,
                       sensor_msgs::Imu* msg) {
  msg->orientation = q;
  for (int i = 0; i < 3; ++i) msg->orientation_covariance[4 * i] = variance[i];
}

bool setImuOrientationWxyz(const std::array<double, 4>& wxyz, double variance, sensor_msgs::Imu* msg) {
  const double norm = std::sqrt(wxyz[0] * wxyz[0] + wxyz[1] * wxyz[1] + wxyz[2] * wxyz[2] + wxyz[3] * wxyz[3]);
  if (!(std::isfinite(norm) && norm > 0.5 && norm < 1.5)) return false;
  geometry_msgs::Quaternion q;
  q.w = wxyz[0] / norm;
  q.x = wxyz[1] / norm;
  q.y = wxyz[2] / norm;
  q.z = wxyz[3] / norm;
  setImuOrientation(q, {{variance, variance, variance}}, msg);
  return true;
}

nav_msgs::Odometry odometryToMsg(const ros::Time& stamp, const std::string& frame, const std::string& child_frame,
                                 const mbot_common::Pose2D& pose, double v, double w) {
  nav_msgs::Odometry o;
  o.header.stamp = stamp;
  o.header.frame_id = frame;
  o.child_frame_id = child_frame;
  o.pose.pose = mbot_common::poseToRos(pose);
  o.twist.twist.linear.x = v;
  o.twist.twist.angular.z = w;
  return o;
}

void setDiagonalCovariance(double pose_variance, double twist_variance, nav_msgs::Odometry* msg) {
  for (int i = 0; i < 6; ++i) {
    msg->pose.covariance[7 * i] = pose_variance;
    msg->twist.covariance[7 * i] = twist_variance;
  }
}

}  // namespace mbot_firmware_bridge

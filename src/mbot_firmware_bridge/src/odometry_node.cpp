// Odometry / gyrodometry node: wheel_state (+ imu) -> odom and tf odom -> base_link.
#include <ros/ros.h>

#include "odometry_ros.h"

int main(int argc, char** argv) {
  ros::init(argc, argv, "odometry");
  mbot_firmware_bridge::OdometryRos node(ros::NodeHandle(), ros::NodeHandle("~"));
  if (!node.ok()) return 1;
  ros::spin();
  return 0;
}

// Conversions between ROS messages and the core types (the only place that knows both).
#pragma once

#include <geometry_msgs/Pose.h>
#include <geometry_msgs/Quaternion.h>
#include <geometry_msgs/Transform.h>
#include <nav_msgs/OccupancyGrid.h>
#include <sensor_msgs/LaserScan.h>

#include "mbot_mapping/occupancy_grid.h"
#include "mbot_mapping/pose.h"
#include "mbot_mapping/scan_inserter.h"

namespace mbot_localization {

mbot_mapping::LaserScanData scanFromRos(const sensor_msgs::LaserScan& scan);
/// x, y and yaw (NaN yaw for a zero or non-finite quaternion).
mbot_mapping::Pose2D poseFromRos(const geometry_msgs::Pose& pose);
mbot_mapping::Pose2D poseFromRos(const geometry_msgs::Transform& tf);
double yawFromQuaternion(const geometry_msgs::Quaternion& q);
geometry_msgs::Quaternion quaternionFromYaw(double yaw);
geometry_msgs::Pose poseToRos(const mbot_mapping::Pose2D& p);
geometry_msgs::Transform transformToRos(const mbot_mapping::Pose2D& p);
/// nav_msgs/OccupancyGrid -> log-odds grid (probability scale, 0.1 per unit; -1 unknown).
/// Throws std::invalid_argument on inconsistent data. A map whose origin has a yaw is rejected
/// (std::invalid_argument) because the grid is axis-aligned.
mbot_mapping::OccupancyGrid gridFromRos(const nav_msgs::OccupancyGrid& msg);

}  // namespace mbot_localization

// Conversions between ROS messages and the core types that mbot_mapping's conversions
// (mbot_mapping/msg_conversion.h: scans, poses) do not already provide, and the tf lookup of
// the nodes.
#pragma once

#include <geometry_msgs/Pose.h>
#include <geometry_msgs/Quaternion.h>
#include <geometry_msgs/Transform.h>
#include <nav_msgs/OccupancyGrid.h>
#include <sensor_msgs/LaserScan.h>

#include <tf2_ros/buffer.h>

#include <string>

#include "mbot_mapping/msg_conversion.h"
#include "mbot_mapping/occupancy_grid.h"
#include "mbot_mapping/pose.h"
#include "mbot_mapping/scan_inserter.h"

namespace mbot_localization {

using mbot_mapping::poseFromRos;  // x, y and yaw (NaN yaw for a zero or non-finite quaternion)
double yawFromQuaternion(const geometry_msgs::Quaternion& q);
geometry_msgs::Quaternion quaternionFromYaw(double yaw);
geometry_msgs::Pose poseToRos(const mbot_mapping::Pose2D& p);
geometry_msgs::Transform transformToRos(const mbot_mapping::Pose2D& p);
/// nav_msgs/OccupancyGrid -> log-odds grid (probability scale, 0.1 per unit; -1 unknown).
/// Throws std::invalid_argument on inconsistent data. A map whose origin has a yaw is rejected
/// (std::invalid_argument) because the grid is axis-aligned.
mbot_mapping::OccupancyGrid gridFromRos(const nav_msgs::OccupancyGrid& msg);

/// The pose of `source` in `target` at `t` (waiting up to `timeout` s) as x, y, yaw. False when
/// the transform is missing or not finite, after a throttled warning naming `node`, the frames
/// and the time.
bool lookupPose2D(const tf2_ros::Buffer& buffer, const std::string& target, const std::string& source,
                  const ros::Time& t, double timeout, const char* node, mbot_mapping::Pose2D* pose);

}  // namespace mbot_localization

// Conversions between ROS messages and the core types (the only place that knows both).
#pragma once

#include <geometry_msgs/Pose.h>
#include <geometry_msgs/Transform.h>
#include <nav_msgs/OccupancyGrid.h>
#include <sensor_msgs/LaserScan.h>

#include <string>

#include "mbot_mapping/map_io.h"
#include "mbot_mapping/occupancy_grid.h"
#include "mbot_mapping/pose.h"
#include "mbot_mapping/scan_inserter.h"

namespace mbot_mapping {

/// The shortest decimal that reads back as `f` (0.05f -> 0.05, not 0.0500000007).
double floatToShortestDouble(float f);

LaserScanData fromRos(const sensor_msgs::LaserScan& scan);
/// x, y and the yaw of the quaternion (a non-finite or zero quaternion gives NaN yaw).
Pose2D poseFromRos(const geometry_msgs::Pose& pose);
Pose2D poseFromRos(const geometry_msgs::Transform& tf);

nav_msgs::OccupancyGrid toRos(const OccupancyMap& map, const std::string& frame_id);
OccupancyMap fromRos(const nav_msgs::OccupancyGrid& msg);

}  // namespace mbot_mapping

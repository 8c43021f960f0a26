// OccupancyMap (mbot_mapping/map_io.h) <-> nav_msgs/OccupancyGrid, with mbot_common's one rule
// set for grids (mbot_common/ros/msg_conversion.h: gridGeometryFromRos / gridToRos). The
// generic conversions (scans, poses, quaternions) are mbot_common's. ROS glue (library
// mbot_mapping_ros); installed for the packages that take maps from ROS messages.
#pragma once

#include <nav_msgs/OccupancyGrid.h>
#include <ros/time.h>

#include <string>

#include "mbot_common/ros/msg_conversion.h"
#include "mbot_mapping/map_io.h"
#include "mbot_mapping/occupancy_grid.h"

namespace mbot_mapping {

/// The map as a message, unrotated (frame `frame_id`, header stamp and map_load_time `stamp`).
/// Throws mbot_common::GridConversionError when the map cannot be a grid message: a non-zero or
/// non-finite origin_yaw (a rotated map_server file), a non-finite origin, a resolution not
/// finite and > 0, or data.size() != width * height.
nav_msgs::OccupancyGrid toRos(const OccupancyMap& map, const std::string& frame_id, const ros::Time& stamp = ros::Time());

/// The message's map (values as in the message, origin_yaw 0). Throws
/// mbot_common::GridConversionError with the reason when the message breaks the grid rules
/// (rotated or non-finite origin, resolution, size; see gridGeometryFromRos).
OccupancyMap fromRos(const nav_msgs::OccupancyGrid& msg);
/// The same; false with the reason instead of throwing.
bool fromRos(const nav_msgs::OccupancyGrid& msg, OccupancyMap* map, std::string* why);

/// The message as a log-odds grid: fromOccupancyMap(fromRos(msg), log_odds_scale) (values 0..100
/// through occupancyValueToLogOdds, -1 unknown). Throws mbot_common::GridConversionError as
/// fromRos, std::invalid_argument for a value above 100.
OccupancyGrid gridFromRos(const nav_msgs::OccupancyGrid& msg, double log_odds_scale = 0.1);

}  // namespace mbot_mapping

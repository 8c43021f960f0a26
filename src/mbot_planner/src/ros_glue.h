// ROS glue shared by the planner and the controller: path and distance-grid messages, and the
// typed plan status. Poses, quaternions, map geometry and tf come from mbot_common_ros.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <mbot_msgs/PlanStatus.h>
#include <nav_msgs/OccupancyGrid.h>
#include <nav_msgs/Path.h>
#include <ros/time.h>

#include "mbot_planner/astar_planner.h"
#include "mbot_planner/obstacle_distance_grid.h"

namespace mbot_planner {

/// Waypoints -> nav_msgs/Path (orientation of each pose along the next segment).
nav_msgs::Path pathToMsg(const std::vector<Point2>& path, const std::string& frame, const ros::Time& stamp);
/// nav_msgs/Path -> waypoints; false (with the reason) when a coordinate is not finite.
bool pathFromMsg(const nav_msgs::Path& msg, std::vector<Point2>* path, std::string* why);

/// The obstacle distances as an OccupancyGrid for rviz: 100 at an obstacle, falling linearly to
/// 0 at `display_max` metres.
/// The inflated zone for rviz: 100 where the obstacle distance is below `radius`, 50 below
/// `radius + margin`, 0 elsewhere; -1 where `map_values` (the map's cells, same size) is -1.
nav_msgs::OccupancyGrid inflatedZoneToMsg(const ObstacleDistanceGrid& grid, const std::vector<int8_t>& map_values,
                                          double radius, double margin, const std::string& frame, const ros::Time& stamp);
nav_msgs::OccupancyGrid distanceGridToMsg(const ObstacleDistanceGrid& grid, double display_max,
                                          const std::string& frame, const ros::Time& stamp);

/// The mbot_msgs/PlanStatus constant of a planner failure (NONE for kNone).
uint8_t planStatusError(PlanError e);
/// The CamelCase name of a PlanStatus constant ("NoPath", "NoMap", ...; "" for NONE).
std::string planStatusErrorName(uint8_t error);

/// The status of one plan of the planner (found or one of its typed failures). Non-finite
/// start / goal coordinates are written as 0 (the message says why).
mbot_msgs::PlanStatus planStatusToMsg(const PlanResult& r, const std::string& source, double time_ms,
                                      const std::string& frame, const ros::Time& stamp);
/// The status of a request the node could not plan (NO_MAP, NO_ROBOT_POSE, WRONG_FRAME).
mbot_msgs::PlanStatus nodeFailureStatus(uint8_t error, const std::string& message, const std::string& source,
                                        const Point2& start, const Point2& goal, const std::string& frame,
                                        const ros::Time& stamp);

}  // namespace mbot_planner

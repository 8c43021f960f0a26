// ROS glue shared by the planner and the controller: message conversion and one tf helper.
#pragma once

#include <string>
#include <vector>

#include <geometry_msgs/PoseStamped.h>
#include <nav_msgs/OccupancyGrid.h>
#include <nav_msgs/Path.h>
#include <tf2_ros/buffer.h>

#include "mbot_planner/astar_planner.h"
#include "mbot_planner/obstacle_distance_grid.h"
#include "mbot_planner/pure_pursuit.h"

namespace mbot_planner {

/// Geometry of an OccupancyGrid message; false (with the reason) when it cannot be planned
/// on: rotated origin, non-positive resolution, data size != width * height.
bool gridGeometryFromMsg(const nav_msgs::OccupancyGrid& msg, GridGeometry* g, std::string* why);

/// Waypoints -> nav_msgs/Path (orientation of each pose along the next segment).
nav_msgs::Path pathToMsg(const std::vector<Point2>& path, const std::string& frame, const ros::Time& stamp);
/// nav_msgs/Path -> waypoints; false (with the reason) when a coordinate is not finite.
bool pathFromMsg(const nav_msgs::Path& msg, std::vector<Point2>* path, std::string* why);

/// The obstacle distances as an OccupancyGrid for rviz: 100 at an obstacle, falling linearly to
/// 0 at `display_max` metres.
nav_msgs::OccupancyGrid distanceGridToMsg(const ObstacleDistanceGrid& grid, double display_max,
                                          const std::string& frame, const ros::Time& stamp);

double yawFromQuaternion(const geometry_msgs::Quaternion& q);

/// The pose of `base` in `fixed` at the latest time (or `stamp`), waiting up to `timeout`; false
/// with a throttled warning naming the frames when tf cannot answer. `pose_stamp` receives the
/// transform's stamp.
bool lookupPose(const tf2_ros::Buffer& tf, const std::string& fixed, const std::string& base, const ros::Time& stamp,
                Pose2* pose, ros::Time* pose_stamp, const ros::Duration& timeout = ros::Duration(0));

}  // namespace mbot_planner

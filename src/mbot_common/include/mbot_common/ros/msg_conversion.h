// Conversions between ROS messages and the base types of mbot_common, with one rule set for
// every package. ROS glue (library mbot_common_ros).
//
// Rules:
// - Quaternion -> yaw: the quaternion is normalised first; a zero-norm or non-finite
//   quaternion has no yaw: NaN. Callers reject NaN (or, where an unset orientation means
//   "no rotation", say so explicitly: see orientationUnset()).
// - OccupancyGrid -> GridGeometry: the origin must be finite and unrotated (an all-zero
//   quaternion counts as unset = unrotated, as left by a default-constructed message), the
//   resolution finite and > 0, and data.size() == width * height; anything else is a clear
//   error (false with the reason, or GridConversionError).
#pragma once

#include <geometry_msgs/Pose.h>
#include <geometry_msgs/Quaternion.h>
#include <geometry_msgs/Transform.h>
#include <geometry_msgs/TransformStamped.h>
#include <nav_msgs/OccupancyGrid.h>
#include <sensor_msgs/LaserScan.h>

#include <stdexcept>
#include <string>
#include <vector>

#include "mbot_common/grid_geometry.h"
#include "mbot_common/laser_scan.h"
#include "mbot_common/pose2d.h"

namespace mbot_common {

/// A frame name without its leading '/' (tf2 frame ids have none).
std::string stripSlash(const std::string& frame);

/// The yaw of a quaternion [rad] in (-pi, pi]; NaN when it is zero or not finite.
double yawFromQuaternion(const geometry_msgs::Quaternion& q);
/// The rotation by `yaw` about z (NaN yaw gives a NaN quaternion: callers check first).
geometry_msgs::Quaternion quaternionFromYaw(double yaw);
/// True for the all-zero quaternion of a default-constructed message.
bool orientationUnset(const geometry_msgs::Quaternion& q);

/// x, y and yaw (NaN when the orientation has no yaw).
Pose2D poseFromRos(const geometry_msgs::Pose& p);
Pose2D poseFromRos(const geometry_msgs::Transform& t);
geometry_msgs::Pose poseToRos(const Pose2D& p);
geometry_msgs::Transform transformToRos(const Pose2D& p);
/// The transform `parent` -> `child` at `stamp` whose child pose in the parent is `p`.
geometry_msgs::TransformStamped transformStampedToRos(const Pose2D& p, const std::string& parent,
                                                      const std::string& child, const ros::Time& stamp);

LaserScanData scanFromRos(const sensor_msgs::LaserScan& scan);

class GridConversionError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

/// The geometry of a map; false (with the reason) when it breaks the rules above. The
/// resolution is read back as its shortest decimal (0.05f -> 0.05).
bool gridGeometryFromRos(const nav_msgs::OccupancyGrid& msg, GridGeometry* geometry, std::string* why);
/// The same, throwing GridConversionError with the reason.
GridGeometry gridGeometryFromRos(const nav_msgs::OccupancyGrid& msg);
/// An OccupancyGrid message of `geometry` with `data` (values -1 unknown, 0..100), unrotated.
/// Throws GridConversionError when data.size() != geometry.size().
nav_msgs::OccupancyGrid gridToRos(const GridGeometry& geometry, const std::vector<int8_t>& data,
                                  const std::string& frame_id, const ros::Time& stamp);

}  // namespace mbot_common

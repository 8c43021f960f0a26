#include "mbot_mapping/ros/msg_conversion.h"

#include <cmath>

#include "mbot_common/grid_geometry.h"

namespace mbot_mapping {

nav_msgs::OccupancyGrid toRos(const OccupancyMap& map, const std::string& frame_id, const ros::Time& stamp) {
  if (!(map.origin_yaw == 0.0)) {
    throw mbot_common::GridConversionError("map origin is rotated (yaw " + std::to_string(map.origin_yaw) +
                                           " rad); only axis-aligned maps are supported");
  }
  const mbot_common::GridGeometry g = map.geometry();
  std::string why;
  if (!g.valid(&why)) throw mbot_common::GridConversionError(why);
  return mbot_common::gridToRos(g, map.data, frame_id, stamp);
}

bool fromRos(const nav_msgs::OccupancyGrid& msg, OccupancyMap* map, std::string* why) {
  mbot_common::GridGeometry g;
  if (!mbot_common::gridGeometryFromRos(msg, &g, why)) return false;
  map->width = g.width;
  map->height = g.height;
  map->resolution = g.resolution;
  map->origin_x = g.origin_x;
  map->origin_y = g.origin_y;
  map->origin_yaw = 0.0;
  map->data = msg.data;
  return true;
}

OccupancyMap fromRos(const nav_msgs::OccupancyGrid& msg) {
  OccupancyMap m;
  std::string why;
  if (!fromRos(msg, &m, &why)) throw mbot_common::GridConversionError(why);
  return m;
}

OccupancyGrid gridFromRos(const nav_msgs::OccupancyGrid& msg, double log_odds_scale) {
  return fromOccupancyMap(fromRos(msg), log_odds_scale);
}

}  // namespace mbot_mapping

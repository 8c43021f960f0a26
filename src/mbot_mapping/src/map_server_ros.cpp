#include "map_server_ros.h"

#include <nav_msgs/MapMetaData.h>

#include "mbot_mapping/map_io.h"
#include "mbot_mapping/msg_conversion.h"

namespace mbot_mapping {

MapServerNode::MapServerNode(const ros::NodeHandle& nh, const ros::NodeHandle& pnh) : nh_(nh), pnh_(pnh) {}

bool MapServerNode::init() {
  pnh_.param("map_file", opts_.map_file, opts_.map_file);
  pnh_.param("frame_id", opts_.frame_id, opts_.frame_id);
  if (opts_.map_file.empty()) {
    ROS_FATAL("map_server: parameter ~map_file is required (a map_server .yaml or a BotLab .map file)");
    return false;
  }
  if (opts_.frame_id.empty()) {
    ROS_FATAL("map_server: parameter ~frame_id must be a non-empty frame name");
    return false;
  }
  OccupancyMap map;
  try {
    const std::string f = opts_.map_file;
    const bool botlab = f.size() > 4 && f.compare(f.size() - 4, 4, ".map") == 0;
    if (botlab) {
      map = toOccupancyMap(loadBotlabMap(f));
    } else {
      map = loadMapServer(f);
    }
  } catch (const MapFileError& e) {
    ROS_FATAL("map_server: cannot load ~map_file: %s", e.what());
    return false;
  }
  msg_ = toRos(map, opts_.frame_id);
  msg_.header.stamp = ros::Time::now();
  msg_.info.map_load_time = msg_.header.stamp;
  map_pub_ = nh_.advertise<nav_msgs::OccupancyGrid>("map", 1, true);
  meta_pub_ = nh_.advertise<nav_msgs::MapMetaData>("map_metadata", 1, true);
  service_ = nh_.advertiseService("static_map", &MapServerNode::onGetMap, this);
  map_pub_.publish(msg_);
  meta_pub_.publish(msg_.info);
  ROS_INFO("map_server: serving %s: %u x %u cells at %.3f m in frame %s", opts_.map_file.c_str(), msg_.info.width,
           msg_.info.height, msg_.info.resolution, opts_.frame_id.c_str());
  return true;
}

bool MapServerNode::onGetMap(nav_msgs::GetMap::Request&, nav_msgs::GetMap::Response& res) {
  res.map = msg_;
  return true;
}

}  // namespace mbot_mapping

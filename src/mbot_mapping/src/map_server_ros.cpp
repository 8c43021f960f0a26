#include "map_server_ros.h"

#include <nav_msgs/MapMetaData.h>

#include "mbot_common/ros/ros_params.h"
#include "mbot_mapping/map_io.h"
#include "mbot_mapping/ros/msg_conversion.h"

namespace mbot_mapping {

MapServerNode::MapServerNode(const ros::NodeHandle& nh, const ros::NodeHandle& pnh) : nh_(nh), pnh_(pnh) {}

bool MapServerNode::init() {
  if (!mbot_common::readRosParams(pnh_, "map_server", &opts_, readMapServerNodeOptions<mbot_common::RosParams&>)) {
    return false;
  }
  std::string why;
  if (!opts_.complete(&why)) {
    ROS_FATAL("map_server: invalid parameter: ~%s", why.c_str());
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
  try {
    msg_ = toRos(map, opts_.frame_id, ros::Time::now());
  } catch (const mbot_common::GridConversionError& e) {
    // A rotated origin is valid in a map_server file but cannot be published as a grid.
    ROS_FATAL("map_server: cannot serve ~map_file %s: %s", opts_.map_file.c_str(), e.what());
    return false;
  }
  map_pub_ = nh_.advertise<nav_msgs::OccupancyGrid>("map", 1, true);
  meta_pub_ = nh_.advertise<nav_msgs::MapMetaData>("map_metadata", 1, true);
  service_ = nh_.advertiseService("static_map", &MapServerNode::onGetMap, this);
  map_pub_.publish(msg_);
  meta_pub_.publish(msg_.info);
  diagnostics_.start(nh_, "none", "map", this, &MapServerNode::diagnostics);
  ROS_INFO("map_server: serving %s: %u x %u cells at %.3f m in frame %s", opts_.map_file.c_str(), msg_.info.width,
           msg_.info.height, msg_.info.resolution, opts_.frame_id.c_str());
  return true;
}

bool MapServerNode::onGetMap(nav_msgs::GetMap::Request&, nav_msgs::GetMap::Response& res) {
  res.map = msg_;
  ++requests_;
  return true;
}

void MapServerNode::diagnostics(diagnostic_updater::DiagnosticStatusWrapper& st) {
  st.summaryf(diagnostic_msgs::DiagnosticStatus::OK, "serving %s", opts_.map_file.c_str());
  st.add("map file", opts_.map_file);
  st.add("frame", opts_.frame_id);
  st.addf("size cells", "%u x %u", msg_.info.width, msg_.info.height);
  st.addf("resolution m", "%.3f", msg_.info.resolution);
  st.add("static_map requests", std::to_string(requests_));
}

}  // namespace mbot_mapping

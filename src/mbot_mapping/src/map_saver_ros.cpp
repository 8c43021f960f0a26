#include "map_saver_ros.h"

#include "mbot_common/ros/ros_params.h"
#include "mbot_mapping/map_io.h"
#include "mbot_mapping/ros/msg_conversion.h"

namespace mbot_mapping {

MapSaverNode::MapSaverNode(const ros::NodeHandle& nh, const ros::NodeHandle& pnh) : nh_(nh), pnh_(pnh) {}

bool MapSaverNode::init() {
  if (!mbot_common::readRosParams(pnh_, "map_saver", &opts_, readMapSaverNodeOptions<mbot_common::RosParams&>)) {
    return false;
  }
  sub_ = nh_.subscribe("map", 1, &MapSaverNode::onMap, this);
  ROS_INFO("map_saver: waiting for %s", sub_.getTopic().c_str());
  return true;
}

void MapSaverNode::onMap(const nav_msgs::OccupancyGridConstPtr& msg) {
  if (done_) return;
  try {
    // Throws for a map that breaks the grid rules (rotated or non-finite origin, bad
    // resolution, data size): it is not saved.
    const OccupancyMap m = fromRos(*msg);
    const std::string& f = opts_.file;
    if (opts_.botlab()) {
      saveBotlabMap(fromOccupancyMap(m), f);
    } else {
      saveMapServer(m, f, opts_.save);
    }
    ROS_INFO("map_saver: saved a %d x %d map (%.3f m) to %s", m.width, m.height, m.resolution, f.c_str());
  } catch (const std::exception& e) {
    ROS_ERROR("map_saver: cannot save the map: %s", e.what());
    failed_ = true;
  }
  done_ = true;
}

}  // namespace mbot_mapping

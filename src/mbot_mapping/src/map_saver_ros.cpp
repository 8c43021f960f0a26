#include "map_saver_ros.h"

#include "mbot_mapping/msg_conversion.h"

namespace mbot_mapping {

MapSaverNode::MapSaverNode(const ros::NodeHandle& nh, const ros::NodeHandle& pnh) : nh_(nh), pnh_(pnh) {}

bool MapSaverNode::init() {
  pnh_.param("file", opts_.file, opts_.file);
  std::string mode = "trinary";
  pnh_.param("mode", mode, mode);
  pnh_.param("occupied_thresh", opts_.save.occupied_thresh, opts_.save.occupied_thresh);
  pnh_.param("free_thresh", opts_.save.free_thresh, opts_.save.free_thresh);
  pnh_.param("timeout", opts_.timeout, opts_.timeout);
  std::string why;
  if (!parseMapMode(mode, &opts_.save.mode)) {
    ROS_FATAL("map_saver: parameter ~mode must be trinary, scale or raw, got '%s'", mode.c_str());
    return false;
  }
  if (!opts_.save.valid(&why)) {
    ROS_FATAL("map_saver: parameter ~%s", why.c_str());
    return false;
  }
  if (!(opts_.timeout >= 0.0)) {
    ROS_FATAL("map_saver: parameter ~timeout must be >= 0 s, got %g", opts_.timeout);
    return false;
  }
  const std::string& f = opts_.file;
  const bool ok_ext = (f.size() > 5 && (f.compare(f.size() - 5, 5, ".yaml") == 0)) ||
                      (f.size() > 4 && (f.compare(f.size() - 4, 4, ".yml") == 0 || f.compare(f.size() - 4, 4, ".map") == 0));
  if (!ok_ext) {
    ROS_FATAL("map_saver: parameter ~file must end in .yaml, .yml or .map, got '%s'", f.c_str());
    return false;
  }
  sub_ = nh_.subscribe("map", 1, &MapSaverNode::onMap, this);
  ROS_INFO("map_saver: waiting for %s", sub_.getTopic().c_str());
  return true;
}

void MapSaverNode::onMap(const nav_msgs::OccupancyGridConstPtr& msg) {
  if (done_) return;
  try {
    const OccupancyMap m = fromRos(*msg);
    const std::string& f = opts_.file;
    if (f.size() > 4 && f.compare(f.size() - 4, 4, ".map") == 0) {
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

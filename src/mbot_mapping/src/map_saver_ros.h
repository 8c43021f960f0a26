// map_saver: waits for one message on `map` and writes it to a file, then stops.
#pragma once

#include <nav_msgs/OccupancyGrid.h>
#include <ros/ros.h>

#include <string>

#include "mbot_mapping/map_io.h"

namespace mbot_mapping {

struct MapSaverNodeOptions {
  std::string file = "map.yaml";  ///< output: .yaml (+ .pgm next to it) or .map
  MapServerSaveOptions save;      ///< mode and thresholds (map_server files)
  double timeout = 0.0;           ///< give up after this many seconds without a map; 0 = wait forever
};

class MapSaverNode {
 public:
  MapSaverNode(const ros::NodeHandle& nh, const ros::NodeHandle& pnh);
  bool init();
  /// True once a map was saved; `failed()` when saving or waiting failed.
  bool done() const { return done_; }
  bool failed() const { return failed_; }
  double timeout() const { return opts_.timeout; }

 private:
  void onMap(const nav_msgs::OccupancyGridConstPtr& msg);

  ros::NodeHandle nh_, pnh_;
  MapSaverNodeOptions opts_;
  ros::Subscriber sub_;
  bool done_ = false;
  bool failed_ = false;
};

}  // namespace mbot_mapping

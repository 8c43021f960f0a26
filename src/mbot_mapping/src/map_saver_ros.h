// map_saver: waits for one message on `map` and writes it to a file, then stops.
#pragma once

#include <nav_msgs/OccupancyGrid.h>
#include <ros/ros.h>

#include <string>

#include "map_saver_options.h"

namespace mbot_mapping {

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

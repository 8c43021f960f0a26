// map_server: loads a map file and serves it (latched `map`, `map_metadata`, `static_map`,
// diagnostics).
#pragma once

#include <nav_msgs/GetMap.h>
#include <nav_msgs/OccupancyGrid.h>
#include <ros/ros.h>

#include <string>

#include "map_server_options.h"
#include "mbot_common/ros/node_diagnostics.h"

namespace mbot_mapping {

class MapServerNode {
 public:
  MapServerNode(const ros::NodeHandle& nh, const ros::NodeHandle& pnh);
  /// Reads the parameters and the file; false (after ROS_FATAL naming the problem) on error.
  bool init();

 private:
  bool onGetMap(nav_msgs::GetMap::Request& req, nav_msgs::GetMap::Response& res);
  /// diagnostics: OK, the file, its size and resolution, static_map requests answered.
  void diagnostics(diagnostic_updater::DiagnosticStatusWrapper& st);

  ros::NodeHandle nh_, pnh_;
  MapServerNodeOptions opts_;
  nav_msgs::OccupancyGrid msg_;
  ros::Publisher map_pub_, meta_pub_;
  ros::ServiceServer service_;
  mbot_common::NodeDiagnostics diagnostics_;
  size_t requests_ = 0;
};

}  // namespace mbot_mapping

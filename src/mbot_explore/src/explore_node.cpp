#include <ros/ros.h>

#include "explore_ros.h"

int main(int argc, char** argv) {
  ros::init(argc, argv, "explore_node");
  mbot_explore::ExploreRos node(ros::NodeHandle(), ros::NodeHandle("~"));
  if (!node.ok()) return 1;
  ros::spin();
  return 0;
}

#include <ros/ros.h>

#include "mapping_ros.h"

int main(int argc, char** argv) {
  ros::init(argc, argv, "mapping_node");
  mbot_mapping::MappingNode node(ros::NodeHandle(), ros::NodeHandle("~"));
  if (!node.init()) return 1;
  ros::spin();
  return 0;
}

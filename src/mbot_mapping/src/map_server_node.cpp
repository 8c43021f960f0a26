#include <ros/ros.h>

#include "map_server_ros.h"

int main(int argc, char** argv) {
  ros::init(argc, argv, "map_server");
  mbot_mapping::MapServerNode node(ros::NodeHandle(), ros::NodeHandle("~"));
  if (!node.init()) return 1;
  ros::spin();
  return 0;
}

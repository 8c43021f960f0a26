#include <ros/ros.h>

#include "forklift_ros.h"

int main(int argc, char** argv) {
  ros::init(argc, argv, "forklift_node");
  mbot_forklift::ForkliftRos node(ros::NodeHandle(), ros::NodeHandle("~"));
  if (!node.ok()) return 1;
  ros::spin();
  return 0;
}

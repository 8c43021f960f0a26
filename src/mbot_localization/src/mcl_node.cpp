#include <ros/ros.h>

#include "mcl_ros.h"

int main(int argc, char** argv) {
  ros::init(argc, argv, "mcl_node");
  mbot_localization::MclNode node{ros::NodeHandle(), ros::NodeHandle("~")};
  if (!node.ok()) return 1;
  ros::spin();
  return 0;
}

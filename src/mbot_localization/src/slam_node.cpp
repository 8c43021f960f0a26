#include <ros/ros.h>

#include "slam_ros.h"

int main(int argc, char** argv) {
  ros::init(argc, argv, "slam_node");
  mbot_localization::SlamNode node{ros::NodeHandle(), ros::NodeHandle("~")};
  if (!node.ok()) return 1;
  ros::spin();
  return 0;
}

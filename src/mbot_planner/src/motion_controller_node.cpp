#include <ros/ros.h>

#include "motion_controller_ros.h"

int main(int argc, char** argv) {
  ros::init(argc, argv, "motion_controller_node");
  mbot_planner::MotionControllerRos node(ros::NodeHandle(), ros::NodeHandle("~"));
  if (!node.ok()) return 1;
  ros::spin();
  return 0;
}

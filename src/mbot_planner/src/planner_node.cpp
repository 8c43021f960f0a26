#include <ros/ros.h>

#include "planner_ros.h"

int main(int argc, char** argv) {
  ros::init(argc, argv, "planner_node");
  mbot_planner::PlannerRos node(ros::NodeHandle(), ros::NodeHandle("~"));
  if (!node.ok()) return 1;
  ros::spin();
  return 0;
}

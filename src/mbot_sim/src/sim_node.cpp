#include <ros/ros.h>

#include "sim_ros.h"

int main(int argc, char** argv) {
  ros::init(argc, argv, "mbot_sim");
  mbot_sim::SimNode node{ros::NodeHandle(), ros::NodeHandle("~")};
  if (!node.init()) return 1;
  node.run();
  return 0;
}

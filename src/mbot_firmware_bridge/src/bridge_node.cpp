// mbot_bridge_node: serial link to the MBot Classic's Pico firmware.
#include <ros/ros.h>

#include "bridge_ros.h"

int main(int argc, char** argv) {
  ros::init(argc, argv, "mbot_bridge");
  mbot_firmware_bridge::BridgeRos node(ros::NodeHandle(), ros::NodeHandle("~"));
  if (!node.ok()) return 1;
  ros::spin();
  return 0;
}

#include <ros/ros.h>

#include "map_saver_ros.h"

int main(int argc, char** argv) {
  ros::init(argc, argv, "map_saver");
  mbot_mapping::MapSaverNode node(ros::NodeHandle(), ros::NodeHandle("~"));
  if (!node.init()) return 1;
  const ros::WallTime start = ros::WallTime::now();
  ros::WallRate rate(50.0);
  while (ros::ok() && !node.done()) {
    ros::spinOnce();
    if (node.timeout() > 0.0 && (ros::WallTime::now() - start).toSec() > node.timeout()) {
      ROS_ERROR("map_saver: no map received within ~timeout = %.1f s", node.timeout());
      return 2;
    }
    rate.sleep();
  }
  return node.failed() ? 3 : 0;
}

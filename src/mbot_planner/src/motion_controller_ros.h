// motion_controller_node glue: follows `plan` with Pure Pursuit on tf map -> base_link and
// publishes cmd_vel.
#pragma once

#include <memory>
#include <string>

#include <nav_msgs/Path.h>
#include <ros/ros.h>
#include <tf2_ros/transform_listener.h>

#include "mbot_planner/pure_pursuit.h"

namespace mbot_planner {

struct MotionControllerNodeOptions {
  PurePursuitOptions pursuit;
  double rate = 20.0;          ///< [Hz] control rate
  double pose_timeout = 0.5;   ///< [s] older poses stop the robot
  std::string map_frame = "map";
  std::string base_frame = "base_link";
};

class MotionControllerRos {
 public:
  MotionControllerRos(ros::NodeHandle nh, ros::NodeHandle pnh);
  bool ok() const { return ok_; }

 private:
  bool readParameters();
  void planCallback(const nav_msgs::Path::ConstPtr& msg);
  void timerCallback(const ros::TimerEvent& e);
  void publish(const Command& c);
  void publishState();

  ros::NodeHandle nh_, pnh_;
  bool ok_ = false;
  MotionControllerNodeOptions opts_;
  std::unique_ptr<PurePursuit> pursuit_;
  tf2_ros::Buffer tf_;
  tf2_ros::TransformListener tf_listener_;
  ros::Subscriber plan_sub_;
  ros::Publisher cmd_pub_, state_pub_;
  ros::Timer timer_;
  ros::Time last_tick_;
  Command last_cmd_;
  FollowState last_state_ = FollowState::kIdle;
  bool state_published_ = false;
};

}  // namespace mbot_planner

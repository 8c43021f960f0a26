// ROS glue of the simulator: reads the parameters, owns publishers and subscribers, steps the
// core on its own clock and publishes /clock.
#pragma once

#include <geometry_msgs/Twist.h>
#include <mbot_msgs/WheelPwm.h>
#include <ros/callback_queue.h>
#include <ros/ros.h>

#include <memory>
#include <string>

#include "mbot_sim/simulator.h"
#include "sim_node_options.h"

namespace mbot_sim {

class SimNode {
 public:
  SimNode(const ros::NodeHandle& nh, const ros::NodeHandle& pnh);
  /// Reads the parameters (readSimNodeConfig), builds the world and the simulator; false
  /// (after ROS_FATAL) on error.
  bool init();
  /// Steps until shutdown.
  void run();

 private:
  void onCmdVel(const geometry_msgs::TwistConstPtr& msg);
  void onPwm(const mbot_msgs::WheelPwmConstPtr& msg);
  void publish(const SimOutputs& out);
  void publishClock();

  ros::NodeHandle nh_, pnh_;
  ros::CallbackQueue queue_;
  SimNodeOptions node_opts_;
  std::unique_ptr<Simulator> sim_;
  ros::Publisher wheel_pub_, imu_pub_, scan_pub_, truth_pub_, collision_pub_, clearance_pub_, clock_pub_,
      map_pub_;
  ros::Subscriber cmd_sub_, pwm_sub_;
  bool was_collided_ = false;
};

}  // namespace mbot_sim

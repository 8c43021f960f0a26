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

namespace mbot_sim {

/// Parameters of the node itself (the core's options are read separately).
struct SimNodeOptions {
  std::string world = "maze";   ///< built-in world name or map YAML path
  double resolution = 0.01;     ///< built-in world resolution [m]
  double speedup = 1.0;         ///< simulated s per wall s; 0 = as fast as possible
  double clock_rate = 200.0;    ///< /clock publication rate in simulated time [Hz]
  std::string map_frame = "map";
  std::string base_frame = "base_link";
  std::string laser_frame = "laser";
  std::string imu_frame = "imu_link";
  bool publish_world_map = true;  ///< latched `ground_truth/map` (the world as an OccupancyGrid)
};

/// Fills `opts` and `node` from private parameters; false with the parameter, its value and
/// allowed range in `why` when one is invalid.
bool readSimParameters(const ros::NodeHandle& pnh, SimulatorOptions* opts, SimNodeOptions* node,
                       std::string* why);

class SimNode {
 public:
  SimNode(const ros::NodeHandle& nh, const ros::NodeHandle& pnh);
  /// Reads parameters, builds the world and the simulator; false (after ROS_FATAL) on error.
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
  ros::Publisher wheel_pub_, imu_pub_, scan_pub_, truth_pub_, collision_pub_, clock_pub_, map_pub_;
  ros::Subscriber cmd_sub_, pwm_sub_;
  bool was_collided_ = false;
};

}  // namespace mbot_sim

// ROS glue of the simulator: reads the parameters, owns publishers and subscribers, steps the
// core on its own clock and publishes /clock.
#pragma once

#include <geometry_msgs/Twist.h>
#include <mbot_msgs/WheelPwm.h>
#include <ros/callback_queue.h>
#include <ros/ros.h>

#include <memory>
#include <string>

#include <sensor_msgs/CameraInfo.h>

#include "mbot_sim/camera_renderer.h"
#include "mbot_sim/scene.h"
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
  /// Sets up the camera (calibration file, mount, renderer); false (after ROS_FATAL) on error.
  bool initCamera(const CameraNodeOptions& opts, int seed);
  /// At each camera time: camera_info, and the image rendered at the current pose when
  /// image_raw has a subscriber, both stamped with the current simulated time.
  void stepCamera();

  ros::NodeHandle nh_, pnh_;
  ros::CallbackQueue queue_;
  SimNodeOptions node_opts_;
  std::unique_ptr<Simulator> sim_;
  ros::Publisher wheel_pub_, imu_pub_, scan_pub_, truth_pub_, collision_pub_, clearance_pub_, clock_pub_,
      map_pub_;
  ros::Subscriber cmd_sub_, pwm_sub_;
  bool was_collided_ = false;

  // Camera.
  CameraNodeOptions camera_opts_;
  Scene scene_;
  std::unique_ptr<CameraRenderer> renderer_;
  Transform3 camera_mount_;  ///< base_link -> camera_optical
  sensor_msgs::CameraInfo camera_info_;
  ros::Publisher image_pub_, info_pub_;
  int64_t camera_index_ = 0;  ///< the next image is at round(index * 1e9 / camera_rate) ns
};

}  // namespace mbot_sim

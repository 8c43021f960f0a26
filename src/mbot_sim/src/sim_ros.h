// ROS glue of the simulator: reads the parameters, owns publishers and subscribers, steps the
// core on its own clock and publishes /clock.
#pragma once

#include <diagnostic_updater/diagnostic_updater.h>
#include <geometry_msgs/Twist.h>
#include <mbot_msgs/WheelPwm.h>
#include <ros/callback_queue.h>
#include <ros/ros.h>
#include <std_msgs/Float32.h>

#include <condition_variable>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include <sensor_msgs/CameraInfo.h>

#include "mbot_sim/camera_renderer.h"
#include "mbot_sim/scene.h"
#include "mbot_sim/simulator.h"
#include "sim_node_options.h"

namespace mbot_sim {

class SimNode {
 public:
  SimNode(const ros::NodeHandle& nh, const ros::NodeHandle& pnh);
  /// Joins the camera's render thread (after its frame in progress).
  ~SimNode();
  /// Reads the parameters (readSimNodeConfig), builds the world and the simulator; false
  /// (after ROS_FATAL) on error.
  bool init();
  /// Steps until shutdown.
  void run();

 private:
  void onCmdVel(const geometry_msgs::TwistConstPtr& msg);
  void onPwm(const mbot_msgs::WheelPwmConstPtr& msg);
  void onLiftPwm(const std_msgs::Float32ConstPtr& msg);
  void publish(const SimOutputs& out);
  /// "the robot hit a wall" / "the forks hit pallet 0 (tag 3)" ... for the collision warning.
  std::string describeContact(const Contact& c) const;
  void publishClock();
  /// Sets up the camera (calibration file, mount, renderer); false (after ROS_FATAL) on error.
  bool initCamera(const CameraNodeOptions& opts, int seed);
  /// At each camera time: camera_info, and when image_raw has a subscriber the frame (stamp,
  /// camera pose and yaw rate now) handed to the render thread, both stamped with the current
  /// simulated time. Waits only while the previous frame is still being rendered.
  void stepCamera();
  /// The render thread: renders and publishes each handed frame, until stopCamera().
  void cameraLoop();
  /// Lets the render thread finish its frame and joins it (no-op when not running).
  void stopCamera();

  ros::NodeHandle nh_, pnh_;
  ros::CallbackQueue queue_;
  SimNodeOptions node_opts_;
  std::unique_ptr<Simulator> sim_;
  ros::Publisher wheel_pub_, imu_pub_, scan_pub_, truth_pub_, collision_pub_, clearance_pub_, clock_pub_,
      map_pub_;
  ros::Subscriber cmd_sub_, pwm_sub_;
  bool was_collided_ = false;
  int64_t collisions_ = 0;  ///< contacts begun
  std::unique_ptr<diagnostic_updater::Updater> diagnostics_;
  double diag_rtf_ = 0.0;   ///< real-time factor over the last diagnostics period
  /// diagnostics: simulated time, real-time factor against the target speed-up, contacts.
  void diagnostics(diagnostic_updater::DiagnosticStatusWrapper& st);

  // The forklift: the lift's slot and the pallets' ground truth.
  ros::Publisher lift_pub_, lift_height_pub_, pallets_pub_, markers_pub_, cones_pub_;
  ros::Subscriber lift_sub_;
  std::vector<PalletState> markers_shown_;  ///< what ground_truth/pallet_markers shows

  // Camera.
  CameraNodeOptions camera_opts_;
  Scene scene_;
  std::unique_ptr<CameraRenderer> renderer_;
  Transform3 camera_mount_;  ///< base_link -> camera_optical
  sensor_msgs::CameraInfo camera_info_;
  ros::Publisher image_pub_, info_pub_;
  int64_t camera_index_ = 0;  ///< the next image is at round(index * 1e9 / camera_rate) ns
  /// A frame to render: everything the render thread needs from the physics thread. The
  /// renderer itself only reads the world's grid and the scene, which nothing changes after
  /// init (the physics thread's lazy distance field is not used by it).
  struct CameraFrame {
    ros::Time stamp;
    Transform3 camera;  ///< camera_optical in the world at the stamp
    double yaw_rate = 0.0;
    std::vector<PalletState> pallets;  ///< where the pallets are at the stamp
  };
  std::thread camera_thread_;
  std::mutex camera_mutex_;
  std::condition_variable camera_cv_;
  CameraFrame camera_frame_;   ///< guarded by camera_mutex_
  bool camera_busy_ = false;   ///< a frame is handed over and not yet published (guarded)
  bool camera_stop_ = false;   ///< guarded
};

}  // namespace mbot_sim

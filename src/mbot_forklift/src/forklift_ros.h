// forklift_node's ROS glue: the `forklift` action server (PICK, PLACE, SET_HEIGHT, APPROACH) on
// the core's PickPlaceMachine, the DC lift's loop (LiftController on forklift/lift_encoder ->
// forklift/lift_pwm), tag sightings from tag_detections, PLACE's drive through plan_path + the
// Pure Pursuit follower, forklift_state and markers.
#pragma once

#include <actionlib/server/simple_action_server.h>
#include <mbot_msgs/AprilTagDetectionArray.h>
#include <mbot_msgs/FollowStatus.h>
#include <mbot_msgs/ForkliftAction.h>
#include <mbot_msgs/LiftEncoder.h>
#include <nav_msgs/Odometry.h>
#include <std_srvs/Trigger.h>
#include <ros/ros.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>

#include <memory>
#include <string>

#include "forklift_node_options.h"
#include "mbot_common/pose_history.h"
#include "mbot_common/ros/tf_lookup.h"
#include "mbot_common/ros/node_diagnostics.h"
#include "mbot_forklift/lift_controller.h"
#include "mbot_forklift/pick_place.h"

namespace mbot_forklift {

class ForkliftRos {
 public:
  ForkliftRos(ros::NodeHandle nh, ros::NodeHandle pnh);
  bool ok() const { return ok_; }

 private:
  using Server = actionlib::SimpleActionServer<mbot_msgs::ForkliftAction>;

  void goalCallback();
  void preemptCallback();
  void odomCallback(const nav_msgs::Odometry::ConstPtr& msg);
  void encoderCallback(const mbot_msgs::LiftEncoder::ConstPtr& msg);
  void tagCallback(const mbot_msgs::AprilTagDetectionArray::ConstPtr& msg);
  void followCallback(const mbot_msgs::FollowStatus::ConstPtr& msg);
  bool homeService(std_srvs::Trigger::Request& req, std_srvs::Trigger::Response& res);
  void tick(const ros::TimerEvent&);
  void stateTick(const ros::TimerEvent&);

  /// Starts the follower on a plan to `goal` (map frame); false with `why` when no plan.
  bool startFollowing(const mbot_common::Pose2D& goal, std::string* why);
  void stopFollowing();
  FollowerStatus followerStatus(double now);
  void publishLiftDuty(double duty);
  void publishStop();
  void publishFeedback(const PickPlaceOutputs& out);
  void publishState();
  void publishMarkers();
  void finish(const PickPlaceOutputs& out);

  ros::NodeHandle nh_, pnh_;
  ForkliftNodeOptions opts_;
  bool ok_ = false;
  tf2_ros::Buffer tf_;
  tf2_ros::TransformListener tf_listener_;
  mbot_common::TfPoseLookup tf_lookup_;
  std::unique_ptr<LiftController> lift_;
  std::unique_ptr<PickPlaceMachine> machine_;
  std::unique_ptr<Server> server_;

  ros::Publisher cmd_pub_, lift_pub_, state_pub_, marker_pub_, plan_pub_;
  ros::Subscriber odom_sub_, encoder_sub_, tag_sub_, follow_sub_;
  ros::ServiceClient plan_client_;
  ros::ServiceServer home_srv_;
  ros::Timer timer_, state_timer_;
  mbot_common::NodeDiagnostics diagnostics_;
  /// diagnostics: the task and phase, the lift's state, height and fault, the link to the lift.
  void diagnostics(diagnostic_updater::DiagnosticStatusWrapper& st);

  // Odometry.
  mbot_common::PoseHistory odom_history_{5.0};
  mbot_common::Pose2D odom_;
  double odom_time_ = -1.0;

  // Lift link.
  bool have_encoder_ = false;
  double encoder_time_ = -1.0;      ///< [s] stamp of the newest lift_encoder
  double encoder_wall_ = -1.0;      ///< [s] ros time it arrived
  double commanded_duty_ = 0.0;
  double mismatch_since_ = -1.0;    ///< [s] since when the link reports a different duty

  // The current task.
  int tag_id_ = -1;
  bool active_ = false;              ///< a goal is being executed
  bool cancel_ = false;
  bool sighting_ = false;            ///< a new sighting of the task's tag since the last cycle
  mbot_common::Pose2D sighting_in_base_, sighting_odom_;
  double sighting_time_ = 0.0;
  double last_sighting_wall_ = -1.0;
  double detections_time_ = -1.0;   ///< [s] ros time of the newest tag_detections message (any)
  mbot_common::Pose2D place_pose_;   ///< PLACE's pallet pose in map_frame
  bool have_place_pose_ = false;
  std::string plan_error_;           ///< why PLACE's plan failed (appended to the result's reason)
  PickPlaceOutputs last_out_;
  double last_feedback_ = -1.0;
  Phase last_phase_ = Phase::kIdle;

  // Follower.
  enum class Follow { kIdle, kWaitingStart, kFollowing, kArrived, kFailed };
  Follow follow_ = Follow::kIdle;
  double follow_started_ = 0.0;
  double stale_since_ = -1.0;
  mbot_msgs::FollowStatus follow_status_;
  bool have_follow_status_ = false;
};

}  // namespace mbot_forklift

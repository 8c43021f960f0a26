// motion_controller_node glue: follows `plan` with Pure Pursuit on tf map -> base_link,
// publishes cmd_vel and the typed follow_status (mbot_msgs/FollowStatus).
#pragma once

#include <memory>
#include <string>

#include <nav_msgs/Path.h>
#include <ros/ros.h>
#include <tf2_ros/transform_listener.h>
#include <visualization_msgs/MarkerArray.h>

#include "mbot_common/ros/tf_lookup.h"
#include "mbot_common/ros/node_diagnostics.h"
#include "mbot_planner/pure_pursuit.h"
#include "motion_controller_node_options.h"

namespace mbot_planner {

class MotionControllerRos {
 public:
  MotionControllerRos(ros::NodeHandle nh, ros::NodeHandle pnh);
  bool ok() const { return ok_; }

 private:
  void planCallback(const nav_msgs::Path::ConstPtr& msg);
  void timerCallback(const ros::TimerEvent& e);
  void publish(const Command& c);
  /// Drops the path (a rejected or empty plan): stops; `why` goes into the status.
  void rejectPlan(const std::string& why);
  /// pursuit_markers: the lookahead point and the arc from `pose` to it while following; one
  /// DELETEALL when following ends (`pose` null: no path, arrived or no pose).
  void publishMarkers(const mbot_common::Pose2D* pose);
  /// diagnostics: the follow state, its reason, distance to go, the last command.
  void diagnostics(diagnostic_updater::DiagnosticStatusWrapper& st);
  /// Publishes follow_status when the state or its message changed.
  void publishState();

  ros::NodeHandle nh_, pnh_;
  bool ok_ = false;
  MotionControllerNodeOptions opts_;
  std::unique_ptr<PurePursuit> pursuit_;
  tf2_ros::Buffer tf_;
  tf2_ros::TransformListener tf_listener_;
  mbot_common::TfPoseLookup tf_lookup_;
  ros::Subscriber plan_sub_;
  ros::Publisher cmd_pub_, state_pub_, markers_pub_;
  bool markers_shown_ = false;  ///< the last pursuit_markers showed a lookahead
  mbot_common::NodeDiagnostics diagnostics_;
  ros::Timer timer_;
  ros::Time last_tick_;
  Command last_cmd_;
  bool stale_ = false;        ///< has a path but no recent pose: stopped
  std::string message_;       ///< the reason of the current state (a rejected plan, a stale pose)
  int last_state_ = -1;       ///< FollowStatus state last published (-1: none yet)
  std::string last_message_;  ///< its message
};

}  // namespace mbot_planner

#include "motion_controller_ros.h"

#include <cmath>
#include <sstream>

#include <geometry_msgs/Twist.h>
#include <mbot_msgs/FollowStatus.h>

#include "mbot_common/ros/ros_params.h"
#include "ros_glue.h"

namespace mbot_planner {

using mbot_msgs::FollowStatus;

namespace {
uint8_t followStatusState(FollowState s) {
  switch (s) {
    case FollowState::kIdle: return FollowStatus::IDLE;
    case FollowState::kTurning: return FollowStatus::TURNING;
    case FollowState::kTracking: return FollowStatus::TRACKING;
    case FollowState::kArrived: return FollowStatus::ARRIVED;
  }
  return FollowStatus::IDLE;
}
}  // namespace

MotionControllerRos::MotionControllerRos(ros::NodeHandle nh, ros::NodeHandle pnh)
    : nh_(nh), pnh_(pnh), tf_listener_(tf_), tf_lookup_(tf_, "motion_controller_node", 2.0) {
  if (!mbot_common::readRosParams(pnh_, "motion_controller_node", &opts_,
                                  [](auto& get, MotionControllerNodeOptions* o, std::string* why) {
                                    return readMotionControllerNodeOptions(get, o, why);
                                  })) {
    return;
  }
  pursuit_ = std::make_unique<PurePursuit>(opts_.pursuit);
  cmd_pub_ = nh_.advertise<geometry_msgs::Twist>("cmd_vel", 10);
  state_pub_ = nh_.advertise<FollowStatus>("follow_status", 10, true);
  markers_pub_ = nh_.advertise<visualization_msgs::MarkerArray>("pursuit_markers", 2, true);
  diagnostics_.start(nh_, "none", "motion controller", this, &MotionControllerRos::diagnostics);
  plan_sub_ = nh_.subscribe("plan", 1, &MotionControllerRos::planCallback, this);
  timer_ = nh_.createTimer(ros::Duration(1.0 / opts_.rate), &MotionControllerRos::timerCallback, this);
  publishState();
  ok_ = true;
  ROS_INFO("motion_controller_node: Pure Pursuit, lookahead %.2f m, max %.2f m/s %.2f rad/s, goal tolerance %.3f m",
           opts_.pursuit.lookahead, opts_.pursuit.max_linear, opts_.pursuit.max_angular, opts_.pursuit.goal_tolerance);
}

void MotionControllerRos::rejectPlan(const std::string& why) {
  pursuit_->clear();
  stale_ = false;
  message_ = why;
  publishState();
}

void MotionControllerRos::planCallback(const nav_msgs::Path::ConstPtr& msg) {
  if (msg->poses.empty()) {
    if (pursuit_->hasPath()) ROS_INFO("motion_controller_node: empty plan: stopping");
    rejectPlan("");
    return;
  }
  if (msg->header.frame_id != opts_.map_frame) {
    const std::string why = "rejected a plan in frame '" + msg->header.frame_id + "' (expected '" + opts_.map_frame + "')";
    ROS_WARN_STREAM_THROTTLE(1.0, "motion_controller_node: " << why << ": stopping");
    rejectPlan(why);
    return;
  }
  std::vector<Point2> path;
  std::string why;
  if (!pathFromMsg(*msg, &path, &why)) {
    ROS_WARN_STREAM_THROTTLE(1.0, "motion_controller_node: rejecting a plan: " << why << ": stopping");
    rejectPlan("rejected a plan: " + why);
    return;
  }
  pursuit_->setPath(path);
  stale_ = false;
  message_.clear();
  ROS_INFO("motion_controller_node: following a plan of %zu waypoints (%.2f m)", path.size(), pathLength(path));
  publishState();
}

void MotionControllerRos::publish(const Command& c) {
  geometry_msgs::Twist t;
  t.linear.x = c.v;
  t.angular.z = c.w;
  cmd_pub_.publish(t);
  last_cmd_ = c;
}

void MotionControllerRos::publishMarkers(const mbot_common::Pose2D* pose) {
  const bool show = pose != nullptr && pursuit_->hasPath() && pursuit_->state() != FollowState::kArrived;
  if (!show && !markers_shown_) return;  // cleared already
  if (markers_pub_.getNumSubscribers() == 0) return;
  visualization_msgs::MarkerArray arr;
  visualization_msgs::Marker clear;
  clear.action = visualization_msgs::Marker::DELETEALL;
  arr.markers.push_back(clear);
  if (show) {
    const Point2 target = pursuit_->lookaheadPoint();
    visualization_msgs::Marker point;
    point.header.frame_id = opts_.map_frame;
    point.header.stamp = ros::Time::now();
    point.ns = "lookahead";
    point.type = visualization_msgs::Marker::SPHERE;
    point.action = visualization_msgs::Marker::ADD;
    point.pose.position.x = target.x;
    point.pose.position.y = target.y;
    point.pose.position.z = 0.02;
    point.pose.orientation.w = 1.0;
    point.scale.x = point.scale.y = point.scale.z = 0.05;
    point.color.r = 1.0f;
    point.color.g = 0.5f;
    point.color.a = 1.0f;
    arr.markers.push_back(point);
    visualization_msgs::Marker arc = point;
    arc.ns = "arc";
    arc.type = visualization_msgs::Marker::LINE_STRIP;
    arc.pose.position.x = arc.pose.position.y = 0.0;
    arc.scale.x = 0.01;  // line width
    arc.scale.y = arc.scale.z = 0.0;
    for (const Point2& q : pursuitArc(*pose, target)) {
      geometry_msgs::Point g;
      g.x = q.x;
      g.y = q.y;
      g.z = 0.02;
      arc.points.push_back(g);
    }
    if (arc.points.size() >= 2) arr.markers.push_back(arc);
  }
  markers_pub_.publish(arr);
  markers_shown_ = show;
}

void MotionControllerRos::diagnostics(diagnostic_updater::DiagnosticStatusWrapper& st) {
  using diagnostic_msgs::DiagnosticStatus;
  const char* state = stale_ ? "stale_pose" : followStateName(pursuit_->state());
  st.add("state", state);
  st.add("reason", message_);
  st.addf("distance to go m", "%.3f", pursuit_->hasPath() ? pursuit_->distanceToGo() : 0.0);
  st.addf("command v m/s", "%.3f", last_cmd_.v);
  st.addf("command w rad/s", "%.3f", last_cmd_.w);
  if (stale_) {
    st.summary(DiagnosticStatus::WARN, message_);
  } else if (!message_.empty()) {
    st.summaryf(DiagnosticStatus::WARN, "%s: %s", state, message_.c_str());
  } else {
    st.summary(DiagnosticStatus::OK, state);
  }
}

void MotionControllerRos::publishState() {
  const uint8_t state = stale_ ? static_cast<uint8_t>(FollowStatus::STALE_POSE) : followStatusState(pursuit_->state());
  if (last_state_ == state && last_message_ == message_) return;
  FollowStatus m;
  m.header.stamp = ros::Time::now();
  m.header.frame_id = opts_.map_frame;
  m.state = state;
  m.state_name = stale_ ? "stale_pose" : followStateName(pursuit_->state());
  m.distance_to_go = pursuit_->hasPath() ? pursuit_->distanceToGo() : 0.0;
  m.message = message_;
  state_pub_.publish(m);
  last_state_ = state;
  last_message_ = message_;
}

void MotionControllerRos::timerCallback(const ros::TimerEvent& e) {
  const ros::Time now = e.current_real;
  double dt = last_tick_.isZero() ? 1.0 / opts_.rate : (now - last_tick_).toSec();
  last_tick_ = now;
  if (!(dt > 0.0) || dt > 1.0) dt = 1.0 / opts_.rate;  // time jumps (sim restarts)
  const bool moving = last_cmd_.v != 0.0 || last_cmd_.w != 0.0;
  if (!pursuit_->hasPath() || pursuit_->state() == FollowState::kArrived) {
    if (moving) publish(pursuit_->stop(dt));
    publishState();
    publishMarkers(nullptr);
    return;
  }
  mbot_common::TfPoseResult pose = tf_lookup_.lookup(opts_.map_frame, opts_.base_frame, ros::Time(0));
  double age = pose ? (now - pose.stamp).toSec() : 0.0;
  if (!opts_.odom_frame.empty()) {
    // tf's latest common time is SLAM's last correction: a scan period plus its processing old
    // (x5 in sim time at speed-up 5). Steering on it lags the robot by up to 0.35 s, enough to
    // swing past a corner into a wall end. The latest correction with the fresh odometry on top
    // is the robot's pose now; the correction itself changes slowly.
    ros::Time correction;
    const mbot_common::TfPoseResult composed =
        tf_lookup_.lookupThrough(opts_.map_frame, opts_.odom_frame, opts_.base_frame, &correction, false);
    if (composed && (now - correction).toSec() <= opts_.correction_timeout &&
        (!pose || composed.stamp > pose.stamp)) {
      pose = composed;
      age = (now - composed.stamp).toSec();
    }
  }
  if (!pose || age > opts_.pose_timeout) {
    ROS_WARN_THROTTLE(2.0, "motion_controller_node: pose %s -> %s is stale or missing: stopping",
                      opts_.map_frame.c_str(), opts_.base_frame.c_str());
    publish(pursuit_->stop(dt));
    publishMarkers(nullptr);
    if (!stale_) {
      std::ostringstream why;
      why.precision(3);
      if (pose) {
        why << "pose " << opts_.map_frame << " -> " << opts_.base_frame << " is " << age << " s old (> pose_timeout "
            << opts_.pose_timeout << " s): stopped";
      } else {
        why << "no pose " << opts_.map_frame << " -> " << opts_.base_frame << ": " << pose.message << ": stopped";
      }
      stale_ = true;
      message_ = why.str();
      publishState();
    }
    return;
  }
  if (stale_) {
    stale_ = false;
    message_.clear();
  }
  publish(pursuit_->update(pose.pose, dt));
  publishState();
  publishMarkers(&pose.pose);
  if (pursuit_->state() == FollowState::kArrived) {
    ROS_INFO("motion_controller_node: arrived (%.3f m from the last waypoint)",
             std::hypot(pursuit_->path().back().x - pose.pose.x, pursuit_->path().back().y - pose.pose.y));
  }
}

}  // namespace mbot_planner

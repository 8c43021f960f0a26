#include "motion_controller_ros.h"

#include <cmath>

#include <geometry_msgs/Twist.h>
#include <std_msgs/String.h>

#include "ros_glue.h"

namespace mbot_planner {

MotionControllerRos::MotionControllerRos(ros::NodeHandle nh, ros::NodeHandle pnh)
    : nh_(nh), pnh_(pnh), tf_listener_(tf_) {
  if (!readParameters()) return;
  pursuit_ = std::make_unique<PurePursuit>(opts_.pursuit);
  cmd_pub_ = nh_.advertise<geometry_msgs::Twist>("cmd_vel", 10);
  state_pub_ = nh_.advertise<std_msgs::String>("follow_status", 10, true);
  plan_sub_ = nh_.subscribe("plan", 1, &MotionControllerRos::planCallback, this);
  timer_ = nh_.createTimer(ros::Duration(1.0 / opts_.rate), &MotionControllerRos::timerCallback, this);
  publishState();
  ok_ = true;
  ROS_INFO("motion_controller_node: Pure Pursuit, lookahead %.2f m, max %.2f m/s %.2f rad/s, goal tolerance %.3f m",
           opts_.pursuit.lookahead, opts_.pursuit.max_linear, opts_.pursuit.max_angular, opts_.pursuit.goal_tolerance);
}

bool MotionControllerRos::readParameters() {
  PurePursuitOptions& p = opts_.pursuit;
  pnh_.param("lookahead", p.lookahead, p.lookahead);
  pnh_.param("linear_gain", p.linear_gain, p.linear_gain);
  pnh_.param("angular_gain", p.angular_gain, p.angular_gain);
  pnh_.param("max_linear", p.max_linear, p.max_linear);
  pnh_.param("min_linear", p.min_linear, p.min_linear);
  pnh_.param("max_angular", p.max_angular, p.max_angular);
  pnh_.param("max_linear_accel", p.max_linear_accel, p.max_linear_accel);
  pnh_.param("max_angular_accel", p.max_angular_accel, p.max_angular_accel);
  pnh_.param("turn_in_place_angle", p.turn_in_place_angle, p.turn_in_place_angle);
  pnh_.param("turn_in_place_exit", p.turn_in_place_exit, p.turn_in_place_exit);
  pnh_.param("turn_gain", p.turn_gain, p.turn_gain);
  pnh_.param("goal_tolerance", p.goal_tolerance, p.goal_tolerance);
  pnh_.param("search_window", p.search_window, p.search_window);
  pnh_.param("rate", opts_.rate, opts_.rate);
  pnh_.param("pose_timeout", opts_.pose_timeout, opts_.pose_timeout);
  pnh_.param("map_frame", opts_.map_frame, opts_.map_frame);
  pnh_.param("base_frame", opts_.base_frame, opts_.base_frame);
  std::string why;
  if (!p.valid(&why)) {
    ROS_FATAL_STREAM("motion_controller_node: invalid parameter: ~" << why);
    return false;
  }
  if (!(opts_.rate >= 1.0 && opts_.rate <= 1000.0)) {
    ROS_FATAL("motion_controller_node: invalid parameter: ~rate must be in [1, 1000] Hz");
    return false;
  }
  if (!(opts_.pose_timeout > 0.0 && opts_.pose_timeout <= 10.0)) {
    ROS_FATAL("motion_controller_node: invalid parameter: ~pose_timeout must be in (0, 10] s");
    return false;
  }
  if (opts_.map_frame.empty() || opts_.base_frame.empty()) {
    ROS_FATAL("motion_controller_node: invalid parameter: ~map_frame and ~base_frame must not be empty");
    return false;
  }
  return true;
}

void MotionControllerRos::planCallback(const nav_msgs::Path::ConstPtr& msg) {
  if (msg->poses.empty()) {
    if (pursuit_->hasPath()) ROS_INFO("motion_controller_node: empty plan: stopping");
    pursuit_->clear();
    publishState();
    return;
  }
  if (msg->header.frame_id != opts_.map_frame) {
    ROS_WARN_STREAM_THROTTLE(1.0, "motion_controller_node: rejecting a plan in frame '"
                                      << msg->header.frame_id << "' (expected '" << opts_.map_frame << "'): stopping");
    pursuit_->clear();
    publishState();
    return;
  }
  std::vector<Point2> path;
  std::string why;
  if (!pathFromMsg(*msg, &path, &why)) {
    ROS_WARN_STREAM_THROTTLE(1.0, "motion_controller_node: rejecting a plan: " << why << ": stopping");
    pursuit_->clear();
    publishState();
    return;
  }
  pursuit_->setPath(path);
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

void MotionControllerRos::publishState() {
  const FollowState s = pursuit_->state();
  if (state_published_ && s == last_state_) return;
  std_msgs::String m;
  m.data = followStateName(s);
  state_pub_.publish(m);
  last_state_ = s;
  state_published_ = true;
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
    return;
  }
  Pose2 pose;
  ros::Time stamp;
  if (!lookupPose(tf_, opts_.map_frame, opts_.base_frame, ros::Time(0), &pose, &stamp) ||
      (now - stamp).toSec() > opts_.pose_timeout) {
    ROS_WARN_THROTTLE(2.0, "motion_controller_node: pose %s -> %s is stale or missing: stopping",
                      opts_.map_frame.c_str(), opts_.base_frame.c_str());
    publish(pursuit_->stop(dt));
    return;
  }
  publish(pursuit_->update(pose, dt));
  publishState();
  if (pursuit_->state() == FollowState::kArrived) {
    ROS_INFO("motion_controller_node: arrived (%.3f m from the last waypoint)",
             std::hypot(pursuit_->path().back().x - pose.x, pursuit_->path().back().y - pose.y));
  }
}

}  // namespace mbot_planner

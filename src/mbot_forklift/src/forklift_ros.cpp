#include "forklift_ros.h"

#include <geometry_msgs/Twist.h>
#include <mbot_msgs/ForkliftState.h>
#include <mbot_msgs/PlanPath.h>
#include <nav_msgs/Path.h>
#include <std_msgs/Float32.h>
#include <tf2/LinearMath/Transform.h>
#include <tf2_geometry_msgs/tf2_geometry_msgs.h>
#include <visualization_msgs/MarkerArray.h>

#include <algorithm>
#include <cmath>

#include "mbot_common/ros/msg_conversion.h"
#include "mbot_common/ros/ros_params.h"

namespace mbot_forklift {

using mbot_common::Pose2D;
using mbot_msgs::ForkliftFeedback;
using mbot_msgs::ForkliftGoal;

// The core's enums carry the message constants' values.
static_assert(static_cast<int>(FeedbackPhase::kSearching) == ForkliftFeedback::SEARCHING, "feedback phase");
static_assert(static_cast<int>(FeedbackPhase::kApproaching) == ForkliftFeedback::APPROACHING, "feedback phase");
static_assert(static_cast<int>(FeedbackPhase::kAligning) == ForkliftFeedback::ALIGNING, "feedback phase");
static_assert(static_cast<int>(FeedbackPhase::kLifting) == ForkliftFeedback::LIFTING, "feedback phase");
static_assert(static_cast<int>(FeedbackPhase::kCarrying) == ForkliftFeedback::CARRYING, "feedback phase");
static_assert(static_cast<int>(FeedbackPhase::kLowering) == ForkliftFeedback::LOWERING, "feedback phase");
static_assert(static_cast<int>(FeedbackPhase::kBackingOff) == ForkliftFeedback::BACKING_OFF, "feedback phase");
static_assert(static_cast<int>(FeedbackPhase::kInserting) == ForkliftFeedback::INSERTING, "feedback phase");
static_assert(static_cast<int>(ForkliftStateCode::kIdle) == mbot_msgs::ForkliftState::IDLE, "lift state");
static_assert(static_cast<int>(ForkliftStateCode::kMoving) == mbot_msgs::ForkliftState::MOVING, "lift state");
static_assert(static_cast<int>(ForkliftStateCode::kHolding) == mbot_msgs::ForkliftState::HOLDING, "lift state");
static_assert(static_cast<int>(ForkliftStateCode::kFault) == mbot_msgs::ForkliftState::FAULT, "lift state");

namespace {
constexpr const char* kNode = "forklift_node";
/// |commanded duty| at least this while the link reports 0: the duty is not applied.
constexpr double kDutyCheckMin = 0.1;
}  // namespace

ForkliftRos::ForkliftRos(ros::NodeHandle nh, ros::NodeHandle pnh)
    : nh_(nh), pnh_(pnh), tf_listener_(tf_), tf_lookup_(tf_, kNode, 2.0) {
  if (!mbot_common::readRosParams(pnh_, kNode, &opts_, [](auto& get, ForkliftNodeOptions* o, std::string* why) {
        return readForkliftNodeOptions(get, o, why);
      })) {
    return;
  }
  lift_ = std::make_unique<LiftController>(opts_.core.lift);
  machine_ = std::make_unique<PickPlaceMachine>(opts_.core.pick_place, opts_.core.approach);
  cmd_pub_ = nh_.advertise<geometry_msgs::Twist>("cmd_vel", 10);
  lift_pub_ = nh_.advertise<std_msgs::Float32>("forklift/lift_pwm", 10);
  state_pub_ = nh_.advertise<mbot_msgs::ForkliftState>("forklift_state", 10);
  diagnostics_.start(nh_, "forklift", "forklift", this, &ForkliftRos::diagnostics);
  marker_pub_ = nh_.advertise<visualization_msgs::MarkerArray>("forklift/markers", 1, true);
  plan_pub_ = nh_.advertise<nav_msgs::Path>("plan", 1, true);
  odom_sub_ = nh_.subscribe("odom", 20, &ForkliftRos::odomCallback, this);
  encoder_sub_ = nh_.subscribe("forklift/lift_encoder", 50, &ForkliftRos::encoderCallback, this);
  tag_sub_ = nh_.subscribe("tag_detections", 5, &ForkliftRos::tagCallback, this);
  follow_sub_ = nh_.subscribe("follow_status", 10, &ForkliftRos::followCallback, this);
  plan_client_ = nh_.serviceClient<mbot_msgs::PlanPath>("plan_path");
  home_srv_ = nh_.advertiseService("forklift/home", &ForkliftRos::homeService, this);
  server_ = std::make_unique<Server>(nh_, "forklift", false);
  server_->registerGoalCallback([this]() { goalCallback(); });
  server_->registerPreemptCallback([this]() { preemptCallback(); });
  server_->start();
  timer_ = nh_.createTimer(ros::Duration(1.0 / opts_.rate), &ForkliftRos::tick, this);
  state_timer_ = nh_.createTimer(ros::Duration(1.0 / opts_.state_rate), &ForkliftRos::stateTick, this);
  ok_ = true;
  ROS_INFO("%s: standoff %.3f m, insertion %.3f m, carry height %.3f m; lift %s on the first forklift/lift_encoder",
           kNode, opts_.core.approach.standoff, opts_.core.pick_place.insertion_depth,
           opts_.core.pick_place.carry_height, opts_.home_on_start ? "homes" : "waits for a homing");
}

// ---------------------------------------------------------------------------------------------
// Action

void ForkliftRos::goalCallback() {
  const bool was_active = active_;
  const ForkliftGoal goal = *server_->acceptNewGoal();
  if (was_active) stopFollowing();
  cancel_ = false;
  sighting_ = false;
  plan_error_.clear();
  last_feedback_ = -1.0;
  std::string bad;
  switch (goal.command) {
    case ForkliftGoal::PICK:
    case ForkliftGoal::APPROACH:
      if (goal.tag_id < 0) {
        bad = "tag_id must be >= 0, got " + std::to_string(goal.tag_id);
        break;
      }
      tag_id_ = goal.tag_id;
      if (goal.command == ForkliftGoal::PICK) {
        machine_->startPick(goal.tag_id);
      } else {
        machine_->startApproach(goal.tag_id);
      }
      break;
    case ForkliftGoal::PLACE: {
      const auto& p = goal.place_pose;
      const Pose2D in_frame = mbot_common::poseFromRos(p.pose);
      if (!mbot_common::isFinite(in_frame)) {
        bad = "place_pose is not finite";
        break;
      }
      const std::string frame = mbot_common::stripSlash(p.header.frame_id);
      Pose2D in_map = in_frame;
      if (!frame.empty() && frame != opts_.map_frame) {
        const mbot_common::TfPoseResult t = tf_lookup_.lookup(opts_.map_frame, frame, ros::Time(0), opts_.tf_timeout);
        if (!t) {
          bad = "place_pose frame '" + frame + "': " + t.message;
          break;
        }
        in_map = mbot_common::compose(t.pose, in_frame);
      }
      place_pose_ = in_map;
      have_place_pose_ = true;
      tag_id_ = -1;
      machine_->startPlace(in_map);
      break;
    }
    case ForkliftGoal::SET_HEIGHT:
      if (!std::isfinite(goal.height)) {
        bad = "height is not finite";
        break;
      }
      tag_id_ = -1;
      machine_->startSetHeight(goal.height);
      break;
    default: bad = "unknown command " + std::to_string(static_cast<int>(goal.command)); break;
  }
  if (!bad.empty()) {
    ROS_ERROR("%s: goal rejected: %s", kNode, bad.c_str());
    mbot_msgs::ForkliftResult r;
    r.success = false;
    r.reason = "invalid goal: " + bad;
    machine_->reset();
    active_ = false;
    if (was_active) publishStop();
    server_->setAborted(r, r.reason);
    return;
  }
  active_ = true;
  ROS_INFO("%s: new goal: %s%s", kNode, taskName(machine_->task()),
           tag_id_ >= 0 ? (" tag " + std::to_string(tag_id_)).c_str() : "");
}

void ForkliftRos::preemptCallback() {
  // Stop now, not at the next cycle; the machine holds the lift and reports CANCELLED.
  cancel_ = true;
  publishStop();
  if (follow_ != Follow::kIdle) stopFollowing();
}

bool ForkliftRos::homeService(std_srvs::Trigger::Request&, std_srvs::Trigger::Response& res) {
  if (active_) {
    res.success = false;
    res.message = std::string("a ") + taskName(machine_->task()) + " task is running: cancel it first";
    return true;
  }
  if (!have_encoder_) {
    res.success = false;
    res.message = "no forklift/lift_encoder yet: the lift link is not running";
    return true;
  }
  const std::string was = lift_->state() == LiftState::kFault ? " (clears the fault: " + lift_->faultReason() + ")" : "";
  lift_->home();
  mismatch_since_ = -1.0;
  ROS_INFO("%s: homing the lift on request%s", kNode, was.c_str());
  res.success = true;
  res.message = "homing" + was;
  return true;
}

void ForkliftRos::finish(const PickPlaceOutputs& out) {
  mbot_msgs::ForkliftResult r;
  r.success = out.success;
  r.reason = out.reason;
  if (!plan_error_.empty() && !out.success) r.reason += " (" + plan_error_ + ")";
  // Stop before the result goes out: a client that has the result may rely on the base being stopped.
  if (follow_ != Follow::kIdle) stopFollowing();
  publishStop();
  if (out.success) {
    ROS_INFO("%s: %s done", kNode, taskName(machine_->task()));
    server_->setSucceeded(r);
  } else if (machine_->phase() == Phase::kCancelled) {
    ROS_INFO("%s: %s", kNode, r.reason.c_str());
    server_->setPreempted(r, r.reason);
  } else {
    ROS_WARN("%s: %s failed: %s", kNode, taskName(machine_->task()), r.reason.c_str());
    server_->setAborted(r, r.reason);
  }
  active_ = false;
  cancel_ = false;
  // Keep carrying() (the pallet stays on the forks) but end the task.
  machine_->reset();
}

// ---------------------------------------------------------------------------------------------
// Inputs

void ForkliftRos::odomCallback(const nav_msgs::Odometry::ConstPtr& msg) {
  const Pose2D p = mbot_common::poseFromRos(msg->pose.pose);
  const double t = msg->header.stamp.toSec();
  if (!mbot_common::isFinite(p)) {
    ROS_WARN_THROTTLE(5.0, "%s: ignoring a non-finite odom pose", kNode);
    return;
  }
  if (!odom_history_.empty() && t < odom_history_.newest()) odom_history_.clear();  // time went back (sim restart)
  odom_history_.add(t, p);
  odom_ = p;
  odom_time_ = ros::Time::now().toSec();
}

void ForkliftRos::encoderCallback(const mbot_msgs::LiftEncoder::ConstPtr& msg) {
  if (ros::Time::now().isZero()) return;  // simulated time has not started: no clock to run the loop on
  const double t = msg->header.stamp.isZero() ? ros::Time::now().toSec() : msg->header.stamp.toSec();
  if (have_encoder_ && t <= encoder_time_) {
    if (t < encoder_time_ - 1.0) {  // a restarted clock: start the lift over
      ROS_WARN("%s: forklift/lift_encoder time went back by %.1f s: homing again", kNode, encoder_time_ - t);
      lift_ = std::make_unique<LiftController>(opts_.core.lift);
      have_encoder_ = false;
    } else {
      return;
    }
  }
  const bool first = !have_encoder_;
  have_encoder_ = true;
  encoder_time_ = t;
  encoder_wall_ = ros::Time::now().toSec();
  if (first && opts_.home_on_start) {
    ROS_INFO("%s: first forklift/lift_encoder (%ld ticks): homing the lift", kNode, static_cast<long>(msg->ticks));
    lift_->home();
  }
  // The link must apply what we command: the bridge refuses lift commands in firmware mode and
  // reports duty 0. A lift that is not driven would look like one resting on its bottom stop.
  if (std::abs(commanded_duty_) >= kDutyCheckMin && std::abs(msg->duty) < 0.5 * kDutyCheckMin) {
    if (mismatch_since_ < 0.0) mismatch_since_ = t;
    if (t - mismatch_since_ >= opts_.duty_check_time && lift_->state() != LiftState::kFault) {
      lift_->reportFault("lift duty not applied: commanded " + mbot_common::ParamRecorder::number(commanded_duty_) +
                         " for " + mbot_common::ParamRecorder::number(opts_.duty_check_time) +
                         " s, the link reports 0 (mbot_bridge_node in control_mode firmware refuses lift commands: "
                         "use control_mode:=host)");
      ROS_ERROR("%s: lift fault: %s", kNode, lift_->faultReason().c_str());
    }
  } else {
    mismatch_since_ = -1.0;
  }
  const LiftState before = lift_->state();
  const double duty = lift_->update(t, msg->ticks, machine_->carrying());
  if (lift_->state() == LiftState::kFault && before != LiftState::kFault) {
    ROS_ERROR("%s: lift fault: %s", kNode, lift_->faultReason().c_str());
  } else if (before == LiftState::kHoming && lift_->state() == LiftState::kIdle) {
    ROS_INFO("%s: lift homed (bottom stop = 0 m at %ld ticks)", kNode, static_cast<long>(msg->ticks));
  }
  publishLiftDuty(duty);
}

void ForkliftRos::tagCallback(const mbot_msgs::AprilTagDetectionArray::ConstPtr& msg) {
  detections_time_ = ros::Time::now().toSec();
  if (!active_ || tag_id_ < 0) return;
  for (const auto& d : msg->detections) {
    if (d.id != tag_id_) continue;
    const std::string camera = mbot_common::stripSlash(d.pose.header.frame_id.empty() ? msg->header.frame_id
                                                                                        : d.pose.header.frame_id);
    const ros::Time stamp = d.pose.header.stamp.isZero() ? msg->header.stamp : d.pose.header.stamp;
    geometry_msgs::TransformStamped cam;
    try {
      cam = tf_.lookupTransform(opts_.base_frame, camera, stamp, ros::Duration(opts_.tf_timeout));
    } catch (const tf2::TransformException& e) {
      try {  // the camera mount is static: the latest is as good
        cam = tf_.lookupTransform(opts_.base_frame, camera, ros::Time(0));
      } catch (const tf2::TransformException& e2) {
        ROS_WARN_THROTTLE(2.0, "%s: tag %d seen but no tf %s -> %s: %s", kNode, d.id, camera.c_str(),
                          opts_.base_frame.c_str(), e2.what());
        return;
      }
    }
    tf2::Transform base_cam, cam_tag;
    tf2::fromMsg(cam.transform, base_cam);
    tf2::fromMsg(d.pose.pose.pose, cam_tag);
    const tf2::Transform base_tag = base_cam * cam_tag;
    // The tag's z axis is its face's outward normal (apriltag_ros convention).
    const tf2::Vector3 n = base_tag.getBasis().getColumn(2);
    const tf2::Vector3 o = base_tag.getOrigin();
    if (!std::isfinite(o.x()) || !std::isfinite(o.y()) || !std::isfinite(n.x()) || !std::isfinite(n.y()) ||
        std::hypot(n.x(), n.y()) < 0.5) {
      ROS_WARN_THROTTLE(2.0, "%s: tag %d pose unusable (not finite, or its face is not upright)", kNode, d.id);
      return;
    }
    const double t = stamp.toSec();
    Pose2D odom_at;
    if (!odom_history_.at(t, &odom_at, 0.05)) {
      ROS_WARN_THROTTLE(2.0, "%s: tag %d at %.3f s: no odometry at that time (have %.3f..%.3f s)", kNode, d.id, t,
                        odom_history_.empty() ? 0.0 : odom_history_.oldest(),
                        odom_history_.empty() ? 0.0 : odom_history_.newest());
      return;
    }
    sighting_ = true;
    sighting_in_base_ = Pose2D{o.x(), o.y(), std::atan2(n.y(), n.x())};
    sighting_odom_ = odom_at;
    sighting_time_ = t;
    last_sighting_wall_ = ros::Time::now().toSec();
    return;
  }
}

void ForkliftRos::followCallback(const mbot_msgs::FollowStatus::ConstPtr& msg) {
  follow_status_ = *msg;
  have_follow_status_ = true;
}

// ---------------------------------------------------------------------------------------------
// Follower (PLACE's DRIVE): plan_path, then the plan on `plan` for the Pure Pursuit controller.

bool ForkliftRos::startFollowing(const Pose2D& goal, std::string* why) {
  mbot_msgs::PlanPath srv;
  srv.request.start.header.frame_id = "";  // the robot's pose (planner_node's tf lookup)
  srv.request.goal.header.frame_id = opts_.map_frame;
  srv.request.goal.header.stamp = ros::Time::now();
  srv.request.goal.pose = mbot_common::poseToRos(goal);
  srv.request.tolerance = opts_.plan_tolerance;
  if (!plan_client_.exists() || !plan_client_.call(srv)) {
    *why = "plan_path service unavailable";
    return false;
  }
  if (!srv.response.status.found || srv.response.plan.poses.empty()) {
    *why = "no plan to the run-in pose (" + std::to_string(goal.x) + ", " + std::to_string(goal.y) + "): " +
           (srv.response.status.error_name.empty() ? "empty plan" : srv.response.status.error_name);
    if (!srv.response.status.message.empty()) *why += ": " + srv.response.status.message;
    return false;
  }
  ROS_INFO("%s: PLACE: following a plan of %zu waypoints (%.2f m) to the run-in pose (%.3f, %.3f)", kNode,
           srv.response.plan.poses.size(), srv.response.status.length_m, goal.x, goal.y);
  plan_pub_.publish(srv.response.plan);
  follow_ = Follow::kWaitingStart;
  follow_started_ = ros::Time::now().toSec();
  stale_since_ = -1.0;
  return true;
}

void ForkliftRos::stopFollowing() {
  nav_msgs::Path empty;
  empty.header.frame_id = opts_.map_frame;
  empty.header.stamp = ros::Time::now();
  plan_pub_.publish(empty);
  follow_ = Follow::kIdle;
}

FollowerStatus ForkliftRos::followerStatus(double now) {
  using mbot_msgs::FollowStatus;
  switch (follow_) {
    case Follow::kIdle: return FollowerStatus::kIdle;
    case Follow::kArrived: return FollowerStatus::kArrived;
    case Follow::kFailed: return FollowerStatus::kFailed;
    default: break;
  }
  const bool fresh = have_follow_status_ && follow_status_.header.stamp.toSec() >= follow_started_ - 1e-6;
  if (fresh) {
    const uint8_t s = follow_status_.state;
    if (s == FollowStatus::TURNING || s == FollowStatus::TRACKING) {
      follow_ = Follow::kFollowing;
      stale_since_ = -1.0;
    } else if (s == FollowStatus::ARRIVED) {
      follow_ = Follow::kArrived;
    } else if (s == FollowStatus::STALE_POSE) {
      if (stale_since_ < 0.0) stale_since_ = now;
      if (now - stale_since_ > opts_.stale_timeout) {
        plan_error_ = "the follower had no robot pose for " + mbot_common::ParamRecorder::number(opts_.stale_timeout) + " s";
        follow_ = Follow::kFailed;
      }
    } else if (s == FollowStatus::IDLE && follow_ == Follow::kFollowing) {
      plan_error_ = "the follower stopped: " + (follow_status_.message.empty() ? std::string("idle") : follow_status_.message);
      follow_ = Follow::kFailed;
    }
  }
  if (follow_ == Follow::kWaitingStart && now - follow_started_ > opts_.follow_start_timeout) {
    // The follower publishes on changes only: a plan that starts within its goal tolerance may
    // leave it ARRIVED without a new message.
    if (have_follow_status_ && follow_status_.state == FollowStatus::ARRIVED) {
      follow_ = Follow::kArrived;
    } else {
      plan_error_ = "the follower did not start within " + mbot_common::ParamRecorder::number(opts_.follow_start_timeout) +
                    " s (is motion_controller_node running?)";
      follow_ = Follow::kFailed;
    }
  }
  switch (follow_) {
    case Follow::kArrived: return FollowerStatus::kArrived;
    case Follow::kFailed: return FollowerStatus::kFailed;
    default: return FollowerStatus::kFollowing;
  }
}

// ---------------------------------------------------------------------------------------------
// Outputs

void ForkliftRos::publishLiftDuty(double duty) {
  commanded_duty_ = duty;
  std_msgs::Float32 m;
  m.data = static_cast<float>(duty);
  lift_pub_.publish(m);
}

void ForkliftRos::publishStop() { cmd_pub_.publish(geometry_msgs::Twist()); }

void ForkliftRos::tick(const ros::TimerEvent&) {
  const double now = ros::Time::now().toSec();
  // The lift link: without encoder data the loop cannot run; stop driving the lift.
  if (have_encoder_ && now - encoder_wall_ > opts_.encoder_timeout && lift_->state() != LiftState::kFault &&
      lift_->state() != LiftState::kUnhomed) {
    lift_->reportFault("no forklift/lift_encoder for " + mbot_common::ParamRecorder::number(opts_.encoder_timeout) + " s");
    ROS_ERROR("%s: lift fault: %s", kNode, lift_->faultReason().c_str());
    publishLiftDuty(0.0);
  }
  if (!active_) return;
  const bool odom_ok = odom_time_ >= 0.0 && now - odom_time_ <= opts_.odom_timeout;
  PickPlaceInputs in;
  in.t = now;
  in.odom = odom_;
  in.lift = lift_->status();
  in.cancel = cancel_;
  in.camera_ok = detections_time_ >= 0.0 && now - detections_time_ <= opts_.camera_timeout;
  if (!in.camera_ok && machine_->phase() == Phase::kSearch) {
    ROS_WARN_THROTTLE(2.0, "%s: SEARCH waits: no tag_detections for %.1f s (is tag_detector_node running?)", kNode,
                      detections_time_ < 0.0 ? 0.0 : now - detections_time_);
  }
  if (sighting_) {
    in.tag_seen = true;
    in.tag_in_base = sighting_in_base_;
    in.tag_time = sighting_time_;
    in.has_odom_at_tag = true;
    in.odom_at_tag = sighting_odom_;
    sighting_ = false;
  }
  in.follower = followerStatus(now);
  if (machine_->phase() == Phase::kPlaceAlign || machine_->phase() == Phase::kDrive) {
    const mbot_common::TfPoseResult p =
        tf_lookup_.lookupThrough(opts_.map_frame, opts_.odom_frame, opts_.base_frame, nullptr, machine_->phase() == Phase::kPlaceAlign);
    if (p) {
      in.has_map_pose = true;
      in.map_pose = p.pose;
    }
  }
  if (!odom_ok && !cancel_) {
    // Hold still until odometry is back (the phase timeouts still run in the machine).
    ROS_WARN_THROTTLE(2.0, "%s: no odom for %.1f s: the robot is stopped", kNode, odom_time_ < 0 ? 0.0 : now - odom_time_);
    publishStop();
    return;
  }
  const PickPlaceOutputs out = machine_->step(in);
  last_out_ = out;
  if (out.lift_request == LiftRequest::kMoveTo) {
    std::string note;
    const TargetResult r = lift_->setTarget(out.lift_target, &note);
    if (r != TargetResult::kAccepted) ROS_WARN("%s: lift target %.3f m: %s", kNode, out.lift_target, note.c_str());
  } else if (out.lift_request == LiftRequest::kHold) {
    lift_->hold();
  }
  if (out.follow_request) {
    std::string why;
    if (!startFollowing(out.follow_goal, &why)) {
      plan_error_ = why;
      follow_ = Follow::kFailed;
      ROS_WARN("%s: PLACE: %s", kNode, why.c_str());
    }
  }
  if (out.follow_cancel && follow_ != Follow::kIdle) stopFollowing();
  switch (out.drive) {
    case DriveMode::kVelocity: {
      geometry_msgs::Twist t;
      t.linear.x = out.v;
      t.angular.z = out.w;
      cmd_pub_.publish(t);
      break;
    }
    case DriveMode::kStop: publishStop(); break;
    case DriveMode::kFollow: break;
  }
  if (out.phase != last_phase_) {
    ROS_INFO("%s: %s -> %s", kNode, phaseName(last_phase_), phaseName(out.phase));
    last_phase_ = out.phase;
    publishFeedback(out);
  } else if (now - last_feedback_ >= 1.0 / opts_.state_rate) {
    publishFeedback(out);
  }
  if (out.finished) {
    finish(out);
    last_phase_ = Phase::kIdle;
  }
}

void ForkliftRos::publishFeedback(const PickPlaceOutputs& out) {
  FeedbackPhase f;
  if (!server_->isActive() || !machine_->feedbackPhase(&f)) return;
  ForkliftFeedback fb;
  fb.phase = static_cast<uint8_t>(f);
  fb.lift_height = static_cast<float>(lift_->height());
  fb.distance_to_target = static_cast<float>(out.distance_to_target);
  if (out.has_errors) {
    fb.distance_error = static_cast<float>(out.errors.distance);
    fb.lateral_error = static_cast<float>(out.errors.lateral);
    fb.yaw_error = static_cast<float>(out.errors.yaw);
  }
  fb.retries = static_cast<uint8_t>(std::min(out.retries, 255));
  server_->publishFeedback(fb);
  last_feedback_ = ros::Time::now().toSec();
}

void ForkliftRos::stateTick(const ros::TimerEvent&) {
  publishState();
  publishMarkers();
}

void ForkliftRos::diagnostics(diagnostic_updater::DiagnosticStatusWrapper& st) {
  using diagnostic_msgs::DiagnosticStatus;
  const LiftStatus s = lift_->status();
  st.add("task", taskName(machine_->task()));
  st.add("phase", phaseName(machine_->phase()));
  st.add("task reason", machine_->reason());
  st.add("lift state", liftStateName(s.state));
  st.addf("lift height m", "%.4f", s.height);
  st.addf("lift target m", "%.4f", s.target);
  st.add("carrying", machine_->carrying() ? "true" : "false");
  st.add("lift encoder", have_encoder_ ? "yes" : "none yet");
  if (s.state == LiftState::kFault) {
    st.summaryf(DiagnosticStatus::ERROR, "lift fault: %s", s.reason.c_str());
  } else if (!have_encoder_) {
    st.summary(DiagnosticStatus::WARN, "no forklift/lift_encoder yet");
  } else {
    st.summaryf(DiagnosticStatus::OK, "%s %s", taskName(machine_->task()), phaseName(machine_->phase()));
  }
}

void ForkliftRos::publishState() {
  const LiftStatus s = lift_->status();
  mbot_msgs::ForkliftState m;
  m.header.stamp = ros::Time::now();
  m.header.frame_id = opts_.base_frame;
  m.state = static_cast<uint8_t>(forkliftStateCode(s.state));
  m.height = static_cast<float>(s.height);
  m.target_height = static_cast<float>(s.target);
  m.carrying = machine_->carrying();
  m.reason = s.reason;
  if (!have_encoder_ && m.reason.empty()) m.reason = "no forklift/lift_encoder yet";
  state_pub_.publish(m);
}

void ForkliftRos::publishMarkers() {
  if (marker_pub_.getNumSubscribers() == 0) return;
  visualization_msgs::MarkerArray arr;
  const ros::Time stamp = ros::Time::now();
  auto marker = [&](const std::string& ns, int type, const std::string& frame, const Pose2D& p, double z,
                    double sx, double sy, double sz, float r, float g, float b, bool show) {
    visualization_msgs::Marker m;
    m.header.frame_id = frame;
    m.header.stamp = stamp;
    m.ns = ns;
    m.id = 0;
    m.type = type;
    m.action = show ? visualization_msgs::Marker::ADD : visualization_msgs::Marker::DELETE;
    m.pose = mbot_common::poseToRos(p);
    m.pose.position.z = z;
    m.scale.x = sx;
    m.scale.y = sy;
    m.scale.z = sz;
    m.color.r = r;
    m.color.g = g;
    m.color.b = b;
    m.color.a = 0.8f;
    arr.markers.push_back(m);
  };
  const Phase ph = machine_->phase();
  const bool approaching = active_ && (ph == Phase::kApproach || ph == Phase::kAlign || ph == Phase::kRetreat) &&
                           machine_->approach().hasTag();
  const Pose2D tag = approaching ? machine_->approach().tagInOdom() : Pose2D{};
  const Pose2D standoff = approaching ? machine_->approach().standoffInOdom() : Pose2D{};
  marker("tag_estimate", visualization_msgs::Marker::ARROW, opts_.odom_frame, tag, 0.05, 0.12, 0.015, 0.015, 0.2f,
         0.4f, 1.0f, approaching);
  marker("standoff_pose", visualization_msgs::Marker::ARROW, opts_.odom_frame, standoff, 0.02, 0.15, 0.02, 0.02,
         0.1f, 0.9f, 0.2f, approaching);
  const bool placing = active_ && have_place_pose_ && machine_->task() == Task::kPlace;
  marker("place_pose", visualization_msgs::Marker::CUBE, opts_.map_frame, placing ? place_pose_ : Pose2D{}, 0.03,
         opts_.core.pick_place.pallet_depth, 0.2, 0.06, 1.0f, 0.6f, 0.1f, placing);
  marker("robot_place_pose", visualization_msgs::Marker::ARROW, opts_.map_frame,
         placing ? machine_->robotPlacePose(place_pose_) : Pose2D{}, 0.02, 0.15, 0.02, 0.02, 1.0f, 0.4f, 0.0f, placing);
  marker("carried_pallet", visualization_msgs::Marker::CUBE, opts_.base_frame, machine_->carriedPallet(), 0.06,
         opts_.core.pick_place.pallet_depth, 0.2, 0.1, 0.7f, 0.5f, 0.3f, machine_->carrying());
  marker_pub_.publish(arr);
}

}  // namespace mbot_forklift

#include "explore_ros.h"

#include <cmath>
#include <limits>
#include <sstream>

#include <geometry_msgs/Twist.h>
#include <mbot_msgs/ExplorationStatus.h>
#include <mbot_msgs/PlanPath.h>
#include <visualization_msgs/MarkerArray.h>

#include "mbot_common/ros/msg_conversion.h"
#include "mbot_common/ros/ros_params.h"
#include "mbot_mapping/map_io.h"
#include "mbot_mapping/ros/msg_conversion.h"

namespace mbot_explore {

using mbot_common::Pose2D;

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
}

ExploreRos::ExploreRos(ros::NodeHandle nh, ros::NodeHandle pnh)
    : nh_(nh), pnh_(pnh), tf_listener_(tf_), tf_lookup_(tf_, "explore_node", 2.0) {
  if (!mbot_common::readRosParams(pnh_, "explore_node", &opts_, [](auto& get, ExploreNodeOptions* o, std::string* why) {
        return readExploreNodeOptions(get, o, why);
      })) {
    return;
  }
  grid_ = std::make_unique<mbot_planner::ObstacleDistanceGrid>(opts_.grid);
  if (opts_.staging.staging && opts_.grid.unknown_is_obstacle) {
    mbot_planner::ObstacleDistanceGridOptions relaxed = opts_.grid;
    relaxed.unknown_is_obstacle = false;
    relaxed_grid_ = std::make_unique<mbot_planner::ObstacleDistanceGrid>(relaxed);
    staging_ = std::make_unique<StagingSearch>(opts_.staging);
  }
  planner_ = std::make_unique<mbot_planner::AStarPlanner>(opts_.astar);
  finder_ = std::make_unique<FrontierFinder>(frontierOptions(opts_));
  goal_finder_ = std::make_unique<FrontierGoalFinder>(opts_.goals);
  selector_ = std::make_unique<TargetSelector>(opts_.selector);
  explorer_ = std::make_unique<Explorer>(opts_.explorer);
  status_pub_ = nh_.advertise<mbot_msgs::ExplorationStatus>("exploration_status", 10, true);
  diagnostics_.start(nh_, "none", "exploration", this, &ExploreRos::diagnostics);
  plan_pub_ = nh_.advertise<nav_msgs::Path>("plan", 1, true);
  cmd_pub_ = nh_.advertise<geometry_msgs::Twist>("cmd_vel", 10);
  marker_pub_ = nh_.advertise<visualization_msgs::MarkerArray>("frontiers", 1, true);
  map_sub_ = nh_.subscribe("map", 1, &ExploreRos::mapCallback, this);
  loc_sub_ = nh_.subscribe("localization_status", 10, &ExploreRos::localizationCallback, this);
  start_srv_ = nh_.advertiseService("explore/start", &ExploreRos::startService, this);
  stop_srv_ = nh_.advertiseService("explore/stop", &ExploreRos::stopService, this);
  plan_client_ = nh_.serviceClient<mbot_msgs::PlanPath>("plan_path");
  timer_ = nh_.createTimer(ros::Duration(1.0 / opts_.rate), &ExploreRos::tick, this);
  status_timer_ = nh_.createTimer(ros::Duration(1.0 / opts_.status_rate), &ExploreRos::statusTick, this);
  autostart_pending_ = opts_.autostart;
  ok_ = true;
  publishStatus();
  ROS_INFO("explore_node: %s; robot radius %.3f m + margin %.3f m, lidar range %.2f m, replan period %.1f s",
           opts_.autostart ? "starts when a map and the robot's pose exist" : "waiting for explore/start",
           opts_.astar.robot_radius, opts_.astar.safety_margin, opts_.goals.lidar_range, opts_.selector.replan_period);
}

void ExploreRos::mapCallback(const nav_msgs::OccupancyGrid::ConstPtr& msg) {
  mbot_common::GridGeometry geom;
  std::string why;
  if (!mbot_common::gridGeometryFromRos(*msg, &geom, &why)) {
    ROS_WARN_STREAM_THROTTLE(5.0, "explore_node: ignoring the map: " << why);
    return;
  }
  if (!msg->header.frame_id.empty() && mbot_common::stripSlash(msg->header.frame_id) != opts_.map_frame) {
    ROS_WARN_STREAM_THROTTLE(5.0, "explore_node: ignoring a map in frame '" << msg->header.frame_id << "' (expected '"
                                                                            << opts_.map_frame << "')");
    return;
  }
  try {
    if (have_map_ && geom == finder_->geometry()) {
      const CellBox box = FrontierFinder::diffBox(geom, values_, msg->data);
      if (!box.empty()) {
        values_ = msg->data;
        grid_->updateRegion(values_, box.x0, box.y0, box.x1, box.y1);
        if (relaxed_grid_) relaxed_grid_->updateRegion(values_, box.x0, box.y0, box.x1, box.y1);
        finder_->update(values_, box);
        if (discGain()) gain_.update(values_, box);
      }
    } else {
      values_ = msg->data;
      grid_->build(geom, values_);
      if (relaxed_grid_) relaxed_grid_->build(geom, values_);
      finder_->compute(geom, values_);
      if (discGain()) gain_.compute(geom, values_);
      path_.clear();  // a new geometry: replan
      need_replan_ = true;
    }
  } catch (const std::exception& e) {
    ROS_WARN_STREAM_THROTTLE(5.0, "explore_node: ignoring the map: " << e.what());
    return;
  }
  known_cells_ = 0;
  for (int8_t v : values_) known_cells_ += v >= 0 ? 1 : 0;
  map_msg_ = msg;
  have_map_ = true;
  if (!path_.empty() && pathUnsafe()) {
    ROS_INFO_THROTTLE(2.0, "explore_node: the map made the current path unsafe: replanning");
    need_replan_ = true;
  }
}

void ExploreRos::localizationCallback(const mbot_msgs::LocalizationStatus::ConstPtr& msg) {
  localization_lost_ = msg->state == mbot_msgs::LocalizationStatus::LOST;
}

bool ExploreRos::pathUnsafe() const {
  // The rest of the path from the waypoint nearest the robot is checked as a whole; cheap
  // (segment traversal) and conservative.
  return mbot_planner::pathClearance(*grid_, path_) < opts_.astar.safeDistance() - 1e-6;
}

bool ExploreRos::startExploring(std::string* why) {
  if (!have_map_) {
    *why = "no map yet";
    return false;
  }
  const auto pose = tf_lookup_.lookup(opts_.map_frame, opts_.base_frame, ros::Time(0), 0.0);
  if (!pose.ok()) {
    *why = "no robot pose: " + pose.message;
    return false;
  }
  const double now = ros::Time::now().toSec();
  if (!explorer_->start(now, pose.pose, why)) return false;
  selector_->reset();
  path_.clear();
  need_replan_ = false;
  home_planned_ = false;
  exhausted_since_ = -1.0;
  recovery_ = Recovery::kNone;
  recovery_for_target_ = -1.0;
  looked_around_ = false;
  ROS_INFO("explore_node: exploring from (%.2f, %.2f)", pose.pose.x, pose.pose.y);
  onStateChange(now);
  return true;
}

bool ExploreRos::startService(std_srvs::Trigger::Request&, std_srvs::Trigger::Response& res) {
  std::string why;
  autostart_pending_ = false;
  res.success = startExploring(&why);
  res.message = res.success ? "exploring" : why;
  if (!res.success) ROS_WARN("explore_node: explore/start refused: %s", why.c_str());
  return true;
}

bool ExploreRos::stopService(std_srvs::Trigger::Request&, std_srvs::Trigger::Response& res) {
  autostart_pending_ = false;
  stopDriving();
  const bool was = explorer_->running();
  explorer_->stop(ros::Time::now().toSec(), "stopped by explore/stop");
  recovery_ = Recovery::kNone;
  onStateChange(ros::Time::now().toSec());
  res.success = true;
  res.message = was ? "stopped" : "was not running";
  return true;
}

void ExploreRos::stopDriving() {
  path_.clear();
  nav_msgs::Path empty;
  empty.header.frame_id = opts_.map_frame;
  empty.header.stamp = ros::Time::now();
  plan_pub_.publish(empty);
  cmd_pub_.publish(geometry_msgs::Twist());
}

bool ExploreRos::planTo(double x, double y, std::string* why) {
  mbot_msgs::PlanPath srv;
  srv.request.start.header.frame_id = "";  // the robot's pose from tf (planner_node)
  srv.request.goal.header.frame_id = opts_.map_frame;
  srv.request.goal.header.stamp = ros::Time::now();
  srv.request.goal.pose.position.x = x;
  srv.request.goal.pose.position.y = y;
  srv.request.goal.pose.orientation.w = 1.0;
  srv.request.tolerance = 0.0;
  if (!plan_client_.exists() || !plan_client_.call(srv)) {
    *why = "plan_path service unavailable";
    service_missing_ = true;
    return false;
  }
  service_missing_ = false;
  if (!srv.response.status.found || srv.response.plan.poses.empty()) {
    *why = srv.response.status.error_name.empty() ? "empty plan" : srv.response.status.error_name;
    if (!srv.response.status.message.empty()) *why += ": " + srv.response.status.message;
    return false;
  }
  ROS_INFO("explore_node: plan to (%.2f, %.2f): %zu waypoints, %.2f m, min clearance %.3f m", x, y,
           srv.response.plan.poses.size(), srv.response.status.length_m, srv.response.status.min_clearance_m);
  path_.clear();
  for (const auto& p : srv.response.plan.poses) path_.push_back({p.pose.position.x, p.pose.position.y});
  plan_pub_.publish(srv.response.plan);
  need_replan_ = false;
  return true;
}

bool ExploreRos::recoveryStep(double now, const Pose2D& pose) {
  geometry_msgs::Twist cmd;
  if (recovery_ == Recovery::kBackUp) {
    const double moved = std::hypot(pose.x - recovery_start_pose_.x, pose.y - recovery_start_pose_.y);
    const double bx = pose.x - 0.05 * std::cos(pose.theta), by = pose.y - 0.05 * std::sin(pose.theta);
    const bool safe_behind = grid_->atWorld(bx, by) >= opts_.astar.robot_radius;
    if (moved >= opts_.backup_distance || !safe_behind ||
        now - recovery_started_ > opts_.backup_distance / opts_.backup_speed + 2.0) {
      recovery_ = Recovery::kTurn;
      recovery_started_ = now;
      recovery_start_pose_ = pose;
    } else {
      cmd.linear.x = -opts_.backup_speed;
      cmd_pub_.publish(cmd);
      return true;
    }
  }
  if (recovery_ == Recovery::kTurn) {
    const double turned = std::fabs(mbot_common::angleDiff(pose.theta, recovery_start_pose_.theta));
    if (turned >= opts_.turn_angle || now - recovery_started_ > opts_.turn_angle / opts_.turn_speed + 2.0) {
      recovery_ = Recovery::kNone;
      cmd_pub_.publish(geometry_msgs::Twist());
      need_replan_ = true;
      ROS_INFO("explore_node: recovery done: replanning");
      return false;
    }
    cmd.angular.z = opts_.turn_speed;
    cmd_pub_.publish(cmd);
    return true;
  }
  return false;
}

void ExploreRos::stageUnreachable(const mbot_planner::CostField& field, const Pose2D& pose) {
  if (!staging_) return;
  std::vector<FrontierGoal*> unreachable;
  std::vector<int32_t> targets;
  const auto& g = grid_->geometry();
  for (auto& goal : goals_) {
    if (std::isfinite(field.at(goal.x, goal.y))) continue;
    unreachable.push_back(&goal);
    targets.push_back(static_cast<int32_t>(g.index(goal.cx, goal.cy)));
  }
  if (targets.empty()) return;
  staging_->compute(field, *relaxed_grid_, values_, targets);
  for (FrontierGoal* gp : unreachable) {
    FrontierGoal& goal = *gp;
    const StagingPoint p = staging_->find(goal.cx, goal.cy);
    // A staging point where the robot already is brings nothing: the goal stays unreachable.
    if (!p.found || std::hypot(p.x - pose.x, p.y - pose.y) <= opts_.selector.reached_distance) continue;
    goal.staged = true;
    goal.goal_x = goal.x;
    goal.goal_y = goal.y;
    goal.x = p.x;
    goal.y = p.y;
    goal.cx = p.sx;
    goal.cy = p.sy;
    goal.extra_cost = p.cost - p.strict_cost;
  }
}

void ExploreRos::exploreStep(double now, const Pose2D& pose, ExplorerInputs* in) {
  // Goal cells of every frontier, costs from one cost field from the robot.
  goals_.clear();
  for (const Frontier* f : finder_->frontiers()) {
    FrontierGoal g = goal_finder_->find(*f, *finder_, values_, *grid_, discGain() ? &gain_ : nullptr);
    if (g.found) goals_.push_back(g);
  }
  planner_->prepare(*grid_);
  const mbot_planner::CostField field = planner_->costField(*grid_, mbot_planner::Point2{pose.x, pose.y});
  if (field.error != mbot_planner::PlanError::kNone) {
    // The robot's cell is not usable for planning (too close to a wall, or the map around it
    // not built yet): wait recovery_after, then back up and turn.
    if (start_blocked_since_ < 0.0) start_blocked_since_ = now;
    ROS_WARN_THROTTLE(2.0, "explore_node: cannot plan from the robot's pose (%s) for %.1f s",
                      mbot_planner::planErrorName(field.error), now - start_blocked_since_);
    if (recovery_ == Recovery::kNone && now - start_blocked_since_ > opts_.recovery_after) {
      start_blocked_since_ = -1.0;
      stopDriving();
      recovery_ = Recovery::kBackUp;
      recovery_started_ = now;
      recovery_start_pose_ = pose;
    }
    return;
  }
  start_blocked_since_ = -1.0;
  stageUnreachable(field, pose);
  const Decision d = selector_->decide(now, pose.x, pose.y, goals_, [&](double x, double y) { return field.at(x, y); });
  if (d.kind != Decision::Kind::kExhausted) exhausted_since_ = -1.0;
  if (d.kind == Decision::Kind::kWaiting) {
    ROS_INFO_THROTTLE(2.0, "explore_node: waiting for the map to catch up with a reached target");
    return;
  }
  if (d.kind == Decision::Kind::kExhausted) {
    stopDriving();
    // Done only when it stays so for completion_delay: the map lags the scans (it is published
    // at its own rate), so the last scans may still open a frontier.
    if (exhausted_since_ < 0.0) exhausted_since_ = now;
    if (now - exhausted_since_ < opts_.completion_delay) {
      ROS_INFO_THROTTLE(2.0, "explore_node: no target left (%zu frontiers, %zu with a goal cell, %d reachable, %d unreachable); confirming for %.1f s",
                        finder_->count(), goals_.size(), d.reachable, d.unreachable, opts_.completion_delay);
      return;
    }
    size_t free_cells = 0;
    for (int8_t v : values_) free_cells += (v >= 0 && v < opts_.grid.occupied_threshold) ? 1 : 0;
    const double res = finder_->geometry().resolution;
    const double free_area = static_cast<double>(free_cells) * res * res;
    if (free_area < opts_.explorer.min_free_area && !looked_around_) {
      // Before "boxed in": turn in place once. SLAM inserts scans only when the robot moves, so
      // a robot that has not moved yet may know little more than its first scan (a map
      // published before the scan was in, a partial first scan).
      looked_around_ = true;
      exhausted_since_ = -1.0;
      ROS_INFO("explore_node: no reachable frontier with only %.2f m^2 known: turning in place once before giving up",
               free_area);
      recovery_ = Recovery::kTurn;
      recovery_started_ = now;
      recovery_start_pose_ = pose;
      return;
    }
    in->exploration_done = true;
    in->free_area = free_area;
    // Every frontier left is out of reach: those with a goal cell the planner cannot reach (a
    // pocket behind a narrow gap), and those with no safe cell that sees them at all (specks of
    // unknown cells at wall surfaces, the outside of the outer wall).
    const size_t left = finder_->count();
    if (left > 0)
      in->done_note = std::to_string(left) + " frontier(s) left unreachable: " + std::to_string(goals_.size()) +
                      " with a goal cell the planner cannot reach, " + std::to_string(left - goals_.size()) +
                      " without a safe viewpoint";
    return;
  }
  if (!d.why.empty() || d.new_target)
    ROS_INFO("explore_node: %s (%.2f, %.2f), cost %.2f, gain %.2f m^2%s%s",
             d.target.staged ? "staging point" : "target", d.target.x, d.target.y, d.target.cost, d.target.gain_m2,
             d.why.empty() ? "" : ": ", d.why.c_str());
  if (d.new_target || d.goal_moved || need_replan_ || path_.empty()) {
    std::string why;
    if (!planTo(d.target.x, d.target.y, &why)) {
      stopDriving();
      if (service_missing_) {  // not the target's fault: keep it, retry next cycle
        ROS_WARN_THROTTLE(5.0, "explore_node: %s: waiting for planner_node", why.c_str());
        return;
      }
      ROS_WARN("explore_node: no plan to the target (%.2f, %.2f): %s: blacklisted", d.target.x, d.target.y,
               why.c_str());
      selector_->reportPlanFailure(why);
      return;
    }
  }
  // Stuck: recovery once per target before the selector's progress_timeout blacklists it.
  if (selector_->secondsWithoutProgress(now) > opts_.recovery_after && recovery_for_target_ != d.target.chosen_at) {
    ROS_INFO("explore_node: no progress for %.1f s: backing up, turning, replanning",
             selector_->secondsWithoutProgress(now));
    recovery_for_target_ = d.target.chosen_at;
    stopDriving();
    recovery_ = Recovery::kBackUp;
    recovery_started_ = now;
    recovery_start_pose_ = pose;
  }
}

void ExploreRos::homeStep(double now, const Pose2D& pose, ExplorerInputs* in) {
  const Pose2D& home = explorer_->home();
  if (std::hypot(pose.x - home.x, pose.y - home.y) <= opts_.explorer.home_tolerance) {
    stopDriving();
    return;
  }
  // Stuck on the way home: recovery, then a new plan.
  if (std::hypot(pose.x - home_anchor_.x, pose.y - home_anchor_.y) >= opts_.explorer.stuck_distance ||
      home_anchor_at_ < 0.0) {
    home_anchor_ = pose;
    home_anchor_at_ = now;
  } else if (now - home_anchor_at_ > opts_.recovery_after && !path_.empty()) {
    ROS_INFO("explore_node: no progress home for %.1f s: backing up, turning, replanning", now - home_anchor_at_);
    home_anchor_at_ = now;
    stopDriving();
    home_planned_ = false;
    recovery_ = Recovery::kBackUp;
    recovery_started_ = now;
    recovery_start_pose_ = pose;
    return;
  }
  if ((home_planned_ && !need_replan_ && !path_.empty()) || now - last_home_plan_ < opts_.home_retry_period) return;
  last_home_plan_ = now;
  std::string why;
  if (planTo(home.x, home.y, &why)) {
    home_planned_ = true;
    in->home_plan_ok = true;
  } else if (service_missing_) {
    ROS_WARN_THROTTLE(5.0, "explore_node: %s: waiting for planner_node", why.c_str());
  } else {
    ROS_WARN("explore_node: no plan home: %s", why.c_str());
    in->home_plan_failed = true;
    home_planned_ = false;
  }
}

void ExploreRos::tick(const ros::TimerEvent&) {
  const double now = ros::Time::now().toSec();
  if (autostart_pending_ && !explorer_->running()) {
    std::string why;
    if (startExploring(&why)) autostart_pending_ = false;
    else ROS_INFO_THROTTLE(5.0, "explore_node: autostart waiting: %s", why.c_str());
  }
  if (!explorer_->running()) return;
  ExplorerInputs in;
  const auto pose = tf_lookup_.lookup(opts_.map_frame, opts_.base_frame, ros::Time(0), 0.0);
  // A pose as old as pose_timeout means the localization stopped (a static transform, stamp 0,
  // is always current).
  const double age = pose.ok() && !pose.stamp.isZero() ? (ros::Time::now() - pose.stamp).toSec() : 0.0;
  const bool fresh = pose.ok() && age <= opts_.pose_timeout;
  if (pose.ok() && !fresh)
    ROS_WARN_THROTTLE(2.0, "explore_node: the robot pose (%s -> %s) is %.1f s old (pose_timeout %.1f s): stopped",
                      opts_.map_frame.c_str(), opts_.base_frame.c_str(), age, opts_.pose_timeout);
  in.pose_valid = fresh;
  in.pose = pose.pose;
  in.localization_lost = localization_lost_;
  in.pose_missing = !fresh;
  if (fresh && have_map_ && !localization_lost_) {
    if (recovery_ != Recovery::kNone && recoveryStep(now, pose.pose)) {
      // driving the recovery
    } else if (explorer_->state() == ExploreState::kInProgress) {
      exploreStep(now, pose.pose, &in);
    } else if (explorer_->state() == ExploreState::kReturningHome) {
      homeStep(now, pose.pose, &in);
    }
  } else if (localization_lost_ || !fresh) {
    stopDriving();
  }
  const ExploreState before = explorer_->state();
  if (explorer_->update(now, in)) {
    if (before == ExploreState::kInProgress && explorer_->state() == ExploreState::kReturningHome) {
      path_.clear();
      home_planned_ = false;
      last_home_plan_ = -1e9;
      home_anchor_at_ = -1.0;
      ExplorerInputs again = in;  // plan home at once
      again.exploration_done = false;
      homeStep(now, pose.pose, &again);
      explorer_->update(now, again);
    }
    onStateChange(now);
  }
}

void ExploreRos::onStateChange(double now) {
  const ExploreState s = explorer_->state();
  if (s != last_state_) {
    ROS_INFO("explore_node: %s -> %s: %s", exploreStateName(last_state_), exploreStateName(s),
             explorer_->reason().c_str());
    if (s == ExploreState::kComplete || s == ExploreState::kFailed) {
      stopDriving();
      ROS_INFO("explore_node: %s after %.1f s, %.2f m, %d target switches, %d blacklisted", exploreStateName(s),
               explorer_->elapsed(now), explorer_->distance(), selector_->switches(), selector_->blacklistedCount());
    }
    if (s == ExploreState::kComplete) saveMap();
    last_state_ = s;
  }
  publishStatus();
  publishMarkers();
}

void ExploreRos::saveMap() {
  if (opts_.save_map_to.empty() || !map_msg_) return;
  try {
    mbot_mapping::saveMapServer(mbot_mapping::fromRos(*map_msg_), opts_.save_map_to);
    ROS_INFO("explore_node: map saved to %s", opts_.save_map_to.c_str());
  } catch (const std::exception& e) {
    ROS_ERROR("explore_node: could not save the map to %s: %s", opts_.save_map_to.c_str(), e.what());
  }
}

void ExploreRos::statusTick(const ros::TimerEvent&) {
  publishStatus();
  publishMarkers();
}

void ExploreRos::publishStatus() {
  mbot_msgs::ExplorationStatus m;
  m.header.stamp = ros::Time::now();
  m.header.frame_id = opts_.map_frame;
  m.state = static_cast<uint8_t>(explorer_->state());
  m.frontier_count = static_cast<uint32_t>(finder_->count());
  const double res = have_map_ ? finder_->geometry().resolution : 0.0;
  m.explored_area = static_cast<float>(known_cells_ * res * res);
  m.reason = explorer_->reason();
  m.distance_m = static_cast<float>(explorer_->distance());
  m.elapsed_s = static_cast<float>(explorer_->elapsed(ros::Time::now().toSec()));
  m.target_switches = static_cast<uint32_t>(selector_->switches());
  m.frontiers_blacklisted = static_cast<uint32_t>(selector_->blacklistedCount());
  status_pub_.publish(m);
}

void ExploreRos::diagnostics(diagnostic_updater::DiagnosticStatusWrapper& st) {
  using diagnostic_msgs::DiagnosticStatus;
  if (!explorer_) {
    st.summary(DiagnosticStatus::ERROR, "not configured");
    return;
  }
  const ExploreState s = explorer_->state();
  const double res = have_map_ ? finder_->geometry().resolution : 0.0;
  st.add("state", exploreStateName(s));
  st.add("reason", explorer_->reason());
  st.add("map", have_map_ ? "yes" : "no");
  st.add("frontiers", std::to_string(finder_ ? finder_->count() : 0));
  st.add("frontiers blacklisted", std::to_string(selector_ ? selector_->blacklistedCount() : 0));
  st.addf("explored area m2", "%.2f", known_cells_ * res * res);
  st.addf("distance m", "%.2f", explorer_->distance());
  st.addf("elapsed s", "%.1f", explorer_->elapsed(ros::Time::now().toSec()));
  if (s == ExploreState::kFailed) {
    st.summaryf(DiagnosticStatus::ERROR, "FAILED: %s", explorer_->reason().c_str());
  } else if (!have_map_) {
    st.summaryf(DiagnosticStatus::WARN, "%s: no map yet", exploreStateName(s));
  } else {
    st.summary(DiagnosticStatus::OK, exploreStateName(s));
  }
}

void ExploreRos::publishMarkers() {
  if (marker_pub_.getNumSubscribers() == 0 || !have_map_) return;
  visualization_msgs::MarkerArray arr;
  visualization_msgs::Marker clear;
  clear.action = visualization_msgs::Marker::DELETEALL;
  arr.markers.push_back(clear);
  const auto& g = finder_->geometry();
  auto base = [&](const std::string& ns, int id, int type) {
    visualization_msgs::Marker m;
    m.header.frame_id = opts_.map_frame;
    m.header.stamp = ros::Time::now();
    m.ns = ns;
    m.id = id;
    m.type = type;
    m.action = visualization_msgs::Marker::ADD;
    m.pose.orientation.w = 1.0;
    m.color.a = 1.0;
    return m;
  };
  visualization_msgs::Marker cells = base("frontier_cells", 0, visualization_msgs::Marker::CUBE_LIST);
  cells.scale.x = cells.scale.y = g.resolution;
  cells.scale.z = 0.01;
  int k = 0;
  for (const Frontier* f : finder_->frontiers()) {
    std_msgs::ColorRGBA c;
    c.r = static_cast<float>(0.5 + 0.5 * std::sin(1.7 * k));
    c.g = static_cast<float>(0.5 + 0.5 * std::sin(1.7 * k + 2.1));
    c.b = static_cast<float>(0.5 + 0.5 * std::sin(1.7 * k + 4.2));
    c.a = 1.0f;
    ++k;
    for (int32_t i : f->cells) {
      geometry_msgs::Point p;
      p.x = g.cellCentreX(i % g.width);
      p.y = g.cellCentreY(i / g.width);
      cells.points.push_back(p);
      cells.colors.push_back(c);
    }
  }
  if (!cells.points.empty()) arr.markers.push_back(cells);
  visualization_msgs::Marker goals = base("goal_cells", 0, visualization_msgs::Marker::SPHERE_LIST);
  goals.scale.x = goals.scale.y = goals.scale.z = 0.08;
  goals.color.r = 0.1f;
  goals.color.g = 0.4f;
  goals.color.b = 1.0f;
  for (const auto& gc : goals_) {
    geometry_msgs::Point p;
    p.x = gc.x;
    p.y = gc.y;
    goals.points.push_back(p);
  }
  if (!goals.points.empty()) arr.markers.push_back(goals);
  // Staged goals: a line from the staging point to the goal it leads towards.
  visualization_msgs::Marker staged = base("staging", 0, visualization_msgs::Marker::LINE_LIST);
  staged.scale.x = 0.02;
  staged.color.r = 1.0f;
  staged.color.g = 0.6f;
  for (const auto& gc : goals_) {
    if (!gc.staged) continue;
    geometry_msgs::Point a, b;
    a.x = gc.x;
    a.y = gc.y;
    b.x = gc.goal_x;
    b.y = gc.goal_y;
    staged.points.push_back(a);
    staged.points.push_back(b);
  }
  if (!staged.points.empty()) arr.markers.push_back(staged);
  if (selector_->target().active && explorer_->state() == ExploreState::kInProgress) {
    visualization_msgs::Marker t = base("target", 0, visualization_msgs::Marker::SPHERE);
    t.pose.position.x = selector_->target().x;
    t.pose.position.y = selector_->target().y;
    t.scale.x = t.scale.y = t.scale.z = 0.15;
    t.color.g = 1.0f;
    arr.markers.push_back(t);
  }
  int id = 0;
  for (const auto& b : selector_->blacklist()) {
    visualization_msgs::Marker m = base("blacklisted", id++, visualization_msgs::Marker::CYLINDER);
    m.pose.position.x = b.x;
    m.pose.position.y = b.y;
    m.scale.x = m.scale.y = 2.0 * opts_.selector.blacklist_radius;
    m.scale.z = 0.02;
    m.color.r = 1.0f;
    m.color.a = 0.4f;
    arr.markers.push_back(m);
  }
  marker_pub_.publish(arr);
}

}  // namespace mbot_explore

#include "planner_ros.h"

#include <chrono>
#include <cstdio>
#include <cmath>
#include <limits>

#include "mbot_common/ros/msg_conversion.h"
#include "mbot_common/ros/ros_params.h"
#include "ros_glue.h"

namespace mbot_planner {

using mbot_common::GridGeometry;
using mbot_msgs::PlanStatus;

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
}

PlannerRos::PlannerRos(ros::NodeHandle nh, ros::NodeHandle pnh)
    : nh_(nh), pnh_(pnh), tf_listener_(tf_), tf_lookup_(tf_, "planner_node", 2.0) {
  if (!mbot_common::readRosParams(pnh_, "planner_node", &opts_, [](auto& get, PlannerNodeOptions* o, std::string* why) {
        return readPlannerNodeOptions(get, o, why);
      })) {
    return;
  }
  grid_ = std::make_unique<ObstacleDistanceGrid>(opts_.grid);
  planner_ = std::make_unique<AStarPlanner>(opts_.astar);
  plan_pub_ = nh_.advertise<nav_msgs::Path>("plan", 1, true);
  status_pub_ = nh_.advertise<PlanStatus>("plan_status", 10, true);
  diagnostics_.start(nh_, "none", "planner", this, &PlannerRos::diagnostics);
  if (opts_.publish_distance_grid) distance_pub_ = pnh_.advertise<nav_msgs::OccupancyGrid>("distance_grid", 1, true);
  if (opts_.publish_inflated_zone) inflated_pub_ = pnh_.advertise<nav_msgs::OccupancyGrid>("inflated_zone", 1, true);
  map_sub_ = nh_.subscribe("map", 1, &PlannerRos::mapCallback, this);
  goal_sub_ = nh_.subscribe("move_base_simple/goal", 1, &PlannerRos::goalCallback, this);
  plan_srv_ = nh_.advertiseService("plan_path", &PlannerRos::planPathService, this);
  make_plan_srv_ = nh_.advertiseService("make_plan", &PlannerRos::makePlanService, this);
  cancel_srv_ = nh_.advertiseService("cancel_goal", &PlannerRos::cancelGoalService, this);
  ok_ = true;
  ROS_INFO("planner_node: robot radius %.3f m + margin %.3f m, clearance cost below %.3f m (factor %.2f, exponent %.2f)",
           opts_.astar.robot_radius, opts_.astar.safety_margin, opts_.astar.max_distance_with_cost,
           opts_.astar.cost_factor, opts_.astar.cost_exponent);
}

void PlannerRos::mapCallback(const nav_msgs::OccupancyGrid::ConstPtr& msg) {
  GridGeometry geom;
  std::string why;
  if (!mbot_common::gridGeometryFromRos(*msg, &geom, &why)) {
    ROS_WARN_STREAM_THROTTLE(5.0, "planner_node: ignoring the map: " << why);
    return;
  }
  if (!msg->header.frame_id.empty() && msg->header.frame_id != opts_.map_frame) {
    ROS_WARN_STREAM_THROTTLE(5.0, "planner_node: ignoring a map in frame '" << msg->header.frame_id << "' (expected '"
                                                                            << opts_.map_frame << "')");
    return;
  }
  const auto t0 = std::chrono::steady_clock::now();
  bool changed = true;
  if (have_map_ && geom == grid_->geometry()) {
    // Only the changed box is recomputed.
    int x0 = geom.width, y0 = geom.height, x1 = -1, y1 = -1;
    for (int y = 0; y < geom.height; ++y) {
      for (int x = 0; x < geom.width; ++x) {
        const size_t i = geom.index(x, y);
        if (map_values_[i] != msg->data[i]) {
          x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y), y1 = std::max(y1, y);
        }
      }
    }
    changed = x1 >= 0;
    if (changed) grid_->updateRegion(msg->data, x0, y0, x1, y1);
  } else {
    grid_->build(geom, msg->data);
  }
  map_values_ = msg->data;
  const bool first = !have_map_;
  have_map_ = true;
  if (changed) planner_->prepare(*grid_);  // costs, moves, landmarks: plans are fast afterwards
  const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  if (first) {
    ROS_INFO("planner_node: map %dx%d at %.3f m, distance grid and %d landmarks in %.1f ms", geom.width, geom.height,
             geom.resolution, planner_->numLandmarks(), ms);
  }
  if (!changed) return;
  if (opts_.publish_distance_grid) {
    distance_pub_.publish(distanceGridToMsg(*grid_, opts_.distance_grid_display_max, opts_.map_frame, msg->header.stamp));
  }
  if (opts_.publish_inflated_zone) {
    inflated_pub_.publish(inflatedZoneToMsg(*grid_, map_values_, opts_.astar.robot_radius, opts_.astar.safety_margin,
                                            opts_.map_frame, msg->header.stamp));
  }
  // Replan when the current path is no longer safe.
  if (!have_goal_ || current_path_.size() < 2) return;
  Point2 robot;
  if (!robotPosition(&robot, nullptr)) return;
  // The part still ahead: from the vertex nearest to the robot on.
  size_t k = 0;
  double best = 1e300;
  for (size_t i = 0; i < current_path_.size(); ++i) {
    const double d = std::hypot(current_path_[i].x - robot.x, current_path_[i].y - robot.y);
    if (d < best) best = d, k = i;
  }
  std::vector<Point2> ahead(current_path_.begin() + static_cast<long>(k > 0 ? k - 1 : 0), current_path_.end());
  if (pathClearance(*grid_, ahead) >= opts_.astar.safeDistance() - 1e-6) return;
  ROS_INFO("planner_node: the map update makes the current path unsafe: replanning");
  const PlanResult r = runPlan(robot, goal_, "replan", 0.0);
  plan_pub_.publish(pathToMsg(r.path, opts_.map_frame, ros::Time::now()));
  current_path_ = r.path;
}

bool PlannerRos::robotPosition(Point2* p, std::string* why) {
  const mbot_common::TfPoseResult r =
      tf_lookup_.lookup(opts_.map_frame, opts_.base_frame, ros::Time(0), opts_.tf_timeout);
  if (!r) {
    if (why) *why = "no robot pose (tf " + opts_.map_frame + " -> " + opts_.base_frame + "): " + r.message;
    return false;
  }
  p->x = r.pose.x;
  p->y = r.pose.y;
  return true;
}

bool PlannerRos::inMapFrame(const geometry_msgs::PoseStamped& pose, const char* what, Point2* p,
                            std::string* why) const {
  p->x = pose.pose.position.x;
  p->y = pose.pose.position.y;
  if (pose.header.frame_id != opts_.map_frame) {
    *why = std::string(what) + " in frame '" + pose.header.frame_id + "' (expected '" + opts_.map_frame + "')";
    return false;
  }
  return true;  // NaN / outside the map are typed failures of the planner
}

void PlannerRos::publishStatus(const PlanStatus& s) {
  status_pub_.publish(s);
  (s.found ? plans_found_ : plans_failed_)++;
  last_status_ = s;
  have_status_ = true;
}

void PlannerRos::diagnostics(diagnostic_updater::DiagnosticStatusWrapper& st) {
  using diagnostic_msgs::DiagnosticStatus;
  st.add("map", have_map_ ? "yes" : "no");
  st.add("plans found", std::to_string(plans_found_));
  st.add("plans failed", std::to_string(plans_failed_));
  if (have_status_) {
    st.add("last plan", last_status_.found ? "found" : last_status_.error_name);
    st.add("last plan source", last_status_.source);
    st.addf("last plan time ms", "%.2f", last_status_.time_ms);
    st.addf("last plan length m", "%.2f", last_status_.length_m);
    st.add("last plan message", last_status_.message);
  }
  if (!have_map_) {
    st.summary(DiagnosticStatus::WARN, "no map yet");
  } else if (have_status_ && !last_status_.found) {
    st.summaryf(DiagnosticStatus::WARN, "last plan failed: %s: %s", last_status_.error_name.c_str(),
                last_status_.message.c_str());
  } else {
    st.summary(DiagnosticStatus::OK, "ok");
  }
}

PlanStatus PlannerRos::rejectRequest(uint8_t error, const std::string& message, const std::string& source,
                                     const Point2& start, const Point2& goal) {
  const PlanStatus s = nodeFailureStatus(error, message, source, start, goal, opts_.map_frame, ros::Time::now());
  publishStatus(s);
  return s;
}

PlanResult PlannerRos::runPlan(const Point2& start, const Point2& goal, const std::string& source,
                               double goal_tolerance, PlanStatus* status) {
  const auto t0 = std::chrono::steady_clock::now();
  // A tolerance adjusts the goal for this call only, on the prepared planner.
  PlanResult r = planner_->plan(*grid_, start, goal, goal_tolerance);
  const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  if (r.found()) {
    ROS_INFO("planner_node (%s): path of %zu waypoints, %.2f m, clearance %.3f m, %d expansions, %.2f ms%s%s",
             source.c_str(), r.path.size(), r.length_m, r.min_clearance_m, r.expansions, ms,
             r.message.empty() ? "" : ": ", r.message.c_str());
  } else {
    ROS_WARN("planner_node (%s): no plan from (%.3f, %.3f) to (%.3f, %.3f): %s: %s", source.c_str(), start.x, start.y,
             goal.x, goal.y, planErrorName(r.error), r.message.c_str());
    r.path.clear();
  }
  const PlanStatus s = planStatusToMsg(r, source, ms, opts_.map_frame, ros::Time::now());
  publishStatus(s);
  if (status) *status = s;
  return r;
}

void PlannerRos::goalCallback(const geometry_msgs::PoseStamped::ConstPtr& msg) {
  Point2 goal, start{kNaN, kNaN};
  std::string why;
  if (!inMapFrame(*msg, "goal", &goal, &why)) {
    ROS_WARN_STREAM_THROTTLE(1.0, "planner_node: rejecting a " << why);
    rejectRequest(PlanStatus::WRONG_FRAME, why, "goal", start, goal);
    return;
  }
  if (!have_map_) {
    ROS_WARN_THROTTLE(1.0, "planner_node: no map yet: ignoring the goal");
    rejectRequest(PlanStatus::NO_MAP, "no map yet", "goal", start, goal);
    return;
  }
  if (!robotPosition(&start, &why)) {
    ROS_WARN_STREAM_THROTTLE(1.0, "planner_node: " << why << ": ignoring the goal");
    rejectRequest(PlanStatus::NO_ROBOT_POSE, why, "goal", start, goal);
    return;
  }
  const PlanResult r = runPlan(start, goal, "goal", 0.0);
  have_goal_ = r.found();
  goal_ = r.found() ? r.goal : goal;
  current_path_ = r.path;
  plan_pub_.publish(pathToMsg(r.path, opts_.map_frame, ros::Time::now()));
}

PlanStatus PlannerRos::answer(const geometry_msgs::PoseStamped& start_msg, const geometry_msgs::PoseStamped& goal_msg,
                              double tolerance, nav_msgs::Path* plan) {
  *plan = pathToMsg({}, opts_.map_frame, ros::Time::now());
  Point2 start{kNaN, kNaN}, goal{goal_msg.pose.position.x, goal_msg.pose.position.y};
  std::string why;
  if (!start_msg.header.frame_id.empty()) start = {start_msg.pose.position.x, start_msg.pose.position.y};
  if (!have_map_) {
    ROS_WARN_THROTTLE(1.0, "planner_node: plan_path called before a map arrived");
    return rejectRequest(PlanStatus::NO_MAP, "no map yet", "service", start, goal);
  }
  if (start_msg.header.frame_id.empty()) {
    if (!robotPosition(&start, &why)) {
      ROS_WARN_STREAM_THROTTLE(1.0, "planner_node: " << why << ": no plan");
      return rejectRequest(PlanStatus::NO_ROBOT_POSE, why, "service", start, goal);
    }
  } else if (!inMapFrame(start_msg, "start", &start, &why)) {
    ROS_WARN_STREAM_THROTTLE(1.0, "planner_node: rejecting a " << why);
    return rejectRequest(PlanStatus::WRONG_FRAME, why, "service", start, goal);
  }
  if (!inMapFrame(goal_msg, "goal", &goal, &why)) {
    ROS_WARN_STREAM_THROTTLE(1.0, "planner_node: rejecting a " << why);
    return rejectRequest(PlanStatus::WRONG_FRAME, why, "service", start, goal);
  }
  PlanStatus status;
  const PlanResult r = runPlan(start, goal, "service", tolerance, &status);
  *plan = pathToMsg(r.path, opts_.map_frame, ros::Time::now());
  return status;
}

bool PlannerRos::cancelGoalService(std_srvs::Trigger::Request&, std_srvs::Trigger::Response& res) {
  // An empty plan stops motion_controller_node whoever sent the path it follows (a goal here,
  // explore_node, forklift_node); the goal is forgotten, so map updates no longer replan it.
  char buf[160];
  if (have_goal_) {
    std::snprintf(buf, sizeof(buf), "cancelled the goal (%.2f, %.2f): path cleared", goal_.x, goal_.y);
  } else {
    std::snprintf(buf, sizeof(buf), "no goal of the planner's own: path cleared");
  }
  have_goal_ = false;
  current_path_.clear();
  plan_pub_.publish(pathToMsg({}, opts_.map_frame, ros::Time::now()));
  res.success = true;
  res.message = buf;
  ROS_INFO("planner_node: cancel_goal: %s", buf);
  return true;
}

bool PlannerRos::planPathService(mbot_msgs::PlanPath::Request& req, mbot_msgs::PlanPath::Response& res) {
  res.status = answer(req.start, req.goal, req.tolerance, &res.plan);
  return true;
}

bool PlannerRos::makePlanService(nav_msgs::GetPlan::Request& req, nav_msgs::GetPlan::Response& res) {
  answer(req.start, req.goal, req.tolerance, &res.plan);
  return true;
}

}  // namespace mbot_planner

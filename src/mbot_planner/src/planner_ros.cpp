#include "planner_ros.h"

#include <chrono>
#include <cmath>
#include <sstream>

#include <std_msgs/String.h>

#include "ros_glue.h"

namespace mbot_planner {

PlannerRos::PlannerRos(ros::NodeHandle nh, ros::NodeHandle pnh) : nh_(nh), pnh_(pnh), tf_listener_(tf_) {
  if (!readParameters()) return;
  grid_ = std::make_unique<ObstacleDistanceGrid>(opts_.grid);
  planner_ = std::make_unique<AStarPlanner>(opts_.astar);
  plan_pub_ = nh_.advertise<nav_msgs::Path>("plan", 1, true);
  status_pub_ = nh_.advertise<std_msgs::String>("plan_status", 10, true);
  if (opts_.publish_distance_grid) distance_pub_ = pnh_.advertise<nav_msgs::OccupancyGrid>("distance_grid", 1, true);
  map_sub_ = nh_.subscribe("map", 1, &PlannerRos::mapCallback, this);
  goal_sub_ = nh_.subscribe("move_base_simple/goal", 1, &PlannerRos::goalCallback, this);
  plan_srv_ = nh_.advertiseService("plan_path", &PlannerRos::planService, this);
  ok_ = true;
  ROS_INFO("planner_node: robot radius %.3f m + margin %.3f m, clearance cost below %.3f m (factor %.2f, exponent %.2f)",
           opts_.astar.robot_radius, opts_.astar.safety_margin, opts_.astar.max_distance_with_cost,
           opts_.astar.cost_factor, opts_.astar.cost_exponent);
}

bool PlannerRos::readParameters() {
  AStarOptions& a = opts_.astar;
  ObstacleDistanceGridOptions& g = opts_.grid;
  pnh_.param("robot_radius", a.robot_radius, a.robot_radius);
  pnh_.param("safety_margin", a.safety_margin, a.safety_margin);
  pnh_.param("max_distance_with_cost", a.max_distance_with_cost, a.max_distance_with_cost);
  pnh_.param("cost_factor", a.cost_factor, a.cost_factor);
  pnh_.param("cost_exponent", a.cost_exponent, a.cost_exponent);
  pnh_.param("max_expansions", a.max_expansions, a.max_expansions);
  a.max_time_s = 0.5;
  pnh_.param("max_planning_time", a.max_time_s, a.max_time_s);
  pnh_.param("max_start_adjust", a.max_start_adjust, a.max_start_adjust);
  pnh_.param("allow_goal_adjust", a.allow_goal_adjust, a.allow_goal_adjust);
  pnh_.param("max_goal_adjust", a.max_goal_adjust, a.max_goal_adjust);
  pnh_.param("simplify", a.simplify, a.simplify);
  pnh_.param("landmarks", a.landmarks, a.landmarks);
  pnh_.param("shortcut_clearance", a.shortcut_clearance, a.shortcut_clearance);
  pnh_.param("occupied_threshold", g.occupied_threshold, g.occupied_threshold);
  pnh_.param("unknown_is_obstacle", g.unknown_is_obstacle, g.unknown_is_obstacle);
  double cap = 1.0;
  pnh_.param("distance_cap", cap, cap);
  g.max_distance = cap == 0.0 ? std::numeric_limits<double>::infinity() : cap;
  pnh_.param("map_frame", opts_.map_frame, opts_.map_frame);
  pnh_.param("base_frame", opts_.base_frame, opts_.base_frame);
  pnh_.param("publish_distance_grid", opts_.publish_distance_grid, opts_.publish_distance_grid);
  pnh_.param("distance_grid_display_max", opts_.distance_grid_display_max, opts_.distance_grid_display_max);
  pnh_.param("tf_timeout", opts_.tf_timeout, opts_.tf_timeout);
  std::string why;
  if (!a.valid(&why)) {
    if (why.rfind("max_time_s", 0) == 0) why = "~max_planning_time must be >= 0 s (0 = unlimited)";
    ROS_FATAL_STREAM("planner_node: invalid parameter: ~" << why);
    return false;
  }
  if (!(cap >= 0.0) || !g.valid(&why)) {
    ROS_FATAL_STREAM("planner_node: invalid parameter: ~" << (cap >= 0.0 ? why : "distance_cap must be >= 0 m (0 = exact everywhere)"));
    return false;
  }
  if (g.max_distance < a.max_distance_with_cost || g.max_distance < a.shortcut_clearance ||
      g.max_distance < a.safeDistance()) {
    ROS_FATAL("planner_node: invalid parameter: ~distance_cap (%.3f m) must be 0 or >= max_distance_with_cost, "
              "shortcut_clearance and robot_radius + safety_margin", cap);
    return false;
  }
  if (!(opts_.distance_grid_display_max > 0.0)) {
    ROS_FATAL("planner_node: invalid parameter: ~distance_grid_display_max must be > 0 m");
    return false;
  }
  if (!(opts_.tf_timeout >= 0.0 && opts_.tf_timeout <= 10.0)) {
    ROS_FATAL("planner_node: invalid parameter: ~tf_timeout must be in [0, 10] s");
    return false;
  }
  if (opts_.map_frame.empty() || opts_.base_frame.empty()) {
    ROS_FATAL("planner_node: invalid parameter: ~map_frame and ~base_frame must not be empty");
    return false;
  }
  return true;
}

void PlannerRos::mapCallback(const nav_msgs::OccupancyGrid::ConstPtr& msg) {
  GridGeometry geom;
  std::string why;
  if (!gridGeometryFromMsg(*msg, &geom, &why)) {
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
  // Replan when the current path is no longer safe.
  if (!have_goal_ || current_path_.size() < 2) return;
  Point2 robot;
  if (!robotPosition(&robot)) return;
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

bool PlannerRos::robotPosition(Point2* p) {
  Pose2 pose;
  ros::Time stamp;
  if (!lookupPose(tf_, opts_.map_frame, opts_.base_frame, ros::Time(0), &pose, &stamp, ros::Duration(opts_.tf_timeout))) {
    return false;
  }
  p->x = pose.x;
  p->y = pose.y;
  return true;
}

bool PlannerRos::checkPose(const geometry_msgs::PoseStamped& pose, const char* what, Point2* p) {
  if (pose.header.frame_id != opts_.map_frame) {
    ROS_WARN_STREAM_THROTTLE(1.0, "planner_node: rejecting a " << what << " in frame '" << pose.header.frame_id
                                                              << "' (expected '" << opts_.map_frame << "')");
    return false;
  }
  p->x = pose.pose.position.x;
  p->y = pose.pose.position.y;
  return true;  // NaN / outside the map are typed failures of the planner
}

PlanResult PlannerRos::runPlan(const Point2& start, const Point2& goal, const std::string& source, double goal_tolerance) {
  const auto t0 = std::chrono::steady_clock::now();
  PlanResult r;
  if (goal_tolerance > 0.0 && std::isfinite(goal_tolerance)) {
    AStarOptions o = opts_.astar;
    o.allow_goal_adjust = true;
    o.max_goal_adjust = goal_tolerance;
    AStarPlanner p(o);
    r = p.plan(*grid_, start, goal);
  } else {
    r = planner_->plan(*grid_, start, goal);
  }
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
  publishStatus(source, r, ms);
  return r;
}

void PlannerRos::publishStatus(const std::string& source, const PlanResult& r, double time_ms) {
  std::ostringstream o;
  o.precision(6);
  o << "{\"source\": \"" << source << "\", \"found\": " << (r.found() ? "true" : "false") << ", \"error\": \""
    << planErrorName(r.error) << "\", \"waypoints\": " << r.path.size() << ", \"length_m\": " << r.length_m
    << ", \"min_clearance_m\": " << (r.found() ? r.min_clearance_m : 0.0) << ", \"expansions\": " << r.expansions
    << ", \"time_ms\": " << time_ms << ", \"start_adjusted\": " << (r.start_adjusted ? "true" : "false")
    << ", \"goal_adjusted\": " << (r.goal_adjusted ? "true" : "false") << ", \"message\": \"";
  for (char c : r.message) o << (c == '"' || c == '\\' ? '\'' : c);
  o << "\"}";
  std_msgs::String s;
  s.data = o.str();
  status_pub_.publish(s);
}

void PlannerRos::goalCallback(const geometry_msgs::PoseStamped::ConstPtr& msg) {
  Point2 goal, start;
  if (!checkPose(*msg, "goal", &goal)) return;
  if (!have_map_) {
    ROS_WARN_THROTTLE(1.0, "planner_node: no map yet: ignoring the goal");
    return;
  }
  if (!robotPosition(&start)) {
    ROS_WARN_THROTTLE(1.0, "planner_node: no robot pose (%s -> %s): ignoring the goal", opts_.map_frame.c_str(),
                      opts_.base_frame.c_str());
    return;
  }
  const PlanResult r = runPlan(start, goal, "goal", 0.0);
  have_goal_ = r.found();
  goal_ = r.found() ? r.goal : goal;
  current_path_ = r.path;
  plan_pub_.publish(pathToMsg(r.path, opts_.map_frame, ros::Time::now()));
}

bool PlannerRos::planService(nav_msgs::GetPlan::Request& req, nav_msgs::GetPlan::Response& res) {
  res.plan.header.frame_id = opts_.map_frame;
  res.plan.header.stamp = ros::Time::now();
  if (!have_map_) {
    ROS_WARN_THROTTLE(1.0, "planner_node: plan_path called before a map arrived");
    PlanResult r;
    r.error = PlanError::kStartOutsideMap;
    r.message = "no map yet";
    publishStatus("service", r, 0.0);
    return true;
  }
  Point2 start, goal;
  if (req.start.header.frame_id.empty()) {
    if (!robotPosition(&start)) return true;  // warned; empty plan
  } else if (!checkPose(req.start, "start", &start)) {
    return true;
  }
  if (!checkPose(req.goal, "goal", &goal)) return true;
  const PlanResult r = runPlan(start, goal, "service", req.tolerance);
  res.plan = pathToMsg(r.path, opts_.map_frame, ros::Time::now());
  return true;
}

}  // namespace mbot_planner

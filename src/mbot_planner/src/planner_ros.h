// planner_node glue: map -> ObstacleDistanceGrid, the plan_path (mbot_msgs/PlanPath),
// make_plan (nav_msgs/GetPlan) and cancel_goal (std_srvs/Trigger) services,
// move_base_simple/goal, plan publication, the typed plan_status and replanning when the map
// makes the current path unsafe.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <geometry_msgs/PoseStamped.h>
#include <mbot_msgs/PlanPath.h>
#include <mbot_msgs/PlanStatus.h>
#include <nav_msgs/GetPlan.h>
#include <nav_msgs/OccupancyGrid.h>
#include <nav_msgs/Path.h>
#include <ros/ros.h>
#include <std_srvs/Trigger.h>
#include <tf2_ros/transform_listener.h>

#include "mbot_common/ros/tf_lookup.h"
#include "mbot_common/ros/node_diagnostics.h"
#include "mbot_planner/astar_planner.h"
#include "mbot_planner/obstacle_distance_grid.h"
#include "planner_node_options.h"

namespace mbot_planner {

class PlannerRos {
 public:
  PlannerRos(ros::NodeHandle nh, ros::NodeHandle pnh);
  /// False when a parameter was invalid (already logged with ROS_FATAL).
  bool ok() const { return ok_; }

 private:
  void mapCallback(const nav_msgs::OccupancyGrid::ConstPtr& msg);
  void goalCallback(const geometry_msgs::PoseStamped::ConstPtr& msg);
  bool planPathService(mbot_msgs::PlanPath::Request& req, mbot_msgs::PlanPath::Response& res);
  bool makePlanService(nav_msgs::GetPlan::Request& req, nav_msgs::GetPlan::Response& res);
  /// cancel_goal: forgets the goal and publishes an empty plan (the follower stops).
  bool cancelGoalService(std_srvs::Trigger::Request& req, std_srvs::Trigger::Response& res);
  /// Both services: plans from `start` (an empty frame: the robot's pose) to `goal`; the plan is
  /// empty on failure; the status is published and returned.
  mbot_msgs::PlanStatus answer(const geometry_msgs::PoseStamped& start, const geometry_msgs::PoseStamped& goal,
                               double tolerance, nav_msgs::Path* plan);
  /// Plans and publishes the status; the path is empty on failure.
  PlanResult runPlan(const Point2& start, const Point2& goal, const std::string& source, double goal_tolerance,
                     mbot_msgs::PlanStatus* status = nullptr);
  /// A request the node cannot plan: warns, publishes and returns the status.
  mbot_msgs::PlanStatus rejectRequest(uint8_t error, const std::string& message, const std::string& source,
                                      const Point2& start, const Point2& goal);
  /// Publishes a plan status and counts it for the diagnostics.
  void publishStatus(const mbot_msgs::PlanStatus& s);
  /// diagnostics: map, plans found / failed, the last plan's outcome and time.
  void diagnostics(diagnostic_updater::DiagnosticStatusWrapper& st);
  /// The robot's position from tf; false with the reason.
  bool robotPosition(Point2* p, std::string* why);
  /// The position of a pose in map_frame; false (with the reason) in another frame.
  bool inMapFrame(const geometry_msgs::PoseStamped& pose, const char* what, Point2* p, std::string* why) const;

  ros::NodeHandle nh_, pnh_;
  bool ok_ = false;
  PlannerNodeOptions opts_;
  std::unique_ptr<ObstacleDistanceGrid> grid_;
  std::unique_ptr<AStarPlanner> planner_;
  std::vector<int8_t> map_values_;
  bool have_map_ = false;
  bool have_goal_ = false;
  Point2 goal_;
  std::vector<Point2> current_path_;
  tf2_ros::Buffer tf_;
  tf2_ros::TransformListener tf_listener_;
  mbot_common::TfPoseLookup tf_lookup_;
  ros::Subscriber map_sub_, goal_sub_;
  ros::Publisher plan_pub_, status_pub_, distance_pub_, inflated_pub_;
  ros::ServiceServer plan_srv_, make_plan_srv_, cancel_srv_;
  mbot_common::NodeDiagnostics diagnostics_;
  size_t plans_found_ = 0, plans_failed_ = 0;
  bool have_status_ = false;
  mbot_msgs::PlanStatus last_status_;
};

}  // namespace mbot_planner

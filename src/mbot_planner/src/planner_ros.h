// planner_node glue: map -> ObstacleDistanceGrid, plan_path service, move_base_simple/goal,
// plan publication and replanning when the map makes the current path unsafe.
#pragma once

#include <memory>
#include <string>

#include <geometry_msgs/PoseStamped.h>
#include <nav_msgs/GetPlan.h>
#include <nav_msgs/OccupancyGrid.h>
#include <ros/ros.h>
#include <tf2_ros/transform_listener.h>

#include "mbot_planner/astar_planner.h"
#include "mbot_planner/obstacle_distance_grid.h"

namespace mbot_planner {

struct PlannerNodeOptions {
  AStarOptions astar;
  ObstacleDistanceGridOptions grid;
  std::string map_frame = "map";
  std::string base_frame = "base_link";
  bool publish_distance_grid = true;
  double distance_grid_display_max = 0.5;  ///< [m]
  double tf_timeout = 0.5;                 ///< [s] wait for the robot pose this long
};

class PlannerRos {
 public:
  PlannerRos(ros::NodeHandle nh, ros::NodeHandle pnh);
  /// False when a parameter was invalid (already logged with ROS_FATAL).
  bool ok() const { return ok_; }

 private:
  bool readParameters();
  void mapCallback(const nav_msgs::OccupancyGrid::ConstPtr& msg);
  void goalCallback(const geometry_msgs::PoseStamped::ConstPtr& msg);
  bool planService(nav_msgs::GetPlan::Request& req, nav_msgs::GetPlan::Response& res);
  /// Plans and publishes the status; the path is empty on failure.
  PlanResult runPlan(const Point2& start, const Point2& goal, const std::string& source, double goal_tolerance);
  bool robotPosition(Point2* p);
  bool checkPose(const geometry_msgs::PoseStamped& pose, const char* what, Point2* p);
  void publishStatus(const std::string& source, const PlanResult& r, double time_ms);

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
  ros::Subscriber map_sub_, goal_sub_;
  ros::Publisher plan_pub_, status_pub_, distance_pub_;
  ros::ServiceServer plan_srv_;
};

}  // namespace mbot_planner

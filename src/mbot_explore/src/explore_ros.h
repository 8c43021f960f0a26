// explore_node's ROS glue: map, tf and localization in; plans through planner_node's plan_path,
// the chosen path out on `plan` (for motion_controller_node), status and markers out.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <mbot_msgs/LocalizationStatus.h>
#include <nav_msgs/OccupancyGrid.h>
#include <nav_msgs/Path.h>
#include <ros/ros.h>
#include <std_srvs/Trigger.h>
#include <tf2_ros/transform_listener.h>

#include "explore_node_options.h"
#include "mbot_common/ros/tf_lookup.h"
#include "mbot_common/ros/node_diagnostics.h"
#include "mbot_explore/explorer.h"
#include "mbot_explore/frontier_finder.h"
#include "mbot_explore/frontier_goals.h"
#include "mbot_explore/staging.h"
#include "mbot_explore/target_selector.h"
#include "mbot_planner/astar_planner.h"
#include "mbot_planner/obstacle_distance_grid.h"

namespace mbot_explore {

class ExploreRos {
 public:
  ExploreRos(ros::NodeHandle nh, ros::NodeHandle pnh);
  bool ok() const { return ok_; }

 private:
  void mapCallback(const nav_msgs::OccupancyGrid::ConstPtr& msg);
  void localizationCallback(const mbot_msgs::LocalizationStatus::ConstPtr& msg);
  bool startService(std_srvs::Trigger::Request& req, std_srvs::Trigger::Response& res);
  bool stopService(std_srvs::Trigger::Request& req, std_srvs::Trigger::Response& res);
  void tick(const ros::TimerEvent&);
  void statusTick(const ros::TimerEvent&);

  bool startExploring(std::string* why);
  /// Plans to (x, y) through plan_path; publishes the path on `plan` when found.
  bool planTo(double x, double y, std::string* why);
  void stopDriving();
  void exploreStep(double now, const mbot_common::Pose2D& pose, ExplorerInputs* in);
  void homeStep(double now, const mbot_common::Pose2D& pose, ExplorerInputs* in);
  /// Recovery (back up, turn in place): true while it drives.
  bool recoveryStep(double now, const mbot_common::Pose2D& pose);
  bool pathUnsafe() const;
  /// Goals the cost field does not reach become staged candidates (staging.h) where possible.
  void stageUnreachable(const mbot_planner::CostField& field, const mbot_common::Pose2D& pose);
  void onStateChange(double now);
  void publishStatus();
  /// diagnostics: the state and its reason, frontiers, explored area, distance, time.
  void diagnostics(diagnostic_updater::DiagnosticStatusWrapper& st);
  void publishMarkers();
  void saveMap();

  ros::NodeHandle nh_, pnh_;
  ExploreNodeOptions opts_;
  bool ok_ = false;
  tf2_ros::Buffer tf_;
  tf2_ros::TransformListener tf_listener_;
  mbot_common::TfPoseLookup tf_lookup_;
  ros::Subscriber map_sub_, loc_sub_;
  ros::Publisher status_pub_, plan_pub_, cmd_pub_, marker_pub_;
  mbot_common::NodeDiagnostics diagnostics_;
  ros::ServiceServer start_srv_, stop_srv_;
  ros::ServiceClient plan_client_;
  ros::Timer timer_, status_timer_;

  // Map state.
  nav_msgs::OccupancyGrid::ConstPtr map_msg_;
  std::vector<int8_t> values_;
  bool have_map_ = false;
  std::unique_ptr<mbot_planner::ObstacleDistanceGrid> grid_;
  /// Occupied cells only (unknown is not an obstacle): the clearance of staging's relaxed paths;
  /// null when staging is off or the planner's grid already ignores unknown cells.
  std::unique_ptr<mbot_planner::ObstacleDistanceGrid> relaxed_grid_;
  std::unique_ptr<StagingSearch> staging_;
  std::unique_ptr<mbot_planner::AStarPlanner> planner_;
  std::unique_ptr<FrontierFinder> finder_;
  std::unique_ptr<FrontierGoalFinder> goal_finder_;
  UnknownAreaCounter gain_;  ///< only kept with gain_rays 0 (the disc count); else the gain is ray-cast
  bool discGain() const { return opts_.goals.gain_rays == 0; }
  size_t known_cells_ = 0;
  std::vector<FrontierGoal> goals_;

  // Exploration state.
  std::unique_ptr<TargetSelector> selector_;
  std::unique_ptr<Explorer> explorer_;
  bool autostart_pending_ = false;
  bool localization_lost_ = false;
  std::vector<mbot_planner::Point2> path_;  ///< the path being driven (empty: none)
  bool need_replan_ = false;
  bool service_missing_ = false;  ///< the last plan failed because plan_path is not there
  double last_home_plan_ = -1e9;
  bool home_planned_ = false;
  mbot_common::Pose2D home_anchor_;  ///< where the robot was when it last moved stuck_distance home
  double home_anchor_at_ = -1.0;
  // Recovery.
  enum class Recovery { kNone, kBackUp, kTurn };
  Recovery recovery_ = Recovery::kNone;
  double recovery_started_ = 0.0;
  double start_blocked_since_ = -1.0;
  double exhausted_since_ = -1.0;  ///< since when no target is left  ///< since when no cost field can start at the robot
  double recovery_for_target_ = -1.0;  ///< chosen_at of the target the recovery was done for
  bool looked_around_ = false;  ///< the one turn in place before "boxed in" was done
  mbot_common::Pose2D recovery_start_pose_;
  ExploreState last_state_ = ExploreState::kIdle;
};

}  // namespace mbot_explore

// mapping_node: builds the occupancy grid from `scan` and a pose source (tf map -> base_link,
// or a nav_msgs/Odometry topic such as ground_truth/odom), publishes `map`, offers `save_map`.
#pragma once

#include <nav_msgs/OccupancyGrid.h>
#include <nav_msgs/Odometry.h>
#include <ros/ros.h>
#include <sensor_msgs/LaserScan.h>
#include <std_srvs/Trigger.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>

#include <deque>
#include <memory>
#include <string>

#include "mbot_mapping/mapper.h"
#include "mbot_mapping/occupancy_grid.h"
#include "mbot_mapping/pose.h"

namespace mbot_mapping {

struct MappingNodeOptions {
  MapperOptions mapper;
  std::string pose_source = "tf";                 ///< "tf" (map_frame -> base_frame) or "topic"
  std::string pose_topic = "ground_truth/odom";   ///< nav_msgs/Odometry, when pose_source = topic
  std::string map_frame = "map";
  std::string base_frame = "base_link";
  double publish_rate = 1.0;       ///< map publications per second [Hz], (0, 100]
  double pose_wait = 0.5;          ///< how long a scan may wait for poses covering it [s], [0, 10]
  double pose_tolerance = 0.05;    ///< pose data may end this much before a beam [s], [0, 1]
  OccupancyValueOptions values;    ///< published values: trinary or probability scale
  std::string save_path = "mbot_map.yaml";  ///< where save_map writes (.yaml or .map); read at each call
};

/// Fills `o` from private parameters; false with the parameter and its allowed range in `why`.
bool readMappingParameters(const ros::NodeHandle& pnh, MappingNodeOptions* o, std::string* why);

class MappingNode {
 public:
  MappingNode(const ros::NodeHandle& nh, const ros::NodeHandle& pnh);
  bool init();

 private:
  void onScan(const sensor_msgs::LaserScanConstPtr& msg);
  void onPose(const nav_msgs::OdometryConstPtr& msg);
  void processPending();
  bool poseAt(const ros::Time& t, Pose2D* p);
  bool laserPose(const std::string& frame, Pose2D* p);
  void publishMap();
  bool onSave(std_srvs::Trigger::Request& req, std_srvs::Trigger::Response& res);

  ros::NodeHandle nh_, pnh_;
  MappingNodeOptions opts_;
  std::unique_ptr<Mapper> mapper_;
  tf2_ros::Buffer tf_buffer_;
  std::unique_ptr<tf2_ros::TransformListener> tf_listener_;
  PoseHistory history_{30.0};
  std::deque<sensor_msgs::LaserScanConstPtr> pending_;
  std::string laser_frame_;
  Pose2D base_to_laser_;
  bool have_laser_ = false;
  ros::Subscriber scan_sub_, pose_sub_;
  ros::Publisher map_pub_;
  ros::ServiceServer save_srv_;
  ros::Timer publish_timer_, pending_timer_;
  size_t dropped_ = 0;
};

}  // namespace mbot_mapping

#include "slam_ros.h"

#include <geometry_msgs/PoseArray.h>
#include <geometry_msgs/PoseWithCovarianceStamped.h>
#include <geometry_msgs/TransformStamped.h>
#include <nav_msgs/OccupancyGrid.h>
#include <tf2/exceptions.h>

#include <cmath>

#include "mbot_mapping/map_io.h"
#include "msg_conversion.h"
#include "slam_params.h"

namespace mbot_localization {

namespace {
std::string strip(const std::string& f) { return !f.empty() && f[0] == '/' ? f.substr(1) : f; }
}  // namespace

SlamNode::SlamNode(ros::NodeHandle nh, ros::NodeHandle pnh) : nh_(nh), pnh_(pnh) {
  auto get = [this](const std::string& name, auto* v) { pnh_.param(name, *v, *v); };
  std::string why;
  slam_opts_ = defaultSlamOptions();
  if (!readSlamNodeOptions(get, &opts_, &why) || !readSlamOptions(get, &slam_opts_, &why)) {
    ROS_FATAL("slam_node: invalid parameter: ~%s", why.c_str());
    ros::shutdown();
    return;
  }
  slam_ = std::make_unique<Slam>(slam_opts_);
  if (slam_opts_.mode == SlamMode::kLocalizationOnly) {
    if (opts_.map_file.empty()) {
      ROS_FATAL("slam_node: ~mode localization_only needs ~map_file");
      ros::shutdown();
      return;
    }
    try {
      slam_->setMap(mbot_mapping::loadAnyMap(opts_.map_file));
    } catch (const std::exception& e) {
      ROS_FATAL("slam_node: ~map_file '%s' cannot be loaded: %s", opts_.map_file.c_str(), e.what());
      ros::shutdown();
      return;
    }
  } else if (slam_opts_.mode == SlamMode::kMappingOnly) {
    ROS_INFO("slam_node: mapping only: poses from tf %s -> %s", opts_.global_frame.c_str(), opts_.base_frame.c_str());
  }
  tf_listener_ = std::make_unique<tf2_ros::TransformListener>(tf_buffer_);
  map_pub_ = nh_.advertise<nav_msgs::OccupancyGrid>("map", 1, true);
  pose_pub_ = nh_.advertise<geometry_msgs::PoseWithCovarianceStamped>("pose", 10);
  cloud_pub_ = nh_.advertise<geometry_msgs::PoseArray>("particlecloud", 2);
  scan_sub_ = nh_.subscribe("scan", 5, &SlamNode::scanCallback, this);
  save_srv_ = nh_.advertiseService("save_map", &SlamNode::onSave, this);
  map_timer_ = nh_.createTimer(ros::Duration(1.0 / opts_.map_publish_rate), &SlamNode::publishMap, this);
  pending_timer_ = nh_.createTimer(ros::Duration(0.01), [this](const ros::TimerEvent&) { processPending(); });
  ROS_INFO("slam_node: mode %s, %s model, %d particles, refine %s", slamModeName(slam_opts_.mode),
           sensorModelTypeName(slam_opts_.filter.sensor.type), slam_opts_.filter.num_particles, slam_opts_.refine ? "on" : "off");
  ok_ = true;
}

bool SlamNode::lookupPose(const std::string& target, const std::string& source, const ros::Time& t, double timeout,
                           mbot_mapping::Pose2D* p) {
  return lookupPose2D(tf_buffer_, target, source, t, timeout, "slam_node", p);
}

void SlamNode::scanCallback(const sensor_msgs::LaserScan::ConstPtr& msg) {
  if (!last_scan_stamp_.isZero() && msg->header.stamp + ros::Duration(opts_.time_jump_tolerance) < last_scan_stamp_) {
    ROS_WARN("slam_node: time jumped back from %.3f to %.3f (bag loop?): clearing the map, filter and tf buffer",
             last_scan_stamp_.toSec(), msg->header.stamp.toSec());
    tf_buffer_.clear();
    slam_->reset();
    pending_.clear();
    ++map_version_;
  }
  last_scan_stamp_ = msg->header.stamp;
  if (msg->ranges.empty() || !std::isfinite(msg->angle_min) || !std::isfinite(msg->angle_increment) ||
      !std::isfinite(msg->time_increment) || !(msg->range_max > 0.0f)) {
    ROS_WARN_THROTTLE(5.0, "slam_node: empty scan or non-finite angle / time / range fields: dropped");
    return;
  }
  // Odometry usually arrives after the scan (and a scan's last beam is up to scan_time later
  // than its stamp): queue it instead of blocking the callback.
  if (pending_.size() >= 20) {
    ROS_WARN_THROTTLE(5.0, "slam_node: 20 scans wait for odometry %s -> %s: dropping the oldest", opts_.odom_frame.c_str(),
                      opts_.base_frame.c_str());
    pending_.pop_front();
  }
  pending_.push_back(msg);
  processPending();
}

void SlamNode::processPending() {
  while (!pending_.empty()) {
    const sensor_msgs::LaserScan::ConstPtr msg = pending_.front();
    const double span = msg->ranges.size() > 1 ? std::max(0.0, static_cast<double>(msg->time_increment) * (msg->ranges.size() - 1)) : 0.0;
    const ros::Time end = msg->header.stamp + ros::Duration(span);
    mbot_mapping::Pose2D o0, o1;
    std::string err;
    if (tf_buffer_.canTransform(opts_.odom_frame, opts_.base_frame, end, ros::Duration(0.0), &err) &&
        lookupPose(opts_.odom_frame, opts_.base_frame, msg->header.stamp, 0.0, &o0) &&
        lookupPose(opts_.odom_frame, opts_.base_frame, end, 0.0, &o1)) {
      pending_.pop_front();
      processScan(*msg, o0, o1);
      continue;
    }
    if (ros::Time::now() - end <= ros::Duration(opts_.tf_timeout)) return;  // wait for it
    // Waited long enough: say what is missing (lookupPose warns, throttled) and drop it.
    ROS_WARN_THROTTLE(5.0, "slam_node: no odometry %s -> %s at the scan's first and last beam (%.3f .. %.3f) within "
                      "tf_timeout %.2f s: scan dropped", opts_.odom_frame.c_str(), opts_.base_frame.c_str(),
                      msg->header.stamp.toSec(), end.toSec(), opts_.tf_timeout);
    pending_.pop_front();
  }
}

void SlamNode::processScan(const sensor_msgs::LaserScan& m, const mbot_mapping::Pose2D& o0, const mbot_mapping::Pose2D& o1) {
  const sensor_msgs::LaserScan* msg = &m;
  const std::string laser = strip(msg->header.frame_id);
  auto it = laser_poses_.find(laser);
  if (it == laser_poses_.end()) {
    mbot_mapping::Pose2D p;
    if (!lookupPose(opts_.base_frame, laser, ros::Time(0), 0.0, &p)) return;
    it = laser_poses_.emplace(laser, p).first;
  }
  const mbot_mapping::LaserScanData scan = mbot_mapping::fromRos(*msg);
  const ros::Time end = msg->header.stamp + ros::Duration(std::max(0.0, scan.endTime() - scan.stamp));
  mbot_mapping::Pose2D g0, g1;
  const bool given = slam_opts_.mode == SlamMode::kMappingOnly;
  if (given) {
    if (!lookupPose(opts_.global_frame, opts_.base_frame, msg->header.stamp, opts_.tf_timeout, &g0)) return;
    if (!lookupPose(opts_.global_frame, opts_.base_frame, end, opts_.tf_timeout, &g1)) g1 = g0;
  }
  SlamStep st;
  try {
    st = slam_->addScan(scan, o0, o1, it->second, given ? &g0 : nullptr, given ? &g1 : nullptr);
  } catch (const std::exception& e) {
    ROS_WARN_THROTTLE(5.0, "slam_node: scan not used: %s", e.what());
    return;
  }
  if (st.inserted) ++map_version_;
  if (st.loop_closed) {
    ROS_INFO_THROTTLE(5.0, "slam_node: loop closure (%zu accepted of %zu tried, %zu undone; %zu graph nodes)",
                      slam_->loopClosures(), slam_->loopAttempts(), slam_->loopsRejected(), slam_->poseGraph().size());
  }
  if (!std::isfinite(st.pose.x) || !std::isfinite(st.pose.y) || !std::isfinite(st.pose.theta)) return;
  if (!given) {
    geometry_msgs::TransformStamped t;
    t.header.stamp = msg->header.stamp + ros::Duration(opts_.transform_tolerance);
    t.header.frame_id = opts_.global_frame;
    t.child_frame_id = opts_.odom_frame;
    t.transform = transformToRos(slam_->mapToOdom());
    tf_broadcaster_.sendTransform(t);
  }
  geometry_msgs::PoseWithCovarianceStamped p;
  p.header.stamp = msg->header.stamp;
  p.header.frame_id = opts_.global_frame;
  p.pose.pose = poseToRos(st.pose);
  const auto& cov = slam_->filter().estimate().covariance;
  const int idx[3] = {0, 1, 5};
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) p.pose.covariance[idx[r] * 6 + idx[c]] = given ? 0.0 : cov[r * 3 + c];
  pose_pub_.publish(p);
  if (!given && cloud_pub_.getNumSubscribers() > 0) {
    geometry_msgs::PoseArray a;
    a.header = p.header;
    for (const Particle& q : slam_->filter().particles()) a.poses.push_back(poseToRos(q.pose()));
    cloud_pub_.publish(a);
  }
}

void SlamNode::publishMap(const ros::TimerEvent&) {
  if (map_version_ == published_version_) return;
  published_version_ = map_version_;
  const auto& grid = slam_opts_.mode == SlamMode::kLocalizationOnly ? slam_->localizationMap() : slam_->grid();
  const mbot_mapping::OccupancyMap m = mbot_mapping::toOccupancyMap(grid);
  nav_msgs::OccupancyGrid msg;
  msg.header.stamp = ros::Time::now();
  msg.header.frame_id = opts_.global_frame;
  msg.info.map_load_time = msg.header.stamp;
  msg.info.resolution = static_cast<float>(m.resolution);
  msg.info.width = static_cast<uint32_t>(m.width);
  msg.info.height = static_cast<uint32_t>(m.height);
  msg.info.origin.position.x = m.origin_x;
  msg.info.origin.position.y = m.origin_y;
  msg.info.origin.orientation.w = 1.0;
  msg.data = m.data;
  map_pub_.publish(msg);
}

bool SlamNode::onSave(std_srvs::Trigger::Request&, std_srvs::Trigger::Response& res) {
  std::string path = opts_.save_path;
  pnh_.getParam("save_path", path);
  try {
    mbot_mapping::saveAnyMap(slam_opts_.mode == SlamMode::kLocalizationOnly ? slam_->localizationMap() : slam_->grid(), path);
    res.success = true;
    res.message = "saved the map of " + std::to_string(slam_->inserted()) + " scans to " + path;
    ROS_INFO("slam_node: %s", res.message.c_str());
  } catch (const std::exception& e) {
    res.success = false;
    res.message = e.what();
    ROS_ERROR("slam_node: save_map failed: %s", e.what());
  }
  return true;
}

}  // namespace mbot_localization

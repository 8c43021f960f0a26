#include "mcl_ros.h"

#include <geometry_msgs/PoseArray.h>
#include <geometry_msgs/TransformStamped.h>
#include <std_msgs/String.h>
#include <tf2/exceptions.h>

#include <cmath>

#include "filter_params.h"
#include "mbot_mapping/map_io.h"
#include "msg_conversion.h"

namespace mbot_localization {

namespace {
std::string strip(const std::string& f) { return !f.empty() && f[0] == '/' ? f.substr(1) : f; }
}  // namespace


MclNode::MclNode(ros::NodeHandle nh, ros::NodeHandle pnh) : nh_(nh), pnh_(pnh) {
  if (!readParameters()) {
    ros::shutdown();
    return;
  }
  pf_ = std::make_unique<ParticleFilter>(filter_opts_);
  tf_listener_ = std::make_unique<tf2_ros::TransformListener>(tf_buffer_);
  pose_pub_ = nh_.advertise<geometry_msgs::PoseWithCovarianceStamped>("pose", 10);
  cloud_pub_ = nh_.advertise<geometry_msgs::PoseArray>("particlecloud", 2);
  status_pub_ = nh_.advertise<std_msgs::String>("localization_status", 10, true);
  if (!opts_.map_file.empty()) {
    try {
      pf_->setMap(mbot_mapping::loadAnyMap(opts_.map_file));
      have_map_ = true;
      ROS_INFO("mcl_node: map %s (%zu free cells)", opts_.map_file.c_str(), pf_->freeCells());
    } catch (const std::exception& e) {
      ROS_FATAL("mcl_node: ~map_file '%s' cannot be loaded: %s", opts_.map_file.c_str(), e.what());
      ros::shutdown();
      return;
    }
    startFilter();
  } else {
    map_sub_ = nh_.subscribe("map", 1, &MclNode::mapCallback, this);
    ROS_INFO("mcl_node: waiting for a map on %s", map_sub_.getTopic().c_str());
  }
  scan_sub_ = nh_.subscribe("scan", 5, &MclNode::scanCallback, this);
  initial_sub_ = nh_.subscribe("initialpose", 2, &MclNode::initialPoseCallback, this);
  global_srv_ = nh_.advertiseService("global_localization", &MclNode::globalLocalization, this);
  publishStatus(true);
  ok_ = true;
}

bool MclNode::readParameters() {
  auto get = [this](const std::string& name, auto* v) { pnh_.param(name, *v, *v); };
  std::string why;
  if (!readMclNodeOptions(get, &opts_, &why)) {
    ROS_FATAL("mcl_node: invalid parameter: ~%s", why.c_str());
    return false;
  }
  if (!readFilterOptions(get, &filter_opts_, &why)) {
    ROS_FATAL("mcl_node: invalid parameter: ~%s", why.c_str());
    return false;
  }
  return true;
}

void MclNode::startFilter() {
  if (opts_.use_initial_pose) {
    pf_->initialize({opts_.initial_pose_x, opts_.initial_pose_y, opts_.initial_pose_a}, opts_.initial_std_xy,
                    opts_.initial_std_theta);
    ROS_INFO("mcl_node: %zu particles around (%.3f, %.3f, %.3f)", pf_->particles().size(), opts_.initial_pose_x,
             opts_.initial_pose_y, opts_.initial_pose_a);
  } else if (pf_->initializeGlobal()) {
    ROS_INFO("mcl_node: global localization with %zu particles over %zu free cells", pf_->particles().size(), pf_->freeCells());
  } else {
    ROS_WARN("mcl_node: the map has no free cell: cannot start global localization");
  }
  have_map_to_odom_ = false;
  publishStatus(true);
}

void MclNode::mapCallback(const nav_msgs::OccupancyGrid::ConstPtr& msg) {
  if (strip(msg->header.frame_id) != opts_.global_frame && !msg->header.frame_id.empty()) {
    ROS_WARN_THROTTLE(5.0, "mcl_node: map in frame '%s', expected '%s': ignored", msg->header.frame_id.c_str(),
                      opts_.global_frame.c_str());
    return;
  }
  try {
    const bool first = !have_map_;
    pf_->setMap(gridFromRos(*msg));
    have_map_ = true;
    ROS_INFO("mcl_node: map %u x %u at %.3f m (%zu free cells)", msg->info.width, msg->info.height, msg->info.resolution,
             pf_->freeCells());
    if (first || !pf_->initialized()) startFilter();
  } catch (const std::exception& e) {
    ROS_WARN_THROTTLE(5.0, "mcl_node: bad map message: %s", e.what());
  }
}

bool MclNode::lookupPose(const std::string& target, const std::string& source, const ros::Time& t, double timeout,
                          mbot_mapping::Pose2D* p) {
  return lookupPose2D(tf_buffer_, target, source, t, timeout, "mcl_node", p);
}

void MclNode::scanCallback(const sensor_msgs::LaserScan::ConstPtr& msg) {
  if (!last_scan_stamp_.isZero() && msg->header.stamp + ros::Duration(opts_.time_jump_tolerance) < last_scan_stamp_) {
    ROS_WARN("mcl_node: time jumped back from %.3f to %.3f (bag loop?): resetting the filter and tf buffer",
             last_scan_stamp_.toSec(), msg->header.stamp.toSec());
    tf_buffer_.clear();
    pf_->reset();
    last_scan_stamp_ = msg->header.stamp;
    if (have_map_) startFilter();
    return;
  }
  last_scan_stamp_ = msg->header.stamp;
  if (!have_map_) {
    ROS_WARN_THROTTLE(5.0, "mcl_node: no map yet (waiting on %s): scan dropped",
                      map_sub_ ? map_sub_.getTopic().c_str() : "~map_file");
    return;
  }
  if (!pf_->initialized()) {
    ROS_WARN_THROTTLE(5.0, "mcl_node: filter not initialized (no initial pose): scan dropped");
    return;
  }
  if (msg->ranges.empty()) {
    ROS_WARN_THROTTLE(5.0, "mcl_node: empty scan (0 beams) dropped");
    return;
  }
  if (!std::isfinite(msg->angle_min) || !std::isfinite(msg->angle_increment) || !std::isfinite(msg->time_increment) ||
      !std::isfinite(msg->range_min) || !std::isfinite(msg->range_max) || msg->range_max <= 0.0f) {
    ROS_WARN_THROTTLE(5.0, "mcl_node: scan with non-finite angles, time increment or range limits dropped");
    return;
  }
  const std::string laser = strip(msg->header.frame_id);
  auto it = laser_poses_.find(laser);
  if (it == laser_poses_.end()) {
    mbot_mapping::Pose2D p;
    if (!lookupPose(opts_.base_frame, laser, ros::Time(0), 0.0, &p)) return;
    it = laser_poses_.emplace(laser, p).first;
  }
  const mbot_mapping::LaserScanData scan = mbot_mapping::fromRos(*msg);
  mbot_mapping::Pose2D o0, o1;
  if (!lookupPose(opts_.odom_frame, opts_.base_frame, msg->header.stamp, opts_.tf_timeout, &o0)) return;
  const ros::Time end = msg->header.stamp + ros::Duration(std::max(0.0, scan.endTime() - scan.stamp));
  if (!lookupPose(opts_.odom_frame, opts_.base_frame, end, opts_.tf_timeout, &o1)) o1 = o0;
  UpdateResult r;
  try {
    r = pf_->update(scan, o0, o1, it->second);
  } catch (const std::exception& e) {
    ROS_WARN_THROTTLE(5.0, "mcl_node: update failed: %s", e.what());
    return;
  }
  have_map_to_odom_ = true;
  if (r.updated) ++updates_;
  if (r.injected > 0) ROS_DEBUG("mcl_node: injected %zu random particles", r.injected);
  publish(msg->header.stamp, r.updated && updates_ % opts_.cloud_every == 0);
  publishStatus(false);
}

void MclNode::publish(const ros::Time& stamp, bool cloud) {
  const mbot_mapping::Pose2D m2o = pf_->mapToOdom();
  if (!std::isfinite(m2o.x) || !std::isfinite(m2o.y) || !std::isfinite(m2o.theta)) {
    ROS_WARN_THROTTLE(5.0, "mcl_node: non-finite estimate not published");
    return;
  }
  geometry_msgs::TransformStamped t;
  t.header.stamp = stamp + ros::Duration(opts_.transform_tolerance);
  t.header.frame_id = opts_.global_frame;
  t.child_frame_id = opts_.odom_frame;
  t.transform = transformToRos(m2o);
  tf_broadcaster_.sendTransform(t);

  const PoseEstimate& e = pf_->estimate();
  geometry_msgs::PoseWithCovarianceStamped p;
  p.header.stamp = stamp;
  p.header.frame_id = opts_.global_frame;
  p.pose.pose = poseToRos(e.pose);
  const int idx[3] = {0, 1, 5};  // x, y, yaw in the 6x6 covariance
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) p.pose.covariance[idx[r] * 6 + idx[c]] = e.covariance[r * 3 + c];
  pose_pub_.publish(p);
  if (cloud && cloud_pub_.getNumSubscribers() > 0) {
    geometry_msgs::PoseArray a;
    a.header = p.header;
    a.poses.reserve(pf_->particles().size());
    for (const Particle& q : pf_->particles()) a.poses.push_back(poseToRos(q.pose()));
    cloud_pub_.publish(a);
  }
}

void MclNode::publishStatus(bool force) {
  const LocalizationStatus s = pf_ ? pf_->status() : LocalizationStatus::kUninitialized;
  if (!force && status_published_ && s == last_status_) return;
  if (status_published_ && s != last_status_) {
    if (s == LocalizationStatus::kLost) {
      ROS_WARN("mcl_node: %s -> %s", statusName(last_status_), statusName(s));
    } else {
      ROS_INFO("mcl_node: %s -> %s", statusName(last_status_), statusName(s));
    }
  }
  std_msgs::String m;
  m.data = statusName(s);
  status_pub_.publish(m);
  last_status_ = s;
  status_published_ = true;
}

void MclNode::initialPoseCallback(const geometry_msgs::PoseWithCovarianceStamped::ConstPtr& msg) {
  if (strip(msg->header.frame_id) != opts_.global_frame) {
    ROS_WARN("mcl_node: initialpose in frame '%s', expected '%s': ignored", msg->header.frame_id.c_str(),
             opts_.global_frame.c_str());
    return;
  }
  const mbot_mapping::Pose2D p = poseFromRos(msg->pose.pose);
  if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.theta)) {
    ROS_WARN("mcl_node: initialpose with non-finite values ignored");
    return;
  }
  if (!have_map_) {
    ROS_WARN("mcl_node: initialpose before any map: ignored");
    return;
  }
  int cx, cy;
  if (!pf_->sensorModel().map().worldToCell(p.x, p.y, &cx, &cy)) {
    ROS_WARN("mcl_node: initialpose (%.2f, %.2f) is outside the map: ignored", p.x, p.y);
    return;
  }
  const double sx = std::sqrt(std::max(0.0, msg->pose.covariance[0]));
  const double st = std::sqrt(std::max(0.0, msg->pose.covariance[35]));
  const double std_xy = std::isfinite(sx) && sx > 0.0 ? sx : opts_.initial_std_xy;
  const double std_th = std::isfinite(st) && st > 0.0 ? st : opts_.initial_std_theta;
  pf_->initialize(p, std_xy, std_th);
  have_map_to_odom_ = false;
  ROS_INFO("mcl_node: initial pose (%.3f, %.3f, %.3f), std %.3f m %.3f rad", p.x, p.y, p.theta, std_xy, std_th);
  publishStatus(true);
}

bool MclNode::globalLocalization(std_srvs::Empty::Request&, std_srvs::Empty::Response&) {
  if (!have_map_) {
    ROS_WARN("mcl_node: global_localization called without a map");
    return false;
  }
  if (!pf_->initializeGlobal()) {
    ROS_WARN("mcl_node: global_localization: the map has no free cell");
    return false;
  }
  have_map_to_odom_ = false;
  ROS_INFO("mcl_node: global localization with %zu particles", pf_->particles().size());
  publishStatus(true);
  return true;
}

}  // namespace mbot_localization

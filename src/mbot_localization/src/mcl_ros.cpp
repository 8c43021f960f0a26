#include "mcl_ros.h"

#include <geometry_msgs/PoseArray.h>
#include <mbot_msgs/LocalizationStatus.h>

#include <cmath>

#include "estimate_msgs.h"
#include "mbot_common/ros/msg_conversion.h"
#include "mbot_common/ros/ros_params.h"
#include "mbot_mapping/map_io.h"
#include "mbot_mapping/ros/msg_conversion.h"

namespace mbot_localization {

using mbot_common::Pose2D;
using mbot_common::stripSlash;

MclNode::MclNode(ros::NodeHandle nh, ros::NodeHandle pnh) : nh_(nh), pnh_(pnh) {
  MclNodeParams params;
  if (!mbot_common::readRosParams(pnh_, "mcl_node", &params, readMclNodeParams<mbot_common::RosParams&>)) {
    ros::shutdown();
    return;
  }
  opts_ = params.node;
  pf_ = std::make_unique<ParticleFilter>(params.filter);
  tf_listener_ = std::make_unique<tf2_ros::TransformListener>(tf_buffer_);
  pose_pub_ = nh_.advertise<geometry_msgs::PoseWithCovarianceStamped>("pose", 10);
  ellipse_pub_ = nh_.advertise<visualization_msgs::Marker>("pose_ellipse", 2);
  cloud_pub_ = nh_.advertise<geometry_msgs::PoseArray>("particlecloud", 2, true);  // latched: rviz sees the last cloud
  status_pub_ = nh_.advertise<mbot_msgs::LocalizationStatus>("localization_status", 10, true);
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
  scans_ = mbot_common::ScanQueue("mcl_node", 20, opts_.tf_timeout);
  odom_at_ = mbot_common::tfPoseSource(tf_, opts_.odom_frame, opts_.base_frame);
  diagnostics_.start(nh_, "none", "localization", this, &MclNode::diagnostics);
  scan_timer_ = nh_.createTimer(ros::Duration(0.01), [this](const ros::TimerEvent&) { processScans(); });
  initial_sub_ = nh_.subscribe("initialpose", 2, &MclNode::initialPoseCallback, this);
  global_srv_ = nh_.advertiseService("global_localization", &MclNode::globalLocalization, this);
  publishStatus(true);
  ok_ = true;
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
  last_fit_ = 0.0;
  publishStatus(true);
}

void MclNode::mapCallback(const nav_msgs::OccupancyGrid::ConstPtr& msg) {
  if (stripSlash(msg->header.frame_id) != opts_.global_frame && !msg->header.frame_id.empty()) {
    ROS_WARN_THROTTLE(5.0, "mcl_node: map in frame '%s', expected '%s': ignored", msg->header.frame_id.c_str(),
                      opts_.global_frame.c_str());
    return;
  }
  try {
    const bool first = !have_map_;
    // mbot_common's grid rules (a rotated or non-finite origin, a bad resolution or size is an
    // error), the values through mbot_mapping's probability scale (-1 unknown).
    pf_->setMap(mbot_mapping::gridFromRos(*msg));
    have_map_ = true;
    ROS_INFO("mcl_node: map %u x %u at %.3f m (%zu free cells)", msg->info.width, msg->info.height, msg->info.resolution,
             pf_->freeCells());
    if (first || !pf_->initialized()) startFilter();
  } catch (const std::exception& e) {
    ROS_WARN_THROTTLE(5.0, "mcl_node: bad map message: %s", e.what());
  }
}

void MclNode::scanCallback(const sensor_msgs::LaserScan::ConstPtr& msg) {
  ros::Time previous;
  if (time_jump_.jumpedBack(msg->header.stamp, opts_.time_jump_tolerance, &previous)) {
    ROS_WARN("mcl_node: time jumped back from %.3f to %.3f (bag loop?): resetting the filter and tf buffer",
             previous.toSec(), msg->header.stamp.toSec());
    tf_buffer_.clear();
    scans_.clear();
    pf_->reset();
    if (have_map_) startFilter();
    return;
  }
  if (!have_map_) {
    ROS_WARN_THROTTLE(5.0, "mcl_node: no map yet (waiting on %s): scan dropped",
                      map_sub_ ? map_sub_.getTopic().c_str() : "~map_file");
    return;
  }
  if (!pf_->initialized()) {
    ROS_WARN_THROTTLE(5.0, "mcl_node: filter not initialized (no initial pose): scan dropped");
    return;
  }
  if (const char* why = mbot_common::unusableScanReason(*msg)) {
    ROS_WARN_THROTTLE(5.0, "mcl_node: %s dropped", why);
    return;
  }
  // Odometry usually arrives after the scan: it waits (in order, without blocking) until tf
  // has odom -> base_link at its first and last beam, at most tf_timeout after the last.
  scans_.push(msg);
  processScans();
}

void MclNode::processScans() {
  scans_.process(
      ros::Time::now(), odom_at_,
      [this](const sensor_msgs::LaserScan& scan, const Pose2D& o0, const Pose2D& o1) { useScan(scan, o0, o1); });
}

void MclNode::useScan(const sensor_msgs::LaserScan& msg, const Pose2D& o0, const Pose2D& o1) {
  if (!pf_->initialized()) return;  // reset while it waited
  Pose2D mount;
  if (!laser_mounts_.get(tf_, opts_.base_frame, msg.header.frame_id, &mount)) return;
  const mbot_common::LaserScanData scan = mbot_common::scanFromRos(msg);
  UpdateResult r;
  try {
    r = pf_->update(scan, o0, o1, mount);
  } catch (const std::exception& e) {
    ROS_WARN_THROTTLE(5.0, "mcl_node: update failed: %s", e.what());
    return;
  }
  if (pf_->sensorSummary() != sensor_logged_) {  // once per map: what the laser gave the sensor model
    sensor_logged_ = pf_->sensorSummary();
    ROS_INFO("mcl_node: sensor: %s", sensor_logged_.c_str());
  }
  // The first scan after a (re)initialization shows the new cloud at once (2D Pose Estimate,
  // global localization), not only after the robot has moved far enough for an update.
  const bool fresh = !have_map_to_odom_;
  have_map_to_odom_ = true;
  if (r.updated) {
    ++updates_;
    last_fit_ = r.fit;
  }
  if (r.injected > 0) ROS_DEBUG("mcl_node: injected %zu random particles", r.injected);
  const bool published = publish(msg.header.stamp, r.updated && updates_ % opts_.cloud_every == 0, fresh);
  publishStatus(published, msg.header.stamp);  // with each estimate; else only a change
}

void MclNode::diagnostics(diagnostic_updater::DiagnosticStatusWrapper& st) {
  using diagnostic_msgs::DiagnosticStatus;
  const LocalizationStatus s = pf_ ? pf_->status() : LocalizationStatus::kUninitialized;
  st.add("status", statusName(s));
  st.add("map", have_map_ ? "yes" : "no");
  st.add("particles", std::to_string(pf_ ? pf_->particles().size() : 0));
  st.add("sensor updates", std::to_string(updates_));
  st.addf("fit", "%.3f", last_fit_);
  st.addf("fit mean", "%.3f", pf_ ? pf_->fitSlow() : 0.0);
  st.add("scans used", std::to_string(scans_.used()));
  st.add("scans dropped (no odometry in time)", std::to_string(scans_.droppedLate()));
  st.add("scans dropped (queue full)", std::to_string(scans_.droppedFull()));
  st.add("scans waiting", std::to_string(scans_.size()));
  if (!have_map_) {
    st.summary(DiagnosticStatus::ERROR, "no map");
  } else if (s == LocalizationStatus::kLocalized) {
    st.summary(DiagnosticStatus::OK, "localized");
  } else {
    st.summaryf(DiagnosticStatus::WARN, "not localized: %s", statusName(s));
  }
}

bool MclNode::publish(const ros::Time& stamp, bool cloud, bool cloud_always) {
  const Pose2D m2o = pf_->mapToOdom();
  if (!mbot_common::isFinite(m2o)) {
    ROS_WARN_THROTTLE(5.0, "mcl_node: non-finite estimate not published");
    return false;
  }
  tf_broadcaster_.sendTransform(
      mbot_common::transformStampedToRos(m2o, opts_.global_frame, opts_.odom_frame, stamp + ros::Duration(opts_.transform_tolerance)));
  std_msgs::Header header;
  header.stamp = stamp;
  header.frame_id = opts_.global_frame;
  const PoseEstimate& e = pf_->estimate();
  pose_pub_.publish(poseEstimateToRos(e.pose, e.covariance, header));
  if (ellipse_pub_.getNumSubscribers() > 0) ellipse_pub_.publish(covarianceEllipseMarker(e.pose, e.covariance, header, "mcl_node"));
  if ((cloud && cloud_pub_.getNumSubscribers() > 0) || cloud_always) {
    cloud_pub_.publish(particleCloudToRos(pf_->particles(), header));
  }
  return true;
}

void MclNode::publishStatus(bool force, const ros::Time& stamp) {
  const LocalizationStatus s = pf_ ? pf_->status() : LocalizationStatus::kUninitialized;
  if (!force && status_published_ && s == last_status_) return;
  if (status_published_ && s != last_status_) {
    if (s == LocalizationStatus::kLost) {
      ROS_WARN("mcl_node: %s -> %s", statusName(last_status_), statusName(s));
    } else {
      ROS_INFO("mcl_node: %s -> %s", statusName(last_status_), statusName(s));
    }
  }
  std_msgs::Header header;
  header.stamp = stamp.isZero() ? ros::Time::now() : stamp;
  header.frame_id = opts_.global_frame;
  status_pub_.publish(localizationStatusToRos(s, last_fit_, pf_ ? pf_->fitSlow() : 0.0, pf_ ? pf_->particles().size() : 0, header));
  last_status_ = s;
  status_published_ = true;
}

void MclNode::initialPoseCallback(const geometry_msgs::PoseWithCovarianceStamped::ConstPtr& msg) {
  if (stripSlash(msg->header.frame_id) != opts_.global_frame) {
    ROS_WARN("mcl_node: initialpose in frame '%s', expected '%s': ignored", msg->header.frame_id.c_str(),
             opts_.global_frame.c_str());
    return;
  }
  const Pose2D p = mbot_common::poseFromRos(msg->pose.pose);
  if (!mbot_common::isFinite(p)) {
    ROS_WARN("mcl_node: initialpose with non-finite values ignored");
    return;
  }
  if (!have_map_) {
    ROS_WARN("mcl_node: initialpose before any map: ignored");
    return;
  }
  int cx, cy;
  if (!pf_->map().worldToCell(p.x, p.y, &cx, &cy)) {
    ROS_WARN("mcl_node: initialpose (%.2f, %.2f) is outside the map: ignored", p.x, p.y);
    return;
  }
  const double sx = std::sqrt(std::max(0.0, msg->pose.covariance[0]));
  const double st = std::sqrt(std::max(0.0, msg->pose.covariance[35]));
  const double std_xy = std::isfinite(sx) && sx > 0.0 ? sx : opts_.initial_std_xy;
  const double std_th = std::isfinite(st) && st > 0.0 ? st : opts_.initial_std_theta;
  pf_->initialize(p, std_xy, std_th);
  have_map_to_odom_ = false;
  last_fit_ = 0.0;
  ROS_INFO("mcl_node: initial pose (%.3f, %.3f, %.3f), std %.3f m %.3f rad", p.x, p.y, p.theta, std_xy, std_th);
  publishStatus(true);
}

bool MclNode::globalLocalization(std_srvs::Empty::Request&, std_srvs::Empty::Response&) {
  if (!have_map_) {
    ROS_WARN("mcl_node: global_localization called without a map");
    return false;
  }
  std::string why;
  if (!globalLocalizationSupported(pf_->options(), &why)) {
    ROS_ERROR("mcl_node: global_localization refused: %s", why.c_str());
    return false;
  }
  if (!pf_->initializeGlobal()) {
    ROS_WARN("mcl_node: global_localization: the map has no free cell");
    return false;
  }
  have_map_to_odom_ = false;
  last_fit_ = 0.0;
  ROS_INFO("mcl_node: global localization with %zu particles", pf_->particles().size());
  publishStatus(true);
  return true;
}

}  // namespace mbot_localization

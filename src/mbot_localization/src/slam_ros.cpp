#include "slam_ros.h"

#include <geometry_msgs/PoseArray.h>
#include <geometry_msgs/PoseWithCovarianceStamped.h>
#include <nav_msgs/OccupancyGrid.h>
#include <std_msgs/String.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "estimate_msgs.h"
#include "mbot_common/ros/msg_conversion.h"
#include "mbot_common/ros/ros_params.h"
#include "mbot_mapping/map_io.h"
#include "mbot_mapping/ros/msg_conversion.h"

namespace mbot_localization {

using mbot_common::Pose2D;

SlamNode::SlamNode(ros::NodeHandle nh, ros::NodeHandle pnh) : nh_(nh), pnh_(pnh) {
  SlamNodeParams params;
  if (!mbot_common::readRosParams(pnh_, "slam_node", &params, readSlamNodeParams<mbot_common::RosParams&>)) {
    ros::shutdown();
    return;
  }
  opts_ = params.node;
  slam_opts_ = params.slam;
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
  ellipse_pub_ = nh_.advertise<visualization_msgs::Marker>("pose_ellipse", 2);
  graph_pub_ = nh_.advertise<visualization_msgs::MarkerArray>("pose_graph", 1, true);
  scan_sub_ = nh_.subscribe("scan", 5, &SlamNode::scanCallback, this);
  scans_ = mbot_common::ScanQueue("slam_node", 20, opts_.tf_timeout);
  odom_at_ = mbot_common::tfPoseSource(tf_, opts_.odom_frame, opts_.base_frame);
  save_srv_ = nh_.advertiseService("save_map", &SlamNode::onSave, this);
  mode_pub_ = nh_.advertise<std_msgs::String>("slam_mode", 1, true);
  status_pub_ = nh_.advertise<mbot_msgs::LocalizationStatus>("localization_status", 10, true);
  mode_srv_ = nh_.advertiseService("set_slam_mode", &SlamNode::onSetMode, this);
  publishMode();
  map_timer_ = nh_.createTimer(ros::Duration(1.0 / opts_.map_publish_rate), &SlamNode::publishMap, this);
  diagnostics_.start(nh_, "slam", "SLAM", this, &SlamNode::diagnostics);
  pending_timer_ = nh_.createTimer(ros::Duration(0.01), [this](const ros::TimerEvent&) { processPending(); });
  ROS_INFO("slam_node: mode %s, %s model, %d particles, refine %s", slamModeName(slam_opts_.mode),
           sensorModelTypeName(slam_opts_.filter.sensor.type), slam_opts_.filter.num_particles, slam_opts_.refine ? "on" : "off");
  ok_ = true;
}

void SlamNode::scanCallback(const sensor_msgs::LaserScan::ConstPtr& msg) {
  ros::Time previous;
  if (time_jump_.jumpedBack(msg->header.stamp, opts_.time_jump_tolerance, &previous)) {
    ROS_WARN("slam_node: time jumped back from %.3f to %.3f (bag loop?): clearing the map, filter and tf buffer",
             previous.toSec(), msg->header.stamp.toSec());
    tf_buffer_.clear();
    slam_->reset();
    scans_.clear();
    ++map_version_;
  }
  if (const char* why = mbot_common::unusableScanReason(*msg)) {
    ROS_WARN_THROTTLE(5.0, "slam_node: %s dropped", why);
    return;
  }
  // Odometry usually arrives after the scan (and a scan's last beam is up to scan_time later
  // than its stamp): queue it instead of blocking the callback.
  scans_.push(msg);
  processPending();
}

void SlamNode::processPending() {
  scans_.process(
      ros::Time::now(), odom_at_,
      [this](const sensor_msgs::LaserScan& scan, const Pose2D& o0, const Pose2D& o1) { processScan(scan, o0, o1); });
}

void SlamNode::processScan(const sensor_msgs::LaserScan& m, const Pose2D& o0, const Pose2D& o1) {
  const sensor_msgs::LaserScan* msg = &m;
  Pose2D mount;
  if (!laser_mounts_.get(tf_, opts_.base_frame, msg->header.frame_id, &mount)) return;
  const mbot_common::LaserScanData scan = mbot_common::scanFromRos(*msg);
  const ros::Time end = mbot_common::lastBeamStamp(*msg);
  Pose2D g0, g1;
  const bool given = slam_opts_.mode == SlamMode::kMappingOnly;
  if (given) {
    const auto start = tf_.lookup(opts_.global_frame, opts_.base_frame, msg->header.stamp, opts_.tf_timeout);
    if (!start) return;
    g0 = start.pose;
    const auto at_end = tf_.lookup(opts_.global_frame, opts_.base_frame, end, opts_.tf_timeout);
    g1 = at_end ? at_end.pose : g0;
  }
  SlamStep st;
  try {
    st = slam_->addScan(scan, o0, o1, mount, given ? &g0 : nullptr, given ? &g1 : nullptr);
  } catch (const std::exception& e) {
    ROS_WARN_THROTTLE(5.0, "slam_node: scan not used: %s", e.what());
    return;
  }
  if (!sensor_logged_ && !slam_->sensorSummary().empty()) {
    sensor_logged_ = true;
    ROS_INFO("slam_node: sensor: %s", slam_->sensorSummary().c_str());
  }
  if (st.inserted) ++map_version_;
  if (st.loop_closed) {
    ROS_INFO_THROTTLE(5.0, "slam_node: loop closure (%zu accepted of %zu tried, %zu undone; %zu graph nodes)",
                      slam_->loopClosures(), slam_->loopAttempts(), slam_->loopsRejected(), slam_->poseGraph().size());
  }
  if (!mbot_common::isFinite(st.pose)) return;
  if (!given) {
    tf_broadcaster_.sendTransform(mbot_common::transformStampedToRos(
        slam_->mapToOdom(), opts_.global_frame, opts_.odom_frame, msg->header.stamp + ros::Duration(opts_.transform_tolerance)));
  }
  std_msgs::Header header;
  header.stamp = msg->header.stamp;
  header.frame_id = opts_.global_frame;
  // mapping_only: the poses are given, no covariance.
  pose_pub_.publish(poseEstimateToRos(st.pose, given ? std::array<double, 9>{} : slam_->filter().estimate().covariance, header));
  if (!given && ellipse_pub_.getNumSubscribers() > 0) {
    ellipse_pub_.publish(covarianceEllipseMarker(st.pose, slam_->filter().estimate().covariance, header, "slam_node"));
  }
  if (!given && cloud_pub_.getNumSubscribers() > 0) cloud_pub_.publish(particleCloudToRos(slam_->filter().particles(), header));
  if (slam_opts_.mode == SlamMode::kLocalizationOnly) publishStatus(msg->header.stamp);
}

void SlamNode::publishStatus(const ros::Time& stamp) {
  // Only in localization_only: in full SLAM the filter tracks its own map (always "localized"),
  // and explore_node pauses on a LOST it would read here.
  const ParticleFilter& f = slam_->filter();
  std_msgs::Header header;
  header.stamp = stamp;
  header.frame_id = opts_.global_frame;
  status_pub_.publish(localizationStatusToRos(f.status(), f.fitFast(), f.fitSlow(), f.particles().size(), header));
}

void SlamNode::publishMode() {
  std_msgs::String m;
  m.data = slamModeName(slam_opts_.mode);
  mode_pub_.publish(m);
}

bool SlamNode::onSetMode(mbot_msgs::SetSlamMode::Request& req, mbot_msgs::SetSlamMode::Response& res) {
  res.success = switchMode(req, &res.message);
  if (res.success) {
    ROS_INFO("slam_node: set_slam_mode: %s", res.message.c_str());
  } else {
    ROS_WARN("slam_node: set_slam_mode refused: %s", res.message.c_str());
  }
  return true;
}

bool SlamNode::switchMode(const mbot_msgs::SetSlamMode::Request& req, std::string* message) {
  using Req = mbot_msgs::SetSlamMode::Request;
  SlamMode target;
  if (req.mode == Req::FULL) {
    target = SlamMode::kFull;
  } else if (req.mode == Req::LOCALIZATION_ONLY) {
    target = SlamMode::kLocalizationOnly;
  } else {
    *message = "mode must be '" + Req::FULL + "' or '" + Req::LOCALIZATION_ONLY + "' (got '" + req.mode + "')";
    return false;
  }
  if (slam_opts_.mode == SlamMode::kMappingOnly) {
    *message = "slam_node runs in mapping_only (poses from tf): it does not switch";
    return false;
  }
  const bool started = slam_->scans() > 0;
  Pose2D map_to_odom = slam_->mapToOdom();  // identity before the first scan
  double std_xy = 0.0, std_theta = 0.0;
  std::string start_text = started ? "the current estimate" : "the next scan's odometry pose";
  mbot_mapping::OccupancyGrid map;
  std::string map_text;
  if (target == SlamMode::kLocalizationOnly) {
    if (!req.map_file.empty()) {
      try {
        map = mbot_mapping::loadAnyMap(req.map_file);
      } catch (const std::exception& e) {
        *message = "cannot load map_file '" + req.map_file + "': " + e.what();
        return false;
      }
      map_text = req.map_file;
    } else if (slam_opts_.mode == SlamMode::kLocalizationOnly) {
      map = slam_->localizationMap();
      map_text = "the map in use";
    } else if (slam_->inserted() > 0) {
      map = slam_->grid();
      map_text = "the map built so far (" + std::to_string(slam_->inserted()) + " scans)";
    } else {
      *message = "no map built yet: give map_file";
      return false;
    }
    if (!req.initial_pose.empty()) {
      std::istringstream in(req.initial_pose);
      Pose2D p;
      std::string rest;
      if (!(in >> p.x >> p.y >> p.theta) || (in >> rest) || !mbot_common::isFinite(p)) {
        *message = "initial_pose must be \"x y theta\" (three finite numbers; got '" + req.initial_pose + "')";
        return false;
      }
      const auto odom = tf_.lookup(opts_.odom_frame, opts_.base_frame, ros::Time(0), 0.2);
      if (!odom) {
        *message = "initial_pose needs tf " + opts_.odom_frame + " -> " + opts_.base_frame + ": " + odom.message;
        return false;
      }
      map_to_odom = mbot_common::compose(p, mbot_common::inverse(odom.pose));
      std_xy = opts_.initial_std_xy;
      std_theta = opts_.initial_std_theta;
      char buf[96];
      std::snprintf(buf, sizeof(buf), "(%.3f, %.3f, %.3f)", p.x, p.y, p.theta);
      start_text = buf;
    }
  } else if (slam_opts_.mode == SlamMode::kFull) {
    *message = "already in full SLAM: nothing changed";
    return true;
  }
  SlamOptions opts = slam_opts_;
  opts.mode = target;
  std::unique_ptr<Slam> next;
  try {
    next = std::make_unique<Slam>(opts);
    if (target == SlamMode::kLocalizationOnly) next->setMap(map);
  } catch (const std::exception& e) {
    *message = std::string("cannot start ") + slamModeName(target) + ": " + e.what();
    return false;
  }
  next->setStart(map_to_odom, std_xy, std_theta);
  slam_ = std::move(next);
  slam_opts_ = opts;
  sensor_logged_ = false;
  ++map_version_;
  publishMode();
  if (target == SlamMode::kFull) {
    *message = "full SLAM: a new map from the current pose on (map frame unchanged)";
  } else {
    *message = "localization_only on " + map_text + ", starting at " + start_text;
  }
  return true;
}

void SlamNode::publishMap(const ros::TimerEvent&) {
  if (map_version_ == published_version_) return;
  published_version_ = map_version_;
  const auto& grid = slam_opts_.mode == SlamMode::kLocalizationOnly ? slam_->localizationMap() : slam_->grid();
  map_pub_.publish(mbot_mapping::toRos(mbot_mapping::toOccupancyMap(grid), opts_.global_frame, ros::Time::now()));
  if (slam_opts_.graph && graph_pub_.getNumSubscribers() > 0) {
    std_msgs::Header header;
    header.stamp = ros::Time::now();
    header.frame_id = opts_.global_frame;
    graph_pub_.publish(poseGraphMarkers(slam_->poseGraph(), header));
  }
}

void SlamNode::diagnostics(diagnostic_updater::DiagnosticStatusWrapper& st) {
  using diagnostic_msgs::DiagnosticStatus;
  st.add("mode", slamModeName(slam_opts_.mode));
  if (slam_opts_.mode != SlamMode::kFull) {
    // The health describes full SLAM; localization_only reports the filter's status.
    if (slam_opts_.mode == SlamMode::kLocalizationOnly) {
      const LocalizationStatus s = slam_->filter().status();
      if (s == LocalizationStatus::kLocalized) {
        st.summary(DiagnosticStatus::OK, "localized");
      } else {
        st.summaryf(DiagnosticStatus::WARN, "not localized: %s", statusName(s));
      }
      st.add("status", statusName(s));
    } else {
      st.summary(DiagnosticStatus::OK, "mapping only");
    }
    st.add("scans", std::to_string(slam_->scans()));
    return;
  }
  const SlamHealth h = slam_->health();
  const std::vector<std::string> doubts = h.doubts(slam_->options().filter.sensor.max_range);
  std::string message = doubts.empty() ? "ok" : doubts.front();
  for (size_t i = 1; i < doubts.size(); ++i) message += "; " + doubts[i];
  st.summary(doubts.empty() ? DiagnosticStatus::OK : DiagnosticStatus::WARN, message);
  st.add("scans", std::to_string(h.scans));
  st.add("scored scans", std::to_string(h.scored_scans));
  st.add("weak scans", std::to_string(h.weak_scans));
  st.add("weak share", std::to_string(h.weakShare()));
  st.add("degenerate scans", std::to_string(h.degenerate_scans));
  st.add("graph nodes", std::to_string(h.nodes));
  st.add("loop closures accepted", std::to_string(h.loops_accepted));
  st.add("loop closures undone", std::to_string(h.loops_rejected));
  st.add("loop closures tried", std::to_string(h.loop_attempts));
  st.add("normalized chi2", std::to_string(h.normalized_chi2));
  st.add("map size m", std::to_string(h.map_width_m) + " x " + std::to_string(h.map_height_m));
  st.add("sensor", slam_->sensorSummary());
}

bool SlamNode::onSave(std_srvs::Trigger::Request&, std_srvs::Trigger::Response& res) {
  std::string path = opts_.save_path;
  try {
    mbot_common::RosParams get(pnh_);  // read again at each call (a wrong type is an error)
    get("save_path", &path);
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

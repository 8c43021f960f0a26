#include "mapping_ros.h"

#include <cmath>

#include "mbot_common/ros/msg_conversion.h"
#include "mbot_common/ros/ros_params.h"
#include "mbot_mapping/map_io.h"
#include "mbot_mapping/ros/msg_conversion.h"

namespace mbot_mapping {

using mbot_common::LaserScanData;
using mbot_common::Pose2D;

MappingNode::MappingNode(const ros::NodeHandle& nh, const ros::NodeHandle& pnh) : nh_(nh), pnh_(pnh) {}

bool MappingNode::init() {
  if (!mbot_common::readRosParams(pnh_, "mapping_node", &opts_, readMappingNodeOptions<mbot_common::RosParams&>)) {
    return false;
  }
  mapper_ = std::make_unique<Mapper>(opts_.mapper);
  tf_listener_ = std::make_unique<tf2_ros::TransformListener>(tf_buffer_, nh_);
  map_pub_ = nh_.advertise<nav_msgs::OccupancyGrid>("map", 1, true);
  scan_sub_ = nh_.subscribe("scan", 20, &MappingNode::onScan, this);
  scans_ = mbot_common::ScanQueue("mapping_node", 50, opts_.pose_wait);
  diagnostics_.start(nh_, "none", "mapping", this, &MappingNode::diagnostics);
  if (opts_.pose_source == "topic") pose_sub_ = nh_.subscribe(opts_.pose_topic, 200, &MappingNode::onPose, this);
  save_srv_ = nh_.advertiseService("save_map", &MappingNode::onSave, this);
  publish_timer_ = nh_.createTimer(ros::Duration(1.0 / opts_.publish_rate), [this](const ros::TimerEvent&) { publishMap(); });
  pending_timer_ = nh_.createTimer(ros::Duration(0.05), [this](const ros::TimerEvent&) { processPending(); });
  ROS_INFO("mapping_node: %s at %.3f m, poses from %s, de-skew %s, hit %d miss %d, max range %.2f m",
           opts_.mapper.grid.grow ? "growing grid" : "fixed grid", opts_.mapper.grid.resolution,
           opts_.pose_source == "tf" ? ("tf " + opts_.map_frame + " -> " + opts_.base_frame).c_str()
                                     : pose_sub_.getTopic().c_str(),
           opts_.mapper.deskew ? "on" : "off", opts_.mapper.insert.hit_odds, opts_.mapper.insert.miss_odds,
           opts_.mapper.insert.max_range);
  return true;
}

void MappingNode::onPose(const nav_msgs::OdometryConstPtr& msg) {
  const Pose2D p = mbot_common::poseFromRos(msg->pose.pose);
  if (!history_.add(msg->header.stamp.toSec(), p)) {
    ROS_WARN_THROTTLE(5.0, "mapping_node: pose on %s at t = %.3f ignored (non-finite, or not newer than the last)",
                      pose_sub_.getTopic().c_str(), msg->header.stamp.toSec());
  }
  processPending();
}

void MappingNode::onScan(const sensor_msgs::LaserScanConstPtr& msg) {
  if (const char* why = mbot_common::unusableScanReason(*msg)) {
    ROS_WARN_THROTTLE(5.0, "mapping_node: scan at t = %.3f dropped: %s", msg->header.stamp.toSec(), why);
    ++dropped_;
    return;
  }
  scans_.push(msg);
  processPending();
}

bool MappingNode::poseAt(const ros::Time& t, Pose2D* p, bool warn) {
  if (opts_.pose_source == "topic") return history_.at(t.toSec(), p, opts_.pose_tolerance);
  const mbot_common::TfPoseResult r = tf_.lookup(opts_.map_frame, opts_.base_frame, t, 0.0, warn);
  if (r) *p = r.pose;
  return r.ok();
}

bool MappingNode::laserPose(const std::string& frame, Pose2D* p) {
  if (have_laser_ && frame == laser_frame_) {
    *p = base_to_laser_;
    return true;
  }
  const mbot_common::TfPoseResult r = tf_.lookup(opts_.base_frame, frame, ros::Time(0));
  if (!r) return false;  // warned (throttled) by the lookup; the scan is dropped
  base_to_laser_ = r.pose;
  laser_frame_ = frame;
  have_laser_ = true;
  *p = base_to_laser_;
  ROS_INFO("mapping_node: laser %s on %s at (%.3f, %.3f, %.3f rad)", frame.c_str(), opts_.base_frame.c_str(), p->x,
           p->y, p->theta);
  return true;
}

void MappingNode::processPending() {
  // While a scan may still wait, a missing pose is normal (tf lags the scan); once it has
  // waited pose_wait, the failing lookup is logged (throttled) and the scan dropped.
  scans_.process(
      ros::Time::now(), [this](const ros::Time& t, bool give_up, Pose2D* p) { return poseAt(t, p, give_up); },
      [this](const sensor_msgs::LaserScan& msg, const Pose2D& a, const Pose2D& b) {
        Pose2D laser;
        if (!laserPose(msg.header.frame_id, &laser)) {
          ++dropped_no_mount_;
          return;
        }
        const InsertStats st = mapper_->addScan(mbot_common::scanFromRos(msg), a, b, laser);
        if (st.clipped > 0) {
          ROS_WARN_THROTTLE(10.0, "mapping_node: %zu beams left the fixed-size grid (see ~grow, ~max_cells)", st.clipped);
        }
      });
}

void MappingNode::diagnostics(diagnostic_updater::DiagnosticStatusWrapper& st) {
  using diagnostic_msgs::DiagnosticStatus;
  const size_t used = scans_.used(), late = scans_.droppedLate(), full = scans_.droppedFull();
  const size_t seen = used + late + full + dropped_ + dropped_no_mount_;
  st.add("poses from", opts_.pose_source == "tf" ? "tf " + opts_.map_frame + " -> " + opts_.base_frame : opts_.pose_topic);
  st.add("scans inserted", std::to_string(used));
  st.add("scans dropped (no pose in time)", std::to_string(late));
  st.add("scans dropped (queue full)", std::to_string(full));
  st.add("scans dropped (unusable)", std::to_string(dropped_));
  st.add("scans dropped (no laser mounting in tf)", std::to_string(dropped_no_mount_));
  st.add("grid cells", std::to_string(mapper_->grid().width()) + " x " + std::to_string(mapper_->grid().height()));
  const size_t drops = seen - used, new_drops = drops - diag_drops_;
  diag_drops_ = drops;
  if (seen == 0) {
    st.summary(DiagnosticStatus::WARN, "no scan yet");
  } else if (new_drops > 0) {
    st.summaryf(DiagnosticStatus::WARN, "%zu scans dropped in the last second", new_drops);
  } else {
    st.summary(DiagnosticStatus::OK, "ok");
  }
}

void MappingNode::publishMap() {
  map_pub_.publish(toRos(toOccupancyMap(mapper_->grid(), opts_.values), opts_.map_frame, ros::Time::now()));
}

bool MappingNode::onSave(std_srvs::Trigger::Request&, std_srvs::Trigger::Response& res) {
  std::string path = opts_.save_path;
  try {
    mbot_common::RosParams get(pnh_);
    get("save_path", &path);  // read at each call: it may change while mapping
    saveAnyMap(mapper_->grid(), path);
    res.success = true;
    res.message = "saved " + std::to_string(mapper_->scanCount()) + " scans' map to " + path;
    ROS_INFO("mapping_node: %s", res.message.c_str());
  } catch (const std::exception& e) {
    res.success = false;
    res.message = e.what();
    ROS_ERROR("mapping_node: save_map failed: %s", e.what());
  }
  return true;
}

}  // namespace mbot_mapping

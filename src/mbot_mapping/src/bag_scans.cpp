#include "bag_scans.h"

#include <geometry_msgs/TransformStamped.h>
#include <nav_msgs/Odometry.h>
#include <rosbag/bag.h>
#include <rosbag/view.h>
#include <sensor_msgs/LaserScan.h>
#include <tf2/buffer_core.h>
#include <tf2/exceptions.h>
#include <tf2_msgs/TFMessage.h>

#include <memory>
#include <stdexcept>

#include "mbot_mapping/msg_conversion.h"

namespace mbot_mapping {

namespace {
std::string strip(const std::string& f) { return !f.empty() && f[0] == '/' ? f.substr(1) : f; }
}  // namespace

BagScans readBagScans(const BagScanOptions& opts, const std::function<void(double)>& progress) {
  rosbag::Bag bag;
  try {
    bag.open(opts.bag, rosbag::bagmode::Read);
  } catch (const rosbag::BagException& e) {
    throw std::runtime_error("cannot open bag '" + opts.bag + "': " + e.what());
  }
  BagScans out;
  const bool use_tf = !opts.pose_tf_frame.empty();
  std::vector<std::string> topics = {opts.scan_topic, "/tf", "/tf_static"};
  if (!use_tf) topics.push_back(opts.pose_topic);
  rosbag::View all(bag);
  if (all.size() == 0) throw std::runtime_error("bag '" + opts.bag + "' has no messages");
  out.duration = (all.getEndTime() - all.getBeginTime()).toSec();
  tf2::BufferCore tf(ros::Duration(out.duration + 60.0));
  PoseHistory history;
  std::vector<LaserScanData> scans;
  std::vector<std::string> scan_frames;
  rosbag::View view(bag, rosbag::TopicQuery(topics));
  const size_t total = view.size();
  size_t k = 0;
  for (const rosbag::MessageInstance& m : view) {
    ++k;
    if (progress && (k % 2000 == 0)) progress(0.9 * static_cast<double>(k) / std::max<size_t>(total, 1));
    const std::string& topic = m.getTopic();
    if (topic == opts.scan_topic) {
      auto s = m.instantiate<sensor_msgs::LaserScan>();
      if (!s) continue;
      ++out.scans_in_bag;
      scans.push_back(fromRos(*s));
      scan_frames.push_back(strip(s->header.frame_id));
    } else if (topic == "/tf" || topic == "/tf_static") {
      auto t = m.instantiate<tf2_msgs::TFMessage>();
      if (!t) continue;
      for (const auto& x : t->transforms) {
        try {
          tf.setTransform(x, "bag", topic == "/tf_static");
        } catch (const std::exception&) {
          // malformed transform: skipped
        }
      }
    } else if (!use_tf && topic == opts.pose_topic) {
      auto o = m.instantiate<nav_msgs::Odometry>();
      if (!o) continue;
      ++out.pose_messages;
      history.add(o->header.stamp.toSec(), poseFromRos(o->pose.pose));
    }
  }
  if (out.scans_in_bag == 0) throw std::runtime_error("bag '" + opts.bag + "' has no sensor_msgs/LaserScan on '" + opts.scan_topic + "'");
  if (!use_tf && history.empty()) {
    throw std::runtime_error("bag '" + opts.bag + "' has no nav_msgs/Odometry on '" + opts.pose_topic + "'");
  }
  out.laser_frame = scan_frames.front();
  try {
    const auto t = tf.lookupTransform(opts.base_frame, out.laser_frame, ros::Time(0));
    out.base_to_laser = poseFromRos(t.transform);
    out.laser_from_tf = true;
  } catch (const tf2::TransformException&) {
    out.base_to_laser = Pose2D{};
  }
  auto poseAt = [&](double t, Pose2D* p) -> bool {
    if (!use_tf) return history.at(t, p, opts.pose_tolerance);
    try {
      const auto x = tf.lookupTransform(opts.pose_tf_frame, opts.base_frame, ros::Time(t));
      *p = poseFromRos(x.transform);
      return true;
    } catch (const tf2::TransformException&) {
      return false;
    }
  };
  for (size_t i = 0; i < scans.size(); ++i) {
    ScanWithPoses s;
    s.scan = std::move(scans[i]);
    if (poseAt(s.scan.stamp, &s.base_start) && poseAt(s.scan.endTime(), &s.base_end)) {
      out.scans.push_back(std::move(s));
    } else {
      ++out.scans_without_pose;
    }
  }
  if (use_tf) out.pose_messages = 0;
  if (progress) progress(1.0);
  return out;
}

}  // namespace mbot_mapping

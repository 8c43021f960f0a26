#include "mbot_common/ros/bag_reader.h"

#include <nav_msgs/Odometry.h>
#include <rosbag/bag.h>
#include <rosbag/view.h>
#include <sensor_msgs/LaserScan.h>
#include <tf2/exceptions.h>
#include <tf2_msgs/TFMessage.h>

#include <algorithm>
#include <stdexcept>

#include "mbot_common/ros/msg_conversion.h"

namespace mbot_common {

bool BagData::tfPose(const std::string& parent, const std::string& child, double t, Pose2D* pose) const {
  if (!tf) return false;
  try {
    const auto x = tf->lookupTransform(parent, child, ros::Time(t));
    *pose = poseFromRos(x.transform);
    return isFinite(*pose);
  } catch (const tf2::TransformException&) {
    return false;
  }
}

BagData readBag(const BagReadOptions& opts, const std::function<void(double)>& progress) {
  rosbag::Bag bag;
  try {
    bag.open(opts.bag, rosbag::bagmode::Read);
  } catch (const rosbag::BagException& e) {
    throw std::runtime_error("cannot open bag '" + opts.bag + "': " + e.what());
  }
  BagData out;
  rosbag::View all(bag);
  if (all.size() == 0) throw std::runtime_error("bag '" + opts.bag + "' has no messages");
  out.start_time = all.getBeginTime().toSec();
  out.duration = (all.getEndTime() - all.getBeginTime()).toSec();
  out.tf = std::make_shared<tf2::BufferCore>(ros::Duration(out.duration + 60.0));

  std::vector<std::string> topics = {opts.scan_topic, "/tf", "/tf_static"};
  if (!opts.odom_topic.empty()) topics.push_back(opts.odom_topic);
  if (!opts.gt_topic.empty()) topics.push_back(opts.gt_topic);
  rosbag::View view(bag, rosbag::TopicQuery(topics));
  const size_t total = std::max<size_t>(view.size(), 1);
  std::vector<double> base_stamps;  // stamps of the transforms that move base_frame
  size_t k = 0;
  for (const rosbag::MessageInstance& m : view) {
    if (progress && (++k % 5000 == 0)) progress(0.95 * static_cast<double>(k) / total);
    const std::string& topic = m.getTopic();
    if (topic == opts.scan_topic) {
      ++out.scans_in_bag;
      auto s = m.instantiate<sensor_msgs::LaserScan>();
      if (!s) continue;
      if (out.scans.empty()) out.laser_frame = stripSlash(s->header.frame_id);
      out.scans.push_back(scanFromRos(*s));
    } else if (topic == "/tf" || topic == "/tf_static") {
      auto t = m.instantiate<tf2_msgs::TFMessage>();
      if (!t) continue;
      const bool is_static = topic == "/tf_static";
      for (auto x : t->transforms) {
        x.header.frame_id = stripSlash(x.header.frame_id);
        x.child_frame_id = stripSlash(x.child_frame_id);
        bool ok = false;
        try {
          ok = out.tf->setTransform(x, "bag", is_static);
        } catch (const std::exception&) {
          ok = false;
        }
        if (!ok) {
          ++out.tf_rejected;
          continue;
        }
        if (!is_static && x.child_frame_id == opts.base_frame && x.header.frame_id == opts.odom_frame) {
          base_stamps.push_back(x.header.stamp.toSec());
        }
      }
    }
    // Both may name the same topic.
    if (!opts.odom_topic.empty() && topic == opts.odom_topic) {
      auto o = m.instantiate<nav_msgs::Odometry>();
      if (!o) continue;
      ++out.odom_messages;
      out.odom.add(o->header.stamp.toSec(), poseFromRos(o->pose.pose));
    }
    if (!opts.gt_topic.empty() && topic == opts.gt_topic) {
      auto o = m.instantiate<nav_msgs::Odometry>();
      if (!o) continue;
      ++out.truth_messages;
      out.truth.add(o->header.stamp.toSec(), poseFromRos(o->pose.pose));
    }
  }
  if (out.scans.empty()) {
    throw std::runtime_error("bag '" + opts.bag + "' has no sensor_msgs/LaserScan on '" + opts.scan_topic + "'");
  }
  if (!out.laser_frame.empty() && out.tfPose(opts.base_frame, out.laser_frame, 0.0, &out.base_to_laser)) {
    out.laser_from_tf = true;
  } else {
    out.base_to_laser = Pose2D{};
  }
  if (!out.odom.empty()) {
    out.odom_source = "topic " + opts.odom_topic;
  } else if (!opts.odom_frame.empty()) {
    std::sort(base_stamps.begin(), base_stamps.end());
    for (double t : base_stamps) {
      Pose2D p;
      if (out.tfPose(opts.odom_frame, opts.base_frame, t, &p)) out.odom.add(t, p);
    }
    if (!out.odom.empty()) out.odom_source = "tf " + opts.odom_frame + " -> " + opts.base_frame;
  }
  if (opts.require_odom && out.odom.empty()) {
    std::string where = opts.odom_topic.empty() ? "" : "topic '" + opts.odom_topic + "'";
    if (!opts.odom_frame.empty()) where += (where.empty() ? "" : " or ") + ("tf " + opts.odom_frame + " -> " + opts.base_frame);
    throw std::runtime_error("bag '" + opts.bag + "' has no odometry (" + where + ")");
  }
  if (!opts.gt_topic.empty() && out.truth.empty()) {
    throw std::runtime_error("bag '" + opts.bag + "' has no nav_msgs/Odometry on '" + opts.gt_topic + "'");
  }
  if (progress) progress(1.0);
  return out;
}

}  // namespace mbot_common

#include "bag_reader.h"

#include <nav_msgs/Odometry.h>
#include <rosbag/bag.h>
#include <rosbag/view.h>
#include <sensor_msgs/LaserScan.h>
#include <tf2/buffer_core.h>
#include <tf2/exceptions.h>
#include <tf2_msgs/TFMessage.h>

#include <stdexcept>

#include "msg_conversion.h"

namespace mbot_localization {

namespace {
std::string strip(const std::string& f) { return !f.empty() && f[0] == '/' ? f.substr(1) : f; }
}  // namespace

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
  out.duration = (all.getEndTime() - all.getBeginTime()).toSec();
  std::vector<std::string> topics = {opts.scan_topic, "/tf", "/tf_static", opts.odom_topic};
  if (!opts.gt_topic.empty()) topics.push_back(opts.gt_topic);
  rosbag::View view(bag, rosbag::TopicQuery(topics));
  const size_t total = view.size();
  std::string laser_frame;
  mbot_mapping::PoseHistory tf_odom;
  size_t k = 0;
  for (const rosbag::MessageInstance& m : view) {
    if (progress && (++k % 5000 == 0)) progress(static_cast<double>(k) / std::max<size_t>(total, 1));
    const std::string& topic = m.getTopic();
    if (topic == opts.scan_topic) {
      auto s = m.instantiate<sensor_msgs::LaserScan>();
      if (!s) continue;
      if (laser_frame.empty()) laser_frame = strip(s->header.frame_id);
      out.scans.push_back(mbot_mapping::fromRos(*s));
    } else if (topic == "/tf" || topic == "/tf_static") {
      auto t = m.instantiate<tf2_msgs::TFMessage>();
      if (!t) continue;
      for (const auto& x : t->transforms) {
        const std::string parent = strip(x.header.frame_id), child = strip(x.child_frame_id);
        if (parent == opts.base_frame && !laser_frame.empty() && child == laser_frame) {
          out.base_to_laser = poseFromRos(x.transform);
          out.laser_from_tf = true;
        } else if (parent == opts.base_frame && laser_frame.empty() && child == "laser") {
          out.base_to_laser = poseFromRos(x.transform);
          out.laser_from_tf = true;
        } else if (parent == opts.odom_frame && child == opts.base_frame) {
          tf_odom.add(x.header.stamp.toSec(), poseFromRos(x.transform));
        }
      }
    } else if (topic == opts.odom_topic || topic == opts.gt_topic) {
      auto o = m.instantiate<nav_msgs::Odometry>();
      if (!o) continue;
      (topic == opts.odom_topic ? out.odom : out.truth).add(o->header.stamp.toSec(), poseFromRos(o->pose.pose));
    }
  }
  if (out.scans.empty()) throw std::runtime_error("bag '" + opts.bag + "' has no sensor_msgs/LaserScan on '" + opts.scan_topic + "'");
  if (!out.odom.empty()) {
    out.odom_source = "topic " + opts.odom_topic;
  } else if (!tf_odom.empty()) {
    out.odom = tf_odom;
    out.odom_source = "tf " + opts.odom_frame + " -> " + opts.base_frame;
  } else {
    throw std::runtime_error("bag '" + opts.bag + "' has no odometry (topic '" + opts.odom_topic + "' or tf " +
                             opts.odom_frame + " -> " + opts.base_frame + ")");
  }
  if (!opts.gt_topic.empty() && out.truth.empty())
    throw std::runtime_error("bag '" + opts.bag + "' has no nav_msgs/Odometry on '" + opts.gt_topic + "'");
  return out;
}

}  // namespace mbot_localization

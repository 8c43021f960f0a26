#include "bag_scans.h"

#include "mbot_common/ros/bag_reader.h"
#include "mbot_common/ros/msg_conversion.h"

namespace mbot_mapping {

BagScans readBagScans(const BagScanOptions& opts, const std::function<void(double)>& progress) {
  const bool use_tf = !opts.pose_tf_frame.empty();
  mbot_common::BagReadOptions ro;
  ro.bag = opts.bag;
  ro.scan_topic = opts.scan_topic;
  ro.base_frame = mbot_common::stripSlash(opts.base_frame);
  // Poses from the topic, or from the bag's tf below: no odom-frame fallback.
  ro.odom_topic = use_tf ? "" : opts.pose_topic;
  ro.odom_frame = "";
  ro.require_odom = !use_tf;
  mbot_common::BagData data = mbot_common::readBag(ro, progress);

  BagScans out;
  out.base_to_laser = data.base_to_laser;
  out.laser_from_tf = data.laser_from_tf;
  out.laser_frame = data.laser_frame;
  out.scans_in_bag = data.scans.size();
  out.pose_messages = use_tf ? 0 : data.odom_messages;
  out.duration = data.duration;
  const std::string pose_frame = mbot_common::stripSlash(opts.pose_tf_frame);
  auto poseAt = [&](double t, mbot_common::Pose2D* p) {
    return use_tf ? data.tfPose(pose_frame, ro.base_frame, t, p) : data.odom.at(t, p, opts.pose_tolerance);
  };
  for (auto& scan : data.scans) {
    ScanWithPoses s;
    s.scan = std::move(scan);
    if (poseAt(s.scan.stamp, &s.base_start) && poseAt(s.scan.endTime(), &s.base_end)) {
      out.scans.push_back(std::move(s));
    } else {
      ++out.scans_without_pose;
    }
  }
  return out;
}

}  // namespace mbot_mapping

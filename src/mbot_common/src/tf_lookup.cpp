#include "mbot_common/ros/tf_lookup.h"

#include <ros/console.h>

#include "mbot_common/ros/msg_conversion.h"

namespace mbot_common {

const char* tfErrorName(TfError e) {
  switch (e) {
    case TfError::kNone: return "";
    case TfError::kLookup: return "Lookup";
    case TfError::kNotFinite: return "NotFinite";
  }
  return "?";
}

TfPoseLookup::TfPoseLookup(const tf2_ros::Buffer& buffer, std::string who, double warn_period)
    : buffer_(buffer), who_(std::move(who)), warn_period_(warn_period) {}

TfPoseResult TfPoseLookup::lookup(const std::string& target, const std::string& source, const ros::Time& time,
                                  double timeout, bool warn) const {
  TfPoseResult r;
  try {
    // Without a timeout the 3-argument lookup: tf2_ros refuses a timeout on a buffer that no
    // listener thread fills.
    const auto tf = timeout > 0.0 ? buffer_.lookupTransform(target, source, time, ros::Duration(timeout))
                                  : buffer_.lookupTransform(target, source, time);
    r.pose = poseFromRos(tf.transform);
    r.stamp = tf.header.stamp;
    if (!isFinite(r.pose)) {
      r.error = TfError::kNotFinite;
      r.message = "the transform is not finite";
    }
  } catch (const tf2::TransformException& e) {
    r.error = TfError::kLookup;
    r.message = e.what();
  }
  if (!r.ok() && warn) {
    const double now = ros::WallTime::now().toSec();
    double& last = last_warn_[{target, source}];
    if (last == 0.0 || now - last >= warn_period_) {
      last = now;
      ROS_WARN("%s: no tf %s -> %s at %.3f: %s", who_.c_str(), target.c_str(), source.c_str(), time.toSec(),
               r.message.c_str());
    }
  }
  return r;
}

TfPoseResult TfPoseLookup::lookupThrough(const std::string& target, const std::string& via, const std::string& source,
                                         ros::Time* upper_stamp, bool warn) const {
  const TfPoseResult upper = lookup(target, via, ros::Time(0), 0.0, warn);
  if (!upper.ok()) return upper;
  TfPoseResult lower = lookup(via, source, ros::Time(0), 0.0, warn);
  if (!lower.ok()) return lower;
  if (upper_stamp) *upper_stamp = upper.stamp;
  lower.pose = compose(upper.pose, lower.pose);
  return lower;
}

}  // namespace mbot_common

#include "msg_conversion.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "mbot_common/ros/msg_conversion.h"
#include "mbot_firmware_bridge/ros/msg_conversion.h"

namespace mbot_sim {

ros::Time toRosTime(double t) {
  ros::Time r;
  r.fromNSec(static_cast<uint64_t>(std::llround(std::max(0.0, t) * 1e9)));
  return r;
}

mbot_msgs::WheelState toMsg(const WheelStateSample& s) {
  return mbot_firmware_bridge::wheelStateToMsg(s, toRosTime(s.stamp));
}

sensor_msgs::Imu toMsg(const ImuSample& s, const std::string& frame) {
  sensor_msgs::Imu m = mbot_firmware_bridge::imuToMsg(toRosTime(s.stamp), frame, s.gyro, s.accel, s.gyro_variance,
                                                      s.accel_variance);
  // Roll and pitch 1e-4: the robot stays level. Without orientation: REP 145 (imuToMsg).
  if (s.has_orientation) {
    mbot_firmware_bridge::setImuOrientation(mbot_common::quaternionFromYaw(s.yaw), {{1e-4, 1e-4, s.yaw_variance}}, &m);
  }
  return m;
}

sensor_msgs::LaserScan toMsg(const LidarScan& s, const std::string& frame) {
  sensor_msgs::LaserScan m;
  m.header.stamp = toRosTime(s.stamp);
  m.header.frame_id = frame;
  m.angle_min = static_cast<float>(s.angle_min);
  m.angle_increment = static_cast<float>(s.angle_increment);
  m.angle_max = static_cast<float>(s.angle_min + (s.ranges.size() - 1) * s.angle_increment);
  m.time_increment = static_cast<float>(s.time_increment);
  m.scan_time = static_cast<float>(s.scan_time);
  m.range_min = static_cast<float>(s.range_min);
  m.range_max = static_cast<float>(s.range_max);
  m.ranges = s.ranges;
  return m;
}

nav_msgs::Odometry toMsg(const GroundTruthSample& s, const std::string& frame,
                         const std::string& child_frame) {
  nav_msgs::Odometry m =
      mbot_firmware_bridge::odometryToMsg(toRosTime(s.stamp), frame, child_frame, s.pose, s.v, s.w);
  // Ground truth: exact; a tiny diagonal keeps consumers that invert it happy.
  mbot_firmware_bridge::setDiagonalCovariance(1e-9, 1e-9, &m);
  return m;
}

nav_msgs::OccupancyGrid toMsg(const GridWorld& world, const std::string& frame, const ros::Time& stamp) {
  const mbot_common::GridGeometry& g = world.geometry();
  std::vector<int8_t> data(g.size());
  for (int cy = 0; cy < g.height; ++cy) {
    for (int cx = 0; cx < g.width; ++cx) data[g.index(cx, cy)] = world.occupied(cx, cy) ? 100 : 0;
  }
  return mbot_common::gridToRos(g, data, frame, stamp);
}

mbot_msgs::LiftEncoder toMsg(const LiftEncoderSample& s) {
  mbot_msgs::LiftEncoder m;
  m.header.stamp = toRosTime(s.stamp);
  m.ticks = s.ticks;
  m.delta_ticks = s.delta_ticks;
  m.delta_time = static_cast<float>(s.delta_time);
  m.duty = static_cast<float>(s.duty);
  return m;
}

mbot_msgs::PalletArray toMsg(const PalletSample& s, const std::vector<PalletSpec>& specs, const std::string& frame) {
  mbot_msgs::PalletArray m;
  m.header.stamp = toRosTime(s.stamp);
  m.header.frame_id = frame;
  m.pallets.resize(s.pallets.size());
  for (size_t i = 0; i < s.pallets.size(); ++i) {
    mbot_msgs::Pallet& p = m.pallets[i];
    p.id = static_cast<int32_t>(i);
    p.tag_id = i < specs.size() ? specs[i].tag_id : -1;
    p.pose = mbot_common::poseToRos(s.pallets[i].pose);
    p.pose.position.z = s.pallets[i].lift;
    p.lift = static_cast<float>(s.pallets[i].lift);
    p.carried = s.pallets[i].carried;
  }
  return m;
}

mbot_msgs::ConeArray conesToMsg(const std::vector<SceneCone>& cones, const std::string& frame, const ros::Time& stamp) {
  mbot_msgs::ConeArray m;
  m.header.stamp = stamp;
  m.header.frame_id = frame;
  for (const SceneCone& c : cones) {
    mbot_msgs::Cone out;
    out.colour = coneColourName(c.colour);
    out.position.x = c.x;
    out.position.y = c.y;
    out.confidence = 1.0f;
    out.sightings = 0;
    m.cones.push_back(out);
  }
  return m;
}

visualization_msgs::MarkerArray palletMarkers(const std::vector<PalletState>& states,
                                              const std::vector<PalletSpec>& specs, const std::string& frame,
                                              const ros::Time& stamp) {
  visualization_msgs::MarkerArray a;
  for (size_t i = 0; i < states.size() && i < specs.size(); ++i) {
    const PalletSpec& p = specs[i];
    visualization_msgs::Marker box;
    box.header.frame_id = frame;
    box.header.stamp = stamp;
    box.ns = "pallets";
    box.id = static_cast<int>(i);
    box.type = visualization_msgs::Marker::CUBE;
    box.action = visualization_msgs::Marker::ADD;
    box.pose = mbot_common::poseToRos(states[i].pose);
    box.pose.position.z = states[i].lift + 0.5 * p.height;
    box.scale.x = p.depth;
    box.scale.y = p.width;
    box.scale.z = p.height;
    box.color.r = 0.69f;
    box.color.g = 0.50f;
    box.color.b = 0.28f;
    box.color.a = 1.0f;
    visualization_msgs::Marker text = box;
    text.ns = "pallets_text";
    text.type = visualization_msgs::Marker::TEXT_VIEW_FACING;
    text.pose.position.z = states[i].lift + p.height + 0.06;
    text.scale.x = text.scale.y = 0.0;
    text.scale.z = 0.06;
    text.color.r = text.color.g = text.color.b = 1.0f;
    text.text = "pallet " + std::to_string(i) + (p.tag_id >= 0 ? " tag " + std::to_string(p.tag_id) : std::string()) +
                (states[i].carried ? " (carried)" : "");
    a.markers.push_back(box);
    a.markers.push_back(text);
  }
  return a;
}

sensor_msgs::CameraInfo toMsg(const CameraInfoFile& info, const std::string& frame) {
  sensor_msgs::CameraInfo m;
  m.header.frame_id = frame;
  m.width = static_cast<uint32_t>(info.intrinsics.width);
  m.height = static_cast<uint32_t>(info.intrinsics.height);
  m.distortion_model = info.distortion_model;
  m.D = info.distortion;
  std::copy(info.camera_matrix.begin(), info.camera_matrix.end(), m.K.begin());
  std::copy(info.rectification_matrix.begin(), info.rectification_matrix.end(), m.R.begin());
  std::copy(info.projection_matrix.begin(), info.projection_matrix.end(), m.P.begin());
  return m;
}

}  // namespace mbot_sim

#include "estimate_msgs.h"

#include <algorithm>

#include "mbot_common/ros/msg_conversion.h"

namespace mbot_localization {

geometry_msgs::PoseWithCovarianceStamped poseEstimateToRos(const mbot_common::Pose2D& pose,
                                                           const std::array<double, 9>& covariance,
                                                           const std_msgs::Header& header) {
  geometry_msgs::PoseWithCovarianceStamped p;
  p.header = header;
  p.pose.pose = mbot_common::poseToRos(pose);
  const int idx[3] = {0, 1, 5};  // x, y, yaw in the 6x6 covariance
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) p.pose.covariance[idx[r] * 6 + idx[c]] = covariance[r * 3 + c];
  return p;
}

visualization_msgs::Marker covarianceEllipseMarker(const mbot_common::Pose2D& pose,
                                                   const std::array<double, 9>& covariance,
                                                   const std_msgs::Header& header, const std::string& ns) {
  const CovarianceEllipse e = covarianceEllipse(covariance);
  visualization_msgs::Marker m;
  m.header = header;
  m.ns = ns;
  m.id = 0;
  m.type = visualization_msgs::Marker::CYLINDER;
  m.action = visualization_msgs::Marker::ADD;
  m.pose.position.x = pose.x;
  m.pose.position.y = pose.y;
  m.pose.position.z = 0.01;
  m.pose.orientation = mbot_common::quaternionFromYaw(e.angle);
  m.scale.x = std::max(0.001, 2.0 * e.semi_major);
  m.scale.y = std::max(0.001, 2.0 * e.semi_minor);
  m.scale.z = 0.02;
  m.color.r = 0.2f;
  m.color.g = 0.4f;
  m.color.b = 1.0f;
  m.color.a = 0.4f;
  return m;
}

geometry_msgs::PoseArray particleCloudToRos(const ParticleSet& particles, const std_msgs::Header& header) {
  geometry_msgs::PoseArray a;
  a.header = header;
  a.poses.reserve(particles.size());
  for (const Particle& q : particles) a.poses.push_back(mbot_common::poseToRos(q.pose()));
  return a;
}

}  // namespace mbot_localization

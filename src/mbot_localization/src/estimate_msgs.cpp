#include "estimate_msgs.h"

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

geometry_msgs::PoseArray particleCloudToRos(const ParticleSet& particles, const std_msgs::Header& header) {
  geometry_msgs::PoseArray a;
  a.header = header;
  a.poses.reserve(particles.size());
  for (const Particle& q : particles) a.poses.push_back(mbot_common::poseToRos(q.pose()));
  return a;
}

}  // namespace mbot_localization

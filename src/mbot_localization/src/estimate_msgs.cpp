#include "estimate_msgs.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "mbot_common/ros/msg_conversion.h"

namespace mbot_localization {

namespace {
float finiteOrZero(double v) { return std::isfinite(v) ? static_cast<float>(v) : 0.0f; }
}  // namespace

mbot_msgs::LocalizationStatus localizationStatusToRos(LocalizationStatus s, double fit, double fit_mean,
                                                      size_t particles, const std_msgs::Header& header) {
  mbot_msgs::LocalizationStatus m;
  m.header = header;
  switch (s) {
    case LocalizationStatus::kUninitialized: m.state = mbot_msgs::LocalizationStatus::UNINITIALIZED; break;
    case LocalizationStatus::kGlobal: m.state = mbot_msgs::LocalizationStatus::GLOBAL; break;
    case LocalizationStatus::kLocalized: m.state = mbot_msgs::LocalizationStatus::LOCALIZED; break;
    case LocalizationStatus::kLost: m.state = mbot_msgs::LocalizationStatus::LOST; break;
  }
  m.state_name = statusName(s);
  m.fit = finiteOrZero(fit);
  m.fit_mean = finiteOrZero(fit_mean);
  m.particles = static_cast<uint32_t>(particles);
  return m;
}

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

visualization_msgs::MarkerArray poseGraphMarkers(const PoseGraph& graph, const std_msgs::Header& header) {
  visualization_msgs::MarkerArray out;
  visualization_msgs::Marker clear;
  clear.action = visualization_msgs::Marker::DELETEALL;
  out.markers.push_back(clear);
  auto make = [&](const char* ns, int type, double width, float r, float g, float b) {
    visualization_msgs::Marker m;
    m.header = header;
    m.ns = ns;
    m.type = type;
    m.action = visualization_msgs::Marker::ADD;
    m.pose.orientation.w = 1.0;
    m.scale.x = m.scale.y = m.scale.z = width;
    m.color.r = r;
    m.color.g = g;
    m.color.b = b;
    m.color.a = 1.0f;
    return m;
  };
  auto point = [](const mbot_common::Pose2D& p) {
    geometry_msgs::Point q;
    q.x = p.x;
    q.y = p.y;
    q.z = 0.03;
    return q;
  };
  visualization_msgs::Marker nodes = make("nodes", visualization_msgs::Marker::SPHERE_LIST, 0.03, 0.2f, 0.5f, 1.0f);
  for (const auto& p : graph.poses()) nodes.points.push_back(point(p));
  visualization_msgs::Marker chain = make("edges", visualization_msgs::Marker::LINE_LIST, 0.005, 0.7f, 0.7f, 0.7f);
  visualization_msgs::Marker loops = make("loop_closures", visualization_msgs::Marker::LINE_LIST, 0.012, 0.1f, 1.0f, 0.2f);
  for (const PoseGraphEdge& e : graph.edges()) {
    if (e.from < 0 || e.to < 0 || static_cast<size_t>(e.from) >= graph.size() || static_cast<size_t>(e.to) >= graph.size()) {
      continue;
    }
    visualization_msgs::Marker& m = std::abs(e.to - e.from) == 1 ? chain : loops;
    m.points.push_back(point(graph.pose(e.from)));
    m.points.push_back(point(graph.pose(e.to)));
  }
  for (auto* m : {&nodes, &chain, &loops}) {
    if (!m->points.empty()) out.markers.push_back(*m);
  }
  return out;
}

geometry_msgs::PoseArray particleCloudToRos(const ParticleSet& particles, const std_msgs::Header& header) {
  geometry_msgs::PoseArray a;
  a.header = header;
  a.poses.reserve(particles.size());
  for (const Particle& q : particles) a.poses.push_back(mbot_common::poseToRos(q.pose()));
  return a;
}

}  // namespace mbot_localization

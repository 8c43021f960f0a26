// The messages mcl_node and slam_node publish for an estimate: tf map -> odom, the pose with
// its covariance, its covariance ellipse, the particle cloud and the localization status. ROS glue.
#pragma once

#include <geometry_msgs/PoseArray.h>
#include <geometry_msgs/PoseWithCovarianceStamped.h>
#include <geometry_msgs/TransformStamped.h>
#include <mbot_msgs/LocalizationStatus.h>
#include <std_msgs/Header.h>
#include <visualization_msgs/Marker.h>
#include <visualization_msgs/MarkerArray.h>

#include <array>
#include <string>

#include "mbot_common/pose2d.h"
#include "mbot_localization/particle.h"
#include "mbot_localization/particle_filter.h"
#include "mbot_localization/pose_graph.h"

namespace mbot_localization {

/// The pose with its x, y, yaw covariance (row-major 3x3) in the x, y, yaw rows and columns of
/// the message's 6x6 covariance (the others 0).
geometry_msgs::PoseWithCovarianceStamped poseEstimateToRos(const mbot_common::Pose2D& pose,
                                                           const std::array<double, 9>& covariance,
                                                           const std_msgs::Header& header);

/// The 95 % position ellipse of the estimate (covarianceEllipse) as a flat translucent
/// cylinder at the pose, 2 cm high; an ellipse smaller than 1 mm is drawn 1 mm wide.
visualization_msgs::Marker covarianceEllipseMarker(const mbot_common::Pose2D& pose,
                                                   const std::array<double, 9>& covariance,
                                                   const std_msgs::Header& header, const std::string& ns);

/// The pose graph for rviz: DELETEALL, then namespace `nodes` (SPHERE_LIST at the optimised
/// node poses), `edges` (LINE_LIST, grey: edges between consecutive nodes, the chain) and
/// `loop_closures` (LINE_LIST, green: every other edge). Empty namespaces are left out.
visualization_msgs::MarkerArray poseGraphMarkers(const PoseGraph& graph, const std_msgs::Header& header);

/// `localization_status`: the filter's state with the fit of the last update and its long-run
/// mean (non-finite values as 0) and the particle count.
mbot_msgs::LocalizationStatus localizationStatusToRos(LocalizationStatus s, double fit, double fit_mean,
                                                      size_t particles, const std_msgs::Header& header);

/// The particles' poses.
geometry_msgs::PoseArray particleCloudToRos(const ParticleSet& particles, const std_msgs::Header& header);

}  // namespace mbot_localization

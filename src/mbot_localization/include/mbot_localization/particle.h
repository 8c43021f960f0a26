// Particles, log-space weight normalisation, effective sample size and the pose estimate
// (weighted mean of the dominant cluster). Core library: no ROS headers.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "mbot_common/pose2d.h"

namespace mbot_localization {

struct Particle {
  double x = 0.0;      ///< [m] map frame
  double y = 0.0;      ///< [m]
  double theta = 0.0;  ///< [rad]
  double log_w = 0.0;  ///< natural log of the (unnormalised or normalised) weight
  mbot_common::Pose2D pose() const { return {x, y, theta}; }
};

using ParticleSet = std::vector<Particle>;

/// Normalises the log-weights in place so that sum(exp(log_w)) == 1 (log-sum-exp with the
/// maximum subtracted: exact for any finite values, e.g. -1e6 and 0). Non-finite log-weights
/// (NaN, -Inf) become weight 0 (log_w = -Inf); when no particle has a finite log-weight all get
/// the uniform weight. Returns the log of the sum of the weights before normalisation.
double normalizeLogWeights(ParticleSet* particles);

/// 1 / sum(w^2) of normalised weights (N for uniform weights, 1 when one particle holds all).
double effectiveSampleSize(const ParticleSet& particles);

struct ClusterOptions {
  double cell_size = 0.25;  ///< xy bin edge for clustering [m], > 0
  bool valid(std::string* why) const;
};

/// Pose estimate with covariance of x, y, theta (row-major 3x3; theta variance from the
/// circular spread).
struct PoseEstimate {
  mbot_common::Pose2D pose;
  std::array<double, 9> covariance{};
  double cluster_weight = 0.0;  ///< fraction of the total weight in the dominant cluster, [0, 1]
  size_t cluster_size = 0;      ///< particles in the dominant cluster
  size_t clusters = 0;          ///< number of clusters
  double stdX() const;
  double stdY() const;
  double stdTheta() const;
};

/// The ellipse of an x, y covariance (the upper-left 2x2 of a row-major 3x3): semi-axes `k`
/// standard deviations long along the eigenvectors (k = sqrt(5.991): 95 % of a 2D Gaussian),
/// `angle` of the major axis from +x [rad, (-pi/2, pi/2]]. Negative or non-finite variances
/// count as 0.
struct CovarianceEllipse {
  double semi_major = 0.0, semi_minor = 0.0, angle = 0.0;
};
constexpr double kEllipse95 = 2.447746830680816;  ///< sqrt(chi-square(2 dof) at 0.95 = 5.991)
CovarianceEllipse covarianceEllipse(const std::array<double, 9>& covariance, double k = kEllipse95);

/// Clusters the particles by connecting occupied xy bins (8-neighbourhood) and returns the
/// weighted mean (circular mean for theta) and covariance of the heaviest cluster. Weights are
/// exp(log_w) relative to the largest (need not be normalised). Empty set: zero pose, 0 weight.
PoseEstimate estimatePose(const ParticleSet& particles, const ClusterOptions& opts = ClusterOptions());

}  // namespace mbot_localization

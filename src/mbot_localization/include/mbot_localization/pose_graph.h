// A 2D pose graph (SE(2) nodes, relative-pose edges with an information matrix) and its
// Gauss-Newton optimiser (sparse Cholesky, Eigen). Loop-closure edges can carry a Cauchy robust
// kernel so that a wrong closure is down-weighted instead of bending the whole map.
// Error of an edge i -> j with measurement z: e = t2v(z^-1 * (x_i^-1 * x_j)) (Grisetti et al.,
// "A tutorial on graph-based SLAM", 2010). Core library: no ROS headers.
#pragma once

#include <array>
#include <vector>

#include "mbot_common/pose2d.h"
#include "mbot_localization/particle.h"

namespace mbot_localization {

struct PoseGraphEdge {
  int from = 0, to = 0;
  mbot_common::Pose2D measurement;                  ///< pose of `to` in the frame of `from`
  /// Information matrix (inverse covariance) of the error (x, y, theta in the frame of the
  /// measured `to` pose), row-major and symmetric.
  std::array<double, 9> information{};
  bool robust = false;                 ///< Cauchy kernel on this edge
  /// Diagonal information from standard deviations [m, m, rad].
  void setStdDevs(double sigma_x, double sigma_y, double sigma_theta);
};

struct PoseGraphOptions {
  int max_iterations = 20;     ///< Gauss-Newton iterations per optimisation, >= 1
  double stop_step = 1e-5;     ///< stop when the largest update is below this (m or rad), > 0
  double cauchy_scale = 3.0;   ///< Cauchy kernel width on the normalised error (chi), > 0
  bool valid(std::string* why) const;
};

struct PoseGraphStats {
  int iterations = 0;
  double chi2_before = 0.0, chi2_after = 0.0;  ///< sum of e^T Omega e (robust edges unweighted)
};

class PoseGraph {
 public:
  explicit PoseGraph(const PoseGraphOptions& opts = PoseGraphOptions());
  /// Adds a node at an initial pose; returns its index. Node 0 is held fixed.
  int addNode(const mbot_common::Pose2D& pose);
  /// Adds an edge between existing nodes (throws std::out_of_range otherwise).
  void addEdge(const PoseGraphEdge& e);
  size_t size() const { return poses_.size(); }
  const mbot_common::Pose2D& pose(int i) const { return poses_[static_cast<size_t>(i)]; }
  const std::vector<mbot_common::Pose2D>& poses() const { return poses_; }
  const std::vector<PoseGraphEdge>& edges() const { return edges_; }
  /// chi^2 = e^T Omega e of one edge at the current poses.
  double edgeChi2(const PoseGraphEdge& e) const;
  /// Gauss-Newton on every node but node 0.
  PoseGraphStats optimize();
  /// Adds a loop edge, optimises, and undoes both (edge and poses) when the edge does not fit:
  /// its own chi^2 after optimising exceeds `max_chi2`, or it raised the sum of the other
  /// edges' chi^2 by more than `max_increase`. Returns true when the edge was kept.
  bool addCheckedEdge(const PoseGraphEdge& e, double max_chi2, double max_increase);
  /// Sum of every edge's chi^2 divided by its degrees of freedom (3 per edge minus 3 per free
  /// node): about 1 when the edges' covariances describe their errors, far above when some
  /// edges contradict the rest. 0 with no redundant edge.
  double normalizedChi2() const;
  void clear();

 private:
  PoseGraphOptions opts_;
  std::vector<mbot_common::Pose2D> poses_;
  std::vector<PoseGraphEdge> edges_;
};

}  // namespace mbot_localization

#include "mbot_localization/pose_graph.h"

#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>
#include <cmath>
#include <stdexcept>
#include <string>

namespace mbot_localization {

using mbot_common::Pose2D;
using mbot_common::wrapAngle;

bool PoseGraphOptions::valid(std::string* why) const {
  if (max_iterations < 1) {
    *why = "graph_max_iterations must be >= 1";
    return false;
  }
  if (!(stop_step > 0.0) || !(cauchy_scale > 0.0)) {
    *why = "graph stop step and loop_cauchy_scale must be > 0";
    return false;
  }
  return true;
}

void PoseGraphEdge::setStdDevs(double sigma_x, double sigma_y, double sigma_theta) {
  information = {1.0 / (sigma_x * sigma_x), 0.0, 0.0, 0.0, 1.0 / (sigma_y * sigma_y), 0.0, 0.0, 0.0, 1.0 / (sigma_theta * sigma_theta)};
}

PoseGraph::PoseGraph(const PoseGraphOptions& opts) : opts_(opts) {
  std::string why;
  if (!opts_.valid(&why)) throw std::invalid_argument(why);
}

int PoseGraph::addNode(const Pose2D& pose) {
  poses_.push_back(pose);
  return static_cast<int>(poses_.size()) - 1;
}

void PoseGraph::addEdge(const PoseGraphEdge& e) {
  const int n = static_cast<int>(poses_.size());
  if (e.from < 0 || e.to < 0 || e.from >= n || e.to >= n || e.from == e.to) throw std::out_of_range("pose graph edge between unknown nodes");
  edges_.push_back(e);
}

void PoseGraph::clear() {
  poses_.clear();
  edges_.clear();
}

namespace {
Eigen::Matrix3d information(const PoseGraphEdge& e) {
  return Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(e.information.data());
}

// Error of edge e at poses xi, xj.
Eigen::Vector3d edgeError(const Pose2D& xi, const Pose2D& xj, const Pose2D& z) {
  const Pose2D d = between(xi, xj);
  const double cz = std::cos(z.theta), sz = std::sin(z.theta);
  const double ex = d.x - z.x, ey = d.y - z.y;
  return {cz * ex + sz * ey, -sz * ex + cz * ey, wrapAngle(d.theta - z.theta)};
}
}  // namespace

double PoseGraph::edgeChi2(const PoseGraphEdge& e) const {
  const Eigen::Vector3d r = edgeError(poses_[e.from], poses_[e.to], e.measurement);
  return r.dot(information(e) * r);
}

PoseGraphStats PoseGraph::optimize() {
  PoseGraphStats st;
  const int n = static_cast<int>(poses_.size());
  auto total = [&]() {
    double c = 0.0;
    for (const auto& e : edges_) c += edgeChi2(e);
    return c;
  };
  st.chi2_before = total();
  if (n < 2 || edges_.empty()) {
    st.chi2_after = st.chi2_before;
    return st;
  }
  const int dim = 3 * (n - 1);  // node 0 fixed
  std::vector<Eigen::Triplet<double>> trip;
  Eigen::VectorXd b(dim);
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver;
  bool analysed = false;
  for (int it = 0; it < opts_.max_iterations; ++it) {
    trip.clear();
    trip.reserve(edges_.size() * 36 + static_cast<size_t>(dim));
    b.setZero();
    for (const auto& e : edges_) {
      const Pose2D& xi = poses_[e.from];
      const Pose2D& xj = poses_[e.to];
      const Eigen::Vector3d r = edgeError(xi, xj, e.measurement);
      const double ci = std::cos(xi.theta), si = std::sin(xi.theta);
      const double cz = std::cos(e.measurement.theta), sz = std::sin(e.measurement.theta);
      Eigen::Matrix2d RiT, RzT, dRiT;
      RiT << ci, si, -si, ci;
      RzT << cz, sz, -sz, cz;
      dRiT << -si, ci, -ci, -si;
      const Eigen::Vector2d dt(xj.x - xi.x, xj.y - xi.y);
      Eigen::Matrix3d A = Eigen::Matrix3d::Zero(), B = Eigen::Matrix3d::Zero();
      A.block<2, 2>(0, 0) = -RzT * RiT;
      A.block<2, 1>(0, 2) = RzT * dRiT * dt;
      A(2, 2) = -1.0;
      B.block<2, 2>(0, 0) = RzT * RiT;
      B(2, 2) = 1.0;
      Eigen::Matrix3d omega = information(e);
      if (e.robust) {
        const double chi2 = r.dot(omega * r);
        const double c2 = opts_.cauchy_scale * opts_.cauchy_scale;
        omega *= 1.0 / (1.0 + chi2 / c2);
      }
      const int bi = 3 * (e.from - 1), bj = 3 * (e.to - 1);
      const Eigen::Matrix3d Hii = A.transpose() * omega * A, Hij = A.transpose() * omega * B,
                            Hjj = B.transpose() * omega * B;
      const Eigen::Vector3d gi = A.transpose() * omega * r, gj = B.transpose() * omega * r;
      for (int u = 0; u < 3; ++u) {
        for (int v = 0; v < 3; ++v) {
          if (e.from > 0) trip.emplace_back(bi + u, bi + v, Hii(u, v));
          if (e.to > 0) trip.emplace_back(bj + u, bj + v, Hjj(u, v));
          if (e.from > 0 && e.to > 0) {
            trip.emplace_back(bi + u, bj + v, Hij(u, v));
            trip.emplace_back(bj + v, bi + u, Hij(u, v));
          }
        }
        if (e.from > 0) b[bi + u] += gi[u];
        if (e.to > 0) b[bj + u] += gj[u];
      }
    }
    for (int k = 0; k < dim; ++k) trip.emplace_back(k, k, 1e-9);  // keeps nodes without edges solvable
    Eigen::SparseMatrix<double> H(dim, dim);
    H.setFromTriplets(trip.begin(), trip.end());
    if (!analysed) {
      solver.analyzePattern(H);
      analysed = true;
    }
    solver.factorize(H);
    if (solver.info() != Eigen::Success) break;
    const Eigen::VectorXd dx = solver.solve(-b);
    if (solver.info() != Eigen::Success || !dx.allFinite()) break;
    for (int k = 1; k < n; ++k) {
      Pose2D& p = poses_[k];
      p.x += dx[3 * (k - 1)];
      p.y += dx[3 * (k - 1) + 1];
      p.theta = wrapAngle(p.theta + dx[3 * (k - 1) + 2]);
    }
    st.iterations = it + 1;
    if (dx.lpNorm<Eigen::Infinity>() < opts_.stop_step) break;
  }
  st.chi2_after = total();
  return st;
}

bool PoseGraph::addCheckedEdge(const PoseGraphEdge& e, double max_chi2, double max_increase) {
  const std::vector<Pose2D> before = poses_;
  double others_before = 0.0, others_after = 0.0;
  for (const PoseGraphEdge& x : edges_) others_before += edgeChi2(x);
  addEdge(e);
  optimize();
  for (size_t q = 0; q + 1 < edges_.size(); ++q) others_after += edgeChi2(edges_[q]);
  if (edgeChi2(edges_.back()) > max_chi2 || others_after - others_before > max_increase) {
    edges_.pop_back();
    poses_ = before;
    return false;
  }
  return true;
}

double PoseGraph::normalizedChi2() const {
  const long dof = 3 * static_cast<long>(edges_.size()) - 3 * (static_cast<long>(poses_.size()) - 1);
  if (dof <= 0) return 0.0;
  double c = 0.0;
  for (const auto& e : edges_) c += edgeChi2(e);
  return c / static_cast<double>(dof);
}

}  // namespace mbot_localization

#include "mbot_localization/slam.h"

#include <Eigen/Cholesky>
#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

namespace mbot_localization {

using mbot_common::Pose2D;
using mbot_common::compose;

bool parseSlamMode(const std::string& s, SlamMode* m) {
  if (s == "mapping" || s == "mapping_only") {
    *m = SlamMode::kMappingOnly;
  } else if (s == "localization" || s == "localization_only") {
    *m = SlamMode::kLocalizationOnly;
  } else if (s == "full" || s == "slam") {
    *m = SlamMode::kFull;
  } else {
    return false;
  }
  return true;
}

const char* slamModeName(SlamMode m) {
  return m == SlamMode::kMappingOnly ? "mapping_only" : (m == SlamMode::kLocalizationOnly ? "localization_only" : "full");
}

SlamOptions defaultSlamOptions() {
  SlamOptions o;
  o.filter.num_particles = 100;
  o.filter.global_particles = 100;
  o.filter.alpha_slow = 0.0;
  o.filter.sensor.type = SensorModelType::kLikelihoodField;
  o.filter.sensor.beam_stride = 0;
  o.filter.sensor.max_range = 0.0;
  o.filter.sensor.sigma_hit = 0.0;
  o.mapper.insert.max_range = 0.0;
  o.field_update_interval = 5;
  o.matcher.window_xy = 1.0;
  return o;
}

namespace {
// Row-major 3x3 arrays (edge information, covariances) as Eigen matrices and back.
Eigen::Matrix3d toMatrix(const std::array<double, 9>& a) { return Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(a.data()); }
std::array<double, 9> toArray(const Eigen::Matrix3d& m) {
  std::array<double, 9> a{};
  Eigen::Map<Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(a.data()) = m;
  return a;
}
// The rotation by theta in x, y, identity in heading.
Eigen::Matrix3d planarRotation(double theta) {
  Eigen::Matrix3d r = Eigen::Matrix3d::Identity();
  r.block<2, 2>(0, 0) << std::cos(theta), -std::sin(theta), std::sin(theta), std::cos(theta);
  return r;
}
}  // namespace

std::string resolveSensorDefaults(const SlamOptions& requested, const mbot_common::LaserScanData* scan, SlamOptions* out) {
  *out = requested;
  SensorDefaultsRule rule;
  rule.stride_step = M_PI / 180.0;  // SLAM scan-matches every beam of a 1 degree step
  std::string summary =
      resolveSensorModelDefaults(requested.filter.sensor, scan, out->mapper.grid.resolution, rule, &out->filter.sensor);
  const bool auto_insert = !(out->mapper.insert.max_range > 0.0);
  if (auto_insert) out->mapper.insert.max_range = out->filter.sensor.max_range;
  char buf[96];
  std::snprintf(buf, sizeof(buf), ", map_max_range %.3g m (%s)", out->mapper.insert.max_range, auto_insert ? "derived" : "set");
  summary += buf;
  if (scan) summary += "; laser: " + describeLaser(*scan);
  return summary;
}

namespace {
// The options with the sensor-dependent values of a nominal laser (before the first scan).
SlamOptions nominal(const SlamOptions& o) {
  SlamOptions r;
  resolveSensorDefaults(o, nullptr, &r);
  return r;
}
}  // namespace

bool SlamOptions::valid(std::string* why) const {
  if (refine_iterations < 1) {
    *why = "refine_iterations must be >= 1";
    return false;
  }
  if (!(refine_step_xy > 0.0) || !(refine_step_theta > 0.0) || !(refine_min_step_xy > 0.0)) {
    *why = "refine_step_xy, refine_step_theta and refine_min_step_xy must be > 0";
    return false;
  }
  if (field_update_interval < 1) {
    *why = "field_update_interval must be >= 1";
    return false;
  }
  if (!(node_distance > 0.0) || !(node_angle > 0.0)) {
    *why = "node_distance and node_angle must be > 0";
    return false;
  }
  if (local_map_rebuild_nodes < 1) {
    *why = "local_map_rebuild_nodes must be >= 1";
    return false;
  }
  if (local_map_nodes < 1 || loop_submap_nodes < 1 || loop_every < 1) {
    *why = "local_map_nodes >= 1, loop_submap_nodes >= 1 and loop_every >= 1 are required";
    return false;
  }
  if (!(odom_sigma_xy > 0.0) || !(odom_sigma_theta > 0.0) || !(loop_sigma_xy > 0.0) || !(loop_sigma_theta > 0.0)) {
    *why = "odom_sigma_xy, odom_sigma_theta, loop_sigma_xy and loop_sigma_theta must be > 0";
    return false;
  }
  if (!(loop_search_radius > 0.0) || !(loop_min_path >= 0.0) || !(loop_max_chi2 > 0.0) || !(loop_max_chi2_increase > 0.0)) {
    *why = "loop_search_radius > 0, loop_min_path >= 0, loop_max_chi2 > 0 and loop_max_chi2_increase > 0 are required";
    return false;
  }
  if (!(loop_window_base >= 0.0) || !(loop_window_per_m >= 0.0)) {
    *why = "loop_window_base and loop_window_per_m must be >= 0";
    return false;
  }
  if (!(polish_sigma > 0.0) || !(polish_step_xy > 0.0) || !(polish_step_theta > 0.0)) {
    *why = "polish_sigma, polish_step_xy and polish_step_theta must be > 0";
    return false;
  }
  if (!(match_cov_step_xy > 0.0) || !(match_cov_step_theta > 0.0) || match_cov_half < 1 || !(match_cov_points > 0.0)) {
    *why = "match_cov_step_xy > 0, match_cov_step_theta > 0, match_cov_half >= 1 and match_cov_points > 0 are required";
    return false;
  }
  if (!(frontend_degenerate_std > 0.0)) {
    *why = "frontend_degenerate_std must be > 0";
    return false;
  }
  if (!(weak_match_score >= 0.0 && weak_match_score <= 1.0)) {
    *why = "weak_match_score must be in [0, 1]";
    return false;
  }
  if (!(loop_window_sigmas >= 0.0)) {
    *why = "loop_window_sigmas must be >= 0";
    return false;
  }
  if (!(loop_min_score > 0.0 && loop_min_score <= 1.0)) {
    *why = "loop_min_score must be in (0, 1]";
    return false;
  }
  if (!(loop_short_path >= 0.0) || !(loop_short_min_score >= loop_min_score && loop_short_min_score <= 1.0)) {
    *why = "loop_short_path must be >= 0 and loop_short_min_score in [loop_min_score, 1]";
    return false;
  }
  if (filter.sensor.max_range < 0.0 || mapper.insert.max_range < 0.0 || filter.sensor.sigma_hit < 0.0 || filter.sensor.beam_stride < 0) {
    *why = "max_range, map_max_range, sigma_hit and beam_stride must be > 0, or 0 (from the laser)";
    return false;
  }
  // The sensor-dependent values may be 0 (from the laser): check the rest with nominal ones.
  const SlamOptions r = nominal(*this);
  return matcher.valid(why) && pose_graph.valid(why) && r.filter.valid(why) && r.mapper.valid(why);
}

namespace {
const SlamOptions& checked(const SlamOptions& o) {
  std::string why;
  if (!o.valid(&why)) throw std::invalid_argument(why);
  return o;
}
// The relative motion a -> b applied to p.
Pose2D carry(const Pose2D& p, const Pose2D& a, const Pose2D& b) {
  return compose(p, between(a, b));
}
}  // namespace

namespace {
// The end points of the beams that hit something (robot frame), for the matcher.
std::vector<std::pair<float, float>> hitPoints(const std::vector<PreparedBeam>& beams) {
  std::vector<std::pair<float, float>> pts;
  for (const PreparedBeam& b : beams) {
    if (!b.max_range) pts.emplace_back(b.ex, b.ey);
  }
  return pts;
}

PoseGraphEdge makeEdge(int from, int to, const Pose2D& z, double sigma_xy, double sigma_theta, bool robust) {
  PoseGraphEdge e;
  e.from = from;
  e.to = to;
  e.measurement = z;
  e.setStdDevs(sigma_xy, sigma_xy, sigma_theta);
  e.robust = robust;
  return e;
}

ScanMatcherOptions polishOptions(const SlamOptions& o) {
  ScanMatcherOptions m;
  m.fine_sigma = m.coarse_sigma = o.polish_sigma;
  return m;
}
}  // namespace

Slam::Slam(const SlamOptions& opts)
    : requested_(checked(opts)),
      opts_(nominal(opts)),
      mapper_(opts_.mapper),
      filter_(opts_.filter),
      graph_(opts_.pose_graph),
      matcher_(opts_.matcher),
      polisher_(polishOptions(opts_)),
      track_(opts_.mapper),
      global_(opts_.mapper) {}

namespace {
// Grid options whose initial extent is centred on (x, y), the origin on a multiple of the
// resolution (so every grid built from them shares cell boundaries).
mbot_mapping::MapperOptions centredOn(mbot_mapping::MapperOptions mo, double x, double y) {
  const double res = mo.grid.resolution;
  mo.grid.origin_x = (std::floor(x / res) - mo.grid.width / 2) * res;
  mo.grid.origin_y = (std::floor(y / res) - mo.grid.height / 2) * res;
  return mo;
}
}  // namespace

void Slam::applySensorDefaults(const mbot_common::LaserScanData& scan, const Pose2D& first) {
  sensor_resolved_ = true;
  sensor_summary_ = resolveSensorDefaults(requested_, &scan, &opts_);
  // The map covers what is seen, wherever odometry starts: centred on the first pose (a log
  // whose odometry starts 555 m out no longer grows a grid that includes the origin).
  if (opts_.mode != SlamMode::kLocalizationOnly && std::isfinite(first.x) && std::isfinite(first.y)) {
    opts_.mapper = centredOn(opts_.mapper, first.x, first.y);
  }
  mapper_ = mbot_mapping::Mapper(opts_.mapper);
  filter_ = ParticleFilter(opts_.filter);
  if (have_fixed_map_) filter_.setMap(fixed_map_);
  track_ = mbot_mapping::Mapper(opts_.mapper);
  global_ = mbot_mapping::Mapper(opts_.mapper);
}

const mbot_mapping::OccupancyGrid& Slam::grid() const {
  if (!(opts_.graph && opts_.mode == SlamMode::kFull)) return mapper_.grid();
  if (global_stale_) {
    global_ = mbot_mapping::Mapper(opts_.mapper);
    global_nodes_ = 0;
    global_stale_ = false;
  }
  for (; global_nodes_ < nodes_.size(); ++global_nodes_) {
    const Node& n = nodes_[global_nodes_];
    const Pose2D& p = graph_.pose(static_cast<int>(global_nodes_));
    global_.addScan(n.scan, p, compose(p, n.end), base_to_laser_);
  }
  return global_.grid();
}

std::vector<Pose2D> Slam::trajectory() const {
  std::vector<Pose2D> out;
  out.reserve(refs_.size());
  for (const ScanRef& r : refs_) out.push_back(r.node < 0 ? r.rel : compose(graph_.pose(r.node), r.rel));
  return out;
}

mbot_mapping::OccupancyGrid Slam::buildGrid(const std::vector<int>& ids) const {
  const double margin = opts_.mapper.insert.max_range + 1.0;
  double x0 = std::numeric_limits<double>::max(), y0 = x0, x1 = -x0, y1 = -x0;
  for (int i : ids) {
    const Pose2D& p = graph_.pose(i);
    x0 = std::min(x0, p.x);
    y0 = std::min(y0, p.y);
    x1 = std::max(x1, p.x);
    y1 = std::max(y1, p.y);
  }
  mbot_mapping::MapperOptions mo = opts_.mapper;
  const double res = mo.grid.resolution;
  mo.grid.grow = false;
  // The origin on a multiple of the resolution: every rebuilt grid shares the cell boundaries of
  // the others (a sub-cell shift between rebuilds moves the map under the filter).
  mo.grid.origin_x = std::floor((x0 - margin) / res) * res;
  mo.grid.origin_y = std::floor((y0 - margin) / res) * res;
  mo.grid.width = static_cast<int>(std::ceil((x1 - x0 + 2 * margin) / res));
  mo.grid.height = static_cast<int>(std::ceil((y1 - y0 + 2 * margin) / res));
  mo.grid.max_cells = std::max(mo.grid.max_cells, mo.grid.width * mo.grid.height);
  mbot_mapping::Mapper m(mo);
  for (int i : ids) {
    const Node& n = nodes_[static_cast<size_t>(i)];
    const Pose2D& p = graph_.pose(i);
    m.addScan(n.scan, p, compose(p, n.end), base_to_laser_);
  }
  return m.grid();
}

void Slam::rebuildLocalMap() {
  const int last = static_cast<int>(nodes_.size()) - 1;
  const int first = std::max(0, last - opts_.local_map_nodes + 1);
  while (!track_scans_.empty() && track_scans_.front().node < first) track_scans_.pop_front();
  // Growing from a grid centred on the newest node (cells aligned with every other grid): the
  // tracking map, and its likelihood field, cover the last nodes' scans, not the way back to
  // the start.
  const Pose2D& newest = graph_.pose(last);
  track_ = mbot_mapping::Mapper(centredOn(opts_.mapper, newest.x, newest.y));
  for (const TrackScan& t : track_scans_) {
    const Pose2D p = compose(graph_.pose(t.node), t.rel);
    track_.addScan(t.scan, p, compose(p, t.end), base_to_laser_);
  }
  filter_.updateTrackingMap(track_.grid(), true);
  if (opts_.polish) polisher_.setGrid(track_.grid());
}

void Slam::addNode(const mbot_common::LaserScanData& scan, const Pose2D& pose, const Pose2D& odom_start,
                   const Pose2D& odom_end) {
  Node n;
  n.scan = scan;
  n.end = between(odom_start, odom_end);
  SensorModelOptions so = opts_.filter.sensor;
  so.beam_stride = 1;
  n.points = hitPoints(prepareScan(scan, odom_start, odom_end, base_to_laser_, so));
  const int id = graph_.addNode(pose);
  if (id > 0) {
    const int prev = id - 1;
    n.path = nodes_.back().path + std::hypot(pose.x - graph_.pose(prev).x, pose.y - graph_.pose(prev).y);
    const Pose2D z = between(graph_.pose(prev), pose);
    double sxy = opts_.odom_sigma_xy, sth = opts_.odom_sigma_theta;
    if (opts_.odom_sigma_scaled) {
      const double ft = std::hypot(z.x, z.y) / opts_.node_distance, fr = std::abs(z.theta) / opts_.node_angle;
      sxy *= std::sqrt(std::max(ft, 0.05));
      sth *= std::sqrt(std::max({ft, fr, 0.05}));
    }
    PoseGraphEdge e = makeEdge(prev, id, z, sxy, sth, false);
    Eigen::Matrix3d edge_inf = toMatrix(e.information), window_inf = edge_inf;
    if (opts_.match_covariance && polisher_.hasGrid() && n.points.size() >= 20) {
      // The match's covariance (graph frame) turned into the node's frame, fused with odometry.
      const Eigen::Matrix3d r = planarRotation(pose.theta);
      const Eigen::Matrix3d local =
          r.transpose() *
          toMatrix(polisher_.covariance(n.points, pose, opts_.match_cov_step_xy, opts_.match_cov_step_theta,
                                        opts_.match_cov_half, opts_.match_cov_points)) *
          r;
      // Only the translation block: the match's heading information (and its correlation with
      // the translation) made the edges far stiffer than the front end's real heading error,
      // and Intel ended 1.15 m off with it (0.023 m without); the heading stays odometry's.
      const Eigen::LLT<Eigen::Matrix2d> llt(local.block<2, 2>(0, 0));
      if (llt.info() == Eigen::Success) edge_inf.block<2, 2>(0, 0) += llt.solve(Eigen::Matrix2d::Identity());
      // The closure windows do use the match's heading: with odometry's alone, the dozens of
      // turns of an exploration compound into windows wide enough to alias maze cells.
      const Eigen::LLT<Eigen::Matrix3d> full(local);
      if (full.info() == Eigen::Success) window_inf += full.solve(Eigen::Matrix3d::Identity());
    }
    e.information = toArray(edge_inf);
    n.edge_cov = toArray(window_inf.inverse());
    graph_.addEdge(e);
  }
  nodes_.push_back(std::move(n));
  ++inserted_;
}

std::array<double, 9> Slam::chainCovariance(int j, int k) const {
  // First-order propagation: a perturbation (dx, dy, dtheta) of edge m (in node m's frame)
  // moves node k by R_m (dx, dy) + dtheta x (p_k - p_m)^perp and turns it by dtheta.
  Eigen::Matrix3d sum = Eigen::Matrix3d::Zero();
  const Pose2D& pk = graph_.pose(k);
  for (int m = j + 1; m <= k; ++m) {
    const Pose2D& pm = graph_.pose(m);
    Eigen::Matrix3d jac = planarRotation(pm.theta);
    jac(0, 2) = -(pk.y - pm.y);
    jac(1, 2) = pk.x - pm.x;
    sum += jac * toMatrix(nodes_[static_cast<size_t>(m)].edge_cov) * jac.transpose();
  }
  return toArray(sum);
}

bool Slam::tryLoopClosure(int k) {
  const Node& nk = nodes_[static_cast<size_t>(k)];
  if (nk.points.size() < 20) return false;
  const Pose2D pk = graph_.pose(k);
  // Candidates: older nodes (not among the last local_map_nodes), far enough back along the path
  // and near the new node. The nearest anchors the edge; the submap holds the nearest few (what
  // earlier passes saw here).
  std::vector<std::pair<double, int>> near;
  for (int j = 0; j <= k - opts_.local_map_nodes; ++j) {
    if (nk.path - nodes_[static_cast<size_t>(j)].path < opts_.loop_min_path) continue;
    const double d = std::hypot(graph_.pose(j).x - pk.x, graph_.pose(j).y - pk.y);
    if (d <= opts_.loop_search_radius) near.emplace_back(d, j);
  }
  if (near.empty()) return false;
  ++loop_attempts_;
  const size_t keep = std::min(near.size(), static_cast<size_t>(opts_.loop_submap_nodes));
  std::partial_sort(near.begin(), near.begin() + static_cast<long>(keep), near.end());
  const int best = near.front().second;
  std::vector<int> sub;
  for (size_t q = 0; q < keep; ++q) sub.push_back(near[q].second);
  matcher_.setGrid(buildGrid(sub));
  // The search window grows with the distance travelled since the candidate (odometry and
  // local-map drift), up to the matcher's window.
  const double loop_path = nk.path - nodes_[static_cast<size_t>(best)].path;
  double window = opts_.loop_window_base + opts_.loop_window_per_m * loop_path;
  if (opts_.loop_window_sigmas > 0.0) {
    const std::array<double, 9> c = chainCovariance(best, k);
    const double a = c[0], b = c[1], d = c[4];
    const double lmax = 0.5 * (a + d) + std::sqrt(0.25 * (a - d) * (a - d) + b * b);
    window = std::max(opts_.loop_window_base, opts_.loop_window_sigmas * std::sqrt(std::max(lmax, 0.0)));
  }
  window = std::min(opts_.matcher.window_xy, window);
  const ScanMatch m = matcher_.match(nk.points, pk, window);
  if (!m.ok || m.score < opts_.loop_min_score || m.second_score > opts_.matcher.ambiguity_ratio * m.score) return false;
  // A short loop must overlap the old submap well: a partial overlap biases the match by a few
  // cm and degrees, more than the front end drifts over a few tens of metres (generated mazes:
  // 0.7-75 cm RMS with such closures, 0.4-2.7 cm without).
  if (loop_path < opts_.loop_short_path && m.score < opts_.loop_short_min_score)
    return false;
  const PoseGraphEdge e =
      makeEdge(best, k, between(graph_.pose(best), m.pose), opts_.loop_sigma_xy, opts_.loop_sigma_theta, true);
  if (!graph_.addCheckedEdge(e, opts_.loop_max_chi2, opts_.loop_max_chi2_increase)) {
    ++loops_rejected_;  // inconsistent with the rest of the graph: undone
    return false;
  }
  ++loops_;
  global_stale_ = true;
  return true;
}

SlamStep Slam::addScanGraph(const mbot_common::LaserScanData& scan, const Pose2D& odom_start, const Pose2D& odom_end,
                            const Pose2D& base_to_laser) {
  SlamStep step;
  base_to_laser_ = base_to_laser;
  if (!started_) {
    // The map frame starts at the first odometry pose (or where setStart put it).
    const Pose2D start = mbot_common::compose(start_map_to_odom_, odom_start);
    filter_.initialize(start, 0.0, 0.0);
    started_ = true;
    addNode(scan, start, odom_start, odom_end);
    track_scans_.push_back({scan, 0, Pose2D(), between(odom_start, odom_end)});
    rebuildLocalMap();
    filter_.update(scan, odom_start, odom_end, base_to_laser);  // consumes the init
    refs_.push_back({0, Pose2D()});
    last_map_to_odom_ = filter_.mapToOdom();
    step.inserted = true;
    step.pose = start;
    return step;
  }
  const UpdateResult r = filter_.update(scan, odom_start, odom_end, base_to_laser);
  step.localized_update = r.updated;
  if (r.updated && opts_.refine) {
    filter_.refineEstimate(opts_.refine_iterations, opts_.refine_step_xy, opts_.refine_step_theta, opts_.refine_min_step_xy);
  }
  if (r.updated && opts_.polish && polisher_.hasGrid()) {
    // Sub-cell polish of the estimate on the interpolated score of the hit points.
    const auto pts = hitPoints(filter_.lastBeams());
    const Pose2D& e = filter_.estimate().pose;
    double polished = 0.0;
    const Pose2D p = polisher_.polish(pts, e, opts_.polish_step_xy, opts_.polish_step_theta, &polished);
    // Only a sub-cell correction: a polish that walks farther left the refinement's basin.
    if (std::hypot(p.x - e.x, p.y - e.y) <= 0.5 * opts_.mapper.grid.resolution &&
        std::abs(mbot_common::wrapAngle(p.theta - e.theta)) <= opts_.polish_step_theta * 4.0) {
      filter_.moveRigidly(p);
      step.match_score = polished;
    } else {
      step.match_score = polisher_.score(pts, e);
    }
    ++scored_scans_;
    if (step.match_score < opts_.weak_match_score) ++weak_scans_;
    if (opts_.frontend_odom_fusion && have_prev_ && pts.size() >= 20) {
      // Where the scan does not pin the pose (along a featureless corridor) the matcher's
      // estimate wanders; there, follow odometry's prediction from the last scan. The heading
      // stays the match's.
      const Pose2D m = filter_.poseFromOdom(odom_start);
      const Pose2D dz = between(prev_odom_, odom_start);
      const Pose2D o = compose(prev_pose_, dz);
      const Pose2D& est = filter_.estimate().pose;
      // Every point counts here (the shape, not a conservative size, is what matters).
      const std::array<double, 9> cw = polisher_.covariance(pts, est, opts_.match_cov_step_xy, opts_.match_cov_step_theta,
                                                            opts_.match_cov_half, static_cast<double>(pts.size()));
      Eigen::Matrix2d cm;
      cm << cw[0], cw[1], cw[3], cw[4];
      const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(0.5 * (cm + cm.transpose()));
      if (eig.info() == Eigen::Success) {
        // Degenerate directions (the score is flat there: std above frontend_degenerate_std)
        // take odometry's position, the others keep the match's.
        Eigen::Vector2d f(m.x, m.y);
        const Eigen::Vector2d d(o.x - m.x, o.y - m.y);
        for (int k = 0; k < 2; ++k) {
          if (std::sqrt(std::max(eig.eigenvalues()[k], 0.0)) > opts_.frontend_degenerate_std) {
            const Eigen::Vector2d v = eig.eigenvectors().col(k);
            f += v * v.dot(d);
          }
        }
        if (f.allFinite() && (f - Eigen::Vector2d(m.x, m.y)).norm() > 0.0) {
          filter_.moveRigidly(Pose2D{est.x + f.x() - m.x, est.y + f.y() - m.y, est.theta});
          ++degenerate_scans_;
        }
      }
    }
  }
  Pose2D pose = filter_.poseFromOdom(odom_start);
  if (r.updated) {
    prev_pose_ = pose;
    prev_odom_ = odom_start;
    have_prev_ = true;
  }
  int last = static_cast<int>(nodes_.size()) - 1;
  const Pose2D from_last = between(graph_.pose(last), pose);
  bool new_node = false;
  if (r.updated && (std::hypot(from_last.x, from_last.y) >= opts_.node_distance ||
                    std::abs(from_last.theta) >= opts_.node_angle)) {
    addNode(scan, pose, odom_start, odom_end);
    last = static_cast<int>(nodes_.size()) - 1;
    step.inserted = true;
    new_node = true;
    if (opts_.loop_closure && last % opts_.loop_every == 0 && tryLoopClosure(last)) {
      // The graph moved: carry the filter with the newest node.
      pose = graph_.pose(last);
      filter_.moveRigidly(pose);
      step.loop_closed = true;
    }
  }
  if (r.updated) {
    // The tracking map holds every updated scan of the last local_map_nodes nodes (a map of the
    // nodes alone is too sparse to track against in a maze), each placed through its node's
    // graph pose; it is rebuilt at each new node (dropping the oldest node's scans and
    // following any closure) and grows scan by scan in between.
    track_scans_.push_back({scan, last, between(graph_.pose(last), pose), between(odom_start, odom_end)});
    if (new_node && (step.loop_closed || ++nodes_since_rebuild_ >= opts_.local_map_rebuild_nodes)) {
      nodes_since_rebuild_ = 0;
      rebuildLocalMap();
    } else {
      track_.addScan(scan, pose, carry(pose, odom_start, odom_end), base_to_laser);
      ++map_updates_;
      const bool rebuild = map_updates_ % static_cast<size_t>(opts_.field_update_interval) == 0;
      filter_.updateTrackingMap(track_.grid(), rebuild);
      if (rebuild && opts_.polish) polisher_.setGrid(track_.grid());
    }
  }
  refs_.push_back({last, between(graph_.pose(last), pose)});
  last_map_to_odom_ = filter_.mapToOdom();
  step.pose = pose;
  return step;
}

void Slam::setMap(const mbot_mapping::OccupancyGrid& grid) {
  fixed_map_ = grid;
  have_fixed_map_ = true;
  filter_.setMap(grid);
}

void Slam::setStart(const Pose2D& map_to_odom, double std_xy, double std_theta) {
  start_map_to_odom_ = map_to_odom;
  start_std_xy_ = std_xy;
  start_std_theta_ = std_theta;
}

void Slam::reset() {
  mapper_ = mbot_mapping::Mapper(opts_.mapper);
  filter_.reset();
  if (have_fixed_map_) filter_.setMap(fixed_map_);
  started_ = false;
  scans_ = inserted_ = map_updates_ = 0;
  last_map_to_odom_ = Pose2D();
  graph_.clear();
  nodes_.clear();
  refs_.clear();
  loops_ = loop_attempts_ = loops_rejected_ = 0;
  scored_scans_ = weak_scans_ = degenerate_scans_ = 0;
  nodes_since_rebuild_ = 0;
  have_prev_ = false;
  global_ = mbot_mapping::Mapper(opts_.mapper);
  track_ = mbot_mapping::Mapper(opts_.mapper);
  track_scans_.clear();
  global_nodes_ = 0;
  global_stale_ = false;
}

Pose2D Slam::mapToOdom() const { return last_map_to_odom_; }

SlamHealth Slam::health() const {
  SlamHealth h;
  h.scans = scans_;
  h.scored_scans = scored_scans_;
  h.weak_scans = weak_scans_;
  h.degenerate_scans = degenerate_scans_;
  h.nodes = graph_.size();
  h.loops_accepted = loops_;
  h.loops_rejected = loops_rejected_;
  h.loop_attempts = loop_attempts_;
  h.normalized_chi2 = graph_.normalizedChi2();
  if (opts_.mode != SlamMode::kLocalizationOnly) {
    const auto& g = grid();
    h.map_width_m = g.width() * g.resolution();
    h.map_height_m = g.height() * g.resolution();
  }
  double x0 = std::numeric_limits<double>::max(), y0 = x0, x1 = -x0, y1 = -x0;
  for (const Pose2D& p : trajectory()) {
    x0 = std::min(x0, p.x);
    y0 = std::min(y0, p.y);
    x1 = std::max(x1, p.x);
    y1 = std::max(y1, p.y);
  }
  if (x1 >= x0) {
    h.path_width_m = x1 - x0;
    h.path_height_m = y1 - y0;
  }
  return h;
}

std::vector<std::string> SlamHealth::doubts(double max_range) const {
  std::vector<std::string> out;
  char buf[256];
  if (scored_scans >= 20 && weakShare() > 0.2) {
    std::snprintf(buf, sizeof(buf), "%.0f%% of the scans matched the map weakly: the map may be smeared or the front end lost",
                  100.0 * weakShare());
    out.emplace_back(buf);
  }
  if (normalized_chi2 > 5.0) {
    std::snprintf(buf, sizeof(buf), "the pose graph's normalised chi^2 is %.1f (about 1 when its edges agree): some constraints contradict the rest",
                  normalized_chi2);
    out.emplace_back(buf);
  }
  if (loops_rejected >= 10 && loops_rejected > (loops_accepted + loops_rejected) / 2) {
    std::snprintf(buf, sizeof(buf), "%zu of %zu closure matches were undone as inconsistent: the odometry or the matches are off",
                  loops_rejected, loops_accepted + loops_rejected);
    out.emplace_back(buf);
  }
  // The grids are centred on the first pose and grow with what is seen: a map far larger than
  // the trajectory plus the sensor's reach on both sides holds scans from poses gone astray.
  const double slack = 4.0 * max_range + 20.0;
  if (map_width_m > path_width_m + slack || map_height_m > path_height_m + slack) {
    std::snprintf(buf, sizeof(buf), "the map is %.0f m x %.0f m for a trajectory of %.0f m x %.0f m", map_width_m, map_height_m,
                  path_width_m, path_height_m);
    out.emplace_back(buf);
  }
  return out;
}

SlamStep Slam::addScan(const mbot_common::LaserScanData& scan, const Pose2D& odom_start, const Pose2D& odom_end,
                       const Pose2D& base_to_laser, const Pose2D* given_start, const Pose2D* given_end) {
  SlamStep step;
  if (!sensor_resolved_) applySensorDefaults(scan, given_start ? *given_start : odom_start);
  ++scans_;
  if (opts_.mode == SlamMode::kMappingOnly) {
    if (!given_start || !given_end) throw std::invalid_argument("mapping-only SLAM needs the given poses");
    mapper_.addScan(scan, *given_start, *given_end, base_to_laser);
    ++inserted_;
    step.inserted = true;
    step.pose = *given_start;
    refs_.push_back({-1, step.pose});
    return step;
  }
  if (opts_.mode == SlamMode::kFull && opts_.graph) return addScanGraph(scan, odom_start, odom_end, base_to_laser);
  if (opts_.mode == SlamMode::kLocalizationOnly && !have_fixed_map_) throw std::logic_error("localization-only SLAM needs a map");
  if (!started_) {
    // The map frame starts at the first odometry pose (or where setStart put it).
    const Pose2D start = given_start ? *given_start : mbot_common::compose(start_map_to_odom_, odom_start);
    const bool spread = opts_.mode == SlamMode::kLocalizationOnly;
    filter_.initialize(start, spread ? start_std_xy_ : 0.0, spread ? start_std_theta_ : 0.0);
    started_ = true;
    if (opts_.mode == SlamMode::kFull) {
      mapper_.addScan(scan, start, carry(start, odom_start, odom_end), base_to_laser);
      ++inserted_;
      filter_.updateTrackingMap(mapper_.grid(), true);
      step.inserted = true;
      filter_.update(scan, odom_start, odom_end, base_to_laser);  // consumes the init
      step.pose = start;
      last_map_to_odom_ = filter_.mapToOdom();
      refs_.push_back({-1, step.pose});
      return step;
    }
  }
  const UpdateResult r = filter_.update(scan, odom_start, odom_end, base_to_laser);
  step.localized_update = r.updated;
  if (r.updated && opts_.refine) {
    filter_.refineEstimate(opts_.refine_iterations, opts_.refine_step_xy, opts_.refine_step_theta, opts_.refine_min_step_xy);
  }
  last_map_to_odom_ = filter_.mapToOdom();
  step.pose = filter_.poseFromOdom(odom_start);
  if (opts_.mode == SlamMode::kFull && r.updated) {
    mapper_.addScan(scan, step.pose, carry(step.pose, odom_start, odom_end), base_to_laser);
    ++inserted_;
    ++map_updates_;
    filter_.updateTrackingMap(mapper_.grid(), map_updates_ % static_cast<size_t>(opts_.field_update_interval) == 0);
    step.inserted = true;
  }
  refs_.push_back({-1, step.pose});
  return step;
}

}  // namespace mbot_localization

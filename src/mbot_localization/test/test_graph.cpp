// Pose graph optimisation, correlative scan matching, and pose-graph SLAM on synthetic data.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "mbot_localization/pose_graph.h"
#include "mbot_localization/scan_matcher.h"
#include "mbot_localization/sensor_model.h"
#include "mbot_localization/slam.h"
#include "mbot_mapping/mapper.h"
#include "test_world.h"

using namespace mbot_localization;
using mbot_common::Pose2D;
using mbot_common::compose;

namespace {
PoseGraphEdge edge(int i, int j, const Pose2D& z, double sxy = 0.02, double sth = 0.01, bool robust = false) {
  PoseGraphEdge e;
  e.from = i;
  e.to = j;
  e.measurement = z;
  e.information = {1.0 / (sxy * sxy), 1.0 / (sxy * sxy), 1.0 / (sth * sth)};
  e.robust = robust;
  return e;
}

// Truth: 40 poses around a 2 m x 2 m square (10 per side, turning at the corners).
std::vector<Pose2D> squareTruth() {
  std::vector<Pose2D> t;
  Pose2D p;
  for (int k = 0; k < 40; ++k) {
    t.push_back(p);
    const bool corner = k % 10 == 9;
    p = compose(p, Pose2D{0.2, 0.0, corner ? M_PI / 2 : 0.0});
  }
  return t;
}

double maxError(const PoseGraph& g, const std::vector<Pose2D>& truth) {
  double m = 0.0;
  for (size_t i = 0; i < truth.size(); ++i) m = std::max(m, std::hypot(g.pose(i).x - truth[i].x, g.pose(i).y - truth[i].y));
  return m;
}
}  // namespace

TEST(PoseGraph, RelativePoseInvertsCompose) {
  const Pose2D a{1.0, -2.0, 0.7}, b{-0.3, 0.5, -2.9};
  const Pose2D r = between(a, b), c = compose(a, r);
  EXPECT_NEAR(c.x, b.x, 1e-12);
  EXPECT_NEAR(c.y, b.y, 1e-12);
  EXPECT_NEAR(mbot_common::wrapAngle(c.theta - b.theta), 0.0, 1e-12);
}

TEST(PoseGraph, ConsistentEdgesRecoverTruthFromPerturbedStart) {
  // Exact edges, perturbed initial poses: Gauss-Newton must land on the truth (checks the
  // Jacobians: wrong ones converge elsewhere or not at all).
  const auto truth = squareTruth();
  PoseGraph g;
  std::mt19937 rng(3);
  std::normal_distribution<double> n(0.0, 0.05);
  for (size_t i = 0; i < truth.size(); ++i) {
    Pose2D p = truth[i];
    if (i > 0) p = {p.x + n(rng), p.y + n(rng), p.theta + n(rng)};
    g.addNode(p);
  }
  for (size_t i = 0; i + 1 < truth.size(); ++i) g.addEdge(edge(i, i + 1, between(truth[i], truth[i + 1])));
  g.addEdge(edge(39, 0, between(truth[39], truth[0])));
  g.addEdge(edge(5, 25, between(truth[5], truth[25])));
  const PoseGraphStats st = g.optimize();
  EXPECT_LT(maxError(g, truth), 1e-6);
  EXPECT_LT(st.chi2_after, 1e-9);
  EXPECT_GT(st.chi2_before, 1.0);
  EXPECT_LE(st.iterations, 20);
}

TEST(PoseGraph, LoopEdgeRemovesOdometryDrift) {
  // Odometry edges with a heading bias drift; one loop edge back to the start pulls the whole
  // square back, and the node-0 pose stays fixed.
  const auto truth = squareTruth();
  PoseGraph g;
  Pose2D p = truth[0];
  g.addNode(p);
  for (size_t i = 0; i + 1 < truth.size(); ++i) {
    Pose2D z = between(truth[i], truth[i + 1]);
    z.theta += 0.01;
    z.x *= 1.02;
    p = compose(p, z);
    g.addNode(p);
    g.addEdge(edge(i, i + 1, z));
  }
  const double before = maxError(g, truth);
  g.addEdge(edge(39, 0, between(truth[39], truth[0]), 0.005, 0.002));
  g.optimize();
  const double after = maxError(g, truth);
  EXPECT_GT(before, 0.4);
  EXPECT_LT(after, 0.25 * before);
  EXPECT_EQ(g.pose(0).x, 0.0);
  EXPECT_EQ(g.pose(0).theta, 0.0);
  EXPECT_THROW(g.addEdge(edge(0, 99, Pose2D())), std::out_of_range);
}

TEST(PoseGraph, CauchyKernelLimitsAWrongLoopEdge) {
  const auto truth = squareTruth();
  auto build = [&](bool robust) {
    PoseGraph g;
    for (const auto& t : truth) g.addNode(t);
    for (size_t i = 0; i + 1 < truth.size(); ++i) g.addEdge(edge(i, i + 1, between(truth[i], truth[i + 1])));
    for (int k = 0; k < 5; ++k) g.addEdge(edge(30 + k, 5 + k, between(truth[30 + k], truth[5 + k]), 0.03, 0.01, true));
    Pose2D wrong = between(truth[20], truth[0]);
    wrong.x += 1.0;  // a 1 m false closure
    g.addEdge(edge(20, 0, wrong, 0.03, 0.01, robust));
    g.optimize();
    return g;
  };
  const double robust_err = maxError(build(true), truth), plain_err = maxError(build(false), truth);
  EXPECT_LT(robust_err, 0.05);
  EXPECT_GT(plain_err, 2.0 * robust_err);
}

namespace {
std::vector<std::pair<float, float>> hitPoints(const mbot_common::LaserScanData& s) {
  SensorModelOptions so;
  so.beam_stride = 1;
  std::vector<std::pair<float, float>> pts;
  for (const auto& b : prepareScan(s, Pose2D(), Pose2D(), Pose2D(), so)) {
    if (!b.max_range) pts.emplace_back(b.ex, b.ey);
  }
  return pts;
}
}  // namespace

TEST(ScanMatcher, FindsTheTruePoseFromAnOffsetGuess) {
  // The grid to match against is mapped from scans at three other poses, as SLAM builds its
  // submaps (hits mark the cell a beam ends in).
  const auto room = test_world::room();
  mbot_mapping::MapperOptions mo;
  mbot_mapping::Mapper mapper(mo);
  for (const Pose2D& p : {Pose2D{1.0, 1.5, 0.0}, Pose2D{2.0, 1.0, 1.5}, Pose2D{3.5, 0.5, 3.0}}) {
    mapper.addScan(test_world::scanFrom(room, p), p, p, Pose2D());
  }
  const auto& g = mapper.grid();
  ScanMatcher m;
  m.setGrid(g);
  const Pose2D truth{1.7, 1.3, 0.4};
  const auto pts = hitPoints(test_world::scanFrom(room, truth));
  ASSERT_GT(pts.size(), 300u);
  const ScanMatch r = m.match(pts, Pose2D{truth.x + 0.45, truth.y - 0.35, truth.theta - 0.2});
  ASSERT_TRUE(r.ok);
  // Within 0.03 m: the map marks the cell a beam ends in, whose centre lies up to half a cell
  // (0.025 m) behind the wall surface the synthetic beams end on.
  EXPECT_NEAR(r.pose.x, truth.x, 0.03);
  EXPECT_NEAR(r.pose.y, truth.y, 0.03);
  EXPECT_NEAR(r.pose.theta, truth.theta, 0.01);
  EXPECT_GT(r.score, 0.8);
  EXPECT_LT(r.second_score, 0.9 * r.score);
  EXPECT_NEAR(m.score(pts, truth), r.score, 0.1);
  // A pose 0.3 m off scores far lower.
  EXPECT_LT(m.score(pts, Pose2D{truth.x + 0.3, truth.y, truth.theta}), 0.6 * r.score);
  // No points, no grid: no match.
  EXPECT_FALSE(m.match({}, truth).ok);
  EXPECT_FALSE(ScanMatcher().match(pts, truth).ok);
}

TEST(ScanMatcher, PolishClimbsToASubCellMaximum) {
  // From 3 cm / 0.03 rad off, the polish on the interpolated score ends closer to the truth, at
  // a higher score, and at a maximum at millimetre scale (a per-cell score has no such maximum:
  // it is flat within a cell).
  const auto room = test_world::room();
  const Pose2D truth{1.7, 1.3, 0.4};
  mbot_mapping::Mapper mapper{mbot_mapping::MapperOptions()};
  for (const Pose2D& q : {truth, Pose2D{1.0, 1.5, 0.0}, Pose2D{2.0, 1.0, 1.5}}) {
    mapper.addScan(test_world::scanFrom(room, q), q, q, Pose2D());
  }
  ScanMatcher m;
  m.setGrid(mapper.grid());
  const auto pts = hitPoints(test_world::scanFrom(room, truth));
  const Pose2D start{truth.x + 0.03, truth.y - 0.03, truth.theta + 0.03};
  double s = 0.0;
  const Pose2D p = m.polish(pts, start, 0.01, 0.005, &s);
  EXPECT_LT(std::hypot(p.x - truth.x, p.y - truth.y), std::hypot(start.x - truth.x, start.y - truth.y));
  EXPECT_LT(std::abs(mbot_common::wrapAngle(p.theta - truth.theta)), 0.02);
  EXPECT_GT(s, m.score(pts, start));
  EXPECT_DOUBLE_EQ(s, m.score(pts, p));
  for (const Pose2D& d : {Pose2D{0.001, 0, 0}, Pose2D{-0.001, 0, 0}, Pose2D{0, 0.001, 0}, Pose2D{0, -0.001, 0},
                          Pose2D{0, 0, 0.0005}, Pose2D{0, 0, -0.0005}}) {
    EXPECT_LE(m.score(pts, Pose2D{p.x + d.x, p.y + d.y, p.theta + d.theta}), s + 1e-6);
  }
}

TEST(ScanMatcher, ACorridorIsAmbiguous) {
  // Two long parallel walls and nothing else within range: sliding along the corridor scores
  // the same, so the best and the distinct second candidate are close.
  mbot_mapping::OccupancyGrid g(400, 60, 0.05, -10.0, -1.5);
  for (int cx = 0; cx < 400; ++cx) {
    g.set(cx, 10, 60);
    g.set(cx, 50, 60);
  }
  ScanMatcher m;
  m.setGrid(g);
  const auto pts = hitPoints(test_world::scanFrom(g, Pose2D{0.0, 0.0, 0.0}, 4.0));
  ASSERT_GT(pts.size(), 100u);
  const ScanMatch r = m.match(pts, Pose2D{0.0, 0.0, 0.0});
  ASSERT_TRUE(r.ok);
  EXPECT_GT(r.second_score, m.options().ambiguity_ratio * r.score);
}

namespace {
struct Drive {
  std::vector<Pose2D> truth, odom;
};
// Four laps around the room's centre, odometry with scale and heading bias.
Drive lapDrive(int laps) {
  Drive d;
  Pose2D t{1.2, 1.4, 0.0}, o = t;
  for (int lap = 0; lap < laps; ++lap) {
    for (int k = 0; k < 160; ++k) {
      const double v = 0.02, w = (k % 40 < 30) ? 0.0 : M_PI / 20;
      t = compose(t, Pose2D{v, 0.0, w});
      o = compose(o, Pose2D{v * 1.05, 0.0, w * 1.02 + 0.003});
      d.truth.push_back(t);
      d.odom.push_back(o);
    }
  }
  return d;
}
double rmsInFirstFrame(const std::vector<Pose2D>& est, const Drive& d) {
  double s2 = 0.0;
  for (size_t k = 0; k < est.size(); ++k) {
    const Pose2D e = between(d.odom.front(), est[k]), t = between(d.truth.front(), d.truth[k]);
    s2 += std::pow(std::hypot(e.x - t.x, e.y - t.y), 2);
  }
  return std::sqrt(s2 / est.size());
}
}  // namespace

TEST(Slam, GraphModeClosesLoopsAndStaysAccurate) {
  const auto g = test_world::room();
  const Drive d = lapDrive(4);
  SlamOptions o = defaultSlamOptions();
  ASSERT_TRUE(o.graph);
  o.local_map_nodes = 8;
  o.loop_min_path = 3.0;
  Slam slam(o);
  for (size_t k = 0; k < d.truth.size(); ++k) slam.addScan(test_world::scanFrom(g, d.truth[k]), d.odom[k], d.odom[k], Pose2D());
  const auto traj = slam.trajectory();
  ASSERT_EQ(traj.size(), d.truth.size());
  EXPECT_GT(slam.loopClosures(), 5u);
  EXPECT_GE(slam.loopAttempts(), slam.loopClosures());
  EXPECT_GT(slam.poseGraph().size(), 40u);
  EXPECT_LT(rmsInFirstFrame(traj, d), 0.03);
  // The map is built from the optimised nodes: its walls are where the room's are.
  const auto& m = slam.grid();
  EXPECT_GT(m.count(mbot_mapping::CellClass::kOccupied), 100u);
  slam.reset();
  EXPECT_EQ(slam.poseGraph().size(), 0u);
  EXPECT_TRUE(slam.trajectory().empty());
}

TEST(Slam, ReportDesignStillAvailable) {
  const auto g = test_world::room();
  const Drive d = lapDrive(2);
  SlamOptions o = defaultSlamOptions();
  o.graph = false;
  o.refine = false;
  Slam slam(o);
  for (size_t k = 0; k < d.truth.size(); ++k) slam.addScan(test_world::scanFrom(g, d.truth[k]), d.odom[k], d.odom[k], Pose2D());
  EXPECT_EQ(slam.poseGraph().size(), 0u);
  EXPECT_EQ(slam.loopClosures(), 0u);
  EXPECT_LT(rmsInFirstFrame(slam.trajectory(), d), 0.03);
}

TEST(Slam, InvalidGraphOptionsAreRejected) {
  SlamOptions o = defaultSlamOptions();
  o.node_distance = 0.0;
  EXPECT_THROW(Slam{o}, std::invalid_argument);
  o = defaultSlamOptions();
  o.loop_min_score = 1.5;
  EXPECT_THROW(Slam{o}, std::invalid_argument);
  o = defaultSlamOptions();
  o.matcher.max_points = 3;
  EXPECT_THROW(Slam{o}, std::invalid_argument);
}

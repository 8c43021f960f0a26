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
  e.setStdDevs(sxy, sxy, sth);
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
// The room mapped from `truth` and two other poses (a submap that has seen the scan's walls).
mbot_mapping::OccupancyGrid roomGridSeenFrom(const Pose2D& truth) {
  const auto room = test_world::room();
  mbot_mapping::Mapper mapper{mbot_mapping::MapperOptions()};
  for (const Pose2D& q : {truth, Pose2D{1.0, 1.5, 0.0}, Pose2D{2.0, 1.0, 1.5}}) {
    mapper.addScan(test_world::scanFrom(room, q), q, q, Pose2D());
  }
  return mapper.grid();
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
  const Pose2D truth{1.7, 1.3, 0.4};
  ScanMatcher m;
  m.setGrid(roomGridSeenFrom(truth));
  const auto pts = hitPoints(test_world::scanFrom(test_world::room(), truth));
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

TEST(ScanMatcher, PolishAndMatchStayInTheirBounds) {
  // 40 polish steps of half a cell reach 20 cells: from a wrong candidate a polish walked 0.6 m
  // along a maze corridor, out of the closure's search window. Bounded, it stays in its box, and
  // a match stays within its window (+ the cell a polish may move).
  const Pose2D truth{1.7, 1.3, 0.4};
  ScanMatcher m;
  m.setGrid(roomGridSeenFrom(truth));
  const auto pts = hitPoints(test_world::scanFrom(test_world::room(), truth));
  const Pose2D start{truth.x + 0.09, truth.y - 0.07, truth.theta + 0.02};
  double free_score = 0.0, boxed_score = 0.0;
  const Pose2D p = m.polish(pts, start, 0.025, 0.005, &free_score);
  EXPECT_GT(std::max(std::abs(p.x - start.x), std::abs(p.y - start.y)), 0.05);  // it walks out of the box
  const Pose2D q = m.polish(pts, start, 0.025, 0.005, &boxed_score, 0.05, 0.01);
  EXPECT_LE(std::abs(q.x - start.x), 0.05 + 1e-9);
  EXPECT_LE(std::abs(q.y - start.y), 0.05 + 1e-9);
  EXPECT_LE(std::abs(q.theta - start.theta), 0.01 + 1e-9);
  EXPECT_GE(boxed_score, m.score(pts, start));
  EXPECT_LE(boxed_score, free_score + 1e-9);
  // A guess 0.4 m off, searched within 0.1 m: the result is where the window allows, not the truth.
  const Pose2D guess{truth.x + 0.4, truth.y, truth.theta};
  const ScanMatch r = m.match(pts, guess, 0.1);
  ASSERT_TRUE(r.ok);
  EXPECT_LE(std::abs(r.pose.x - guess.x), 0.1 + 0.05 + 1e-9);
  EXPECT_LE(std::abs(r.pose.y - guess.y), 0.1 + 0.05 + 1e-9);
}

namespace {
// A 20 m corridor along x: walls at y = -1 and +1, nothing else.
mbot_mapping::OccupancyGrid corridorGrid() {
  mbot_mapping::OccupancyGrid g(400, 60, 0.05, -10.0, -1.5);
  for (int cx = 0; cx < 400; ++cx) {
    g.set(cx, 10, 60);
    g.set(cx, 50, 60);
  }
  return g;
}
}  // namespace

TEST(ScanMatcher, ACorridorIsAmbiguous) {
  // Two long parallel walls and nothing else within range: sliding along the corridor scores
  // the same, so the best and the distinct second candidate are close.
  const mbot_mapping::OccupancyGrid g = corridorGrid();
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

TEST(ScanMatcher, CovarianceIsLargeAlongACorridorAndSmallAcross) {
  // The corridor of ACorridorIsAmbiguous (walls at y = -1 and +1): sliding along it does not
  // change the score, across it does.
  const mbot_mapping::OccupancyGrid g = corridorGrid();
  ScanMatcher m;
  m.setGrid(g);
  const Pose2D at{0.0, 0.0, 0.0};
  const auto pts = hitPoints(test_world::scanFrom(g, at, 4.0));
  // The scan taken as 200 independent points (the shape; SLAM's default of 5 widens both).
  const auto c = m.covariance(pts, at, 0.02, 0.005, 3, 200.0);
  const double sx = std::sqrt(c[0]), sy = std::sqrt(c[4]);
  // Along: flat over the whole +-0.06 m grid (a uniform 0.14 m wide distribution, std 0.04 m).
  EXPECT_GT(sx, 0.035);
  // Across: the walls pin it to under a centimetre.
  EXPECT_LT(sy, 0.01);
  EXPECT_GT(sx, 4.0 * sy);  // sy includes the 0.02 m step's floor (std 0.006 m)
  // A scan counted as 20 points: still clearly narrower across.
  const auto c20 = m.covariance(pts, at, 0.02, 0.005, 3, 20.0);
  EXPECT_GT(std::sqrt(c20[0]), 2.0 * std::sqrt(c20[4]));
  EXPECT_LT(std::sqrt(c20[4]), 0.02);
  // The same corridor turned by 90 degrees: the large variance follows it into y.
  mbot_mapping::OccupancyGrid g2(60, 400, 0.05, -1.5, -10.0);
  for (int cy = 0; cy < 400; ++cy) {
    g2.set(10, cy, 60);
    g2.set(50, cy, 60);
  }
  m.setGrid(g2);
  const auto c2 = m.covariance(hitPoints(test_world::scanFrom(g2, at, 4.0)), at, 0.02, 0.005, 3, 200.0);
  EXPECT_GT(std::sqrt(c2[4]), 4.0 * std::sqrt(c2[0]));
  // A room with corners pins both directions.
  const auto room = test_world::room();
  m.setGrid(room);
  const Pose2D in{1.7, 1.3, 0.4};
  const auto c3 = m.covariance(hitPoints(test_world::scanFrom(room, in)), in, 0.02, 0.005, 3, 200.0);
  EXPECT_LT(std::sqrt(c3[0]), 0.015);
  EXPECT_LT(std::sqrt(c3[4]), 0.015);
  // Fewer independent points: a wider distribution.
  const auto c4 = m.covariance(hitPoints(test_world::scanFrom(room, in)), in, 0.02, 0.005, 3, 2.0);
  EXPECT_GT(c4[0], c3[0]);
}

TEST(PoseGraph, PlantedWrongLoopClosuresAreUndone) {
  // The square's chain with edges as stiff as good scan matches make them (5 mm, 2 mrad):
  // correct closures are kept, closures one maze cell (0.6 m) or 0.3 rad off are undone and
  // leave the poses exactly as they were.
  const auto truth = squareTruth();
  PoseGraph g;
  for (const auto& t : truth) g.addNode(t);
  for (size_t i = 0; i + 1 < truth.size(); ++i) g.addEdge(edge(i, i + 1, between(truth[i], truth[i + 1]), 0.005, 0.002));
  for (int k = 0; k < 3; ++k) {
    EXPECT_TRUE(g.addCheckedEdge(edge(30 + k, 5 + k, between(truth[30 + k], truth[5 + k]), 0.03, 0.01, true), 30.0, 30.0));
  }
  const size_t edges = g.edges().size();
  const std::vector<Pose2D> before = g.poses();
  Pose2D shifted = between(truth[20], truth[0]);
  shifted.x += 0.6;
  EXPECT_FALSE(g.addCheckedEdge(edge(20, 0, shifted, 0.03, 0.01, true), 30.0, 30.0));
  Pose2D turned = between(truth[25], truth[2]);
  turned.theta += 0.3;
  EXPECT_FALSE(g.addCheckedEdge(edge(25, 2, turned, 0.03, 0.01, true), 30.0, 30.0));
  EXPECT_EQ(g.edges().size(), edges);
  for (size_t i = 0; i < before.size(); ++i) {
    EXPECT_EQ(g.pose(i).x, before[i].x);
    EXPECT_EQ(g.pose(i).theta, before[i].theta);
  }
  EXPECT_LT(maxError(g, truth), 1e-6);
  // The graph's normalised chi^2: ~0 when every edge agrees, far above 1 with a wrong edge kept.
  EXPECT_LT(g.normalizedChi2(), 0.1);
  g.addEdge(edge(20, 0, shifted, 0.03, 0.01, false));
  g.optimize();
  EXPECT_GT(g.normalizedChi2(), 1.0);
}

TEST(Slam, SensorDefaultsComeFromTheLaser) {
  const SlamOptions req = defaultSlamOptions();
  EXPECT_EQ(req.filter.sensor.max_range, 0.0);
  mbot_common::LaserScanData sick;  // a SICK LMS: 180 beams at 1 degree, 80 m
  sick.angle_increment = M_PI / 180.0;
  sick.range_max = 80.0;
  sick.ranges.assign(180, 3.0f);
  SlamOptions r;
  const std::string summary = resolveSensorDefaults(req, &sick, &r);
  EXPECT_DOUBLE_EQ(r.filter.sensor.max_range, 15.0);
  EXPECT_DOUBLE_EQ(r.mapper.insert.max_range, 15.0);
  EXPECT_NEAR(r.filter.sensor.sigma_hit, 0.03, 1e-12);
  EXPECT_EQ(r.filter.sensor.beam_stride, 1);
  EXPECT_NE(summary.find("max_range 15 m (derived)"), std::string::npos) << summary;
  mbot_common::LaserScanData half = sick;  // 361 beams at 0.5 degree, 8 m
  half.angle_increment = M_PI / 360.0;
  half.range_max = 8.0;
  resolveSensorDefaults(req, &half, &r);
  EXPECT_DOUBLE_EQ(r.filter.sensor.max_range, 8.0);
  EXPECT_EQ(r.filter.sensor.beam_stride, 2);
  half.range_max = std::numeric_limits<float>::quiet_NaN();  // no usable range_max
  resolveSensorDefaults(req, &half, &r);
  EXPECT_DOUBLE_EQ(r.filter.sensor.max_range, 15.0);
  // Set values are kept; the insertion range follows an explicit sensor range.
  SlamOptions set = req;
  set.filter.sensor.max_range = 5.5;
  set.filter.sensor.sigma_hit = 0.05;
  set.filter.sensor.beam_stride = 3;
  const std::string s2 = resolveSensorDefaults(set, &sick, &r);
  EXPECT_DOUBLE_EQ(r.filter.sensor.max_range, 5.5);
  EXPECT_DOUBLE_EQ(r.mapper.insert.max_range, 5.5);
  EXPECT_DOUBLE_EQ(r.filter.sensor.sigma_hit, 0.05);
  EXPECT_EQ(r.filter.sensor.beam_stride, 3);
  EXPECT_NE(s2.find("max_range 5.5 m (set)"), std::string::npos) << s2;
  // Slam resolves them at the first scan, from that scan's laser.
  const auto room = test_world::room();
  Slam slam(req);
  EXPECT_TRUE(slam.sensorSummary().empty());
  slam.addScan(test_world::scanFrom(room, Pose2D{1.0, 1.0, 0.0}), Pose2D{1.0, 1.0, 0.0}, Pose2D{1.0, 1.0, 0.0}, Pose2D());
  EXPECT_DOUBLE_EQ(slam.options().filter.sensor.max_range, 12.0);  // scanFrom's range_max
  EXPECT_FALSE(slam.sensorSummary().empty());
  // Negative values are errors, not "from the laser".
  SlamOptions bad = req;
  bad.filter.sensor.max_range = -1.0;
  EXPECT_THROW(Slam{bad}, std::invalid_argument);
}

TEST(Slam, OdometryFarFromTheOriginGivesTheSameResult) {
  // The same drive with odometry starting 555 m out (a real log's): the same trajectory and a
  // map of the same size (the grids are centred on the first pose and the tracking map on the
  // newest node, never stretched back to the origin).
  const auto room = test_world::room();
  const Drive d = lapDrive(2);
  auto run = [&](const Pose2D& shift, std::vector<Pose2D>* traj, size_t* cells) {
    SlamOptions o = defaultSlamOptions();
    o.local_map_nodes = 8;
    o.loop_min_path = 3.0;
    Slam slam(o);
    for (size_t k = 0; k < d.truth.size(); ++k) {
      const Pose2D odom = compose(shift, d.odom[k]);
      slam.addScan(test_world::scanFrom(room, d.truth[k]), odom, odom, Pose2D());
    }
    *traj = slam.trajectory();
    for (Pose2D& p : *traj) p = between(shift, p);  // back into the unshifted frame
    *cells = static_cast<size_t>(slam.grid().width()) * slam.grid().height();
  };
  std::vector<Pose2D> a, b;
  size_t ca = 0, cb = 0;
  run(Pose2D(), &a, &ca);
  run(Pose2D{555.0, -30.0, 0.0}, &b, &cb);
  ASSERT_EQ(a.size(), b.size());
  EXPECT_LT(rmsInFirstFrame(a, d), 0.03);
  EXPECT_LT(rmsInFirstFrame(b, d), 0.03);
  double worst = 0.0;
  for (size_t k = 0; k < a.size(); ++k) worst = std::max(worst, std::hypot(a[k].x - b[k].x, a[k].y - b[k].y));
  EXPECT_LT(worst, 0.02);
  EXPECT_EQ(cb, ca);
  EXPECT_LT(cb, 200000u);  // a grid reaching back to the origin would hold > 10^8 cells
}

TEST(Slam, OffCentreLaserIsPlacedThroughItsMounting) {
  // The laser sits 0.15 m ahead, 0.08 m right of the base, turned 0.4 rad: the scans are taken
  // from there. Given the mounting, SLAM tracks the base as well as with a centred laser; told
  // the laser is centred, it does not (so the mounting really is used).
  const auto room = test_world::room();
  const Drive d = lapDrive(2);
  const Pose2D mount{0.15, -0.08, 0.4};
  auto run = [&](const Pose2D& told) {
    SlamOptions o = defaultSlamOptions();
    o.local_map_nodes = 8;
    o.loop_min_path = 3.0;
    Slam slam(o);
    for (size_t k = 0; k < d.truth.size(); ++k) {
      slam.addScan(test_world::scanFrom(room, compose(d.truth[k], mount)), d.odom[k], d.odom[k], told);
    }
    return rmsInFirstFrame(slam.trajectory(), d);
  };
  EXPECT_LT(run(mount), 0.03);
  EXPECT_GT(run(Pose2D()), 0.06);
}

TEST(Slam, OdometryJumpsAreAbsorbed) {
  // Wheel slip: at two moments odometry jumps 0.25 m / 0.15 rad that the robot never moved (and
  // keeps the offset). Scan matching must take the robot's real motion, not the jump.
  const auto room = test_world::room();
  Drive d = lapDrive(2);
  const size_t n = d.truth.size();
  Pose2D w;  // odometry frame offset accumulated by the jumps
  for (size_t k = 0; k < n; ++k) {
    if (k == n / 3 || k == 2 * n / 3) {
      // A jump in the robot frame at that moment; odometry then integrates on from there.
      w = compose(compose(compose(w, d.odom[k]), Pose2D{0.25, 0.0, 0.15}), mbot_common::inverse(d.odom[k]));
    }
    d.odom[k] = compose(w, d.odom[k]);
  }
  SlamOptions o = defaultSlamOptions();
  o.local_map_nodes = 8;
  o.loop_min_path = 3.0;
  Slam slam(o);
  for (size_t k = 0; k < n; ++k) slam.addScan(test_world::scanFrom(room, d.truth[k]), d.odom[k], d.odom[k], Pose2D());
  const auto traj = slam.trajectory();
  // Against the truth in the first pose's frame (the odometry is not the truth after a jump).
  double s2 = 0.0;
  for (size_t k = 0; k < n; ++k) {
    const Pose2D e = between(traj.front(), traj[k]), t = between(d.truth.front(), d.truth[k]);
    s2 += std::pow(std::hypot(e.x - t.x, e.y - t.y), 2);
  }
  EXPECT_LT(std::sqrt(s2 / n), 0.03);
}

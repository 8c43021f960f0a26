// Evaluation metrics (pose files, trajectory error, the Kümmerle relation metric) and the SLAM
// core in the synthetic room (full SLAM with drifting odometry, mapping only, localization only).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>

#include "mbot_localization/slam.h"
#include "mbot_localization/trajectory_eval.h"
#include "test_world.h"

using namespace mbot_localization;
using mbot_common::Pose2D;
using mbot_common::compose;

namespace {
std::vector<StampedPose> wiggle(int n) {
  std::vector<StampedPose> v;
  for (int i = 0; i < n; ++i) v.push_back({10.0 + i, {0.1 * i, std::sin(0.2 * i), 0.3 * std::cos(0.1 * i)}});
  return v;
}
}  // namespace

TEST(PoseFile, RoundTripAndErrors) {
  const std::string path = ::testing::TempDir() + "/poses.txt";
  const auto v = wiggle(20);
  writePoseFile(path, v);
  const auto r = readPoseFile(path);
  ASSERT_EQ(r.size(), v.size());
  for (size_t i = 0; i < v.size(); ++i) {
    EXPECT_NEAR(r[i].t, v[i].t, 1e-9);
    EXPECT_NEAR(r[i].p.x, v[i].p.x, 1e-6);
    EXPECT_NEAR(r[i].p.theta, v[i].p.theta, 1e-6);
  }
  {
    std::ofstream bad(path);
    bad << "# comment\n1 2 3 4\n1 2 three 4\n";
  }
  EXPECT_THROW(readPoseFile(path), std::runtime_error);
  EXPECT_THROW(readPoseFile("/nonexistent/x.txt"), std::runtime_error);
}

TEST(TrajectoryError, KnownOffsets) {
  mbot_common::PoseHistory gt;
  for (int i = 0; i <= 100; ++i) gt.add(i * 0.1, {i * 0.01, 0.0, 0.0});
  std::vector<StampedPose> est;
  for (int i = 0; i < 10; ++i) est.push_back({i * 1.0 + 0.05, {i * 0.1 + 0.005 + (i == 3 ? 0.04 : 0.03), 0.0, 0.1}});
  est.push_back({50.0, {0, 0, 0}});  // outside the ground truth
  const TrajectoryError e = evaluateTrajectory(est, gt);
  EXPECT_EQ(e.evaluated, 10u);
  EXPECT_EQ(e.skipped, 1u);
  EXPECT_NEAR(e.max_position, 0.04, 1e-9);
  EXPECT_NEAR(e.rms_position, std::sqrt((9 * 0.03 * 0.03 + 0.04 * 0.04) / 10), 1e-9);
  EXPECT_NEAR(e.rms_heading, 0.1, 1e-9);
}

TEST(Relations, MetricIsZeroForExactAndInvariantToGlobalFrame) {
  const auto truth = wiggle(30);
  std::vector<Relation> rel;
  for (int i = 0; i + 3 < 30; i += 2) rel.push_back({truth[i].t, truth[i + 3].t, between(truth[i].p, truth[i + 3].p)});
  // The estimate: the truth in another global frame (rotated and shifted).
  std::vector<StampedPose> est;
  for (const auto& p : truth) est.push_back({p.t, compose(Pose2D{5.0, -2.0, 1.0}, p.p)});
  const RelationError r = evaluateRelations(est, rel);
  EXPECT_EQ(r.used, rel.size());
  EXPECT_NEAR(r.trans_mean, 0.0, 1e-9);
  EXPECT_NEAR(r.rot_mean, 0.0, 1e-9);
  // Perturb one pose by 0.1 m in its own x: the relations that use it see exactly 0.1 m.
  est[9].p = compose(est[9].p, Pose2D{0.1, 0.0, 0.0});
  const RelationError r2 = evaluateRelations(est, rel);
  size_t affected = 0;
  for (size_t k = 0; k < r2.used; ++k) {
    if (r2.trans_error[k] > 1e-9) {
      ++affected;
      EXPECT_NEAR(r2.trans_error[k], 0.1, 1e-9);
    }
  }
  EXPECT_EQ(affected, 1u);  // only relation (6, 9) ends at pose 9; none starts there
  // A relation whose stamp has no estimate is not used.
  rel.push_back({999.0, truth[0].t, Pose2D()});
  EXPECT_EQ(evaluateRelations(est, rel).used, rel.size() - 1);
  EXPECT_EQ(evaluateRelations(est, rel).total, rel.size());
}

namespace {
// A loop in the synthetic room with odometry that over-reads translation by 5 % and drifts in yaw.
struct SlamRun {
  std::vector<Pose2D> truth, odom;
};
SlamRun drive() {
  SlamRun r;
  Pose2D t{1.5, 1.5, 0.0}, o{1.5, 1.5, 0.0};
  for (int lap = 0; lap < 2; ++lap) {
    for (int k = 0; k < 160; ++k) {
      const double v = 0.02, w = (k % 40 < 30) ? 0.0 : M_PI / 20;
      t = compose(t, Pose2D{v, 0.0, w});
      o = compose(o, Pose2D{v * 1.05, 0.0, w * 1.02 + 0.003});
      r.truth.push_back(t);
      r.odom.push_back(o);
    }
  }
  return r;
}
}  // namespace

TEST(Slam, FullSlamBeatsOdometry) {
  const auto g = test_world::room();
  const SlamRun r = drive();
  Slam slam(defaultSlamOptions());
  double s2 = 0.0, o2 = 0.0;
  for (size_t k = 0; k < r.truth.size(); ++k) {
    const SlamStep st = slam.addScan(test_world::scanFrom(g, r.truth[k]), r.odom[k], r.odom[k], Pose2D());
    // The SLAM map frame starts at the first odometry pose, which equals the first truth pose
    // composed with the first odometry step error; compare in the frame of the first pose.
    const Pose2D e = between(r.odom.front(), st.pose), t = between(r.truth.front(), r.truth[k]);
    const Pose2D od = between(r.odom.front(), r.odom[k]);
    s2 += std::pow(std::hypot(e.x - t.x, e.y - t.y), 2);
    o2 += std::pow(std::hypot(od.x - t.x, od.y - t.y), 2);
  }
  const double rms = std::sqrt(s2 / r.truth.size()), odom_rms = std::sqrt(o2 / r.truth.size());
  EXPECT_LT(rms, 0.03) << "odometry RMS " << odom_rms;
  EXPECT_GT(odom_rms, 5 * rms);
  EXPECT_GT(slam.inserted(), 40u);  // graph nodes: one per 0.2 m or 0.2 rad
  EXPECT_GT(slam.grid().count(mbot_mapping::CellClass::kOccupied), 100u);
}

TEST(Slam, MappingOnlyAndLocalizationOnly) {
  const auto g = test_world::room();
  const SlamRun r = drive();
  SlamOptions mo = defaultSlamOptions();
  mo.mode = SlamMode::kMappingOnly;
  Slam mapper(mo);
  for (size_t k = 0; k < 160; ++k) {
    mapper.addScan(test_world::scanFrom(g, r.truth[k]), r.odom[k], r.odom[k], Pose2D(), &r.truth[k], &r.truth[k]);
  }
  EXPECT_THROW(mapper.addScan(test_world::scanFrom(g, r.truth[0]), r.odom[0], r.odom[0], Pose2D()), std::invalid_argument);
  // The map from true poses: the wall cells seen are occupied where the room has walls.
  const auto& m = mapper.grid();
  size_t occ = 0, right = 0;
  for (int cy = 0; cy < m.height(); ++cy) {
    for (int cx = 0; cx < m.width(); ++cx) {
      if (m.cellClass(cx, cy) != mbot_mapping::CellClass::kOccupied) continue;
      ++occ;
      int gx, gy;
      bool near = false;
      if (g.worldToCell(m.cellCentreX(cx), m.cellCentreY(cy), &gx, &gy)) {
        for (int dx = -1; dx <= 1; ++dx)
          for (int dy = -1; dy <= 1; ++dy) near = near || g.at(gx + dx, gy + dy) > 0;
      }
      right += near;
    }
  }
  ASSERT_GT(occ, 100u);
  EXPECT_GT(static_cast<double>(right) / occ, 0.97);

  SlamOptions lo = defaultSlamOptions();
  lo.mode = SlamMode::kLocalizationOnly;
  Slam loc(lo);
  EXPECT_THROW(loc.addScan(test_world::scanFrom(g, r.truth[0]), r.odom[0], r.odom[0], Pose2D()), std::logic_error);
  loc.setMap(g);
  double worst = 0.0;
  for (size_t k = 0; k < r.truth.size(); ++k) {
    const SlamStep st = loc.addScan(test_world::scanFrom(g, r.truth[k]), r.odom[k], r.odom[k], Pose2D(), k == 0 ? &r.truth[0] : nullptr);
    worst = std::max(worst, std::hypot(st.pose.x - r.truth[k].x, st.pose.y - r.truth[k].y));
  }
  EXPECT_LT(worst, 0.05);
  EXPECT_EQ(loc.inserted(), 0u);
}

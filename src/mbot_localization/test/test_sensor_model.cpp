// Sensor models: distance field against brute force, ray casting, REP 117 beam selection,
// de-skew, and the score ordering of both models (the true pose outscores shifted poses).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "mbot_localization/distance_field.h"
#include "mbot_localization/sensor_model.h"
#include "test_world.h"

using namespace mbot_localization;
using mbot_common::Pose2D;
using mbot_common::LaserScanData;
using mbot_mapping::OccupancyGrid;

TEST(DistanceField, MatchesBruteForce) {
  std::mt19937 rng(7);
  OccupancyGrid g(37, 23, 0.1, -1.0, 2.0);
  std::uniform_int_distribution<int> u(0, 99);
  for (int cy = 0; cy < g.height(); ++cy)
    for (int cx = 0; cx < g.width(); ++cx) g.set(cx, cy, u(rng) < 4 ? 50 : (u(rng) < 50 ? -20 : 0));
  const ObstacleDistanceField f(g, 10.0);
  for (int cy = 0; cy < g.height(); ++cy) {
    for (int cx = 0; cx < g.width(); ++cx) {
      double best = 10.0;
      for (int oy = 0; oy < g.height(); ++oy)
        for (int ox = 0; ox < g.width(); ++ox)
          if (g.at(ox, oy) > 0) best = std::min(best, 0.1 * std::hypot(ox - cx, oy - cy));
      ASSERT_NEAR(f.at(cx, cy), best, 1e-5) << cx << "," << cy;
    }
  }
  EXPECT_FLOAT_EQ(f.at(-1, 0), 10.0f);
  EXPECT_FLOAT_EQ(f.atWorld(-100.0, 0.0), 10.0f);
}

TEST(DistanceField, CappedMatchesBruteForce) {
  // A cap of 3.5 cells: every distance up to it exact, everything farther at the cap.
  std::mt19937 rng(11);
  OccupancyGrid g(41, 29, 0.1, 0.0, 0.0);
  std::uniform_int_distribution<int> u(0, 99);
  for (int cy = 0; cy < g.height(); ++cy)
    for (int cx = 0; cx < g.width(); ++cx) g.set(cx, cy, u(rng) < 2 ? 50 : -20);
  const ObstacleDistanceField f(g, 0.35);
  for (int cy = 0; cy < g.height(); ++cy) {
    for (int cx = 0; cx < g.width(); ++cx) {
      double best = 0.35;
      for (int oy = 0; oy < g.height(); ++oy)
        for (int ox = 0; ox < g.width(); ++ox)
          if (g.at(ox, oy) > 0) best = std::min(best, 0.1 * std::hypot(ox - cx, oy - cy));
      ASSERT_NEAR(f.at(cx, cy), best, 1e-5) << cx << "," << cy;
    }
  }
}

TEST(DistanceField, CapAndEmptyGrid) {
  OccupancyGrid g(10, 10, 0.1, 0.0, 0.0);  // all unknown: no obstacle
  const ObstacleDistanceField f(g, 0.7);
  EXPECT_FLOAT_EQ(f.at(5, 5), 0.7f);
  g.set(0, 0, 10);
  const ObstacleDistanceField f2(g, 0.5);
  EXPECT_FLOAT_EQ(f2.at(9, 9), 0.5f);
  EXPECT_NEAR(f2.at(3, 4), 0.5, 1e-6);
  EXPECT_NEAR(f2.at(3, 0), 0.3, 1e-6);
}

TEST(SensorModel, CastRayFindsWalls) {
  SensorModelOptions o;
  o.type = SensorModelType::kBeam;
  SensorModel m(o);
  m.setMap(test_world::room());
  // From (2.0, 1.5) along +y: the wall at y = 3.0 (cells from 3.0).
  EXPECT_NEAR(m.castRay(2.0, 1.5, 0.0, 1.0, 5.0), 1.5, 0.051);
  // Along -x: the wall at x = 0.
  EXPECT_NEAR(m.castRay(2.0, 1.5, -1.0, 0.0, 5.0), 2.0, 0.051);
  // Along +x: the obstacle at x = 2.5.
  EXPECT_NEAR(m.castRay(2.0, 1.5, 1.0, 0.0, 5.0), 0.5, 0.051);
  // Nothing within the limit.
  EXPECT_DOUBLE_EQ(m.castRay(2.0, 1.5, 1.0, 0.0, 0.3), 0.3);
  // Diagonal against the independent caster.
  const double a = 0.7;
  EXPECT_NEAR(m.castRay(1.2, 1.3, std::cos(a), std::sin(a), 5.0),
              test_world::trueRange(m.map(), 1.2, 1.3, a, 5.0), 0.051);
}

TEST(SensorModel, PrepareScanFollowsRep117) {
  LaserScanData s;
  s.angle_min = 0.0;
  s.angle_increment = 0.1;
  s.range_min = 0.1;
  s.range_max = 10.0;
  const float inf = std::numeric_limits<float>::infinity();
  s.ranges = {1.0f, std::nanf(""), inf, -inf, 0.05f, 11.0f, 7.0f, 2.0f};
  SensorModelOptions o;
  o.beam_stride = 1;
  o.max_range = 5.5;
  BeamCounts c;
  auto beams = prepareScan(s, Pose2D(), Pose2D(), Pose2D(), o, &c);
  EXPECT_EQ(c.total, 8u);
  EXPECT_EQ(c.nan, 1u);
  EXPECT_EQ(c.neg_inf, 1u);
  EXPECT_EQ(c.out_of_range, 2u);  // 0.05 < range_min, 11 > range_max
  EXPECT_EQ(c.max_range, 2u);     // +Inf and 7.0 > max_range
  ASSERT_EQ(beams.size(), 4u);
  EXPECT_FALSE(beams[0].max_range);
  EXPECT_NEAR(beams[0].ex, 1.0, 1e-6);
  EXPECT_TRUE(beams[1].max_range);
  EXPECT_NEAR(std::hypot(beams[1].ex, beams[1].ey), 5.5, 1e-5);
  EXPECT_TRUE(beams[2].max_range);
  EXPECT_FALSE(beams[3].max_range);
  EXPECT_NEAR(beams[3].range, 2.0, 1e-6);
  // Max-range readings dropped when not used; stride keeps every n-th beam.
  o.use_max_range = false;
  o.beam_stride = 2;
  beams = prepareScan(s, Pose2D(), Pose2D(), Pose2D(), o, &c);
  EXPECT_EQ(c.strided_out, 4u);
  ASSERT_EQ(beams.size(), 1u);  // indices 0 (1.0), 2 (+Inf dropped), 4 (too short), 6 (7.0 dropped)
  EXPECT_NEAR(beams[0].range, 1.0, 1e-6);
  // Empty scan: no beams, no crash.
  s.ranges.clear();
  EXPECT_TRUE(prepareScan(s, Pose2D(), Pose2D(), Pose2D(), o, &c).empty());
}

TEST(SensorModel, DeskewMovesLaterBeams) {
  LaserScanData s;
  s.angle_min = 0.0;
  s.angle_increment = M_PI / 2;
  s.range_min = 0.1;
  s.range_max = 10.0;
  s.ranges = {1.0f, 1.0f, 1.0f};
  SensorModelOptions o;
  o.beam_stride = 1;
  // The base moves 0.2 m forward during the scan; the laser sits 0.1 m ahead of the base.
  auto beams = prepareScan(s, Pose2D{5, 5, 0}, Pose2D{5.2, 5, 0}, Pose2D{0.1, 0, 0}, o);
  ASSERT_EQ(beams.size(), 3u);
  EXPECT_NEAR(beams[0].ox, 0.1, 1e-6);
  EXPECT_NEAR(beams[1].ox, 0.2, 1e-6);  // half way
  EXPECT_NEAR(beams[2].ox, 0.3, 1e-6);
  EXPECT_NEAR(beams[2].ex, 0.3 - 1.0, 1e-6);  // pointing backwards (angle pi)
  EXPECT_NEAR(beams[1].ey, 1.0, 1e-6);
}

class ScoreOrdering : public ::testing::TestWithParam<SensorModelType> {};

TEST_P(ScoreOrdering, TruePoseOutscoresShiftedPoses) {
  const OccupancyGrid g = test_world::room();
  SensorModelOptions o;
  o.type = GetParam();
  o.beam_stride = 2;
  SensorModel m(o);
  m.setMap(g);
  const Pose2D poses[] = {{1.5, 1.5, 0.3}, {3.2, 1.0, -2.0}, {0.5, 2.5, 1.2}};
  for (const Pose2D& truth : poses) {
    const LaserScanData scan = test_world::scanFrom(g, truth);
    const auto beams = prepareScan(scan, Pose2D(), Pose2D(), Pose2D(), o);
    ASSERT_GT(beams.size(), 100u);
    const double l0 = m.logLikelihood(beams, truth);
    for (double d : {0.1, 0.2}) {
      for (const Pose2D& off : {Pose2D{d, 0, 0}, Pose2D{-d, 0, 0}, Pose2D{0, d, 0}, Pose2D{0, -d, 0},
                                Pose2D{0, 0, d}, Pose2D{0, 0, -d}}) {
        const Pose2D shifted{truth.x + off.x, truth.y + off.y, truth.theta + off.theta};
        EXPECT_GT(l0, m.logLikelihood(beams, shifted))
            << sensorModelTypeName(o.type) << " truth " << truth.x << "," << truth.y << " offset " << off.x << ","
            << off.y << "," << off.theta;
      }
    }
    // Larger shifts score lower still (likelihood field: monotone near the optimum).
    if (o.type == SensorModelType::kLikelihoodField) {
      EXPECT_GT(m.logLikelihood(beams, {truth.x + 0.05, truth.y, truth.theta}),
                m.logLikelihood(beams, {truth.x + 0.2, truth.y, truth.theta}));
    }
  }
}

INSTANTIATE_TEST_SUITE_P(BothModels, ScoreOrdering,
                         ::testing::Values(SensorModelType::kBeam, SensorModelType::kLikelihoodField));

TEST(SensorModel, WeighAddsLogLikelihoodAndTempering) {
  const OccupancyGrid g = test_world::room();
  SensorModelOptions o;
  o.log_likelihood_scale = 0.25;
  SensorModel m(o);
  m.setMap(g);
  const Pose2D truth{1.5, 1.5, 0.3};
  const auto beams = prepareScan(test_world::scanFrom(g, truth), Pose2D(), Pose2D(), Pose2D(), o);
  ParticleSet ps = {{1.5, 1.5, 0.3, -1.0}, {1.7, 1.5, 0.3, -1.0}};
  const double mean = m.weigh(beams, &ps);
  EXPECT_NEAR(ps[0].log_w, -1.0 + m.logLikelihood(beams, truth), 1e-9);
  EXPECT_GT(ps[0].log_w, ps[1].log_w);
  EXPECT_GT(mean, 0.0);
  SensorModelOptions full = o;
  full.log_likelihood_scale = 1.0;
  SensorModel m1(full);
  m1.setMap(g);
  EXPECT_NEAR(m1.logLikelihood(beams, truth) * 0.25, m.logLikelihood(beams, truth), 1e-9);
}

TEST(SensorModel, InvalidOptionsThrow) {
  SensorModelOptions o;
  o.beam_stride = -1;
  EXPECT_THROW(SensorModel m(o), std::invalid_argument);
  o = SensorModelOptions();
  o.sigma_hit = -0.01;
  EXPECT_THROW(SensorModel m(o), std::invalid_argument);
  o = SensorModelOptions();
  o.max_range = std::numeric_limits<double>::infinity();
  EXPECT_THROW(SensorModel m(o), std::invalid_argument);
  // 0 = unset: a nominal laser's values.
  o = SensorModelOptions();
  const SensorModel nominal(o);
  EXPECT_EQ(nominal.options().beam_stride, 1);
  EXPECT_DOUBLE_EQ(nominal.options().max_range, 15.0);
  EXPECT_DOUBLE_EQ(nominal.options().sigma_hit, 0.03);
  o = SensorModelOptions();
  o.beam_z_after = 1.0;  // below beam_z_on
  EXPECT_THROW(SensorModel m(o), std::invalid_argument);
  SensorModel ok{SensorModelOptions()};
  EXPECT_THROW(ok.logLikelihood({}, Pose2D()), std::logic_error);  // no map
}

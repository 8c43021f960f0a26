// Global localization: the branch-and-bound scan match (exact against a brute-force search,
// far cheaper), the particle filter's seeded global start and its confirmation over travel,
// and the localization evaluation against a reference trajectory.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "mbot_localization/global_matcher.h"
#include "mbot_localization/particle_filter.h"
#include "mbot_localization/trajectory_eval.h"
#include "test_world.h"

using namespace mbot_localization;
using mbot_common::Pose2D;

namespace {
std::vector<PreparedBeam> beamsFrom(const mbot_mapping::OccupancyGrid& g, const Pose2D& truth) {
  SensorModelOptions o;
  o.beam_stride = 4;
  o.max_range = 5.5;
  o.sigma_hit = 0.03;
  return prepareScan(test_world::scanFrom(g, truth), Pose2D(), Pose2D(), Pose2D(), o);
}
}  // namespace

TEST(GlobalMatcher, FindsTheTruePoseAndMatchesABruteForceSearch) {
  const mbot_mapping::OccupancyGrid g = test_world::room();
  GlobalMatcher bnb;
  bnb.setMap(g);
  GlobalMatcherOptions flat;
  flat.levels = 0;  // every leaf scored: a brute-force search
  GlobalMatcher brute(flat);
  brute.setMap(g);
  const Pose2D truths[] = {{1.5, 1.5, 0.3}, {3.2, 0.5, -2.0}, {0.4, 2.5, 1.4}};
  for (const Pose2D& t : truths) {
    const auto beams = beamsFrom(g, t);
    const std::vector<GlobalCandidate> c = bnb.search(beams);
    ASSERT_FALSE(c.empty());
    for (size_t i = 1; i < c.size(); ++i) EXPECT_LE(c[i].score, c[i - 1].score);
    // The best is the true pose, to the search's cell (0.05 m) and heading step (1 degree).
    EXPECT_NEAR(c[0].pose.x, t.x, 0.06);
    EXPECT_NEAR(c[0].pose.y, t.y, 0.06);
    EXPECT_NEAR(mbot_common::wrapAngle(c[0].pose.theta - t.theta), 0.0, 0.03);
    EXPECT_GT(c[0].score, 0.8);
    const size_t bnb_nodes = bnb.lastNodes();
    const std::vector<GlobalCandidate> b = brute.search(beams);
    ASSERT_FALSE(b.empty());
    EXPECT_NEAR(b[0].score, c[0].score, 1e-9);  // branch and bound is exact
    EXPECT_LT(bnb_nodes * 5, brute.lastNodes()) << "the bounds pruned too little";
  }
}

TEST(GlobalMatcher, NoMapOrNoReturnGivesNothing) {
  GlobalMatcher m;
  const mbot_mapping::OccupancyGrid g = test_world::room();
  EXPECT_TRUE(m.search(beamsFrom(g, {1.5, 1.5, 0.0})).empty());  // no map yet
  m.setMap(g);
  std::vector<PreparedBeam> none(3);
  for (PreparedBeam& b : none) b.max_range = true;
  EXPECT_TRUE(m.search(none).empty());
  GlobalMatcherOptions bad;
  bad.min_score_ratio = 0.0;
  EXPECT_THROW(GlobalMatcher{bad}, std::invalid_argument);
}

TEST(ParticleFilter, GlobalStartIsSeededAndConfirmedOverTravel) {
  const mbot_mapping::OccupancyGrid g = test_world::room();
  ParticleFilterOptions o;
  o.global_particles = 2000;
  ParticleFilter pf(o);
  pf.setMap(g);
  ASSERT_TRUE(pf.initializeGlobal());
  const Pose2D truth{1.5, 1.5, 0.3};
  // Standing still: the first scan seeds the cloud around the candidates and the cloud can be
  // tight at once, but without travel it is not yet trusted.
  for (int k = 0; k < 3; ++k) pf.update(test_world::scanFrom(g, truth), Pose2D(), Pose2D(), Pose2D());
  ASSERT_FALSE(pf.globalSeeds().empty());
  EXPECT_NEAR(pf.globalSeeds().front().pose.x, truth.x, 0.06);
  EXPECT_NEAR(pf.globalSeeds().front().pose.y, truth.y, 0.06);
  EXPECT_EQ(pf.status(), LocalizationStatus::kGlobal);
  // Driving 1.2 m straight on: localized, at the true pose.
  Pose2D t = truth;
  for (int k = 1; k <= 24; ++k) {
    const Pose2D odom{0.05 * k, 0.0, 0.0};
    t = mbot_common::compose(truth, odom);
    pf.update(test_world::scanFrom(g, t), odom, odom, Pose2D());
  }
  EXPECT_EQ(pf.status(), LocalizationStatus::kLocalized);
  const Pose2D e = pf.poseFromOdom({0.05 * 24, 0.0, 0.0});
  EXPECT_NEAR(e.x, t.x, 0.05);
  EXPECT_NEAR(e.y, t.y, 0.05);
}

TEST(ParticleFilter, BeamModelRefusesGlobalLocalization) {
  ParticleFilterOptions o;
  o.sensor.type = SensorModelType::kBeam;
  std::string why;
  EXPECT_FALSE(globalLocalizationSupported(o, &why));
  EXPECT_NE(why.find("beam model"), std::string::npos);
  ParticleFilter pf(o);
  pf.setMap(test_world::room());
  EXPECT_THROW(pf.initializeGlobal(), std::invalid_argument);
  o.sensor.type = SensorModelType::kLikelihoodField;
  EXPECT_TRUE(globalLocalizationSupported(o, &why));
}

TEST(Eval, LocalizationAgainstAReference) {
  std::vector<StampedPose> ref, est;
  std::vector<bool> loc;
  for (int i = 0; i <= 100; ++i) {
    const double t = 0.1 * i;
    ref.push_back({t, {0.1 * i, 0.0, 0.0}});
    // 0 .. 1 s: global, far off; 1 .. 2 s: localized 2 m off (wrong); then lost for 1 s,
    // then localized 0.05 m off.
    double off = 0.05;
    bool l = true;
    if (i < 10) {
      off = 5.0;
      l = false;
    } else if (i < 20) {
      off = 2.0;
    } else if (i < 30) {
      off = 1.0;
      l = false;
    }
    est.push_back({t, {0.1 * i, off, 0.0}});
    loc.push_back(l);
  }
  const LocalizationEval e = evaluateLocalization(est, loc, ref, 0.5);
  EXPECT_EQ(e.evaluated, 101u);
  EXPECT_NEAR(e.localized_after, 1.0, 1e-9);
  EXPECT_NEAR(e.converged_after, 3.0, 1e-9);
  EXPECT_EQ(e.wrong_localized, 10u);
  EXPECT_EQ(e.status_changes, 2u);  // localized -> lost -> localized
  EXPECT_NEAR(e.median, 0.05, 1e-9);
  EXPECT_NEAR(e.max, 2.0, 1e-9);
  EXPECT_THROW(evaluateLocalization(est, std::vector<bool>(3), ref), std::invalid_argument);
}

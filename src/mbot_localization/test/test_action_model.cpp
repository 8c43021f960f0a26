// Action model: decomposition, sample mean and variance against the noise formulas, minimum
// motion, backward driving.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "mbot_localization/action_model.h"

using mbot_localization::ActionModel;
using mbot_localization::ActionModelOptions;
using mbot_localization::decompose;
using mbot_localization::OdometryIncrement;
using mbot_localization::Particle;
using mbot_localization::ParticleSet;
using mbot_common::Pose2D;
using mbot_common::wrapAngle;

namespace {

struct Moments {
  double mean[3] = {0, 0, 0};
  double var[3] = {0, 0, 0};
};

// Samples n poses from `start` and recovers each sample's (rot1, trans, rot2) by decomposing it.
Moments sampleMoments(const ActionModel& model, const Pose2D& start, const OdometryIncrement& inc, int n) {
  std::mt19937 rng(42);
  std::vector<std::array<double, 3>> v(n);
  Moments m;
  for (int i = 0; i < n; ++i) {
    const Pose2D p = model.sample(start, inc, rng);
    const OdometryIncrement d = decompose(start, p);
    v[i] = {d.rot1, d.trans, d.rot2};
    for (int k = 0; k < 3; ++k) m.mean[k] += v[i][k] / n;
  }
  for (int i = 0; i < n; ++i) {
    for (int k = 0; k < 3; ++k) m.var[k] += (v[i][k] - m.mean[k]) * (v[i][k] - m.mean[k]) / (n - 1);
  }
  return m;
}

}  // namespace

TEST(ActionModel, DecomposeRecoversIncrement) {
  const Pose2D a{1.0, 2.0, 0.3};
  // rot1 0.4, trans 0.5, rot2 -0.25 applied by hand.
  const double h = a.theta + 0.4;
  const Pose2D b{a.x + 0.5 * std::cos(h), a.y + 0.5 * std::sin(h), wrapAngle(h - 0.25)};
  const OdometryIncrement inc = decompose(a, b);
  EXPECT_NEAR(inc.rot1, 0.4, 1e-12);
  EXPECT_NEAR(inc.trans, 0.5, 1e-12);
  EXPECT_NEAR(inc.rot2, -0.25, 1e-12);
}

TEST(ActionModel, BackwardMotionHasNegativeTranslation) {
  const Pose2D a{0.0, 0.0, 0.0};
  const Pose2D b{-0.3, 0.01, 0.02};
  const OdometryIncrement inc = decompose(a, b);
  EXPECT_LT(inc.trans, 0.0);
  EXPECT_LT(std::fabs(inc.rot1), M_PI / 2);
  EXPECT_NEAR(std::fabs(inc.trans), std::hypot(0.3, 0.01), 1e-12);
  EXPECT_NEAR(wrapAngle(inc.rot1 + inc.rot2), 0.02, 1e-12);
}

TEST(ActionModel, SampleMeanAndVarianceMatchFormulas) {
  ActionModelOptions o;  // defaults: k1 0.002, k2 0.025, floors
  ActionModel model(o);
  const OdometryIncrement inc{0.3, 0.5, -0.2};
  const Pose2D start{0.5, -1.0, 1.0};
  const int n = 100000;
  const Moments m = sampleMoments(model, start, inc, n);
  const double s1 = std::sqrt(o.k1 * 0.3) + o.rot_floor;
  const double st = std::sqrt(o.k2 * 0.5) + o.trans_floor;
  const double s2 = std::sqrt(o.k1 * 0.2) + o.rot_floor;
  // Means within 4 standard errors; variances within 3 % (standard error ~0.45 %).
  EXPECT_NEAR(m.mean[0], 0.3, 4 * s1 / std::sqrt(n));
  EXPECT_NEAR(m.mean[1], 0.5, 4 * st / std::sqrt(n));
  EXPECT_NEAR(m.mean[2], -0.2, 4 * s2 / std::sqrt(n));
  EXPECT_NEAR(m.var[0], s1 * s1, 0.03 * s1 * s1);
  EXPECT_NEAR(m.var[1], st * st, 0.03 * st * st);
  EXPECT_NEAR(m.var[2], s2 * s2, 0.03 * s2 * s2);
}

TEST(ActionModel, CrossTermsAddVariance) {
  ActionModelOptions o;
  o.cross_terms = true;
  o.k_rot_from_trans = 0.02;
  o.k_trans_from_rot = 0.004;
  ActionModel model(o);
  const OdometryIncrement inc{0.5, 0.4, 0.1};
  const int n = 100000;
  const Moments m = sampleMoments(model, Pose2D(), inc, n);
  const double s1 = std::sqrt(o.k1 * 0.5 + o.k_rot_from_trans * 0.4) + o.rot_floor;
  const double st = std::sqrt(o.k2 * 0.4 + o.k_trans_from_rot * 0.6) + o.trans_floor;
  const double s2 = std::sqrt(o.k1 * 0.1 + o.k_rot_from_trans * 0.4) + o.rot_floor;
  EXPECT_NEAR(m.var[0], s1 * s1, 0.03 * s1 * s1);
  EXPECT_NEAR(m.var[1], st * st, 0.03 * st * st);
  EXPECT_NEAR(m.var[2], s2 * s2, 0.03 * s2 * s2);
  double b1, bt, b2;
  ActionModel plain{ActionModelOptions()};
  plain.noiseStd(inc, &b1, &bt, &b2);
  EXPECT_GT(s1, b1);
  EXPECT_GT(st, bt);
}

TEST(ActionModel, PureRotationKeepsPosition) {
  ActionModel model{ActionModelOptions()};
  std::mt19937 rng(3);
  const OdometryIncrement inc = decompose(Pose2D{1, 1, 0}, Pose2D{1, 1, 1.0});
  EXPECT_EQ(inc.trans, 0.0);
  double sx = 0.0;
  for (int i = 0; i < 2000; ++i) {
    const Pose2D p = model.sample(Pose2D{1, 1, 0}, inc, rng);
    sx += std::hypot(p.x - 1, p.y - 1);
  }
  // Only the translation floor (1 mm std) moves the position.
  EXPECT_LT(sx / 2000, 0.002);
}

TEST(ActionModel, NoUpdateBelowMinimumMotion) {
  ActionModelOptions o;
  ActionModel model(o);
  EXPECT_FALSE(model.update(Pose2D{0, 0, 0}));  // first pose: stored only
  EXPECT_FALSE(model.update(Pose2D{0.001, 0.0, 0.0}));
  EXPECT_FALSE(model.update(Pose2D{0.002, 0.0, 0.01}));
  EXPECT_TRUE(model.update(Pose2D{0.003, 0.0, 0.0}));  // 3 mm since the first pose
  EXPECT_NEAR(model.increment().trans, 0.003, 1e-12);
  EXPECT_FALSE(model.update(Pose2D{0.003, 0.0, 0.015}));
  EXPECT_TRUE(model.update(Pose2D{0.003, 0.0, 0.025}));  // 0.025 rad
  EXPECT_NEAR(model.increment().rot2 + model.increment().rot1, 0.025, 1e-12);
}

TEST(ActionModel, StandingStillDoesNotSpreadParticles) {
  ActionModel model{ActionModelOptions()};
  std::mt19937 rng(5);
  ParticleSet ps(100, Particle{1.0, 2.0, 0.5, 0.0});
  model.update(Pose2D{0, 0, 0});
  for (int i = 0; i < 1000; ++i) {
    // Odometry jitter well below the minimum motion.
    if (model.update(Pose2D{0.0005 * std::sin(i), 0.0005 * std::cos(i), 0.001 * std::sin(0.3 * i)})) {
      model.apply(&ps, rng);
    }
  }
  for (const Particle& p : ps) {
    EXPECT_EQ(p.x, 1.0);
    EXPECT_EQ(p.y, 2.0);
  }
}

TEST(ActionModel, InvalidOptionsThrow) {
  ActionModelOptions o;
  o.k1 = -1.0;
  EXPECT_THROW(ActionModel m(o), std::invalid_argument);
  o = ActionModelOptions();
  o.min_trans = std::nan("");
  EXPECT_THROW(ActionModel m(o), std::invalid_argument);
}

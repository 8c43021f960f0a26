#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "mbot_common/pose2d.h"
#include "mbot_common/pose_history.h"

using namespace mbot_common;

TEST(Angle, WrapsToHalfOpenInterval) {
  EXPECT_DOUBLE_EQ(wrapAngle(0.0), 0.0);
  EXPECT_DOUBLE_EQ(wrapAngle(M_PI), M_PI);
  EXPECT_DOUBLE_EQ(wrapAngle(-M_PI), M_PI);  // (-pi, pi]
  EXPECT_NEAR(wrapAngle(3.0 * M_PI), M_PI, 1e-12);
  EXPECT_NEAR(wrapAngle(2.0 * M_PI + 0.1), 0.1, 1e-12);
  EXPECT_NEAR(wrapAngle(-2.0 * M_PI - 0.1), -0.1, 1e-12);
  EXPECT_NEAR(wrapAngle(1000.0), std::atan2(std::sin(1000.0), std::cos(1000.0)), 1e-9);
  EXPECT_TRUE(std::isnan(wrapAngle(std::nan(""))));
  EXPECT_TRUE(std::isnan(wrapAngle(INFINITY)));
}

TEST(Angle, RandomAnglesStayInRangeAndKeepDirection) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-100.0, 100.0);
  for (int i = 0; i < 10000; ++i) {
    const double a = u(rng), w = wrapAngle(a);
    ASSERT_GT(w, -M_PI);
    ASSERT_LE(w, M_PI);
    ASSERT_NEAR(std::cos(w), std::cos(a), 1e-9);
    ASSERT_NEAR(std::sin(w), std::sin(a), 1e-9);
  }
}

TEST(Angle, DiffIsShortestSignedRotation) {
  EXPECT_NEAR(angleDiff(0.1, -0.1), 0.2, 1e-12);
  EXPECT_NEAR(angleDiff(M_PI - 0.1, -M_PI + 0.1), -0.2, 1e-12);
  EXPECT_NEAR(angleDiff(-M_PI + 0.1, M_PI - 0.1), 0.2, 1e-12);
}

TEST(Pose, ComposeInverseBetween) {
  const Pose2D a{1.0, 2.0, 0.5}, b{-0.3, 0.7, -2.0};
  const Pose2D ab = compose(a, b);
  const Pose2D back = between(a, ab);
  EXPECT_NEAR(back.x, b.x, 1e-12);
  EXPECT_NEAR(back.y, b.y, 1e-12);
  EXPECT_NEAR(back.theta, b.theta, 1e-12);
  const Pose2D id = compose(a, inverse(a));
  EXPECT_NEAR(id.x, 0.0, 1e-12);
  EXPECT_NEAR(id.y, 0.0, 1e-12);
  EXPECT_NEAR(id.theta, 0.0, 1e-12);
  // A quarter turn maps the local +x axis to the parent's +y.
  const Pose2D q = compose({0.0, 0.0, M_PI / 2}, {1.0, 0.0, 0.0});
  EXPECT_NEAR(q.x, 0.0, 1e-12);
  EXPECT_NEAR(q.y, 1.0, 1e-12);
  EXPECT_NEAR(distance(a, b), std::hypot(1.3, 1.3), 1e-12);
}

TEST(Pose, InterpolateTakesTheShorterArc) {
  const Pose2D a{0.0, 0.0, M_PI - 0.1}, b{2.0, -2.0, -M_PI + 0.1};
  const Pose2D m = interpolate(a, b, 0.5);
  EXPECT_NEAR(m.x, 1.0, 1e-12);
  EXPECT_NEAR(m.y, -1.0, 1e-12);
  EXPECT_NEAR(std::fabs(m.theta), M_PI, 1e-12);
}

TEST(Pose, IntegrateArcIsExactOnACircle) {
  // A full circle of radius 0.5 in 1000 steps comes back to the start; a quarter of it ends at
  // (r, r) turned by pi/2.
  const double r = 0.5;
  Pose2D p;
  const int n = 1000;
  for (int i = 0; i < n; ++i) p = integrateArc(p, 2.0 * M_PI * r / n, 2.0 * M_PI / n);
  EXPECT_NEAR(p.x, 0.0, 1e-9);
  EXPECT_NEAR(p.y, 0.0, 1e-9);
  EXPECT_NEAR(p.theta, 0.0, 1e-9);
  const Pose2D q = integrateArc({}, M_PI / 2 * r, M_PI / 2);
  EXPECT_NEAR(q.x, r, 1e-12);
  EXPECT_NEAR(q.y, r, 1e-12);
  EXPECT_NEAR(q.theta, M_PI / 2, 1e-12);
  const Pose2D s = integrateArc({1.0, 1.0, M_PI / 2}, 2.0, 0.0);  // straight: no singularity
  EXPECT_NEAR(s.x, 1.0, 1e-12);
  EXPECT_NEAR(s.y, 3.0, 1e-12);
}

TEST(PoseHistory, InterpolatesAndRejectsOutOfOrder) {
  PoseHistory h;
  EXPECT_TRUE(h.add(1.0, {0.0, 0.0, 0.0}));
  EXPECT_TRUE(h.add(2.0, {1.0, 2.0, 1.0}));
  EXPECT_FALSE(h.add(2.0, {5.0, 5.0, 0.0}));
  EXPECT_FALSE(h.add(3.0, {std::nan(""), 0.0, 0.0}));
  Pose2D p;
  ASSERT_TRUE(h.at(1.25, &p));
  EXPECT_NEAR(p.x, 0.25, 1e-12);
  EXPECT_NEAR(p.y, 0.5, 1e-12);
  EXPECT_NEAR(p.theta, 0.25, 1e-12);
  EXPECT_FALSE(h.at(2.1, &p));
  EXPECT_TRUE(h.at(2.1, &p, 0.2));
  EXPECT_DOUBLE_EQ(p.x, 1.0);
  PoseHistory k(1.0);
  for (int i = 0; i < 10; ++i) k.add(i, {});
  EXPECT_GE(k.oldest(), 7.0);
}

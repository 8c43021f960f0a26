// The online trapezoidal reference: limits, exact arrival without overshoot, goal changes.
#include <gtest/gtest.h>

#include <cmath>

#include "mbot_forklift/trapezoid_profile.h"

using mbot_forklift::TrapezoidProfile;

namespace {
struct ProfileRun {
  double max_v = 0.0, max_dv = 0.0, overshoot = 0.0, time = 0.0;
  bool done = false;
};
ProfileRun run(TrapezoidProfile* p, double goal, double dt, int max_steps) {
  ProfileRun r;
  const double start = p->position();
  const double dir = goal >= start ? 1.0 : -1.0;
  p->setGoal(goal);
  double v_prev = p->velocity();
  for (int k = 0; k < max_steps && !p->done(); ++k) {
    p->step(dt);
    r.time += dt;
    r.max_v = std::max(r.max_v, std::abs(p->velocity()));
    r.max_dv = std::max(r.max_dv, std::abs(p->velocity() - v_prev));
    r.overshoot = std::max(r.overshoot, dir * (p->position() - goal));
    v_prev = p->velocity();
  }
  r.done = p->done();
  return r;
}
}  // namespace

TEST(TrapezoidProfile, RespectsLimitsAndLandsOnTheGoal) {
  for (double dt : {0.005, 0.02, 0.05}) {
    for (double goal : {0.08, 0.001, -0.05}) {
      TrapezoidProfile p(0.03, 0.1);
      p.reset(0.0);
      const ProfileRun r = run(&p, goal, dt, 100000);
      ASSERT_TRUE(r.done) << "dt " << dt << " goal " << goal;
      EXPECT_EQ(p.position(), goal);
      EXPECT_EQ(p.velocity(), 0.0);
      EXPECT_LE(r.max_v, 0.03 + 1e-12);
      EXPECT_LE(r.max_dv, 0.1 * dt + 1e-12);
      EXPECT_LE(r.overshoot, 1e-12);
      EXPECT_LE(r.time, p.durationBound(goal) + 2 * dt);
    }
  }
}

TEST(TrapezoidProfile, ReachesFullSpeedOnALongMoveAndTakesAboutTheTrapezoidTime) {
  TrapezoidProfile p(0.03, 0.1);
  p.reset(0.0);
  const ProfileRun r = run(&p, 0.08, 0.01, 100000);
  EXPECT_NEAR(r.max_v, 0.03, 1e-9);
  // Ideal trapezoid: d / v + v / a = 2.667 + 0.3 s.
  EXPECT_NEAR(r.time, 0.08 / 0.03 + 0.03 / 0.1, 0.05);
}

TEST(TrapezoidProfile, AGoalBehindWhileMovingDeceleratesWithinTheLimit) {
  TrapezoidProfile p(0.03, 0.1);
  p.reset(0.0);
  p.setGoal(0.08);
  for (int k = 0; k < 100; ++k) p.step(0.01);  // 1 s: at full speed
  ASSERT_NEAR(p.velocity(), 0.03, 1e-9);
  const double stop = p.stoppingPoint();
  EXPECT_NEAR(stop, p.position() + 0.03 * 0.03 / 0.2, 1e-12);
  const ProfileRun r = run(&p, 0.0, 0.01, 100000);  // reverse: stops, comes back
  ASSERT_TRUE(r.done);
  EXPECT_EQ(p.position(), 0.0);
  EXPECT_LE(r.max_dv, 0.1 * 0.01 + 1e-12);
}

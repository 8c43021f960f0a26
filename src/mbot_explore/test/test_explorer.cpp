// The exploration state machine: every transition.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "mbot_explore/explorer.h"

using namespace mbot_explore;
using mbot_common::Pose2D;

namespace {
ExplorerInputs at(double x, double y) {
  ExplorerInputs in;
  in.pose_valid = true;
  in.pose = Pose2D{x, y, 0.0};
  return in;
}
}  // namespace

TEST(Explorer, StartsIdleAndStartsOnlyOnce) {
  Explorer e;
  EXPECT_EQ(e.state(), ExploreState::kIdle);
  EXPECT_FALSE(e.update(0.0, at(0, 0)));  // idle: inputs do nothing
  std::string why;
  EXPECT_FALSE(e.start(0.0, Pose2D{std::nan(""), 0, 0}, &why));
  EXPECT_NE(why.find("finite"), std::string::npos);
  ASSERT_TRUE(e.start(1.0, Pose2D{0, 0, 0}, &why));
  EXPECT_EQ(e.state(), ExploreState::kInProgress);
  EXPECT_FALSE(e.start(2.0, Pose2D{0, 0, 0}, &why));
  EXPECT_NE(why.find("IN_PROGRESS"), std::string::npos);
  EXPECT_STREQ(exploreStateName(ExploreState::kReturningHome), "RETURNING_HOME");
  EXPECT_EQ(static_cast<int>(ExploreState::kIdle), 4);  // mbot_msgs/ExplorationStatus numbers
  EXPECT_EQ(static_cast<int>(ExploreState::kFailed), 3);
}

TEST(Explorer, FullRunToCompleteWithDistanceAndTime) {
  Explorer e;
  std::string why;
  ASSERT_TRUE(e.start(10.0, Pose2D{0, 0, 0}, &why));
  EXPECT_FALSE(e.update(11.0, at(0, 0)));
  EXPECT_FALSE(e.update(12.0, at(1, 0)));
  EXPECT_FALSE(e.update(13.0, at(1, 1)));
  ExplorerInputs done = at(1, 1);
  done.exploration_done = true;
  done.free_area = 10.0;  // [m^2] more than min_free_area
  done.done_note = "1 unreachable frontier";
  EXPECT_TRUE(e.update(14.0, done));
  EXPECT_EQ(e.state(), ExploreState::kReturningHome);
  EXPECT_NE(e.reason().find("1 unreachable frontier"), std::string::npos);
  EXPECT_FALSE(e.update(15.0, at(0.5, 0.5)));
  EXPECT_FALSE(e.update(16.0, at(0.06, 0.0)));  // 6 cm: not yet (tolerance 5 cm)
  EXPECT_TRUE(e.update(17.0, at(0.03, 0.0)));
  EXPECT_EQ(e.state(), ExploreState::kComplete);
  EXPECT_NE(e.reason().find("1 unreachable frontier"), std::string::npos);  // the pocket is reported
  EXPECT_NEAR(e.distance(), 1.0 + 1.0 + std::hypot(0.5, 0.5) + std::hypot(0.44, 0.5) + 0.03, 1e-9);
  EXPECT_NEAR(e.elapsed(100.0), 7.0, 1e-12);  // frozen at the end
  EXPECT_FALSE(e.running());
  // COMPLETE -> a new start is allowed.
  EXPECT_TRUE(e.start(20.0, Pose2D{0, 0, 0}, &why));
  EXPECT_NEAR(e.distance(), 0.0, 1e-12);
}

TEST(Explorer, DoneAtHomeCompletesAtOnce) {
  Explorer e;
  std::string why;
  ASSERT_TRUE(e.start(0.0, Pose2D{0, 0, 0}, &why));
  ExplorerInputs done = at(0.01, 0);
  done.exploration_done = true;
  done.free_area = 10.0;  // [m^2] more than min_free_area
  EXPECT_TRUE(e.update(1.0, done));
  EXPECT_EQ(e.state(), ExploreState::kComplete);
}

TEST(Explorer, NoProgressFails) {
  ExplorerOptions o;
  o.stuck_timeout = 30.0;
  o.stuck_distance = 0.1;
  Explorer e(o);
  std::string why;
  ASSERT_TRUE(e.start(0.0, Pose2D{0, 0, 0}, &why));
  EXPECT_FALSE(e.update(20.0, at(0.2, 0)));  // moved: the clock restarts at 20
  EXPECT_FALSE(e.update(45.0, at(0.25, 0)));  // jitter below stuck_distance
  EXPECT_FALSE(e.update(50.0, at(0.25, 0)));
  EXPECT_TRUE(e.update(50.5, at(0.25, 0)));
  EXPECT_EQ(e.state(), ExploreState::kFailed);
  EXPECT_NE(e.reason().find("no progress"), std::string::npos);
  EXPECT_FALSE(e.update(60.0, at(5, 5)));  // finished: nothing changes
  // No pose at all for stuck_timeout also fails.
  Explorer e2(o);
  ASSERT_TRUE(e2.start(0.0, Pose2D{0, 0, 0}, &why));
  EXPECT_TRUE(e2.update(31.0, ExplorerInputs()));
  EXPECT_EQ(e2.state(), ExploreState::kFailed);
}

TEST(Explorer, LocalizationLostAfterGrace) {
  ExplorerOptions o;
  o.localization_grace = 5.0;
  Explorer e(o);
  std::string why;
  ASSERT_TRUE(e.start(0.0, Pose2D{0, 0, 0}, &why));
  ExplorerInputs lost = at(0, 0);
  lost.localization_lost = true;
  EXPECT_FALSE(e.update(1.0, lost));
  EXPECT_FALSE(e.update(5.0, lost));
  EXPECT_FALSE(e.update(6.0, at(0.2, 0)));  // recovered within the grace: clock reset
  ExplorerInputs lost2 = at(0.4, 0);
  lost2.localization_lost = true;
  EXPECT_FALSE(e.update(7.0, lost2));
  EXPECT_FALSE(e.update(12.0, lost2));
  EXPECT_TRUE(e.update(12.5, lost2));
  EXPECT_EQ(e.state(), ExploreState::kFailed);
  EXPECT_NE(e.reason().find("localization lost"), std::string::npos);
}

TEST(Explorer, NoFreshPoseFailsAfterTheGrace) {
  // The localization died: no pose at all (pose_valid false), so no progress either; FAILED
  // after localization_grace with its own reason, long before stuck_timeout.
  Explorer e;  // grace 5 s, stuck_timeout 60 s
  std::string why;
  ASSERT_TRUE(e.start(0.0, Pose2D{0, 0, 0}, &why));
  ExplorerInputs missing;
  missing.pose_missing = true;
  EXPECT_FALSE(e.update(1.0, missing));
  EXPECT_FALSE(e.update(4.0, missing));
  EXPECT_FALSE(e.update(5.0, at(0.2, 0)));  // back within the grace: clock reset
  EXPECT_FALSE(e.update(6.0, missing));
  EXPECT_FALSE(e.update(10.5, missing));
  EXPECT_TRUE(e.update(11.5, missing));
  EXPECT_EQ(e.state(), ExploreState::kFailed);
  EXPECT_NE(e.reason().find("no robot pose"), std::string::npos);
  EXPECT_EQ(e.reason().find("no progress"), std::string::npos);
}

TEST(Explorer, HomeUnreachableAfterAttempts) {
  ExplorerOptions o;
  o.home_plan_attempts = 3;
  Explorer e(o);
  std::string why;
  ASSERT_TRUE(e.start(0.0, Pose2D{0, 0, 0}, &why));
  ExplorerInputs done = at(2, 0);
  done.exploration_done = true;
  done.free_area = 10.0;  // [m^2] more than min_free_area
  ASSERT_TRUE(e.update(1.0, done));
  ExplorerInputs fail = at(2.2, 0);
  fail.home_plan_failed = true;
  EXPECT_FALSE(e.update(2.0, fail));
  EXPECT_FALSE(e.update(3.0, fail));
  ExplorerInputs ok = at(2.4, 0);
  ok.home_plan_ok = true;  // a success resets the count
  EXPECT_FALSE(e.update(4.0, ok));
  EXPECT_FALSE(e.update(5.0, fail));
  EXPECT_FALSE(e.update(6.0, fail));
  EXPECT_TRUE(e.update(7.0, fail));
  EXPECT_EQ(e.state(), ExploreState::kFailed);
  EXPECT_NE(e.reason().find("home unreachable"), std::string::npos);
}

TEST(Explorer, StuckWhileReturningHomeAndStop) {
  ExplorerOptions o;
  o.stuck_timeout = 10.0;
  Explorer e(o);
  std::string why;
  ASSERT_TRUE(e.start(0.0, Pose2D{0, 0, 0}, &why));
  EXPECT_FALSE(e.update(8.0, at(0, 0)));
  ExplorerInputs done = at(0, 0.5);
  done.exploration_done = true;
  done.free_area = 10.0;  // [m^2] more than min_free_area
  ASSERT_TRUE(e.update(9.0, done));  // moved 0.5: returning home, its own clock
  EXPECT_FALSE(e.update(18.0, at(0, 0.5)));
  EXPECT_TRUE(e.update(19.5, at(0, 0.5)));
  EXPECT_EQ(e.state(), ExploreState::kFailed);
  // stop: any state -> IDLE
  ASSERT_TRUE(e.start(20.0, Pose2D{0, 0, 0}, &why));
  e.stop(21.0);
  EXPECT_EQ(e.state(), ExploreState::kIdle);
  EXPECT_EQ(e.reason(), "stopped");
  EXPECT_FALSE(e.running());
  ASSERT_TRUE(e.start(22.0, Pose2D{0, 0, 0}, &why));  // IDLE -> IN_PROGRESS again
  EXPECT_EQ(e.state(), ExploreState::kInProgress);
}

TEST(Explorer, BoxedInFailsInsteadOfCompleting) {
  Explorer e;
  std::string why;
  ASSERT_TRUE(e.start(0.0, Pose2D{0, 0, 0}, &why));
  ExplorerInputs done = at(0.0, 0.0);
  done.exploration_done = true;
  done.free_area = 0.3;  // a walled-in 0.6 m cell
  EXPECT_TRUE(e.update(1.0, done));
  EXPECT_EQ(e.state(), ExploreState::kFailed);
  EXPECT_NE(e.reason().find("boxed in"), std::string::npos) << e.reason();
  EXPECT_NE(e.reason().find("0.30 m^2"), std::string::npos) << e.reason();
  ExplorerOptions o;
  o.min_free_area = 0.0;  // never
  Explorer f(o);
  ASSERT_TRUE(f.start(0.0, Pose2D{0, 0, 0}, &why));
  EXPECT_TRUE(f.update(1.0, done));
  EXPECT_EQ(f.state(), ExploreState::kComplete);
}

TEST(Explorer, InvalidOptions) {
  ExplorerOptions o;
  o.home_tolerance = 0.0;
  std::string why;
  EXPECT_FALSE(o.valid(&why));
  EXPECT_NE(why.find("home_tolerance"), std::string::npos);
  EXPECT_THROW(Explorer{o}, std::invalid_argument);
}

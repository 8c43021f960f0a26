// TargetSelector: choice by cost vs gain, commitment and hysteresis, blacklisting (plan failure,
// no progress) and the final retry. Costs come from an exact callback.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <map>
#include <utility>
#include <vector>

#include "mbot_explore/target_selector.h"

using namespace mbot_explore;

namespace {
const double kInf = std::numeric_limits<double>::infinity();

Candidate cand(int id, double x, double y, double gain = 0.0, double length = 1.0) {
  Candidate c;
  c.frontier_id = id;
  c.found = true;
  c.x = x;
  c.y = y;
  c.gain_m2 = gain;
  c.length_m = length;
  return c;
}

// Costs by goal position (exact), default: the straight-line distance from the robot.
struct Costs {
  std::map<std::pair<double, double>, double> fixed;
  double rx = 0.0, ry = 0.0;
  PathCostFn fn() {
    return [this](double x, double y) {
      auto it = fixed.find({x, y});
      return it != fixed.end() ? it->second : std::hypot(x - rx, y - ry);
    };
  }
};
}  // namespace

TEST(TargetSelector, LowestPathCostWithoutGain) {
  TargetSelectorOptions o;
  o.gain_weight = 0.0;
  TargetSelector s(o);
  Costs costs;
  // The straight-line nearest (1, 0) is behind a wall: path cost 8. (0, 3) wins.
  costs.fixed[{1.0, 0.0}] = 8.0;
  const std::vector<Candidate> c{cand(1, 1.0, 0.0), cand(2, 0.0, 3.0), cand(3, 5.0, 0.0)};
  const Decision d = s.decide(0.0, 0.0, 0.0, c, costs.fn());
  ASSERT_EQ(d.kind, Decision::Kind::kTarget);
  EXPECT_TRUE(d.new_target);
  EXPECT_EQ(d.target.frontier_id, 2);
  EXPECT_DOUBLE_EQ(d.target.cost, 3.0);
  EXPECT_EQ(d.reachable, 3);
}

TEST(TargetSelector, GainTradesAgainstCost) {
  // Cost 2 with gain 1 m^2 vs cost 4 with gain 30 m^2: the weights decide.
  const std::vector<Candidate> c{cand(1, 2.0, 0.0, 1.0), cand(2, 4.0, 0.0, 30.0)};
  Costs costs;
  TargetSelectorOptions o;
  o.cost_weight = 1.0;
  o.gain_weight = 0.0;
  EXPECT_EQ(TargetSelector(o).decide(0, 0, 0, c, costs.fn()).target.frontier_id, 1);
  o.gain_weight = 0.1;  // scores 1.9 vs 1.0
  EXPECT_EQ(TargetSelector(o).decide(0, 0, 0, c, costs.fn()).target.frontier_id, 2);
  o.gain_weight = 0.05;  // 1.95 vs 2.5
  EXPECT_EQ(TargetSelector(o).decide(0, 0, 0, c, costs.fn()).target.frontier_id, 1);
  TargetSelector s(o);
  EXPECT_DOUBLE_EQ(s.score(4.0, 30.0), 4.0 - 1.5);
}

TEST(TargetSelector, UnreachableAndShortFrontiers) {
  TargetSelectorOptions o;
  o.gain_weight = 0.0;
  TargetSelector s(o);
  Costs costs;
  costs.fixed[{1.0, 0.0}] = kInf;
  // The short frontier (0.1 m) is nearer, but a long one exists: the long one is chosen.
  std::vector<Candidate> c{cand(1, 1.0, 0.0), cand(2, 2.0, 0.0, 0.0, 0.1), cand(3, 6.0, 0.0, 0.0, 1.0)};
  Decision d = s.decide(0, 0, 0, c, costs.fn());
  EXPECT_EQ(d.target.frontier_id, 3);
  EXPECT_EQ(d.unreachable, 1);
  EXPECT_EQ(d.reachable, 2);
  // Only short ones reachable: a short one is still a target (never complete while one is reachable).
  TargetSelector s2(o);
  c.pop_back();
  d = s2.decide(0, 0, 0, c, costs.fn());
  ASSERT_EQ(d.kind, Decision::Kind::kTarget);
  EXPECT_EQ(d.target.frontier_id, 2);
  // None reachable: exhausted.
  TargetSelector s3(o);
  costs.fixed[{2.0, 0.0}] = kInf;
  EXPECT_EQ(s3.decide(0, 0, 0, c, costs.fn()).kind, Decision::Kind::kExhausted);
  // Candidates without a goal cell are ignored.
  Candidate nogoal = cand(9, 0.5, 0.0);
  nogoal.found = false;
  EXPECT_EQ(TargetSelector(o).decide(0, 0, 0, {nogoal}, costs.fn()).kind, Decision::Kind::kExhausted);
}

TEST(TargetSelector, CommitmentAndHysteresis) {
  TargetSelectorOptions o;
  o.gain_weight = 0.0;
  o.replan_period = 3.0;
  o.hysteresis = 1.0;
  o.progress_timeout = 100.0;
  TargetSelector s(o);
  Costs costs;
  costs.fixed[{5.0, 0.0}] = 5.0;
  costs.fixed[{0.0, 5.0}] = 6.0;
  std::vector<Candidate> c{cand(1, 5.0, 0.0), cand(2, 0.0, 5.0)};
  ASSERT_EQ(s.decide(0.0, 0, 0, c, costs.fn()).target.frontier_id, 1);
  // The other becomes better by 0.5 (< hysteresis): kept, also after the replan period.
  costs.fixed[{0.0, 5.0}] = 4.5;
  EXPECT_EQ(s.decide(1.0, 0, 0, c, costs.fn()).target.frontier_id, 1);
  EXPECT_EQ(s.decide(4.0, 0, 0, c, costs.fn()).target.frontier_id, 1);
  // Better by 2 (> hysteresis) but within the replan period of the last evaluation (t = 4): kept.
  costs.fixed[{0.0, 5.0}] = 3.0;
  Decision d = s.decide(5.0, 0, 0, c, costs.fn());
  EXPECT_EQ(d.target.frontier_id, 1);
  EXPECT_FALSE(d.switched);
  EXPECT_EQ(s.switches(), 0);
  // After the period: switched, counted.
  d = s.decide(7.5, 0, 0, c, costs.fn());
  EXPECT_EQ(d.target.frontier_id, 2);
  EXPECT_TRUE(d.switched);
  EXPECT_TRUE(d.new_target);
  EXPECT_EQ(s.switches(), 1);
  // Without hysteresis and period it would flip back and forth: with them it does not.
  costs.fixed[{5.0, 0.0}] = 2.9;
  EXPECT_EQ(s.decide(8.0, 0, 0, c, costs.fn()).target.frontier_id, 2);
  EXPECT_EQ(s.switches(), 1);
}

TEST(TargetSelector, DropsReachedGoneAndUnreachableTargetsWithoutCountingSwitches) {
  TargetSelectorOptions o;
  o.gain_weight = 0.0;
  TargetSelector s(o);
  Costs costs;
  std::vector<Candidate> c{cand(1, 1.0, 0.0), cand(2, 0.0, 3.0)};
  ASSERT_EQ(s.decide(0, 0, 0, c, costs.fn()).target.frontier_id, 1);
  // The frontier's goal moves a little as the map grows: the target follows it (same target).
  c[0] = cand(7, 1.3, 0.0);
  Decision d = s.decide(0.5, 0, 0, c, costs.fn());
  EXPECT_EQ(d.target.frontier_id, 7);
  EXPECT_FALSE(d.new_target);
  EXPECT_TRUE(d.goal_moved);
  // Reached: its area is skipped (the frontier would be seen from there), a new target.
  d = s.decide(1.0, 1.25, 0.0, c, costs.fn());
  EXPECT_EQ(d.why, "target reached");
  EXPECT_EQ(d.target.frontier_id, 2);
  EXPECT_TRUE(d.new_target);
  EXPECT_TRUE(s.isBlacklisted(1.3, 0.0));
  EXPECT_EQ(s.blacklistedCount(), 0);  // not a failure
  c.erase(c.begin());                   // the reached frontier disappears
  // Unreachable now: dropped, none left (the reached area's frontier is gone too).
  costs.fixed[{0.0, 3.0}] = kInf;
  d = s.decide(2.0, 0, 0, c, costs.fn());
  EXPECT_EQ(d.kind, Decision::Kind::kExhausted);
  EXPECT_EQ(s.switches(), 0);
  EXPECT_EQ(s.blacklistedCount(), 0);
}

TEST(TargetSelector, PlanFailureBlacklistsAreaAndFinalRetry) {
  TargetSelectorOptions o;
  o.gain_weight = 0.0;
  o.blacklist_radius = 0.5;
  TargetSelector s(o);
  Costs costs;
  // Two goals of one blocked area (0.3 m apart) and a far one.
  std::vector<Candidate> c{cand(1, 1.0, 0.0), cand(2, 1.3, 0.0), cand(3, 0.0, 4.0)};
  ASSERT_EQ(s.decide(0, 0, 0, c, costs.fn()).target.frontier_id, 1);
  s.reportPlanFailure("NoPath");
  EXPECT_EQ(s.blacklistedCount(), 1);
  EXPECT_TRUE(s.isBlacklisted(1.3, 0.0));  // the area, with its radius
  EXPECT_FALSE(s.isBlacklisted(0.0, 4.0));
  Decision d = s.decide(1, 0, 0, c, costs.fn());
  EXPECT_EQ(d.target.frontier_id, 3);
  // The far one is explored (its frontier disappears): only the blacklisted area remains. It is
  // retried once before the explorer gives up.
  c.pop_back();
  d = s.decide(2, 0, 0, c, costs.fn());
  ASSERT_EQ(d.kind, Decision::Kind::kTarget);
  EXPECT_EQ(d.target.frontier_id, 1);
  EXPECT_TRUE(s.retried());
  EXPECT_NE(d.why.find("retrying"), std::string::npos);
  // It fails again: blacklisted for good, nothing left.
  s.reportPlanFailure("NoPath");
  EXPECT_EQ(s.blacklistedCount(), 2);
  EXPECT_TRUE(s.blacklist().back().after_retry);
  d = s.decide(3, 0, 0, c, costs.fn());
  EXPECT_EQ(d.kind, Decision::Kind::kExhausted);
  d = s.decide(4, 0, 0, c, costs.fn());
  EXPECT_EQ(d.kind, Decision::Kind::kExhausted);
  // A new exploration forgets all of it.
  s.reset();
  EXPECT_EQ(s.decide(5, 0, 0, c, costs.fn()).target.frontier_id, 1);
  EXPECT_EQ(s.blacklistedCount(), 0);
}

TEST(TargetSelector, NoProgressBlacklists) {
  TargetSelectorOptions o;
  o.gain_weight = 0.0;
  o.progress_timeout = 10.0;
  o.progress_distance = 0.2;
  TargetSelector s(o);
  Costs costs;
  std::vector<Candidate> c{cand(1, 3.0, 0.0), cand(2, 0.0, 5.0)};
  ASSERT_EQ(s.decide(0, 0, 0, c, costs.fn()).target.frontier_id, 1);
  // Approaching resets the clock.
  costs.rx = 0.5;
  EXPECT_EQ(s.decide(8, 0.5, 0, c, costs.fn()).target.frontier_id, 1);
  EXPECT_NEAR(s.secondsWithoutProgress(8.0), 0.0, 1e-12);
  // Stuck at 0.5 (small jitter < progress_distance) for more than 10 s: blacklisted.
  costs.rx = 0.6;
  EXPECT_EQ(s.decide(17, 0.6, 0, c, costs.fn()).target.frontier_id, 1);
  EXPECT_NEAR(s.secondsWithoutProgress(17.0), 9.0, 1e-12);
  const Decision d = s.decide(18.5, 0.6, 0, c, costs.fn());
  EXPECT_EQ(d.target.frontier_id, 2);
  EXPECT_EQ(s.blacklistedCount(), 1);
  EXPECT_EQ(s.blacklist()[0].why, "no progress");
  EXPECT_EQ(s.switches(), 0);
}

TEST(TargetSelector, InvalidOptions) {
  TargetSelectorOptions o;
  o.replan_period = 0.0;
  std::string why;
  EXPECT_FALSE(o.valid(&why));
  EXPECT_NE(why.find("replan_period"), std::string::npos);
  EXPECT_THROW(TargetSelector{o}, std::invalid_argument);
}

TEST(TargetSelector, ReachedAreaWaitsThenComesBackOnceThenSkipped) {
  TargetSelectorOptions o;
  o.gain_weight = 0.0;
  o.revisit_delay = 5.0;
  TargetSelector s(o);
  Costs costs;
  std::vector<Candidate> c{cand(1, 1.0, 0.0)};
  ASSERT_EQ(s.decide(0, 0, 0, c, costs.fn()).target.frontier_id, 1);
  // Reached while its frontier is still in the (lagging) map: wait, not exhausted, no retry used.
  Decision d = s.decide(1, 0.95, 0, c, costs.fn());
  EXPECT_EQ(d.why, "target reached");
  EXPECT_EQ(d.kind, Decision::Kind::kWaiting);
  EXPECT_FALSE(s.retried());
  EXPECT_EQ(s.decide(5.9, 0.95, 0, c, costs.fn()).kind, Decision::Kind::kWaiting);
  // After revisit_delay it comes back.
  d = s.decide(6.1, 0.5, 0, c, costs.fn());
  ASSERT_EQ(d.kind, Decision::Kind::kTarget);
  EXPECT_EQ(d.target.frontier_id, 1);
  // Reached a second time: skipped until the final retry, which brings it back once.
  d = s.decide(7, 0.95, 0, c, costs.fn());
  EXPECT_EQ(d.kind, Decision::Kind::kTarget);
  EXPECT_TRUE(s.retried());
  d = s.decide(8, 0.5, 0, c, costs.fn());
  d = s.decide(9, 0.95, 0, c, costs.fn());  // reached again after the retry: waits once more
  EXPECT_EQ(d.kind, Decision::Kind::kWaiting);
  d = s.decide(15, 0.5, 0, c, costs.fn());
  d = s.decide(16, 0.95, 0, c, costs.fn());  // and then it is given up for good
  EXPECT_EQ(d.kind, Decision::Kind::kExhausted);
  EXPECT_EQ(s.blacklistedCount(), 0);  // reached areas are not failures
}

// The report's commitment (keep_target_when_seen, the benchmark's baseline): a target whose
// frontier was seen on the way is still driven to until it is reached or replan_period has
// passed; by default it is dropped at once.
TEST(TargetSelector, ReportCommitmentKeepsASeenTargetUntilTheTimeThreshold) {
  for (bool keep : {false, true}) {
    TargetSelectorOptions o;
    o.gain_weight = 0.0;
    o.hysteresis = 0.0;
    o.replan_period = 10.0;
    o.keep_target_when_seen = keep;
    TargetSelector s(o);
    Costs costs;
    std::vector<Candidate> c{cand(1, 2.0, 0.0), cand(2, 0.0, 3.0)};
    ASSERT_EQ(s.decide(0, 0, 0, c, costs.fn()).target.frontier_id, 1);
    c.erase(c.begin());  // frontier 1 seen on the way
    costs.rx = 0.5;
    Decision d = s.decide(1.0, 0.5, 0, c, costs.fn());
    if (!keep) {
      EXPECT_EQ(d.why, "target's frontier gone, unreachable or unsafe");
      EXPECT_TRUE(d.new_target);
      EXPECT_EQ(d.target.frontier_id, 2);
      continue;
    }
    EXPECT_FALSE(d.new_target);
    EXPECT_TRUE(d.target.active);
    EXPECT_NEAR(d.target.x, 2.0, 1e-12);
    EXPECT_NEAR(d.target.cost, 1.5, 1e-12);  // the path cost to the kept goal
    costs.rx = 1.5;
    EXPECT_FALSE(s.decide(9.0, 1.5, 0, c, costs.fn()).new_target);
    // The time threshold has passed: the nearest frontier.
    costs.rx = 1.6;
    d = s.decide(10.5, 1.6, 0, c, costs.fn());
    EXPECT_TRUE(d.new_target);
    EXPECT_EQ(d.target.frontier_id, 2);
    EXPECT_EQ(s.switches(), 0);
  }
  // A kept target that becomes unreachable is dropped at once.
  TargetSelectorOptions o;
  o.keep_target_when_seen = true;
  TargetSelector s(o);
  Costs costs;
  std::vector<Candidate> c{cand(1, 2.0, 0.0), cand(2, 0.0, 3.0)};
  ASSERT_EQ(s.decide(0, 0, 0, c, costs.fn()).target.frontier_id, 1);
  c.erase(c.begin());
  costs.fixed[{2.0, 0.0}] = kInf;
  const Decision d = s.decide(1.0, 0, 0, c, costs.fn());
  EXPECT_TRUE(d.new_target);
  EXPECT_EQ(d.target.frontier_id, 2);
}

// A frontier that disappears and comes back (a few cells at a wall end, redrawn by SLAM) is
// skipped for revisit_delay after the first time and until the final retry after the second:
// other frontiers go first, and the run does not shuttle between two such spots.
TEST(TargetSelector, FrontierGoneTwiceIsLeftForTheFinalRetry) {
  TargetSelectorOptions o;
  o.gain_weight = 0.0;
  o.revisit_delay = 5.0;
  o.replan_period = 100.0;
  TargetSelector s(o);
  Costs costs;
  std::vector<Candidate> c{cand(1, 2.0, 0.0), cand(2, 0.0, 3.0)};
  ASSERT_EQ(s.decide(0, 0, 0, c, costs.fn()).target.frontier_id, 1);
  // Gone: the next frontier; the spot is skipped while revisit_delay runs.
  Decision d = s.decide(1, 0, 0, {cand(2, 0.0, 3.0)}, costs.fn());
  EXPECT_EQ(d.why, "target's frontier gone, unreachable or unsafe");
  EXPECT_EQ(d.target.frontier_id, 2);
  EXPECT_TRUE(s.isBlacklisted(2.0, 0.0, 1.0));
  EXPECT_FALSE(s.isBlacklisted(2.0, 0.0, 6.5));
  // Back at once (cheaper than the current target, but skipped): no switch to it.
  c = {cand(3, 2.0, 0.0), cand(2, 0.0, 3.0)};
  EXPECT_EQ(s.decide(2, 0, 0, c, costs.fn()).target.frontier_id, 2);
  // After revisit_delay it is a candidate again: frontier 2 gone, so it is the target.
  d = s.decide(7, 0, 0, {cand(4, 2.0, 0.0)}, costs.fn());
  EXPECT_EQ(d.target.frontier_id, 4);
  // Gone a second time: while any other frontier is left, the others go first.
  d = s.decide(8, 0, 0, {cand(6, 0.0, 5.0)}, costs.fn());
  EXPECT_EQ(d.target.frontier_id, 6);
  d = s.decide(9, 0, 0, {cand(5, 2.0, 0.0), cand(8, 0.0, -4.0)}, costs.fn());
  EXPECT_EQ(d.target.frontier_id, 8);
  EXPECT_TRUE(s.isBlacklisted(2.0, 0.0, 30.0));
  // Nothing else left: the final retry brings it back once (never declared complete before).
  d = s.decide(30, 0, 0, {cand(7, 2.0, 0.0)}, costs.fn());
  EXPECT_EQ(d.kind, Decision::Kind::kTarget);
  EXPECT_EQ(d.target.frontier_id, 7);
  EXPECT_TRUE(s.retried());
  EXPECT_EQ(s.blacklistedCount(), 0);  // not failures
  EXPECT_EQ(s.switches(), 0);
}

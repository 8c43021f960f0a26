// Pure Pursuit on an ideal unicycle: arrival, limits, turn in place, the 1 m square.
#include <gtest/gtest.h>

#include <cmath>

#include "mbot_planner/pure_pursuit.h"

using namespace mbot_planner;

namespace {

struct Sim {
  mbot_common::Pose2D pose;
  void step(const Command& c, double dt) {
    pose.x += c.v * std::cos(pose.theta) * dt;
    pose.y += c.v * std::sin(pose.theta) * dt;
    pose.theta = mbot_common::wrapAngle(pose.theta + c.w * dt);
  }
};

double segDist(const Point2& a, const Point2& b, double x, double y) {
  const double bx = b.x - a.x, by = b.y - a.y;
  double t = ((x - a.x) * bx + (y - a.y) * by) / (bx * bx + by * by);
  t = std::max(0.0, std::min(1.0, t));
  return std::hypot(a.x + t * bx - x, a.y + t * by - y);
}

}  // namespace

TEST(PurePursuit, ArrivesWithinToleranceAndRespectsLimits) {
  PurePursuitOptions o;
  PurePursuit pp(o);
  pp.setPath({{0, 0}, {1.5, 0}, {1.5, 1.0}});
  Sim sim;
  const double dt = 0.02;
  Command prev;
  int steps = 0;
  for (; steps < 3000 && pp.state() != FollowState::kArrived; ++steps) {
    const Command c = pp.update(sim.pose, dt);
    EXPECT_LE(std::abs(c.v), o.max_linear + 1e-12);
    EXPECT_LE(std::abs(c.w), o.max_angular + 1e-12);
    EXPECT_LE(std::abs(c.v - prev.v), o.max_linear_accel * dt + 1e-12);
    EXPECT_LE(std::abs(c.w - prev.w), o.max_angular_accel * dt + 1e-12);
    EXPECT_GE(c.v, 0.0);
    prev = c;
    sim.step(c, dt);
  }
  ASSERT_EQ(pp.state(), FollowState::kArrived);
  // Decelerate to a stop, then it is within tolerance.
  for (int k = 0; k < 50; ++k) sim.step(pp.update(sim.pose, dt), dt);
  EXPECT_LE(std::hypot(sim.pose.x - 1.5, sim.pose.y - 1.0), o.goal_tolerance + 0.005);
  const Command c = pp.update(sim.pose, dt);
  EXPECT_EQ(c.v, 0.0);
  EXPECT_EQ(c.w, 0.0);
  EXPECT_LT(steps * dt, 20.0);
}

TEST(PurePursuit, TurnsInPlaceWhenTheHeadingErrorIsLarge) {
  PurePursuit pp;
  pp.setPath({{0, 0}, {-1.0, 0.0}});  // behind the robot
  Sim sim;
  const double dt = 0.02;
  const Command c0 = pp.update(sim.pose, dt);
  EXPECT_EQ(pp.state(), FollowState::kTurning);
  EXPECT_EQ(c0.v, 0.0);
  EXPECT_GT(std::abs(c0.w), 0.0);
  double max_x = 0.0;
  for (int k = 0; k < 2000 && pp.state() != FollowState::kArrived; ++k) {
    const Command c = pp.update(sim.pose, dt);
    if (pp.state() == FollowState::kTurning) {
      EXPECT_EQ(c.v, 0.0);
    }
    sim.step(c, dt);
    max_x = std::max(max_x, sim.pose.x);
  }
  EXPECT_EQ(pp.state(), FollowState::kArrived);
  EXPECT_LT(max_x, 0.01);  // it never drove forward away from the goal
}

// A turn in place that ends at full rate (2.5 rad/s) goes on for w^2 / 2a = 0.5 rad after its
// exit, and the robot drives off along that overshoot. With a stiff turn_gain (10: w = 2.5 rad/s
// down to 0.25 rad of error) the proportional law alone did; the turn now slows down so that
// it can stop at zero error.
TEST(PurePursuit, TurnInPlaceStopsWithoutOvershoot) {
  PurePursuitOptions o;
  o.turn_gain = 10.0;
  PurePursuit pp(o);
  pp.setPath({{0, 0}, {0.0, -1.0}});  // behind the robot
  Sim sim;
  sim.pose.theta = M_PI / 2;  // facing away: a half turn
  const double dt = 1.0 / 20.0;  // the node's rate
  double max_overshoot = 0.0, max_dev = 0.0, side = 0.0;
  bool turned = false;
  for (int k = 0; k < 2000 && pp.state() != FollowState::kArrived; ++k) {
    const Command c = pp.update(sim.pose, dt);
    turned = turned || pp.state() == FollowState::kTurning;
    sim.step(c, dt);
    // The path heads to -pi/2: the overshoot is the heading past it, on the other side from
    // the one the turn came from.
    const double e = mbot_common::wrapAngle(sim.pose.theta + M_PI / 2);
    if (side == 0.0 && std::abs(e) < M_PI / 2 && std::abs(e) > 1e-9) side = e > 0 ? 1.0 : -1.0;
    if (side != 0.0 && e * side < 0.0 && std::abs(e) < M_PI / 2) max_overshoot = std::max(max_overshoot, std::abs(e));
    max_dev = std::max(max_dev, std::abs(sim.pose.x));
  }
  EXPECT_TRUE(turned);
  EXPECT_EQ(pp.state(), FollowState::kArrived);
  EXPECT_LT(max_overshoot, 0.1);  // proportional alone: 0.23 rad
  EXPECT_LT(max_dev, 0.01);  // it leaves along the path (proportional alone: 0.026 m off)
}

TEST(PurePursuit, FourLapsOfTheSquareEndAtTheStart) {
  std::vector<Point2> path{{0, 0}};
  for (int lap = 0; lap < 4; ++lap) {
    for (const Point2& p : {Point2{1, 0}, Point2{1, 1}, Point2{0, 1}, Point2{0, 0}}) path.push_back(p);
  }
  PurePursuitOptions o;
  PurePursuit pp(o);
  pp.setPath(path);
  Sim sim;
  const double dt = 0.02;
  double max_dev = 0.0;
  double travelled = 0.0;
  for (int k = 0; k < 20000 && pp.state() != FollowState::kArrived; ++k) {
    const Command c = pp.update(sim.pose, dt);
    travelled += c.v * dt;
    sim.step(c, dt);
    double d = 1e9;
    for (size_t i = 1; i < 5; ++i) d = std::min(d, segDist(path[i - 1], path[i], sim.pose.x, sim.pose.y));
    max_dev = std::max(max_dev, d);
  }
  ASSERT_EQ(pp.state(), FollowState::kArrived);
  for (int j = 0; j < 50; ++j) sim.step(pp.update(sim.pose, dt), dt);
  EXPECT_LE(std::hypot(sim.pose.x, sim.pose.y), o.goal_tolerance + 0.005);
  EXPECT_LT(max_dev, 0.2);   // corner cutting of the 0.4 m lookahead stays bounded
  EXPECT_GT(travelled, 13.0);  // it really drove four laps (16 m less the cut corners)
  EXPECT_LT(travelled, 16.0);
}

TEST(PurePursuit, EmptyPathAndStopDecelerate) {
  PurePursuitOptions o;
  PurePursuit pp(o);
  Sim sim;
  EXPECT_EQ(pp.update(sim.pose, 0.02).v, 0.0);
  pp.setPath({{0, 0}, {3, 0}});
  Command c;
  for (int k = 0; k < 100; ++k) c = pp.update(sim.pose, 0.02), sim.step(c, 0.02);
  EXPECT_NEAR(c.v, o.max_linear, 1e-9);
  const Command s = pp.stop(0.02);
  EXPECT_NEAR(s.v, o.max_linear - o.max_linear_accel * 0.02, 1e-9);
  pp.clear();
  EXPECT_FALSE(pp.hasPath());
  Command last = s;
  for (int k = 0; k < 100; ++k) last = pp.update(sim.pose, 0.02);
  EXPECT_EQ(last.v, 0.0);
  EXPECT_EQ(last.w, 0.0);
}

TEST(PurePursuit, RejectsInvalidOptions) {
  PurePursuitOptions o;
  o.lookahead = 0.0;
  EXPECT_THROW(PurePursuit{o}, std::invalid_argument);
  o = PurePursuitOptions();
  o.min_linear = 1.0;
  std::string why;
  EXPECT_FALSE(o.valid(&why));
  EXPECT_NE(why.find("min_linear"), std::string::npos);
  o = PurePursuitOptions();
  o.turn_in_place_exit = 2.0;
  EXPECT_FALSE(o.valid(&why));
}

namespace {
// Follows (0,0) -> (1,0) -> (1,1) -> (0,1) (two right-angle corners, a wall end inside each)
// and returns the largest distance of the robot from the path.
double cornerDeviation(const PurePursuitOptions& o, double* min_lookahead_used, int* turned_in_place, double* seconds) {
  const std::vector<Point2> path{{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  PurePursuit pp(o);
  pp.setPath(path);
  Sim sim;
  const double dt = 0.02;
  double max_dev = 0.0;
  *min_lookahead_used = o.lookahead;
  int steps = 0, turning = 0;
  for (int k = 0; k < 5000 && pp.state() != FollowState::kArrived; ++k, ++steps) {
    const Command c = pp.update(sim.pose, dt);
    turning += pp.state() == FollowState::kTurning;
    *min_lookahead_used = std::min(*min_lookahead_used, pp.lastLookahead());
    sim.step(c, dt);
    double d = 1e9;
    for (size_t i = 1; i < path.size(); ++i) d = std::min(d, segDist(path[i - 1], path[i], sim.pose.x, sim.pose.y));
    max_dev = std::max(max_dev, d);
  }
  EXPECT_EQ(pp.state(), FollowState::kArrived);
  *turned_in_place = turning;
  *seconds = steps * dt;
  return max_dev;
}
}  // namespace

TEST(PurePursuit, CornersAreNotCutByMoreThanMaxCornerCut) {
  PurePursuitOptions o;  // lookahead 0.4, max_corner_cut 0.03, min_lookahead 0.15
  double shortest = 0.0, seconds = 0.0, seconds_without = 0.0;
  int turning = -1;
  const double with = cornerDeviation(o, &shortest, &turning, &seconds);
  // The chord bound at min_lookahead (~0.035 m at a right angle) plus the controller's lag.
  EXPECT_LT(with, 0.045);
  EXPECT_LT(shortest, o.lookahead);  // it did shorten the lookahead
  EXPECT_GE(shortest, o.min_lookahead - 1e-12);
  EXPECT_EQ(turning, 0);  // it rounds the corners, no stop to turn in place (SLAM prefers that)
  o.max_corner_cut = 0.0;  // off: the full lookahead cuts each corner by about 0.1 m
  const double without = cornerDeviation(o, &shortest, &turning, &seconds_without);
  EXPECT_GT(without, 0.08);
  EXPECT_DOUBLE_EQ(shortest, o.lookahead);
  EXPECT_LT(seconds, 1.25 * seconds_without);  // at most 25 % slower on this corner-only path
}

TEST(PurePursuit, RejectsAMinLookaheadAboveTheLookahead) {
  PurePursuitOptions o;
  o.min_lookahead = 0.5;
  std::string why;
  EXPECT_FALSE(o.valid(&why));
  EXPECT_NE(why.find("min_lookahead"), std::string::npos);
  o.min_lookahead = 0.15;
  o.max_corner_cut = -0.01;
  EXPECT_THROW(PurePursuit{o}, std::invalid_argument);
}

TEST(PursuitArc, FromTheRobotTangentToItsHeadingToTheTarget) {
  const mbot_common::Pose2D pose{1.0, 2.0, 0.7};
  const Point2 target{1.3, 2.5};
  const std::vector<Point2> arc = pursuitArc(pose, target, 0.01);
  ASSERT_GE(arc.size(), 10u);
  EXPECT_NEAR(arc.front().x, pose.x, 1e-12);
  EXPECT_NEAR(arc.front().y, pose.y, 1e-12);
  EXPECT_NEAR(arc.back().x, target.x, 1e-9);
  EXPECT_NEAR(arc.back().y, target.y, 1e-9);
  // Tangent to the heading at the robot.
  const double start_dir = std::atan2(arc[1].y - arc[0].y, arc[1].x - arc[0].x);
  EXPECT_NEAR(mbot_common::wrapAngle(start_dir - pose.theta), 0.0, 0.05);
  // Every point on the circle of radius 1 / kappa around the centre left or right of the robot.
  const double c = std::cos(pose.theta), s = std::sin(pose.theta);
  const double dx = target.x - pose.x, dy = target.y - pose.y;
  const double x = c * dx + s * dy, y = -s * dx + c * dy;
  const double r = (x * x + y * y) / (2.0 * y);
  const double cx = pose.x - s * r, cy = pose.y + c * r;
  for (const Point2& p : arc) EXPECT_NEAR(std::hypot(p.x - cx, p.y - cy), std::abs(r), 1e-9);
  // About `step` apart.
  for (size_t i = 1; i < arc.size(); ++i) EXPECT_LE(std::hypot(arc[i].x - arc[i - 1].x, arc[i].y - arc[i - 1].y), 0.0101);
}

TEST(PursuitArc, StraightAheadAndBadInput) {
  const std::vector<Point2> line = pursuitArc({0.0, 0.0, 0.0}, {0.5, 0.0}, 0.1);
  ASSERT_EQ(line.size(), 6u);
  for (const Point2& p : line) EXPECT_NEAR(p.y, 0.0, 1e-12);
  EXPECT_NEAR(line.back().x, 0.5, 1e-12);
  EXPECT_TRUE(pursuitArc({0.0, 0.0, std::nan("")}, {0.5, 0.0}).empty());
  EXPECT_TRUE(pursuitArc({0.0, 0.0, 0.0}, {INFINITY, 0.0}).empty());
  EXPECT_EQ(pursuitArc({0.0, 0.0, 0.0}, {0.0, 0.0}).size(), 1u);
}

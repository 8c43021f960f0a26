// The forklift in the simulator: the lift model (stops, load, jam, wiring, encoder), the lift's
// virtual firmware slot (watchdog, bad commands), the planar geometry the contacts use
// (against brute force), and pallets: insertion, blocking, engagement, lifting, carrying,
// releasing, pushing, the lidar, a carried pallet against a wall, the scene keys, determinism.
// No built-in world: every test builds its own grid.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <functional>
#include <random>
#include <string>
#include <vector>

#include "mbot_sim/lift_model.h"
#include "mbot_sim/pallet.h"
#include "mbot_sim/scene.h"
#include "mbot_sim/simulator.h"

using namespace mbot_sim;  // NOLINT
using mbot_common::Pose2D;

namespace {

constexpr double kDeg = M_PI / 180.0;

// A 6 x 6 m grid around the origin with no wall.
GridWorld openGrid() { return GridWorld(600, 600, 0.01, -3.0, -3.0); }

// An ideal robot: equal true and believed wheels, no slip, no noise (so a straight drive is
// straight), a noiseless lidar; the lift's speed noise off.
SimulatorOptions idealOptions() {
  SimulatorOptions o;
  o.truth.wheel_radius = {{0.04185, 0.04185}};
  o.truth.track = 0.1557;
  for (int i = 0; i < 2; ++i) {
    o.truth.motor[i].speed_noise = 0.0;
    o.calibration[i].slope_pos = o.truth.motor[i].slope_pos;
    o.calibration[i].intercept_pos = o.truth.motor[i].intercept_pos;
    o.calibration[i].slope_neg = o.truth.motor[i].slope_neg;
    o.calibration[i].intercept_neg = o.truth.motor[i].intercept_neg;
  }
  o.truth.slip.base = o.truth.slip.noise = o.truth.slip.accel_gain = o.truth.slip.turn_scrub = 0.0;
  o.imu.gyro_bias = o.imu.gyro_bias_walk = o.imu.gyro_noise = 0.0;
  o.lidar.range_noise = 0.0;
  o.lidar.dropout_probability = 0.0;
  o.lift.speed_noise = 0.0;
  return o;
}

// The interface's pallet: 0.20 x 0.12 x 0.12 m, pocket 0.12 x 0.03 m, tag 0.07 m, its front face
// (tag) toward -x at x = face_x, centred on y = 0.
PalletSpec palletFacingMinusX(double face_x, int tag_id = 3) {
  PalletSpec p;
  p.tag_id = tag_id;
  p.x = face_x + 0.5 * p.depth;
  p.y = 0.0;
  p.yaw = M_PI;
  return p;
}

// The lift duty that holds the forks where they are: a carried pallet's weight (the lift is
// back-driven by it), else nothing (static friction holds an unloaded lift).
double holdDuty(const Simulator& sim) {
  double d = 0.0;
  for (size_t i = 0; i < sim.pallets().size(); ++i) d += sim.palletStates()[i].carried ? sim.pallets()[i].load_duty : 0.0;
  return d;
}

// Drives `distance` [m] along the start heading (a P law on the distance travelled, heading
// held), re-sending the command every 10 ms, the lift held.
void driveAlong(Simulator* sim, double distance, double seconds = 6.0, SimOutputs* out = nullptr) {
  const Pose2D start = sim->pose();
  const double c = std::cos(start.theta), s = std::sin(start.theta);
  SimOutputs local;
  SimOutputs* o = out ? out : &local;
  const double end = sim->time() + seconds;
  while (sim->time() < end) {
    const double done = (sim->pose().x - start.x) * c + (sim->pose().y - start.y) * s;
    const double v = std::max(-0.1, std::min(0.1, 3.0 * (distance - done)));
    const double w = -3.0 * mbot_common::angleDiff(sim->pose().theta, start.theta);
    sim->commandVelocity(std::abs(distance - done) < 2e-4 ? 0.0 : v, w);
    sim->commandLift(holdDuty(*sim));
    sim->advance(0.01, o);
  }
  for (int i = 0; i < 30; ++i) {
    sim->commandVelocity(0.0, 0.0);
    sim->commandLift(holdDuty(*sim));
    sim->advance(0.01, o);
  }
}

// Turns in place by `angle` [rad].
void turnBy(Simulator* sim, double angle, double seconds = 6.0) {
  const double target = sim->pose().theta + angle;
  SimOutputs out;
  const double end = sim->time() + seconds;
  while (sim->time() < end) {
    const double err = mbot_common::angleDiff(target, sim->pose().theta);
    sim->commandVelocity(0.0, std::abs(err) < 1e-3 ? 0.0 : std::max(-1.0, std::min(1.0, 3.0 * err)));
    sim->commandLift(holdDuty(*sim));
    sim->advance(0.01, &out);
  }
  for (int i = 0; i < 30; ++i) {
    sim->commandVelocity(0.0, 0.0);
    sim->commandLift(holdDuty(*sim));
    sim->advance(0.01, &out);
  }
}

// Holds the lift duty for `seconds` (re-sent every 10 ms, within the watchdog).
void holdLift(Simulator* sim, double duty, double seconds, SimOutputs* out = nullptr) {
  SimOutputs local;
  const double end = sim->time() + seconds;
  while (sim->time() < end - 1e-9) {
    sim->commandLift(duty);
    sim->advance(0.01, out ? out : &local);
  }
}

// Moves the forks to `height` [m] (a P law on the true height with the load and the dead
// band fed forward), then holds them.
void liftTo(Simulator* sim, double height, double seconds = 3.0) {
  const double end = sim->time() + seconds;
  SimOutputs out;
  while (sim->time() < end) {
    const double err = height - sim->liftHeight();
    if (std::abs(err) < 2e-4) break;
    sim->commandLift(std::max(-0.6, std::min(0.6, 20.0 * err + holdDuty(*sim) + (err > 0 ? 0.03 : -0.03))));
    sim->advance(0.01, &out);
  }
  for (int i = 0; i < 10; ++i) {
    sim->commandLift(holdDuty(*sim));
    sim->advance(0.01, &out);
  }
}

LiftModelOptions noiselessLift() {
  LiftModelOptions o;
  o.speed_noise = 0.0;
  return o;
}

double runLift(LiftModel* m, double duty, double load, double seconds, double dt = 0.001) {
  const int n = static_cast<int>(std::lround(seconds / dt));
  bool stopped = false;
  for (int i = 0; i < n; ++i) {
    m->drawNoise(dt);
    stopped = m->integrate(duty, load, 0.0, 1.0, dt);
  }
  return stopped ? 1.0 : 0.0;
}

// Brute force: do two rectangles share interior points? (a grid of sample points of a.)
bool sampledOverlap(const OrientedRect& a, const OrientedRect& b) {
  for (int i = 1; i < 80; ++i) {
    for (int j = 1; j < 80; ++j) {
      const double lx = a.hx * (2.0 * i / 80 - 1.0), ly = a.hy * (2.0 * j / 80 - 1.0);
      const double x = a.cx + lx * a.c - ly * a.s, y = a.cy + lx * a.s + ly * a.c;
      if (signedDistance(b, x, y) < 0.0) return true;
    }
  }
  return false;
}

std::string writeFile(const std::string& name, const std::string& text) {
  const std::string path = "/tmp/mbot_sim_test_forklift_" + name;
  std::ofstream(path) << text;
  return path;
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// The lift model alone.

TEST(LiftModel, SteadyStateLagAndDeadBand) {
  const LiftModelOptions o = noiselessLift();
  EXPECT_DOUBLE_EQ(o.steadyStateSpeed(0.03, 0.0), 0.0);
  EXPECT_DOUBLE_EQ(o.steadyStateSpeed(-0.03, 0.0), 0.0);
  EXPECT_NEAR(o.steadyStateSpeed(1.0, 0.0), 0.097, 1e-12);   // (1 - 0.03) * 0.1
  EXPECT_NEAR(o.steadyStateSpeed(-0.5, 0.0), -0.047, 1e-12);
  EXPECT_NEAR(o.steadyStateSpeed(0.5, 0.15), 0.032, 1e-12);  // the load opposes upward motion
  EXPECT_DOUBLE_EQ(o.steadyStateSpeed(std::nan(""), 0.0), 0.0);
  EXPECT_DOUBLE_EQ(o.steadyStateSpeed(7.0, 0.0), o.steadyStateSpeed(1.0, 0.0));
  LiftModel m(o, 1);
  runLift(&m, 0.5, 0.0, 0.05);  // one time constant
  EXPECT_NEAR(m.speed(), 0.047 * (1.0 - std::exp(-1.0)), 1e-9);
  // The height is the integral of the lagged speed: v (t - tau (1 - e^(-t/tau))).
  EXPECT_NEAR(m.height(), 0.047 * (0.05 - 0.05 * (1.0 - std::exp(-1.0))), 1e-9);
  EXPECT_EQ(m.ticks(), static_cast<int64_t>(std::floor(m.height() / 1e-5)));
  LiftModel still(o, 1);
  runLift(&still, 0.02, 0.0, 1.0);
  EXPECT_DOUBLE_EQ(still.height(), 0.0);
  EXPECT_EQ(still.ticks(), 0);
}

TEST(LiftModel, HardStopsJamAndWiring) {
  LiftModelOptions o = noiselessLift();
  LiftModel top(o, 1);
  EXPECT_EQ(runLift(&top, 1.0, 0.0, 3.0), 1.0);  // held at the stop
  EXPECT_DOUBLE_EQ(top.height(), 0.1);
  EXPECT_DOUBLE_EQ(top.speed(), 0.0);
  EXPECT_EQ(top.ticks(), 10000);
  EXPECT_EQ(runLift(&top, -1.0, 0.0, 3.0), 1.0);
  EXPECT_DOUBLE_EQ(top.height(), 0.0);
  EXPECT_EQ(top.ticks(), 0);
  // A jam at 3 cm: stopped there from below, and from above.
  o.jam_height = 0.03;
  LiftModel below(o, 1);
  runLift(&below, 0.8, 0.0, 2.0);
  EXPECT_DOUBLE_EQ(below.height(), 0.03);
  o.start_height = 0.07;
  LiftModel above(o, 1);
  runLift(&above, -0.8, 0.0, 2.0);
  EXPECT_DOUBLE_EQ(above.height(), 0.03);
  EXPECT_EQ(above.ticks(), -4000);  // the encoder counts from the start height
  // Swapped wires: duty up drives the forks down.
  LiftModelOptions w = noiselessLift();
  w.wiring = -1;
  w.start_height = 0.05;
  LiftModel swapped(w, 1);
  runLift(&swapped, 0.5, 0.0, 0.5);
  EXPECT_LT(swapped.height(), 0.05 - 0.015);
  EXPECT_LT(swapped.ticks(), -1500);
  // Extra bounds (a pocket's ceiling) stop it too, and never move it.
  LiftModel ceiling(noiselessLift(), 1);
  for (int i = 0; i < 1000; ++i) ceiling.integrate(1.0, 0.0, 0.0, 0.021, 0.001);
  EXPECT_DOUBLE_EQ(ceiling.height(), 0.021);
  ceiling.integrate(1.0, 0.0, 0.0, 0.01, 0.001);  // a bound below the forks: they stay
  EXPECT_DOUBLE_EQ(ceiling.height(), 0.021);
}

TEST(LiftModel, SpeedNoiseIsSmallSeededAndOffWhileHeld) {
  const LiftModelOptions o;  // speed_noise 0.5 mm/s
  LiftModel a(o, 5), b(o, 5), c(o, 6);
  runLift(&a, 0.5, 0.0, 0.5);
  runLift(&b, 0.5, 0.0, 0.5);
  runLift(&c, 0.5, 0.0, 0.5);
  EXPECT_EQ(a.height(), b.height());
  EXPECT_NE(a.height(), c.height());
  EXPECT_NEAR(a.height(), c.height(), 0.001);
  const double h = a.height();
  runLift(&a, 0.0, 0.0, 0.5);  // coasts to a stop, then held by static friction
  const double stopped = a.height();
  runLift(&a, 0.0, 0.0, 1.0);
  EXPECT_DOUBLE_EQ(a.height(), stopped);
  EXPECT_GT(stopped, h);
}

TEST(LiftModel, InvalidOptionsNameTheParameter) {
  const std::vector<std::pair<std::function<void(LiftModelOptions*)>, std::string>> bad = {
      {[](LiftModelOptions* o) { o->meters_per_tick = 0.0; }, "lift/meters_per_tick"},
      {[](LiftModelOptions* o) { o->max_travel = -0.1; }, "lift/max_travel"},
      {[](LiftModelOptions* o) { o->jam_height = 0.2; }, "lift/jam_height"},
      {[](LiftModelOptions* o) { o->wiring = 2; }, "lift/wiring"},
      {[](LiftModelOptions* o) { o->start_height = 0.5; }, "lift/start_height"},
      {[](LiftModelOptions* o) { o->dead_band = std::nan(""); }, "lift/dead_band"},
  };
  for (const auto& [edit, name] : bad) {
    LiftModelOptions o;
    edit(&o);
    std::string why;
    EXPECT_FALSE(o.valid(&why)) << name;
    EXPECT_EQ(why.rfind(name, 0), 0u) << why;
  }
  SimulatorOptions s;
  s.forks.engage_depth = 0.1;  // longer than the forks
  std::string why;
  EXPECT_FALSE(s.valid(&why));
  EXPECT_NE(why.find("forks/engage_depth"), std::string::npos) << why;
  SimulatorOptions r;
  r.lift_encoder_rate = 0.0;
  EXPECT_FALSE(r.valid(&why));
  EXPECT_NE(why.find("lift/encoder_rate"), std::string::npos) << why;
}

// ---------------------------------------------------------------------------------------------
// The lift through the simulator's virtual firmware.

// Driving down (homing): the forks stop at the bottom stop and the ticks stop; the encoder
// samples come at lift/encoder_rate with the applied duty.
TEST(SimLift, HomingStopsAtTheBottomAndTheTicksStop) {
  SimulatorOptions o = idealOptions();
  o.lift.start_height = 0.05;
  Simulator sim(o, openGrid());
  SimOutputs out;
  holdLift(&sim, -0.6, 2.0, &out);
  EXPECT_DOUBLE_EQ(sim.liftHeight(), 0.0);
  EXPECT_TRUE(sim.liftAtStop());
  ASSERT_EQ(out.lift_encoder.size(), 200u);  // 100 Hz
  for (size_t i = 0; i < out.lift_encoder.size(); ++i) {
    EXPECT_NEAR(out.lift_encoder[i].stamp, 0.01 * (i + 1), 1e-12);
    EXPECT_NEAR(out.lift_encoder[i].delta_time, 0.01, 1e-12);
  }
  const auto& last = out.lift_encoder.back();
  EXPECT_EQ(last.ticks, -5000);  // 5 cm down from the start, where the count was 0
  EXPECT_EQ(last.delta_ticks, 0);
  EXPECT_DOUBLE_EQ(last.duty, -0.6);  // still applied: the motor stalls against the stop
  int moving = 0;
  for (size_t i = 150; i < out.lift_encoder.size(); ++i) moving += out.lift_encoder[i].delta_ticks != 0;
  EXPECT_EQ(moving, 0);
  // Moving down at (0.6 - 0.03) * 0.1 m/s = 57 ticks per 10 ms.
  EXPECT_NEAR(out.lift_encoder[40].delta_ticks, -57, 1);
  double sum = 0.0;
  for (const auto& s : out.lift_encoder) sum += s.delta_ticks;
  EXPECT_EQ(sum, last.ticks);
}

TEST(SimLift, TopStopWatchdogAndBadCommands) {
  Simulator sim(idealOptions(), openGrid());
  SimOutputs out;
  holdLift(&sim, 1.0, 2.0, &out);
  EXPECT_DOUBLE_EQ(sim.liftHeight(), 0.1);
  EXPECT_EQ(out.lift_encoder.back().ticks, 10000);
  EXPECT_EQ(out.lift_encoder.back().delta_ticks, 0);
  // NaN / Inf rejected (nothing changes), beyond +-1 clamped.
  EXPECT_EQ(sim.commandLift(std::nan("")), CommandResult::kRejected);
  EXPECT_EQ(sim.commandLift(std::numeric_limits<double>::infinity()), CommandResult::kRejected);
  EXPECT_EQ(sim.commandLift(-3.0), CommandResult::kClamped);
  out.clear();
  sim.advance(0.1, &out);
  EXPECT_DOUBLE_EQ(out.lift_encoder.back().duty, -1.0);
  EXPECT_DOUBLE_EQ(sim.liftDuty(), -1.0);
  // The watchdog: 0.5 s after the last lift command the duty is 0, whatever the wheels get.
  for (int i = 0; i < 60; ++i) {
    sim.commandVelocity(0.0, 0.0);
    sim.advance(0.01, &out);
  }
  EXPECT_DOUBLE_EQ(sim.liftDuty(), 0.0);
  EXPECT_DOUBLE_EQ(out.lift_encoder.back().duty, 0.0);
  sim.advance(1.0, &out);  // coasts to a stop
  const double h = sim.liftHeight();
  EXPECT_GT(h, 0.01);
  sim.advance(0.5, &out);
  EXPECT_DOUBLE_EQ(sim.liftHeight(), h);
  // Lift commands do not feed the wheels' watchdog either.
  sim.commandVelocity(0.2, 0.0);
  holdLift(&sim, 0.0, 1.0);
  EXPECT_NEAR(sim.forwardSpeed(), 0.0, 1e-6);
}

// A pallet's weight slows lifting: on the forks, the same duty lifts (0.5 - 0.15 - 0.03) / (0.5 -
// 0.03) as fast (measured by the encoder).
TEST(SimLift, LoadSlowsLifting) {
  auto speedAt = [](bool loaded) {
    SimulatorOptions o = idealOptions();
    Simulator sim(o, openGrid(), {palletFacingMinusX(0.25)});
    driveAlong(&sim, 0.14);
    if (!loaded) driveAlong(&sim, -0.14);  // forks out again
    holdLift(&sim, 0.45, 0.8);               // lifts a pallet on the forks
    SimOutputs out;
    holdLift(&sim, 0.45, 0.2, &out);
    EXPECT_EQ(sim.palletStates()[0].carried, loaded);
    double ticks = 0.0;
    for (const auto& s : out.lift_encoder) ticks += s.delta_ticks;
    return ticks * 1e-5 / 0.2;
  };
  const double free = speedAt(false), loaded = speedAt(true);
  EXPECT_NEAR(free, 0.042, 0.0005);
  EXPECT_NEAR(loaded, 0.027, 0.0005);
}

// A jammed lift stalls: the duty is applied, the ticks do not move (what the lift controller's
// stall detection sees).
TEST(SimLift, JamStalls) {
  SimulatorOptions o = idealOptions();
  o.lift.jam_height = 0.02;
  Simulator sim(o, openGrid());
  SimOutputs out;
  holdLift(&sim, 0.6, 1.5, &out);
  EXPECT_DOUBLE_EQ(sim.liftHeight(), 0.02);
  EXPECT_TRUE(sim.liftAtStop());
  EXPECT_EQ(out.lift_encoder.back().ticks, 2000);
  for (size_t i = out.lift_encoder.size() - 50; i < out.lift_encoder.size(); ++i) {
    EXPECT_EQ(out.lift_encoder[i].delta_ticks, 0);
    EXPECT_DOUBLE_EQ(out.lift_encoder[i].duty, 0.6);
  }
}

// ---------------------------------------------------------------------------------------------
// Geometry.

TEST(PalletGeometry, RayRectangleAndOverlapAgainstBruteForce) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int hits = 0, overlaps = 0;
  for (int n = 0; n < 400; ++n) {
    OrientedRect r = OrientedRect::inFrame({0.3 * u(rng), 0.3 * u(rng), M_PI * u(rng)}, 0.0, 0.0,
                                           0.05 + 0.1 * std::abs(u(rng)), 0.05 + 0.1 * std::abs(u(rng)));
    const double x = 0.8 * u(rng), y = 0.8 * u(rng), a = M_PI * u(rng);
    const double dx = std::cos(a), dy = std::sin(a);
    const double d = rayRectDistance(r, x, y, dx, dy);
    // March along the ray: the first sample inside is where the ray enters.
    double first = std::numeric_limits<double>::infinity();
    for (double t = 0.0; t < 3.0; t += 1e-4) {
      if (signedDistance(r, x + t * dx, y + t * dy) <= 0.0) {
        first = t;
        break;
      }
    }
    if (std::isinf(first)) {
      EXPECT_TRUE(std::isinf(d) || signedDistance(r, x + d * dx, y + d * dy) < 1e-6) << n;
    } else {
      ++hits;
      EXPECT_NEAR(d, first, 1.5e-4) << n;
    }
    const OrientedRect b = OrientedRect::inFrame({0.3 * u(rng), 0.3 * u(rng), M_PI * u(rng)}, 0.0, 0.0,
                                                 0.02 + 0.1 * std::abs(u(rng)), 0.01 + 0.05 * std::abs(u(rng)));
    const double o = rectOverlap(r, b);
    if (std::abs(o) > 0.003) {  // clear cases (the sampling resolves ~2 mm)
      EXPECT_EQ(o > 0.0, sampledOverlap(r, b) || sampledOverlap(b, r)) << n << " overlap " << o;
      overlaps += o > 0.0;
    }
  }
  EXPECT_GT(hits, 25);
  EXPECT_GT(overlaps, 50);
  // Signed distance: outside Euclidean, inside minus the depth.
  const OrientedRect sq = OrientedRect::inFrame({1.0, 2.0, 0.0}, 0.0, 0.0, 0.1, 0.05);
  EXPECT_NEAR(signedDistance(sq, 1.3, 2.0), 0.2, 1e-12);
  EXPECT_NEAR(signedDistance(sq, 1.4, 2.45), 0.5, 1e-12);
  EXPECT_NEAR(signedDistance(sq, 1.0, 2.01), -0.04, 1e-12);
  EXPECT_NEAR(rayRectDistance(sq, 1.0, 2.0, 1.0, 0.0), 0.0, 1e-12);  // from inside: 0
}

TEST(PalletGeometry, EngagementNeedsThePlateInsideThePocketAndDeepEnough) {
  const ForkOptions f;
  const PalletSpec p = palletFacingMinusX(0.25);
  // The tip 0.05 m past the face, centred: engaged; 0.02 m: not yet.
  EXPECT_TRUE(forksEngaged(f, {0.14, 0.0, 0.0}, p, p.restingPose()));
  EXPECT_FALSE(forksEngaged(f, {0.11, 0.0, 0.0}, p, p.restingPose()));
  EXPECT_TRUE(forksEngaged(f, {0.12, 0.0, 0.0}, p, p.restingPose()));  // exactly engage_depth
  // Laterally: the plate's edge within pocket_width / 2 = 0.06 m.
  EXPECT_TRUE(forksEngaged(f, {0.14, 0.0199, 0.0}, p, p.restingPose()));
  EXPECT_FALSE(forksEngaged(f, {0.14, 0.0201, 0.0}, p, p.restingPose()));
  // Through the back face (the pocket goes through): from the far side, facing -x.
  EXPECT_TRUE(forksEngaged(f, {0.37 + 0.11, 0.0, M_PI}, p, p.restingPose()));
  EXPECT_FALSE(forksEngaged(f, {0.37 + 0.14, 0.0, M_PI}, p, p.restingPose()));
  // Sideways: never.
  EXPECT_FALSE(forksEngaged(f, {0.31, -0.25, M_PI / 2}, p, p.restingPose()));
}

// ---------------------------------------------------------------------------------------------
// Pallets in the simulator.

// Aligned insertion (the fork's centre line within 1.5 cm of the pocket's at the face, heading
// within 2 deg) touches nothing; lifting then lifts the pallet.
TEST(SimPallet, AlignedInsertionWithoutContactThenLift) {
  for (double e : {-0.015, 0.0, 0.015}) {
    for (double yaw : {-2.0 * kDeg, 0.0, 2.0 * kDeg}) {
      SimulatorOptions o = idealOptions();
      // The robot on the line through (face, e) along yaw, 0.25 m before the face (the standoff).
      o.start = {0.25 - 0.25 * std::cos(yaw), e - 0.25 * std::sin(yaw), yaw};
      Simulator sim(o, openGrid(), {palletFacingMinusX(0.25)});
      driveAlong(&sim, 0.14);
      const std::string what = "e " + std::to_string(e) + " yaw " + std::to_string(yaw);
      EXPECT_EQ(sim.collisionCount(), 0u) << what;
      EXPECT_NEAR(mbot_common::distance(sim.pose(), o.start), 0.14, 0.002) << what;
      EXPECT_NEAR(sim.pose().theta, yaw, 0.2 * kDeg) << what;
      // Where the forks are: the centre line at the face within 1.5 cm (+ the drive's error).
      const double at_face = sim.pose().y + (0.25 - sim.pose().x) * std::tan(sim.pose().theta);
      EXPECT_NEAR(at_face, e, 0.001) << what;
      liftTo(&sim, 0.04);
      const PalletState& st = sim.palletStates()[0];
      EXPECT_TRUE(st.carried) << what;
      EXPECT_NEAR(st.lift, 0.005 + sim.liftHeight() + 0.004 - 0.03, 1e-9) << what;
      EXPECT_NEAR(st.pose.x, 0.31, 1e-12) << what;  // lifted where it stood
      EXPECT_EQ(sim.collisionCount(), 0u) << what;
    }
  }
}

// 3 cm off laterally the plate runs into the block beside the pocket; with the forks raised
// above the pocket into the pallet's face. Both are collisions; the pallet does not move.
TEST(SimPallet, BlockedOffsetOrRaisedForks) {
  for (int c = 0; c < 2; ++c) {
    SimulatorOptions o = idealOptions();
    if (c == 0) o.start.y = 0.03;
    Simulator sim(o, openGrid(), {palletFacingMinusX(0.25)});
    if (c == 1) liftTo(&sim, 0.04);  // plate 0.045..0.049 m: above the pocket, below the top
    SimOutputs out;
    driveAlong(&sim, 0.14, 4.0, &out);
    EXPECT_GE(sim.collisionCount(), 1u) << c;
    EXPECT_TRUE(std::any_of(out.ground_truth.begin(), out.ground_truth.end(), [](const GroundTruthSample& g) {
      return g.collided && g.contact.kind == ContactKind::kForks && g.contact.pallet == 0;
    })) << c;
    // Stopped with the tip at the face (0.09 m driven), the plate not in the pallet's solid
    // parts, the pallet where it was.
    EXPECT_NEAR(sim.pose().x, 0.09, 0.002) << c;
    const PalletSpec& p = sim.pallets()[0];
    const OrientedRect plate = sim.options().forks.plate(sim.pose());
    const auto sides = p.sideBlocks(p.restingPose());
    const double overlap = c == 0 ? std::max(rectOverlap(plate, sides[0]), rectOverlap(plate, sides[1]))
                                  : rectOverlap(plate, p.footprint(p.restingPose()));
    EXPECT_LE(overlap, 0.0) << c;
    EXPECT_GT(overlap, -0.002) << c;
    const PalletState& st = sim.palletStates()[0];
    EXPECT_EQ(st.pose.x, 0.31);
    EXPECT_EQ(st.pose.y, 0.0);
    EXPECT_EQ(st.lift, 0.0);
    EXPECT_FALSE(st.carried);
  }
}

// Not deep enough (tip 1 cm in): the pocket's ceiling stops the lift; the pallet stays.
TEST(SimPallet, ShallowForksStallAtThePocketCeiling) {
  Simulator sim(idealOptions(), openGrid(), {palletFacingMinusX(0.25)});
  driveAlong(&sim, 0.10);
  EXPECT_EQ(sim.collisionCount(), 0u);
  holdLift(&sim, 0.6, 1.0);
  EXPECT_NEAR(sim.liftHeight(), 0.03 - 0.004 - 0.005, 1e-12);
  EXPECT_TRUE(sim.liftAtStop());
  EXPECT_FALSE(sim.palletStates()[0].carried);
  EXPECT_EQ(sim.palletStates()[0].lift, 0.0);
  // Pushing the forks deeper at the ceiling is free (the channel), and then lifting lifts it.
  driveAlong(&sim, 0.04);
  EXPECT_EQ(sim.collisionCount(), 0u);
  holdLift(&sim, 0.6, 0.3);
  EXPECT_TRUE(sim.palletStates()[0].carried);
  EXPECT_GT(sim.palletStates()[0].lift, 0.005);
}

// A lifted pallet moves rigidly with the robot (its pose in base_link kept), lowered it is
// released where it is, and backing out leaves it there.
TEST(SimPallet, CarriedKeepsItsRelativePoseAndIsReleasedWhereLowered) {
  SimulatorOptions o = idealOptions();
  o.start = {0.0, 0.01, 1.0 * kDeg};
  Simulator sim(o, openGrid(), {palletFacingMinusX(0.25)});
  driveAlong(&sim, 0.14);
  liftTo(&sim, 0.05);
  ASSERT_TRUE(sim.palletStates()[0].carried);
  const Pose2D rel = mbot_common::between(sim.pose(), sim.palletStates()[0].pose);
  driveAlong(&sim, -0.4);
  turnBy(&sim, M_PI / 2);
  driveAlong(&sim, 0.3);
  EXPECT_GT(mbot_common::distance(sim.pose(), o.start), 0.3);
  const PalletState carried = sim.palletStates()[0];
  ASSERT_TRUE(carried.carried);
  const Pose2D now = mbot_common::between(sim.pose(), carried.pose);
  EXPECT_NEAR(now.x, rel.x, 1e-9);
  EXPECT_NEAR(now.y, rel.y, 1e-9);
  EXPECT_NEAR(mbot_common::angleDiff(now.theta, rel.theta), 0.0, 1e-9);
  EXPECT_NEAR(carried.lift, 0.005 + 0.05 + 0.004 - 0.03, 3e-4);
  EXPECT_EQ(sim.collisionCount(), 0u);
  // Lower: released at the pose it had on the forks.
  holdLift(&sim, -0.4, 1.5);
  EXPECT_DOUBLE_EQ(sim.liftHeight(), 0.0);
  const PalletState released = sim.palletStates()[0];
  EXPECT_FALSE(released.carried);
  EXPECT_EQ(released.lift, 0.0);
  EXPECT_NEAR(released.pose.x, carried.pose.x, 1e-12);
  EXPECT_NEAR(released.pose.y, carried.pose.y, 1e-12);
  driveAlong(&sim, -0.3);
  EXPECT_EQ(sim.palletStates()[0].pose.x, released.pose.x);
  EXPECT_EQ(sim.palletStates()[0].pose.y, released.pose.y);
  EXPECT_EQ(sim.palletStates()[0].pose.theta, released.pose.theta);
  EXPECT_EQ(sim.collisionCount(), 0u);
}

// Pushing a pallet with the body (its side face) is blocked: a collision, and the pallet does
// not move. Turning there is refused too when it would swing into it.
TEST(SimPallet, PushingWithTheBodyBlocksAndThePalletStays) {
  SimulatorOptions o = idealOptions();
  o.start = {0.31, -0.5, -M_PI / 2};  // below the pallet, backing toward its -y side (y = -0.10)
  Simulator sim(o, openGrid(), {palletFacingMinusX(0.25)});
  SimOutputs out;
  driveAlong(&sim, -0.5, 6.0, &out);
  EXPECT_GE(sim.collisionCount(), 1u);
  EXPECT_TRUE(sim.collided());
  bool body = false;
  for (const auto& s : out.ground_truth) body |= s.collided && s.contact.kind == ContactKind::kBody;
  EXPECT_TRUE(body);
  // The body (radius 0.1) stops at the side face.
  EXPECT_LE(sim.pose().y, -0.10 - 0.1 + 1e-9);
  EXPECT_GT(sim.pose().y, -0.10 - 0.1 - 0.002);
  const PalletState& st = sim.palletStates()[0];
  EXPECT_EQ(st.pose.x, 0.31);
  EXPECT_EQ(st.pose.y, 0.0);
  EXPECT_EQ(st.pose.theta, M_PI);
  // Turning there (the forks point away from it): the disc turns in place, the pallet stays.
  turnBy(&sim, 0.5);
  EXPECT_EQ(sim.palletStates()[0].pose.x, 0.31);
  EXPECT_EQ(sim.palletStates()[0].pose.y, 0.0);
}

// Forks above a low pallet's top pass over it (the body still stops at it); lowered, they come
// to rest on its top.
TEST(SimPallet, ForksAboveTheTopPassOverAndRestOnIt) {
  PalletSpec low = palletFacingMinusX(0.25, -1);
  low.height = 0.05;
  low.pocket_height = 0.02;
  Simulator sim(idealOptions(), openGrid(), {low});
  liftTo(&sim, 0.06);  // underside 0.065 m, above the 0.05 m top
  driveAlong(&sim, 0.14);
  EXPECT_EQ(sim.collisionCount(), 0u);
  EXPECT_NEAR(sim.pose().x, 0.14, 0.002);
  holdLift(&sim, -0.5, 1.0);
  EXPECT_NEAR(sim.forkUnderside(), 0.05, 1e-12);
  EXPECT_TRUE(sim.liftAtStop());
  EXPECT_FALSE(sim.palletStates()[0].carried);
}

// The lidar sees the footprint exactly (the lidar plane is above the pocket), carried too.
TEST(SimPallet, LidarSeesTheFootprint) {
  Simulator sim(idealOptions(), openGrid(), {palletFacingMinusX(0.25)});
  SimOutputs out;
  sim.advance(0.25, &out);
  ASSERT_GE(out.scans.size(), 1u);
  const LidarScan& s = out.scans[0];
  const LidarModel model(sim.options().lidar, 0, 0);
  const OrientedRect foot = sim.pallets()[0].footprint(sim.palletStates()[0].pose);
  int on_pallet = 0;
  for (int k = 0; k < 360; ++k) {
    const double a = model.beamAngle(k);
    const double expect = rayRectDistance(foot, 0.0, 0.0, std::cos(a), std::sin(a));
    if (std::isinf(expect)) {
      EXPECT_TRUE(std::isinf(s.ranges[k])) << k;  // the open grid has nothing else
      continue;
    }
    ++on_pallet;
    EXPECT_NEAR(s.ranges[k], expect, 1e-5) << k;
  }
  EXPECT_NEAR(s.ranges[180], 0.25, 1e-6);  // straight ahead: the face
  EXPECT_GE(on_pallet, 2 * 19);            // +-21.8 deg: atan(0.1 / 0.25)
  // Carried 1.2 m away and turned: the scan's returns follow it.
  driveAlong(&sim, 0.14);
  liftTo(&sim, 0.04);
  driveAlong(&sim, -1.2, 8.0);
  turnBy(&sim, 0.6);
  out.clear();
  sim.advance(0.25, &out);
  const PalletState st = sim.palletStates()[0];
  ASSERT_TRUE(st.carried);
  const OrientedRect moved = sim.pallets()[0].footprint(st.pose);
  const LidarScan& t = out.scans.back();
  const Pose2D p = t.beam_poses[180];
  const double expect = rayRectDistance(moved, p.x, p.y, std::cos(p.theta), std::sin(p.theta));
  EXPECT_NEAR(expect, 0.11, 1e-3);
  EXPECT_EQ(t.ranges[180], -std::numeric_limits<float>::infinity());  // closer than range_min
  const Pose2D q = t.beam_poses[0];  // behind: the open grid
  EXPECT_TRUE(std::isinf(t.ranges[0]) && t.ranges[0] > 0) << q.x;
}

// A carried pallet running into a wall stops the robot (and never enters the wall).
TEST(SimPallet, CarriedPalletAgainstAWallBlocks) {
  GridWorld g = openGrid();
  g.addWall(-1.0, 0.0, -1.0, 2.0, 0.05);  // wall x in [-1.025, -0.975], y in [0, 2]
  // Robot and pallet side by side away from the wall, the pallet carried then moved toward it.
  SimulatorOptions o = idealOptions();
  o.start = {0.0, 1.0, 0.0};
  PalletSpec p = palletFacingMinusX(0.25);
  p.y = 1.0;
  Simulator sim(o, g, {p});
  driveAlong(&sim, 0.14);
  liftTo(&sim, 0.04);
  ASSERT_TRUE(sim.palletStates()[0].carried);
  turnBy(&sim, M_PI);  // the pallet swings round to the robot's new front, toward the wall
  SimOutputs out;
  driveAlong(&sim, 1.5, 10.0, &out);
  EXPECT_GE(sim.collisionCount(), 1u);
  bool carried_wall = false;
  for (const auto& s : out.ground_truth) carried_wall |= s.collided && s.contact.kind == ContactKind::kCarriedWall;
  EXPECT_TRUE(carried_wall);
  // The pallet's far face (its back, x = pose - depth / 2 along its normal) short of the wall.
  const PalletState& st = sim.palletStates()[0];
  const OrientedRect foot = sim.pallets()[0].footprint(st.pose);
  double min_x = 1e9;
  for (double sx : {-1.0, 1.0}) {
    for (double sy : {-1.0, 1.0}) min_x = std::min(min_x, foot.cx + sx * foot.hx * foot.c - sy * foot.hy * foot.s);
  }
  EXPECT_GT(min_x, -0.975 - 0.005 - 1e-9);  // no occupied cell centre (>= 0.005 m inside the wall) in it
  EXPECT_LT(min_x, -0.975 + 0.01);
  EXPECT_TRUE(st.carried);
  EXPECT_GT(sim.pose().x, -0.975 + 0.1);  // the robot itself far from the wall
}

// The same seed and commands give the same pallets, lift and robot; another seed differs.
TEST(SimPallet, DeterministicForASeed) {
  auto run = [](int seed) {
    SimulatorOptions o;  // default noise everywhere
    o.seed = seed;
    Simulator sim(o, openGrid(), {palletFacingMinusX(0.25)});
    SimOutputs out;
    driveAlong(&sim, 0.14, 4.0, &out);
    holdLift(&sim, 0.5, 0.6, &out);
    driveAlong(&sim, -0.3, 4.0, &out);
    return out;
  };
  const SimOutputs a = run(3), b = run(3), c = run(4);
  ASSERT_EQ(a.lift_encoder.size(), b.lift_encoder.size());
  for (size_t i = 0; i < a.lift_encoder.size(); ++i) EXPECT_EQ(a.lift_encoder[i].ticks, b.lift_encoder[i].ticks);
  ASSERT_EQ(a.pallets.size(), b.pallets.size());
  for (size_t i = 0; i < a.pallets.size(); ++i) {
    EXPECT_EQ(a.pallets[i].pallets[0].pose.x, b.pallets[i].pallets[0].pose.x);
    EXPECT_EQ(a.pallets[i].pallets[0].lift, b.pallets[i].pallets[0].lift);
  }
  EXPECT_TRUE(a.pallets.back().pallets[0].carried);
  bool differs = false;
  for (size_t i = 0; i < std::min(a.lift_encoder.size(), c.lift_encoder.size()); ++i) {
    differs |= a.lift_encoder[i].ticks != c.lift_encoder[i].ticks;
  }
  EXPECT_TRUE(differs);
}

TEST(SimPallet, BadPalletsAndBlockedStartsAreRejected) {
  GridWorld g = openGrid();
  g.addWall(1.0, -1.0, 1.0, 1.0, 0.05);
  SimulatorOptions o = idealOptions();
  auto expectThrow = [&](const std::vector<PalletSpec>& pallets, const std::string& part) {
    try {
      Simulator sim(o, g, pallets);
      ADD_FAILURE() << "no error, expected '" << part << "'";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
    }
  };
  PalletSpec on_wall = palletFacingMinusX(0.95, 7);
  expectThrow({on_wall}, "pallet 0 (tag 7)");
  expectThrow({palletFacingMinusX(0.25), palletFacingMinusX(0.3, 4)}, "pallet 1 (tag 4)");
  expectThrow({palletFacingMinusX(0.05)}, "start pose");  // the body in it
  PalletSpec bad = palletFacingMinusX(0.25);
  bad.pocket_width = 0.3;
  expectThrow({bad}, "pocket_width");
}

// ---------------------------------------------------------------------------------------------
// The `pallets` scene key and the extra scene file's merge.

TEST(ScenePallets, ParseWithDefaultsAndMergeIntoAScene) {
  const std::string path = writeFile("pallets.yaml",
                                     "pallets:\n  - {tag_id: 5, x: 1.0, y: 0.5, yaw: 3.14159}\n"
                                     "  - {tag_id: -1, x: -1.0, y: 0.0, yaw: 0.0, width: 0.3, depth: 0.2, height: 0.15,"
                                     " pocket_width: 0.2, pocket_height: 0.04, tag_size: 0.08, load_duty: 0.2}\n");
  const Scene s = loadSceneYaml(path);
  ASSERT_EQ(s.pallets.size(), 2u);
  const PalletSpec def;
  EXPECT_EQ(s.pallets[0].tag_id, 5);
  EXPECT_DOUBLE_EQ(s.pallets[0].x, 1.0);
  EXPECT_DOUBLE_EQ(s.pallets[0].yaw, 3.14159);
  EXPECT_DOUBLE_EQ(s.pallets[0].width, def.width);
  EXPECT_DOUBLE_EQ(s.pallets[0].depth, 0.12);
  EXPECT_DOUBLE_EQ(s.pallets[0].height, 0.12);
  EXPECT_DOUBLE_EQ(s.pallets[0].pocket_width, 0.12);
  EXPECT_DOUBLE_EQ(s.pallets[0].pocket_height, 0.03);
  EXPECT_DOUBLE_EQ(s.pallets[0].tag_size, 0.07);
  EXPECT_DOUBLE_EQ(s.pallets[0].load_duty, 0.15);
  EXPECT_EQ(s.pallets[1].tag_id, -1);
  EXPECT_DOUBLE_EQ(s.pallets[1].width, 0.3);
  EXPECT_DOUBLE_EQ(s.pallets[1].depth, 0.2);
  EXPECT_DOUBLE_EQ(s.pallets[1].height, 0.15);
  EXPECT_DOUBLE_EQ(s.pallets[1].pocket_width, 0.2);
  EXPECT_DOUBLE_EQ(s.pallets[1].pocket_height, 0.04);
  EXPECT_DOUBLE_EQ(s.pallets[1].tag_size, 0.08);
  EXPECT_DOUBLE_EQ(s.pallets[1].load_duty, 0.2);
  Scene base;
  base.wall_height = 0.3;
  base.tags.push_back(SceneTag{});
  const Scene extra = loadSceneYaml(writeFile("extra.yaml",
                                              "wall_height: 0.5\ntags:\n  - {id: 9, size: 0.05, x: 0, y: 1, z: 0.1, yaw: 0}\n"
                                              "cones:\n  - {colour: blue, x: 0.5, y: 0.5}\n"
                                              "pallets:\n  - {tag_id: 2, x: 0.5, y: -0.5, yaw: 0}\n"),
                                    "scene file");
  addSceneObjects(extra, &base);
  EXPECT_DOUBLE_EQ(base.wall_height, 0.3);
  ASSERT_EQ(base.tags.size(), 2u);
  EXPECT_EQ(base.tags[1].id, 9);
  EXPECT_EQ(base.cones.size(), 1u);
  ASSERT_EQ(base.pallets.size(), 1u);
  EXPECT_EQ(base.pallets[0].tag_id, 2);
}

TEST(ScenePallets, MalformedEntriesNameTheFileKeyAndIndex) {
  const std::vector<std::pair<std::string, std::string>> bad = {
      {"pallets:\n  - {tag_id: 1, x: 0, y: 0, yaw: 0}\n  - {tag_id: 2, x: 0, y: 0}\n", "'pallets' entry 1: missing field 'yaw'"},
      {"pallets:\n  - {x: 0, y: 0, yaw: 0}\n", "'pallets' entry 0: missing field 'tag_id'"},
      {"pallets:\n  - {tag_id: 587, x: 0, y: 0, yaw: 0}\n", "'pallets' entry 0: field 'tag_id'"},
      {"pallets:\n  - {tag_id: -2, x: 0, y: 0, yaw: 0}\n", "'pallets' entry 0: field 'tag_id'"},
      {"pallets:\n  - {tag_id: 1, x: a, y: 0, yaw: 0}\n", "'pallets' entry 0: field 'x'"},
      {"pallets:\n  - {tag_id: 1, x: 0, y: 0, yaw: 0, width: -1}\n", "'pallets' entry 0: field 'width'"},
      {"pallets:\n  - {tag_id: 1, x: 0, y: 0, yaw: 0, pocket_width: 0.25}\n", "'pallets' entry 0: pocket_width"},
      {"pallets:\n  - {tag_id: 1, x: 0, y: 0, yaw: 0, pocket_height: 0.2}\n", "'pallets' entry 0: pocket_height"},
      {"pallets:\n  - {tag_id: 1, x: 0, y: 0, yaw: 0, tag_size: 0.1}\n", "'pallets' entry 0: tag_size"},
      {"pallets:\n  - {tag_id: 1, x: 0, y: 0, yaw: 0, load_duty: 1.5}\n", "'pallets' entry 0: load_duty"},
      {"pallets:\n  - {tag_id: 1, x: 0, y: 0, yaw: 0, colour: red}\n", "'pallets' entry 0: unknown field 'colour'"},
      {"pallets: {tag_id: 1}\n", "'pallets' must be a list"},
  };
  for (const auto& [text, expect] : bad) {
    const std::string path = writeFile("bad.yaml", text);
    try {
      loadSceneYaml(path, "scene file");
      ADD_FAILURE() << "no error for: " << text;
    } catch (const WorldError& e) {
      const std::string msg = e.what();
      EXPECT_NE(msg.find("scene file '" + path + "'"), std::string::npos) << msg;
      EXPECT_NE(msg.find(expect), std::string::npos) << "expected '" << expect << "' in: " << msg;
    }
  }
}

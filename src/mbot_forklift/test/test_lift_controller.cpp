// LiftController against the simulated DC lift (test/plants.h): homing, tracking within the
// speed / acceleration limits, soft limits, gravity feedforward, stall, timeout and
// wrong-polarity faults, command handling.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "mbot_forklift/lift_controller.h"
#include "plants.h"

using namespace mbot_forklift;
using mbot_forklift::testing::LiftPlant;

namespace {

constexpr double kDt = 0.02;  // the node's 50 Hz

struct Rig {
  LiftOptions opts;
  LiftController lift;
  LiftPlant plant;
  double t = 0.0;
  double duty = 0.0;
  double max_speed = 0.0;  // measured from the plant's true height, over each cycle
  explicit Rig(const LiftOptions& o = LiftOptions()) : opts(o), lift(o) { plant.meters_per_tick = o.meters_per_tick; }
  void cycle() {
    duty = lift.update(t, plant.ticks(), plant.loaded);
    EXPECT_LE(std::abs(duty), opts.max_duty + 1e-12);
    const double h0 = plant.height;
    plant.step(duty, kDt);
    max_speed = std::max(max_speed, std::abs(plant.height - h0) / kDt);
    t += kDt;
  }
  /// Runs until the state leaves `s` or `seconds` pass; true when it left.
  bool runWhile(LiftState s, double seconds) {
    const double end = t + seconds;
    while (t < end) {
      cycle();
      if (lift.state() != s) return true;
    }
    return false;
  }
  void run(double seconds) {
    const double end = t + seconds;
    while (t < end) cycle();
  }
  void homeIt() {
    lift.home();
    ASSERT_TRUE(runWhile(LiftState::kHoming, 20.0));
    ASSERT_EQ(lift.state(), LiftState::kIdle) << lift.faultReason();
  }
};

}  // namespace

TEST(LiftController, StartsUnhomedAndRejectsTargets) {
  LiftController lift;
  EXPECT_EQ(lift.state(), LiftState::kUnhomed);
  EXPECT_EQ(lift.status().reason, "not homed");
  std::string note;
  EXPECT_EQ(lift.setTarget(0.02, &note), TargetResult::kRejected);
  EXPECT_EQ(note, "lift not homed");
  EXPECT_EQ(lift.update(0.0, 100, false), 0.0);
  EXPECT_EQ(lift.update(0.02, 100, false), 0.0);
  EXPECT_EQ(lift.state(), LiftState::kUnhomed);
}

TEST(LiftController, HomingDrivesDownToTheBottomStopAndSetsZero) {
  for (double start : {0.0, 0.03, 0.09}) {
    SCOPED_TRACE(start);
    Rig r;
    r.plant.height = start;
    r.lift.home();
    double min_duty = 0.0;
    bool left = false;
    while (r.t < 20.0 && !left) {
      r.cycle();
      min_duty = std::min(min_duty, r.duty);
      EXPECT_GE(r.duty, -r.opts.homing_duty - 1e-12);  // never harder than the homing duty
      EXPECT_LE(r.duty, 0.0);                          // never upwards
      left = r.lift.state() != LiftState::kHoming;
    }
    ASSERT_EQ(r.lift.state(), LiftState::kIdle) << r.lift.faultReason();
    EXPECT_NEAR(min_duty, -r.opts.homing_duty, 1e-12);
    EXPECT_EQ(r.plant.height, 0.0);  // it is at the stop
    EXPECT_NEAR(r.lift.height(), 0.0, 1e-12);
    // Time: travel at ~0.3 * 0.1 m/s minus the dead band, then homing_stall_time.
    EXPECT_LT(r.t, start / 0.025 + r.opts.homing_stall_time + 0.5);
    r.run(0.5);
    EXPECT_EQ(r.duty, 0.0);  // resting on the stop, motor off
    // The zero is the stop: a 0.05 m target puts the true height there.
    EXPECT_EQ(r.lift.setTarget(0.05), TargetResult::kAccepted);
    ASSERT_TRUE(r.runWhile(LiftState::kMoving, 10.0));
    EXPECT_EQ(r.lift.state(), LiftState::kHolding);
    EXPECT_NEAR(r.plant.height, 0.05, r.opts.position_tolerance);
  }
}

TEST(LiftController, HomingTimesOutWithoutAStop) {
  Rig r;
  r.plant.height = 0.09;
  r.plant.speed_per_duty = 0.004;  // far too slow to reach the stop within homing_timeout
  r.lift.home();
  ASSERT_TRUE(r.runWhile(LiftState::kHoming, 30.0));
  EXPECT_EQ(r.lift.state(), LiftState::kFault);
  EXPECT_NE(r.lift.faultReason().find("bottom stop not found within 10.0 s"), std::string::npos) << r.lift.faultReason();
  EXPECT_NEAR(r.t, r.opts.homing_timeout, 0.1);
  r.run(1.0);
  EXPECT_EQ(r.duty, 0.0);
}

TEST(LiftController, TracksTargetsWithinTheSpeedAndAccelerationLimits) {
  Rig r;
  r.homeIt();
  r.max_speed = 0.0;
  double max_ref_dv = 0.0, max_err = 0.0, v_prev = 0.0;
  for (double target : {0.07, 0.02, 0.05, 0.0}) {
    ASSERT_NE(r.lift.setTarget(target), TargetResult::kRejected);
    while (r.lift.state() == LiftState::kMoving && r.t < 100.0) {
      r.cycle();
      max_ref_dv = std::max(max_ref_dv, std::abs(r.lift.referenceVelocity() - v_prev));
      v_prev = r.lift.referenceVelocity();
      max_err = std::max(max_err, std::abs(r.lift.referencePosition() - r.plant.height));
    }
    EXPECT_NE(r.lift.state(), LiftState::kFault) << r.lift.faultReason();
    EXPECT_NEAR(r.plant.height, target, r.opts.position_tolerance) << "target " << target;
    r.run(1.0);  // holds it
    EXPECT_NEAR(r.plant.height, target, r.opts.position_tolerance) << "target " << target;
    EXPECT_NEAR(r.lift.height(), target, r.opts.position_tolerance + r.opts.meters_per_tick);
  }
  EXPECT_EQ(r.lift.state(), LiftState::kIdle);  // target 0: resting on the stop
  EXPECT_EQ(r.duty, 0.0);
  // The measured (true) speed stays within the limit (10 % for the tracking transient) and reaches it.
  EXPECT_LE(r.max_speed, 1.1 * r.opts.max_speed);
  EXPECT_GE(r.max_speed, 0.9 * r.opts.max_speed);
  EXPECT_LE(max_ref_dv, r.opts.max_accel * kDt + 1e-12);
  EXPECT_LT(max_err, 0.003);  // the PID tracks the reference within 3 mm
}

TEST(LiftController, TargetsOutsideTheSoftLimitsAreClampedAndReported) {
  LiftOptions o;
  o.min_height = 0.01;
  Rig r(o);
  r.homeIt();
  std::string note;
  EXPECT_EQ(r.lift.setTarget(0.5, &note), TargetResult::kClamped);
  EXPECT_EQ(r.lift.target(), o.max_height);
  EXPECT_NE(note.find("outside the soft limits"), std::string::npos) << note;
  double highest = 0.0;
  while (r.lift.state() == LiftState::kMoving && r.t < 20.0) {
    r.cycle();
    highest = std::max(highest, r.plant.height);
  }
  EXPECT_EQ(r.lift.state(), LiftState::kHolding);
  EXPECT_LE(highest, o.max_height + o.position_tolerance);
  EXPECT_EQ(r.lift.setTarget(-1.0, &note), TargetResult::kClamped);
  EXPECT_EQ(r.lift.target(), 0.01);
  ASSERT_TRUE(r.runWhile(LiftState::kMoving, 20.0));
  EXPECT_NEAR(r.plant.height, 0.01, o.position_tolerance);
  EXPECT_EQ(r.lift.setTarget(std::nan(""), &note), TargetResult::kRejected);
  EXPECT_EQ(r.lift.target(), 0.01);
  EXPECT_EQ(r.lift.setTarget(0.03, &note), TargetResult::kAccepted);
  EXPECT_TRUE(note.empty());
}

TEST(LiftController, GravityFeedforwardHoldsALoad) {
  // The same moves loaded, with and without the feedforward: with it the tracking error while
  // moving and the error after arrival stay small; without it the integrator has to catch up.
  struct Errors {
    double track = 0.0, settle = 0.0;
    bool fault = false;
  };
  auto run = [](double gravity_duty) {
    LiftOptions o;
    o.gravity_duty = gravity_duty;
    Rig r(o);
    r.homeIt();
    r.plant.loaded = true;
    Errors e;
    for (double target : {0.06, 0.02, 0.04}) {
      r.lift.setTarget(target);
      while (r.lift.state() == LiftState::kMoving && r.t < 60.0) {
        r.cycle();
        e.track = std::max(e.track, std::abs(r.lift.referencePosition() - r.plant.height));
      }
      e.fault = e.fault || r.lift.state() == LiftState::kFault;
      r.run(0.5);
      e.settle = std::max(e.settle, std::abs(r.plant.height - target));
    }
    return e;
  };
  const Errors ff = run(0.15), none = run(0.0);
  EXPECT_FALSE(ff.fault);
  EXPECT_LT(ff.settle, 0.0003);
  EXPECT_LT(ff.track, 0.001);
  EXPECT_GT(none.track, 1.5 * ff.track);  // the feedforward is what keeps it small
}

TEST(LiftController, AJammedLiftStopsWithinStallTimeAndFaults) {
  Rig r;
  r.homeIt();
  r.lift.setTarget(0.07);
  r.run(0.8);  // on its way up
  ASSERT_EQ(r.lift.state(), LiftState::kMoving);
  r.plant.jammed = true;
  double high_since = -1.0, fault_at = -1.0;
  while (r.t < 20.0) {
    const double now = r.t;
    r.cycle();
    if (high_since < 0.0 && std::abs(r.duty) >= r.opts.stall_duty) high_since = now;
    if (r.lift.state() == LiftState::kFault) {
      fault_at = now;
      break;
    }
  }
  ASSERT_GE(high_since, 0.0);
  ASSERT_GE(fault_at, 0.0);
  EXPECT_EQ(r.duty, 0.0);
  // The duty was high from high_since on: the fault comes within stall_time + one cycle.
  EXPECT_LE(fault_at - high_since, r.opts.stall_time + kDt + 1e-9);
  EXPECT_GE(fault_at - high_since, r.opts.stall_time - kDt - 1e-9);
  EXPECT_NE(r.lift.faultReason().find("stall"), std::string::npos) << r.lift.faultReason();
  EXPECT_EQ(r.lift.status().state, LiftState::kFault);
  // It stays off: unjammed, commanded, held, stopped -- duty 0 until a new home().
  r.plant.jammed = false;
  std::string note;
  EXPECT_EQ(r.lift.setTarget(0.02, &note), TargetResult::kRejected);
  EXPECT_NE(note.find("lift fault"), std::string::npos);
  r.lift.hold();
  r.lift.stop();
  for (int k = 0; k < 100; ++k) {
    r.cycle();
    ASSERT_EQ(r.duty, 0.0);
  }
  EXPECT_EQ(r.lift.state(), LiftState::kFault);
  r.homeIt();  // clears the fault
  EXPECT_TRUE(r.lift.faultReason().empty());
  EXPECT_EQ(r.lift.setTarget(0.02), TargetResult::kAccepted);
}

TEST(LiftController, AJammedLiftWhileHoldingFaultsToo) {
  LiftOptions o;
  Rig r(o);
  r.homeIt();
  r.lift.setTarget(0.04);
  ASSERT_TRUE(r.runWhile(LiftState::kMoving, 10.0));
  ASSERT_EQ(r.lift.state(), LiftState::kHolding);
  // Something presses the forks down hard (more than the motor can lift): the loop pushes back,
  // the lift does not move, and the motor must be turned off.
  r.plant.load_duty = 0.9;
  r.plant.loaded = true;
  ASSERT_TRUE(r.runWhile(LiftState::kHolding, 5.0));
  EXPECT_EQ(r.lift.state(), LiftState::kFault);
  EXPECT_EQ(r.duty, 0.0);
}

TEST(LiftController, AMoveThatTakesTooLongTimesOut) {
  LiftOptions o;
  o.max_integral_duty = 0.05;  // not enough to overcome the extra friction below
  o.kp = 5.0;                  // a soft loop: the duty stays below stall_duty, no stall fault
  o.kd = 0.0;
  Rig r(o);
  r.homeIt();
  r.plant.dead_band = 0.3;  // a stiff screw: the lift creeps far behind the reference
  r.lift.setTarget(0.06);
  const double start = r.t;
  ASSERT_TRUE(r.runWhile(LiftState::kMoving, 30.0));
  EXPECT_EQ(r.lift.state(), LiftState::kFault);
  EXPECT_NE(r.lift.faultReason().find("move timeout"), std::string::npos) << r.lift.faultReason();
  const double bound = 0.06 / o.max_speed + o.max_speed / o.max_accel + o.move_timeout;
  EXPECT_NEAR(r.t - start, bound, 2 * kDt);
  EXPECT_EQ(r.duty, 0.0);
}

TEST(LiftController, WrongPolarityFaultsWhileMovingAndWhileHoming) {
  {
    Rig r;
    r.homeIt();
    r.lift.setTarget(0.03);
    ASSERT_TRUE(r.runWhile(LiftState::kMoving, 10.0));
    r.plant.reversed_motor = true;  // rewired between moves
    r.lift.setTarget(0.07);
    const double start = r.t;
    ASSERT_TRUE(r.runWhile(LiftState::kMoving, 10.0));
    EXPECT_EQ(r.lift.state(), LiftState::kFault);
    EXPECT_NE(r.lift.faultReason().find("wrong polarity"), std::string::npos) << r.lift.faultReason();
    EXPECT_LT(r.t - start, 1.0);
    EXPECT_GT(r.plant.height, 0.015);  // stopped long before it ran far the wrong way
    r.run(0.5);
    EXPECT_EQ(r.duty, 0.0);
  }
  {
    Rig r;
    r.plant.reversed_motor = true;
    r.plant.height = 0.03;
    r.lift.home();
    ASSERT_TRUE(r.runWhile(LiftState::kHoming, 10.0));
    EXPECT_EQ(r.lift.state(), LiftState::kFault);
    EXPECT_NE(r.lift.faultReason().find("homing: wrong polarity"), std::string::npos) << r.lift.faultReason();
    EXPECT_LT(r.plant.height, 0.04);
  }
}

TEST(LiftController, HoldStopsSmoothlyAndStopTurnsTheMotorOff) {
  Rig r;
  r.homeIt();
  r.lift.setTarget(0.08);
  r.run(1.0);
  ASSERT_EQ(r.lift.state(), LiftState::kMoving);
  const double ref_v = r.lift.referenceVelocity();
  const double expected = r.lift.referencePosition() + ref_v * ref_v / (2.0 * r.opts.max_accel);
  r.lift.hold();
  EXPECT_NEAR(r.lift.target(), expected, 1e-9);
  ASSERT_TRUE(r.runWhile(LiftState::kMoving, 5.0));
  EXPECT_EQ(r.lift.state(), LiftState::kHolding);
  EXPECT_NEAR(r.plant.height, expected, r.opts.position_tolerance);
  r.lift.stop();
  EXPECT_EQ(r.lift.state(), LiftState::kIdle);
  r.cycle();
  EXPECT_EQ(r.duty, 0.0);
  EXPECT_EQ(forkliftStateCode(r.lift.state()), ForkliftStateCode::kIdle);
}

TEST(LiftController, StateCodesMapOntoForkliftState) {
  EXPECT_EQ(static_cast<int>(forkliftStateCode(LiftState::kUnhomed)), 0);
  EXPECT_EQ(static_cast<int>(forkliftStateCode(LiftState::kIdle)), 0);
  EXPECT_EQ(static_cast<int>(forkliftStateCode(LiftState::kHoming)), 1);
  EXPECT_EQ(static_cast<int>(forkliftStateCode(LiftState::kMoving)), 1);
  EXPECT_EQ(static_cast<int>(forkliftStateCode(LiftState::kHolding)), 2);
  EXPECT_EQ(static_cast<int>(forkliftStateCode(LiftState::kFault)), 3);
  EXPECT_STREQ(liftStateName(LiftState::kHolding), "holding");
}

TEST(LiftController, InvalidOptionsAreRejectedByName) {
  LiftOptions o;
  std::string why;
  EXPECT_TRUE(o.valid(&why)) << why;
  o.max_height = o.min_height;
  EXPECT_FALSE(o.valid(&why));
  EXPECT_NE(why.find("max_height"), std::string::npos) << why;
  o = LiftOptions();
  o.meters_per_tick = 0.0;
  EXPECT_FALSE(o.valid(&why));
  EXPECT_NE(why.find("meters_per_tick"), std::string::npos) << why;
  o = LiftOptions();
  o.gravity_duty = 1.0;
  EXPECT_FALSE(o.valid(&why));
  EXPECT_NE(why.find("gravity_duty"), std::string::npos) << why;
  o = LiftOptions();
  o.stall_time = 0.0;
  EXPECT_THROW(LiftController{o}, std::invalid_argument);
}

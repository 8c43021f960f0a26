// PickPlaceMachine in a small closed-loop world: a unicycle robot, the simulated DC lift under
// LiftController, a camera with perfect sightings of a pallet tag at a known pose, and a path
// follower that drives straight to the place pose (or fails, or never arrives).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "mbot_forklift/pick_place.h"
#include "plants.h"

using namespace mbot_forklift;
using mbot_common::Pose2D;
using mbot_forklift::testing::LiftPlant;
using mbot_forklift::testing::TagCamera;
using mbot_forklift::testing::Unicycle;

namespace {

constexpr double kDt = 0.02;

enum class FollowerBehaviour { kArrive, kFail, kNever };

struct World {
  PickPlaceOptions po;
  ApproachOptions ao;
  PickPlaceMachine m;
  LiftController lift;
  LiftPlant plant;
  Unicycle robot;
  TagCamera camera;
  Pose2D tag{1.2, 0.3, M_PI + 0.15};  // the pallet's tag face, its normal back towards the start
  bool camera_on = true;
  bool robot_stuck = false;
  bool use_fake_lift = false;
  LiftStatus fake_lift;
  FollowerBehaviour behaviour = FollowerBehaviour::kArrive;
  FollowerStatus follower = FollowerStatus::kIdle;
  Pose2D follow_goal;
  double follow_start = 0.0;
  int follow_requests = 0, follow_cancels = 0, lift_holds = 0;
  bool cancel = false;
  bool camera_ok = true;
  double t = 0.0;
  PickPlaceOutputs out;
  std::vector<Phase> phases;           // the distinct phases in order
  std::function<void(World&)> on_phase;  // called when the phase changes

  World(const PickPlaceOptions& p = PickPlaceOptions(), const ApproachOptions& a = ApproachOptions())
      : po(p), ao(a), m(p, a) {
    robot.pose = Pose2D{0.0, 0.0, -M_PI / 2};  // facing away: SEARCH has to turn
  }

  void homeLift() {
    lift.home();
    for (int k = 0; k < 1000 && lift.state() != LiftState::kIdle; ++k) cycle();
    ASSERT_EQ(lift.state(), LiftState::kIdle) << lift.faultReason();
    phases.clear();
  }

  void cycle() {
    PickPlaceInputs in;
    in.t = t;
    in.odom = robot.pose;
    Pose2D rel;
    in.tag_seen = camera_on && camera.sees(robot.pose, tag, &rel);
    in.tag_in_base = rel;
    in.lift = use_fake_lift ? fake_lift : lift.status();
    in.follower = follower;
    in.has_map_pose = true;  // odom is the map frame here
    in.map_pose = robot.pose;
    in.cancel = cancel;
    in.camera_ok = camera_ok;
    out = m.step(in);
    EXPECT_TRUE(std::isfinite(out.v) && std::isfinite(out.w));
    if (out.drive != DriveMode::kVelocity) {
      EXPECT_EQ(out.v, 0.0);
      EXPECT_EQ(out.w, 0.0);
    }
    if (phases.empty() || phases.back() != out.phase) {
      phases.push_back(out.phase);
      if (on_phase) on_phase(*this);
    }
    if (out.lift_request == LiftRequest::kMoveTo) lift.setTarget(out.lift_target);
    if (out.lift_request == LiftRequest::kHold) {
      ++lift_holds;
      lift.hold();
    }
    plant.loaded = m.carrying();
    plant.step(lift.update(t, plant.ticks(), m.carrying()), kDt);
    if (out.follow_request) {
      ++follow_requests;
      follow_goal = out.follow_goal;
      follow_start = t;
      follower = FollowerStatus::kFollowing;
    }
    if (out.follow_cancel) {
      ++follow_cancels;
      follower = FollowerStatus::kIdle;
    }
    if (follower == FollowerStatus::kFollowing) followStep();
    if (out.drive == DriveMode::kVelocity && !robot_stuck) robot.step(out.v, out.w, kDt);
    t += kDt;
  }

  void followStep() {
    switch (behaviour) {
      case FollowerBehaviour::kArrive: {
        const double d = mbot_common::distance(robot.pose, follow_goal);
        if (d <= 0.2 * kDt) {
          robot.pose = follow_goal;
          follower = FollowerStatus::kArrived;
        } else {
          const double s = 0.2 * kDt / d;
          robot.pose.x += s * (follow_goal.x - robot.pose.x);
          robot.pose.y += s * (follow_goal.y - robot.pose.y);
          robot.pose.theta = std::atan2(follow_goal.y - robot.pose.y, follow_goal.x - robot.pose.x);
        }
        break;
      }
      case FollowerBehaviour::kFail:
        if (t - follow_start > 1.0) follower = FollowerStatus::kFailed;
        break;
      case FollowerBehaviour::kNever: break;
    }
  }

  /// Runs until the machine finishes or `seconds` pass; true when it finished.
  bool runToEnd(double seconds) {
    const double end = t + seconds;
    while (t < end) {
      cycle();
      if (out.finished) return true;
    }
    return false;
  }
};

bool contains(const std::vector<Phase>& v, Phase p) { return std::find(v.begin(), v.end(), p) != v.end(); }

std::string names(const std::vector<Phase>& v) {
  std::string s;
  for (Phase p : v) s += std::string(s.empty() ? "" : " ") + phaseName(p);
  return s;
}

}  // namespace

TEST(PickPlace, FullPickSequenceInClosedLoop) {
  World w;
  w.homeLift();
  Pose2D at_lift, at_insert;
  double lift_height_at_insert = -1.0;
  w.on_phase = [&](World& x) {
    if (x.out.phase == Phase::kInsert) {
      at_insert = x.robot.pose;
      lift_height_at_insert = x.plant.height;
    }
    if (x.out.phase == Phase::kLift) at_lift = x.robot.pose;
  };
  w.m.startPick(3);
  double search_w = 0.0;
  bool search_checked = false;
  while (w.t < 120.0 && !w.out.finished) {
    w.cycle();
    if (w.out.phase == Phase::kSearch && !search_checked) {
      search_checked = true;
      search_w = w.out.w;
      EXPECT_EQ(w.out.v, 0.0);
    }
  }
  ASSERT_TRUE(w.out.success) << w.out.reason << " phases: " << names(w.phases);
  EXPECT_EQ(names(w.phases), "SEARCH APPROACH ALIGN LOWER INSERT LIFT BACK_OUT DONE");
  EXPECT_EQ(search_w, w.po.search_angular);
  EXPECT_TRUE(w.out.reason.empty());
  EXPECT_EQ(w.out.retries, 0);
  // INSERT started at the standoff pose, aligned, with the forks down.
  const Pose2D s = mbot_common::between(w.tag, at_insert);
  EXPECT_NEAR(s.x, w.ao.standoff, 0.01);
  EXPECT_NEAR(s.y, 0.0, w.ao.lateral_tolerance);
  EXPECT_LE(std::abs(mbot_common::angleDiff(s.theta, M_PI)), w.ao.yaw_tolerance);
  EXPECT_NEAR(lift_height_at_insert, w.po.insert_height, w.po.lift_tolerance);
  // LIFT started insertion_depth further in, still on the axis.
  const Pose2D l = mbot_common::between(w.tag, at_lift);
  EXPECT_NEAR(l.x, w.ao.standoff - w.po.insertion_depth, 0.01);
  EXPECT_NEAR(l.y, 0.0, 0.012);
  // Backed out by back_out_distance with the pallet up.
  const Pose2D e = mbot_common::between(w.tag, w.robot.pose);
  EXPECT_NEAR(e.x, w.ao.standoff - w.po.insertion_depth + w.po.back_out_distance, 0.01);
  EXPECT_TRUE(w.m.carrying());
  EXPECT_NEAR(w.plant.height, w.po.carry_height, w.po.lift_tolerance);
  EXPECT_EQ(w.lift.state(), LiftState::kHolding);
  // Finished: stays stopped.
  for (int k = 0; k < 10; ++k) {
    w.cycle();
    EXPECT_TRUE(w.out.finished);
    EXPECT_EQ(w.out.drive, DriveMode::kStop);
    EXPECT_EQ(w.out.phase, Phase::kDone);
  }
}

TEST(PickPlace, MisalignmentBacksOffAndRetries) {
  World w;
  w.homeLift();
  int aligns = 0;
  w.on_phase = [&](World& x) {
    if (x.out.phase == Phase::kAlign && ++aligns == 1) {
      // The pallet is nudged sideways just as the robot stops: 3 cm off the axis.
      x.tag = mbot_common::compose(x.tag, Pose2D{0.0, 0.03, 0.0});
    }
  };
  w.m.startPick(3);
  ASSERT_TRUE(w.runToEnd(150.0));
  ASSERT_TRUE(w.out.success) << w.out.reason << " phases: " << names(w.phases);
  EXPECT_EQ(names(w.phases), "SEARCH APPROACH ALIGN RETREAT APPROACH ALIGN LOWER INSERT LIFT BACK_OUT DONE");
  EXPECT_EQ(w.out.retries, 1);
  EXPECT_TRUE(contains(w.phases, Phase::kRetreat));
}

TEST(PickPlace, MisalignedEveryTimeFailsAfterMaxRetries) {
  PickPlaceOptions po;
  po.max_retries = 2;
  World w(po);
  w.homeLift();
  w.on_phase = [&](World& x) {
    if (x.out.phase == Phase::kAlign) x.tag = mbot_common::compose(x.tag, Pose2D{0.0, 0.03, 0.0});
  };
  w.m.startPick(3);
  ASSERT_TRUE(w.runToEnd(200.0));
  EXPECT_FALSE(w.out.success);
  EXPECT_EQ(w.out.phase, Phase::kFailed);
  EXPECT_EQ(w.out.retries, 2);
  EXPECT_EQ(w.out.reason.rfind("ALIGN: lateral 0.03", 0), 0u) << w.out.reason;  // the 3 cm the tag moved
  EXPECT_NE(w.out.reason.find("after 2 retries"), std::string::npos) << w.out.reason;
  EXPECT_EQ(std::count(w.phases.begin(), w.phases.end(), Phase::kRetreat), 2);
}

TEST(PickPlace, SearchTimesOut) {
  World w;
  w.homeLift();
  w.camera_on = false;
  w.m.startPick(3);
  const double start = w.t;
  ASSERT_TRUE(w.runToEnd(60.0));
  EXPECT_EQ(w.out.phase, Phase::kFailed);
  EXPECT_EQ(w.out.reason, "SEARCH: tag 3 not seen within 30.0 s");
  EXPECT_NEAR(w.t - start, w.po.search_timeout, 2 * kDt);
  EXPECT_EQ(w.out.v, 0.0);
  EXPECT_EQ(w.out.w, 0.0);
}

TEST(PickPlace, ApproachFailsWhenTheTagIsLost) {
  World w;
  w.homeLift();
  double approach_start = -1.0;
  w.on_phase = [&](World& x) {
    if (x.out.phase == Phase::kApproach) approach_start = x.t;
  };
  w.m.startPick(3);
  while (w.t < 60.0 && !w.out.finished) {
    w.cycle();
    if (approach_start >= 0.0 && w.t > approach_start + 2.0) w.camera_on = false;
  }
  EXPECT_EQ(w.out.phase, Phase::kFailed);
  EXPECT_EQ(w.out.reason, "APPROACH: tag 3 lost for 2.0 s");
  EXPECT_NEAR(w.t, approach_start + 2.0 + w.ao.tag_timeout, 3 * kDt);
}

TEST(PickPlace, ApproachTimesOut) {
  PickPlaceOptions po;
  po.approach_timeout = 5.0;
  World w(po);
  w.homeLift();
  double approach_start = -1.0;
  w.on_phase = [&](World& x) {
    if (x.out.phase == Phase::kApproach) {
      approach_start = x.t;
      x.robot_stuck = true;  // wheels spin, nothing moves
    }
  };
  w.m.startPick(3);
  ASSERT_TRUE(w.runToEnd(60.0));
  EXPECT_EQ(w.out.reason.rfind("APPROACH: standoff not reached within 5.0 s", 0), 0u) << w.out.reason;
  EXPECT_NEAR(w.t, approach_start + 5.0, 2 * kDt);
}

TEST(PickPlace, AlignFailsWithoutASightingAtRest) {
  for (bool long_tag_timeout : {false, true}) {
    SCOPED_TRACE(long_tag_timeout);
    ApproachOptions ao;
    if (long_tag_timeout) ao.tag_timeout = 10.0;  // > align_timeout: the phase timeout fires first
    World w(PickPlaceOptions(), ao);
    w.homeLift();
    double align_start = -1.0;
    w.on_phase = [&](World& x) {
      if (x.out.phase == Phase::kAlign) {
        align_start = x.t;
        x.camera_on = false;
      }
    };
    w.m.startPick(3);
    ASSERT_TRUE(w.runToEnd(80.0));
    if (long_tag_timeout) {
      EXPECT_EQ(w.out.reason, "ALIGN: no sighting at rest within 5.0 s");
      EXPECT_NEAR(w.t, align_start + w.po.align_timeout, 2 * kDt);
    } else {
      EXPECT_EQ(w.out.reason, "ALIGN: tag 3 lost for 2.0 s");
      EXPECT_NEAR(w.t, align_start + ao.tag_timeout, 2 * kDt);
    }
  }
}

TEST(PickPlace, StraightMovesTimeOut) {
  struct Case {
    Phase phase;
    std::string reason;
    double timeout;
  };
  const PickPlaceOptions d;
  for (const Case& c : {Case{Phase::kRetreat, "RETREAT: 0.150 m back not driven within 10.0 s", d.retreat_timeout},
                        Case{Phase::kInsert, "INSERT: 0.140 m forward not driven within 15.0 s", d.insert_timeout},
                        Case{Phase::kBackOut, "BACK_OUT: 0.250 m back not driven within 15.0 s", d.back_out_timeout}}) {
    SCOPED_TRACE(phaseName(c.phase));
    World w;
    w.homeLift();
    double start = -1.0;
    w.on_phase = [&](World& x) {
      if (c.phase == Phase::kRetreat && x.out.phase == Phase::kAlign)
        x.tag = mbot_common::compose(x.tag, Pose2D{0.0, 0.03, 0.0});
      if (x.out.phase == c.phase) {
        start = x.t;
        x.robot_stuck = true;
      }
    };
    w.m.startPick(3);
    ASSERT_TRUE(w.runToEnd(150.0));
    EXPECT_EQ(w.out.reason, c.reason);
    EXPECT_NEAR(w.t, start + c.timeout, 2 * kDt);
  }
}

TEST(PickPlace, LiftPhasesTimeOutAndLiftFaultsFail) {
  // LOWER and LIFT with a lift that never gets there.
  for (Phase p : {Phase::kLower, Phase::kLift}) {
    SCOPED_TRACE(phaseName(p));
    World w;
    w.homeLift();
    double start = -1.0;
    w.on_phase = [&](World& x) {
      if (x.out.phase == p) {
        start = x.t;
        x.use_fake_lift = true;
        x.fake_lift.state = LiftState::kMoving;
        x.fake_lift.height = 0.02;
      }
    };
    w.m.startPick(3);
    ASSERT_TRUE(w.runToEnd(150.0));
    if (p == Phase::kLower) {
      EXPECT_EQ(w.out.reason, "LOWER: lift not at 0.000 m within 10.0 s (at 0.020 m, moving)");
    } else {
      EXPECT_EQ(w.out.reason, "LIFT: lift not at 0.040 m within 10.0 s (at 0.020 m, moving)");
    }
    EXPECT_NEAR(w.t, start + 10.0, 2 * kDt);
  }
  // A jam while lifting the pallet: the lift faults, so does the task.
  World w;
  w.homeLift();
  w.on_phase = [&](World& x) {
    if (x.out.phase == Phase::kLift) x.plant.jammed = true;
  };
  w.m.startPick(3);
  ASSERT_TRUE(w.runToEnd(150.0));
  EXPECT_EQ(w.out.reason.rfind("LIFT: lift fault: stall", 0), 0u) << w.out.reason;
  EXPECT_EQ(w.lift.lastDuty(), 0.0);
}

TEST(PickPlace, AnUnhomedLiftFailsTheLiftPhase) {
  World w;  // not homed
  w.m.startSetHeight(0.03);
  ASSERT_TRUE(w.runToEnd(5.0));
  EXPECT_EQ(w.out.reason, "LIFT: lift not homed");
}

TEST(PickPlace, CancelStopsAndHoldsTheLift) {
  World w;
  w.homeLift();
  w.m.startPick(3);
  while (w.t < 60.0 && w.out.phase != Phase::kApproach) w.cycle();
  for (int k = 0; k < 25; ++k) w.cycle();
  ASSERT_EQ(w.out.phase, Phase::kApproach);
  ASSERT_GT(w.out.v, 0.0);
  w.cancel = true;
  w.cycle();
  EXPECT_EQ(w.out.phase, Phase::kCancelled);
  EXPECT_TRUE(w.out.finished);
  EXPECT_FALSE(w.out.success);
  EXPECT_EQ(w.out.reason, "cancelled in APPROACH");
  EXPECT_EQ(w.out.lift_request, LiftRequest::kHold);
  EXPECT_EQ(w.out.drive, DriveMode::kStop);
  EXPECT_EQ(w.out.v, 0.0);
  EXPECT_EQ(w.out.w, 0.0);
  EXPECT_EQ(w.lift_holds, 1);
  w.cancel = false;
  const Pose2D p = w.robot.pose;
  for (int k = 0; k < 50; ++k) w.cycle();
  EXPECT_EQ(w.out.phase, Phase::kCancelled);
  EXPECT_EQ(w.lift_holds, 1);  // once
  EXPECT_EQ(w.robot.pose.x, p.x);
  EXPECT_EQ(w.robot.pose.y, p.y);

  // Cancelled while driving to the place pose: the follower is stopped too.
  World d;
  d.homeLift();
  d.behaviour = FollowerBehaviour::kNever;
  d.m.startPlace(Pose2D{1.0, 1.0, 0.0});
  for (int k = 0; k < 20; ++k) d.cycle();
  ASSERT_EQ(d.out.phase, Phase::kDrive);
  d.cancel = true;
  d.cycle();
  EXPECT_EQ(d.out.reason, "cancelled in DRIVE");
  EXPECT_EQ(d.follow_cancels, 1);
  EXPECT_EQ(d.follower, FollowerStatus::kIdle);
}

TEST(PickPlace, PlaceDrivesThroughTheFollowerLowersAndBacksOut) {
  World w;
  w.homeLift();
  w.m.startSetHeight(0.04);
  ASSERT_TRUE(w.runToEnd(20.0));
  ASSERT_TRUE(w.out.success) << w.out.reason;
  const Pose2D place{0.8, -0.5, 0.3};
  w.phases.clear();
  w.m.startPlace(place);
  w.out = PickPlaceOutputs();
  bool followed = false;
  while (w.t < 100.0 && !w.out.finished) {
    w.cycle();
    if (w.out.phase == Phase::kDrive) {
      EXPECT_EQ(w.out.drive, DriveMode::kFollow);
      followed = true;
    }
  }
  ASSERT_TRUE(w.out.success) << w.out.reason << " phases: " << names(w.phases);
  EXPECT_TRUE(followed);
  EXPECT_EQ(names(w.phases), "DRIVE PLACE_ALIGN LOWER BACK_OUT DONE");
  EXPECT_EQ(w.follow_requests, 1);
  // No pick before: the nominal pallet offset, straight ahead. The path ends place_run_in behind
  // the robot's place pose; PLACE_ALIGN drives the rest.
  const Pose2D carried = w.m.carriedPallet();
  EXPECT_NEAR(carried.x, w.ao.standoff - w.po.insertion_depth + 0.5 * w.po.pallet_depth, 1e-12);
  EXPECT_EQ(carried.y, 0.0);
  const Pose2D robot_place = mbot_common::compose(place, mbot_common::inverse(carried));
  const Pose2D run_in = mbot_common::compose(robot_place, Pose2D{-w.po.place_run_in, 0.0, 0.0});
  EXPECT_NEAR(w.follow_goal.x, run_in.x, 1e-9);
  EXPECT_NEAR(w.follow_goal.y, run_in.y, 1e-9);
  EXPECT_NEAR(w.follow_goal.theta, place.theta, 1e-9);
  EXPECT_NEAR(w.plant.height, w.po.place_height, w.po.lift_tolerance);
  EXPECT_FALSE(w.m.carrying());
  // Backed out straight along the place heading from the robot's place pose.
  const Pose2D rel = mbot_common::between(robot_place, w.robot.pose);
  EXPECT_NEAR(rel.x, -w.po.back_out_distance, 0.01);
  EXPECT_NEAR(rel.y, 0.0, 0.01);
}

TEST(PickPlace, PlaceFailsWhenTheFollowerFailsOrTimesOut) {
  {
    World w;
    w.homeLift();
    w.behaviour = FollowerBehaviour::kFail;
    w.m.startPlace(Pose2D{2.0, 0.0, 0.0});
    ASSERT_TRUE(w.runToEnd(20.0));
    EXPECT_EQ(w.out.reason, "DRIVE: the follower failed to reach the place pose");
    EXPECT_EQ(w.follow_requests, 1);
  }
  {
    PickPlaceOptions po;
    po.drive_timeout = 5.0;
    World w(po);
    w.homeLift();
    w.behaviour = FollowerBehaviour::kNever;
    w.m.startPlace(Pose2D{2.0, 0.0, 0.0});
    const double start = w.t;
    ASSERT_TRUE(w.runToEnd(20.0));
    EXPECT_EQ(w.out.reason, "DRIVE: place pose not reached within 5.0 s");
    EXPECT_EQ(w.follow_cancels, 1);
    EXPECT_NEAR(w.t - start, 5.0, 2 * kDt);
  }
}

TEST(PickPlace, SetHeightMovesTheLiftAndReportsTheDirection) {
  World w;
  w.homeLift();
  w.m.startSetHeight(0.05);
  w.cycle();
  FeedbackPhase f;
  ASSERT_TRUE(w.m.feedbackPhase(&f));
  EXPECT_EQ(f, FeedbackPhase::kLifting);
  ASSERT_TRUE(w.runToEnd(20.0));
  ASSERT_TRUE(w.out.success) << w.out.reason;
  EXPECT_EQ(names(w.phases), "LIFT DONE");
  EXPECT_NEAR(w.plant.height, 0.05, w.po.lift_tolerance);
  EXPECT_FALSE(w.m.feedbackPhase(&f));
  w.phases.clear();
  w.m.startSetHeight(0.01);
  w.cycle();
  ASSERT_TRUE(w.m.feedbackPhase(&f));
  EXPECT_EQ(f, FeedbackPhase::kLowering);
  ASSERT_TRUE(w.runToEnd(20.0));
  EXPECT_TRUE(w.out.success);
  EXPECT_NEAR(w.plant.height, 0.01, w.po.lift_tolerance);
}

TEST(PickPlace, PhasesMapOntoTheActionFeedback) {
  // The numeric values are Forklift.action's constants.
  EXPECT_EQ(static_cast<int>(FeedbackPhase::kSearching), 0);
  EXPECT_EQ(static_cast<int>(FeedbackPhase::kApproaching), 1);
  EXPECT_EQ(static_cast<int>(FeedbackPhase::kAligning), 2);
  EXPECT_EQ(static_cast<int>(FeedbackPhase::kLifting), 3);
  EXPECT_EQ(static_cast<int>(FeedbackPhase::kCarrying), 4);
  EXPECT_EQ(static_cast<int>(FeedbackPhase::kLowering), 5);
  EXPECT_EQ(static_cast<int>(FeedbackPhase::kBackingOff), 6);
  EXPECT_EQ(static_cast<int>(FeedbackPhase::kInserting), 7);
  World w;
  w.homeLift();
  std::vector<std::pair<Phase, FeedbackPhase>> seen;
  w.m.startPick(3);
  while (w.t < 120.0 && !w.out.finished) {
    w.cycle();
    FeedbackPhase f;
    if (w.m.feedbackPhase(&f) && (seen.empty() || seen.back().first != w.out.phase)) seen.emplace_back(w.out.phase, f);
  }
  ASSERT_TRUE(w.out.success) << w.out.reason;
  const std::vector<std::pair<Phase, FeedbackPhase>> expect = {
      {Phase::kSearch, FeedbackPhase::kSearching},   {Phase::kApproach, FeedbackPhase::kApproaching},
      {Phase::kAlign, FeedbackPhase::kAligning},     {Phase::kLower, FeedbackPhase::kLowering},
      {Phase::kInsert, FeedbackPhase::kInserting},   {Phase::kLift, FeedbackPhase::kLifting},
      {Phase::kBackOut, FeedbackPhase::kBackingOff}};
  EXPECT_EQ(seen, expect);
}

TEST(PickPlace, ANewTaskReplacesTheCurrentOne) {
  World w;
  w.homeLift();
  w.m.startPick(3);
  for (int k = 0; k < 30; ++k) w.cycle();
  ASSERT_EQ(w.out.phase, Phase::kSearch);
  w.phases.clear();
  w.m.startSetHeight(0.02);
  ASSERT_TRUE(w.runToEnd(20.0));
  EXPECT_TRUE(w.out.success);
  EXPECT_EQ(names(w.phases), "LIFT DONE");
  w.m.reset();
  w.cycle();
  EXPECT_EQ(w.out.phase, Phase::kIdle);
  EXPECT_FALSE(w.out.finished);
}

TEST(PickPlace, InvalidOptionsAreRejected) {
  PickPlaceOptions o;
  std::string why;
  EXPECT_TRUE(o.valid(&why)) << why;
  o.carry_height = -0.01;
  EXPECT_FALSE(o.valid(&why));
  EXPECT_NE(why.find("carry_height"), std::string::npos) << why;
  o = PickPlaceOptions();
  o.max_retries = -1;
  EXPECT_FALSE(o.valid(&why));
  EXPECT_NE(why.find("max_retries"), std::string::npos) << why;
  EXPECT_THROW(PickPlaceMachine{o}, std::invalid_argument);
}

TEST(PickPlace, ApproachAloneStopsAtTheStandoffPose) {
  World w;
  w.homeLift();
  w.m.startApproach(3);
  bool had_errors = false;
  while (w.t < 120.0 && !w.out.finished) {
    w.cycle();
    if (w.out.phase == Phase::kApproach) had_errors = had_errors || w.out.has_errors;
  }
  ASSERT_TRUE(w.out.success) << w.out.reason << " phases: " << names(w.phases);
  EXPECT_EQ(names(w.phases), "SEARCH APPROACH ALIGN DONE");
  EXPECT_TRUE(had_errors);
  EXPECT_NEAR(w.plant.height, 0.0, 1e-3);  // the lift is left alone
  const Pose2D standoff = mbot_common::compose(w.tag, Pose2D{w.ao.standoff, 0.0, M_PI});
  const Pose2D rel = mbot_common::between(standoff, w.robot.pose);
  EXPECT_NEAR(rel.x, 0.0, w.ao.axis_tolerance + w.po.distance_tolerance);
  EXPECT_NEAR(rel.y, 0.0, w.ao.lateral_tolerance);
  EXPECT_NEAR(rel.theta, 0.0, w.ao.yaw_tolerance);
  EXPECT_FALSE(w.m.carrying());
}

TEST(PickPlace, PickThenPlacePutsThePalletOnThePlacePose) {
  World w;
  w.homeLift();
  // The pallet's true footprint centre, pallet_depth / 2 behind its tag face.
  const Pose2D pallet = mbot_common::compose(w.tag, Pose2D{-0.5 * w.po.pallet_depth, 0.0, 0.0});
  Pose2D pallet_in_base;  // rigid from the lift on
  w.on_phase = [&](World& x) {
    if (x.out.phase == Phase::kLift) pallet_in_base = mbot_common::between(x.robot.pose, pallet);
  };
  w.m.startPick(3);
  ASSERT_TRUE(w.runToEnd(120.0));
  ASSERT_TRUE(w.out.success) << w.out.reason;
  // The machine's estimate of the carried pallet is the true one (perfect sightings).
  EXPECT_NEAR(w.m.carriedPallet().x, pallet_in_base.x, 2e-3);
  EXPECT_NEAR(w.m.carriedPallet().y, pallet_in_base.y, 2e-3);
  EXPECT_NEAR(mbot_common::angleDiff(w.m.carriedPallet().theta, pallet_in_base.theta), 0.0, 1e-3);

  const Pose2D place{-0.6, 0.9, 2.0};
  Pose2D released;
  w.phases.clear();
  w.on_phase = [&](World& x) {
    if (x.out.phase == Phase::kBackOut) released = mbot_common::compose(x.robot.pose, pallet_in_base);
  };
  w.m.startPlace(place);
  ASSERT_TRUE(w.runToEnd(200.0));
  ASSERT_TRUE(w.out.success) << w.out.reason << " phases: " << names(w.phases);
  EXPECT_EQ(names(w.phases), "DRIVE PLACE_ALIGN LOWER BACK_OUT DONE");
  EXPECT_LT(mbot_common::distance(released, place), 0.01);
  EXPECT_NEAR(mbot_common::angleDiff(released.theta, place.theta), 0.0, 0.035);
}

TEST(PickPlace, SearchWaitsWhileNoDetectionsArrive) {
  PickPlaceOptions po;
  po.search_timeout = 3.0;
  World w(po);
  w.homeLift();
  w.camera_ok = false;
  w.m.startPick(3);
  const Pose2D start = w.robot.pose;
  ASSERT_TRUE(w.runToEnd(10.0));
  EXPECT_EQ(w.out.reason, "SEARCH: tag 3 not seen within 3.0 s (no tag detections arriving)");
  EXPECT_EQ(w.robot.pose.theta, start.theta);  // never turned
  // Detections arriving: it turns and finds the tag.
  World v;
  v.homeLift();
  v.camera_ok = false;
  v.m.startPick(3);
  for (int k = 0; k < 50; ++k) v.cycle();
  EXPECT_EQ(v.out.phase, Phase::kSearch);
  EXPECT_EQ(v.robot.pose.theta, start.theta);
  v.camera_ok = true;
  for (int k = 0; k < 2000 && v.out.phase == Phase::kSearch; ++k) v.cycle();
  EXPECT_EQ(v.out.phase, Phase::kApproach);
}

TEST(PickPlace, PlaceAlignMisalignedBacksOffAndRetries) {
  World w;
  w.homeLift();
  const Pose2D place{0.8, -0.5, 0.3};
  const Pose2D robot_place = w.m.robotPlacePose(place);
  int shifted = 0;
  w.on_phase = [&](World& x) {
    // The follower "arrives" 3 cm to the side and just before the place line: at the line, out of
    // the lateral tolerance, PLACE_ALIGN has to back off and try again.
    if (x.out.phase == Phase::kPlaceAlign && shifted++ == 0) {
      x.robot.pose = mbot_common::compose(robot_place, Pose2D{-0.006, 0.03, 0.0});
    }
  };
  w.m.startPlace(place);
  ASSERT_TRUE(w.runToEnd(200.0));
  ASSERT_TRUE(w.out.success) << w.out.reason << " phases: " << names(w.phases);
  EXPECT_EQ(names(w.phases), "DRIVE PLACE_ALIGN RETREAT PLACE_ALIGN LOWER BACK_OUT DONE");
  EXPECT_EQ(w.out.retries, 1);
  const Pose2D rel = mbot_common::between(robot_place, w.robot.pose);
  EXPECT_NEAR(rel.y, 0.0, w.po.place_lateral_tolerance);
}

// The pick / place / set-height behaviour as a state machine driven by step(inputs) -> outputs
// at the node's control rate. It owns an ApproachController; the lift and the path follower
// stay outside (the machine reads their status and emits requests), so the same machine runs
// with the DC lift or a servo lift, and with any planner / follower. Core library: no ROS.
//
// PICK:       SEARCH -> APPROACH -> ALIGN -> LOWER -> INSERT -> LIFT -> BACK_OUT -> DONE
//                          ^          |
//                          +- RETREAT + (misaligned: back off and retry, up to max_retries)
// PLACE:      DRIVE (planner + follower to a run-in pose) -> PLACE_ALIGN (pose control onto the
//             place pose; misaligned: RETREAT and again) -> LOWER -> BACK_OUT -> DONE
// SET_HEIGHT: LIFT -> DONE
// APPROACH:   SEARCH -> APPROACH -> ALIGN (-> RETREAT -> APPROACH) -> DONE (the approach alone)
// Any phase -> FAILED (timeout, tag lost, follower failed, lift fault, with a reason naming the
// phase and the cause) or CANCELLED (cancel input: stop, hold the lift).
#pragma once

#include <cstdint>
#include <string>

#include "mbot_common/pose2d.h"
#include "mbot_forklift/approach_controller.h"
#include "mbot_forklift/lift_controller.h"

namespace mbot_forklift {

enum class Task { kNone, kPick, kPlace, kSetHeight, kApproach };
const char* taskName(Task t);

enum class Phase {
  kIdle,
  kSearch,    ///< turn in place until the tag is seen
  kApproach,  ///< ApproachController to the standoff pose
  kAlign,     ///< at rest at the standoff: check lateral / yaw on a fresh sighting
  kRetreat,   ///< straight back by retry_back_off (on odometry), then APPROACH again
  kLower,     ///< lift to insert_height (PICK) or place_height (PLACE)
  kInsert,    ///< straight forward by insertion_depth (on odometry)
  kLift,      ///< lift to carry_height (PICK) or the requested height (SET_HEIGHT)
  kDrive,     ///< follow the planner's path to the run-in pose before the place pose (PLACE)
  kPlaceAlign,  ///< pose control from the run-in pose onto the place pose (PLACE)
  kBackOut,   ///< straight back by back_out_distance (on odometry)
  kDone,
  kFailed,
  kCancelled,
};
/// Upper-case names used in the failure reasons: "SEARCH", "APPROACH", ..., "BACK_OUT".
const char* phaseName(Phase p);

/// The values of mbot_msgs/Forklift.action's feedback phase constants; the node static_asserts
/// they agree.
enum class FeedbackPhase : uint8_t {
  kSearching = 0,
  kApproaching = 1,
  kAligning = 2,
  kLifting = 3,
  kCarrying = 4,
  kLowering = 5,
  kBackingOff = 6,
  kInserting = 7,
};

/// The path follower's state as the node reports it (plain enum; the node maps its
/// FollowStatus message onto it).
enum class FollowerStatus { kIdle, kFollowing, kArrived, kFailed };

struct PickPlaceOptions {
  double insert_height = 0.0;         ///< [m] fork height for sliding under the pallet (PICK's LOWER), >= 0
  double carry_height = 0.04;         ///< [m] fork height while carrying (PICK's LIFT), >= insert_height
  double place_height = 0.0;          ///< [m] fork height that sets the pallet down (PLACE's LOWER), >= 0
  double lift_tolerance = 0.002;      ///< [m] the lift is there when at rest within this of the requested height, > 0
  double insertion_depth = 0.14;      ///< [m] INSERT drives this far forward from the standoff pose (standoff 0.25 - body radius 0.10 - 0.01 m gap: the fork tip 0.05 m into the pocket), > 0
  double back_out_distance = 0.25;    ///< [m] BACK_OUT drives this far backward, > 0
  double retry_back_off = 0.15;       ///< [m] RETREAT drives this far backward before a retry, > 0
  int max_retries = 3;                ///< retries of a misaligned approach, >= 0
  double search_angular = 0.5;        ///< [rad/s] turn rate in SEARCH (> 0 counter-clockwise, < 0 clockwise), != 0
  double straight_speed = 0.08;       ///< [m/s] speed of the straight moves (INSERT, BACK_OUT, RETREAT), > 0
  double straight_min_speed = 0.01;   ///< [m/s] creep speed of the straight moves (dead-band), [0, straight_speed]
  double straight_accel = 0.2;        ///< [m/s^2] speed-up limit of the straight moves, > 0
  double heading_gain = 2.0;          ///< [1/s] heading hold on the straight moves (w = gain * heading error), >= 0
  double distance_tolerance = 0.003;  ///< [m] a straight move ends within this of its distance, > 0
  double align_settle_time = 0.3;     ///< [s] ALIGN waits this long at rest for a sighting taken at rest, >= 0
  double search_timeout = 30.0;       ///< [s] SEARCH phase timeout, > 0
  double approach_timeout = 40.0;     ///< [s] APPROACH phase timeout, > 0
  double align_timeout = 5.0;         ///< [s] ALIGN phase timeout, > 0
  double retreat_timeout = 10.0;      ///< [s] RETREAT phase timeout, > 0
  double lower_timeout = 10.0;        ///< [s] LOWER phase timeout, > 0
  double insert_timeout = 15.0;       ///< [s] INSERT phase timeout, > 0
  double lift_timeout = 10.0;         ///< [s] LIFT phase timeout, > 0
  double drive_timeout = 120.0;       ///< [s] DRIVE phase timeout, > 0
  double back_out_timeout = 15.0;     ///< [s] BACK_OUT phase timeout, > 0
  double pallet_depth = 0.12;         ///< [m] pallet footprint depth along its face normal (tag face -> footprint centre = depth / 2), > 0
  double place_run_in = 0.3;          ///< [m] the path ends this far behind the robot's place pose; PLACE_ALIGN drives the rest, > 0
  double place_lateral_tolerance = 0.02;  ///< [m] PLACE_ALIGN backs off and retries (max_retries) when the robot stops further than this across its place pose, > 0
  double place_align_timeout = 30.0;  ///< [s] PLACE_ALIGN phase timeout, > 0
  bool valid(std::string* why) const;
};

struct PickPlaceInputs {
  double t = 0.0;                      ///< [s] time of this cycle (increasing)
  mbot_common::Pose2D odom;            ///< the robot in odom now
  bool tag_seen = false;               ///< the task's tag (PICK's tag_id) was detected in a new image
  mbot_common::Pose2D tag_in_base;     ///< its face pose in base_link (see approach_controller.h)
  double tag_time = -1.0;              ///< [s] the image's time (< 0: t)
  bool has_odom_at_tag = false;        ///< odom_at_tag is the odometry at the image's time (else odom is used)
  mbot_common::Pose2D odom_at_tag;
  LiftStatus lift;                     ///< the lift now
  FollowerStatus follower = FollowerStatus::kIdle;  ///< the path follower now (PLACE's DRIVE)
  bool has_map_pose = false;           ///< map_pose is the robot's pose in the place pose's frame now (PLACE_ALIGN needs it)
  mbot_common::Pose2D map_pose;
  bool camera_ok = true;               ///< tag detections are arriving (SEARCH only turns while they are)
  bool cancel = false;                 ///< stop the task (CANCELLED)
};

enum class DriveMode {
  kStop,      ///< publish v = w = 0
  kVelocity,  ///< publish (v, w)
  kFollow,    ///< the path follower drives (publish nothing of the machine's)
};
enum class LiftRequest {
  kNone,    ///< leave the lift alone
  kMoveTo,  ///< lift.setTarget(lift_target) (emitted once, on the cycle a phase needs it)
  kHold,    ///< lift.hold() (on cancel)
};

struct PickPlaceOutputs {
  Phase phase = Phase::kIdle;
  DriveMode drive = DriveMode::kStop;
  double v = 0.0;  ///< [m/s]
  double w = 0.0;  ///< [rad/s]
  bool follow_request = false;     ///< plan and follow a path to follow_goal (emitted once, entering DRIVE)
  mbot_common::Pose2D follow_goal; ///< the place pose, in the frame it was given
  bool follow_cancel = false;      ///< stop the follower (DRIVE cancelled, timed out)
  LiftRequest lift_request = LiftRequest::kNone;
  double lift_target = 0.0;        ///< [m] with kMoveTo
  bool finished = false;           ///< DONE, FAILED or CANCELLED (emitted every cycle from then on)
  bool success = false;            ///< DONE
  std::string reason;              ///< why FAILED / CANCELLED ("" otherwise)
  double distance_to_target = 0.0; ///< [m] to the standoff pose (APPROACH), left of a straight move; 0 otherwise
  bool has_errors = false;         ///< APPROACH / ALIGN / PLACE_ALIGN: `errors` are the alignment errors
  ApproachErrors errors;
  int retries = 0;                 ///< misaligned approaches retried so far
};

class PickPlaceMachine {
 public:
  /// Throws std::invalid_argument when an options struct is invalid.
  explicit PickPlaceMachine(const PickPlaceOptions& opts = PickPlaceOptions(),
                            const ApproachOptions& approach = ApproachOptions());
  const PickPlaceOptions& options() const { return opts_; }
  const ApproachController& approach() const { return approach_; }

  /// New tasks; each replaces the current one (the node preempts) and starts at the next step().
  void startPick(int tag_id);
  /// `place_pose`: where the carried pallet's footprint centre should end up, x along its front
  /// face's normal (the frame of the planner; `map_pose` is in it). The robot's own place pose is
  /// place_pose o inverse(carriedPallet()).
  void startPlace(const mbot_common::Pose2D& place_pose);
  void startSetHeight(double height);
  /// The approach alone: SEARCH, APPROACH, ALIGN (with its retries), then DONE at the standoff pose.
  void startApproach(int tag_id);
  /// Back to IDLE with no task (outputs stop, no lift request).
  void reset();

  PickPlaceOutputs step(const PickPlaceInputs& in);

  Task task() const { return task_; }
  Phase phase() const { return phase_; }
  bool finished() const { return phase_ == Phase::kDone || phase_ == Phase::kFailed || phase_ == Phase::kCancelled; }
  const std::string& reason() const { return reason_; }
  /// A pallet is on the forks (from PICK's LIFT until PLACE's LOWER has finished): the node
  /// passes it to LiftController::update() as `loaded`.
  bool carrying() const { return carrying_; }
  int retries() const { return retries_; }
  /// The carried pallet's footprint centre in base_link: measured at PICK's LIFT (the tag estimate
  /// moved by odometry, pallet_depth / 2 behind the face); before any pick the nominal one, straight
  /// ahead at standoff - insertion_depth + pallet_depth / 2.
  const mbot_common::Pose2D& carriedPallet() const { return pallet_in_base_; }
  /// The robot's place pose for a pallet place pose (see startPlace).
  mbot_common::Pose2D robotPlacePose(const mbot_common::Pose2D& place_pose) const;
  /// The action feedback phase for the current phase; false for IDLE / DONE / FAILED /
  /// CANCELLED (no feedback: the result is sent).
  bool feedbackPhase(FeedbackPhase* out) const;

 private:
  void enter(Phase p, double t);
  void fail(const std::string& why);
  bool timedOut(double t, double timeout) const { return t - phase_start_ > timeout; }
  bool liftAt(const LiftStatus& lift, double height) const;
  /// One step of a straight move (sign +1 forward, -1 backward) of `distance` from move_start_;
  /// true when done.
  bool straightStep(double t, const mbot_common::Pose2D& odom, double sign, double distance, PickPlaceOutputs* out);

  PickPlaceOptions opts_;
  ApproachController approach_;
  ApproachController place_approach_;  ///< PLACE_ALIGN: the robot's place pose as a virtual tag
  Task task_ = Task::kNone;
  Phase phase_ = Phase::kIdle;
  std::string reason_;
  int tag_id_ = -1;
  mbot_common::Pose2D place_pose_;
  mbot_common::Pose2D robot_place_;  ///< robotPlacePose(place_pose_), fixed at DRIVE's entry
  mbot_common::Pose2D pallet_in_base_;
  double set_height_ = 0.0;
  bool started_ = false;  ///< the task's first step has run
  double phase_start_ = 0.0;
  bool phase_entered_ = false;  ///< the current phase's entry actions have not been emitted yet
  int retries_ = 0;
  bool carrying_ = false;
  bool lift_down_ = false;  ///< the current lift move goes down (LOWERING feedback)
  double lift_requested_ = 0.0;
  mbot_common::Pose2D move_start_;
  double move_v_ = 0.0;   ///< last straight-move speed magnitude [m/s]
  double t_prev_ = 0.0;
  double last_seen_ = -1.0;  ///< [s] time of the newest sighting in this task
};

}  // namespace mbot_forklift

// The forklift's lift: a DC gear motor (the Pico's third motor slot) with its encoder (the third
// encoder channel), a lead screw or pulley (meters_per_tick) and a hard bottom stop. Homing,
// trapezoidal position control (PID + speed feedforward + gravity feedforward when loaded), soft
// limits, and the guards that stop a jammed or miswired lift: stall, move timeout, wrong
// polarity, travel beyond the soft limits. Core library: no ROS.
//
// The node calls update() at a fixed rate with the raw encoder count and sends the returned
// duty to the motor. Commands (home, setTarget, hold, stop) may come at any time between updates.
//
// A servo lift fits the same command and state interface (LiftStatus, home / setTarget / hold /
// stop): its update() would return a position command (the TrapezoidProfile's reference, as a
// servo pulse through a calibrated height -> pulse map) instead of a duty; home() would only
// mark the lift homed (a servo is absolute); without position feedback it reports MOVING until
// the reference reaches the target plus a settle time and cannot detect a stall. See README.
#pragma once

#include <cstdint>
#include <deque>
#include <string>

#include "mbot_forklift/trapezoid_profile.h"

namespace mbot_forklift {

struct LiftOptions {
  double meters_per_tick = 1.0e-5;   ///< [m/tick] fork travel per encoder tick (lead screw or pulley), != 0; < 0 flips the encoder's sign
  double min_height = 0.0;           ///< [m] lower soft limit (above the bottom stop at 0), >= 0
  double max_height = 0.08;          ///< [m] upper soft limit, > min_height
  double limit_margin = 0.005;       ///< [m] a measured height this far beyond a soft limit is a fault, > 0
  double max_speed = 0.03;           ///< [m/s] reference speed limit, > 0
  double max_accel = 0.1;            ///< [m/s^2] reference acceleration limit, > 0
  double kp = 60.0;                  ///< [duty/m] proportional gain on the tracking error, >= 0
  double ki = 100.0;                 ///< [duty/(m s)] integral gain, >= 0
  double kd = 0.5;                   ///< [duty/(m/s)] gain on the speed error (reference - measured), >= 0
  double kv = 10.0;                  ///< [duty/(m/s)] feedforward of the reference speed, >= 0
  double ka = 0.5;                   ///< [duty/(m/s^2)] feedforward of the reference acceleration (motor time constant * kv), >= 0
  double friction_duty = 0.03;       ///< [duty] static friction feedforward, added in the direction of the reference speed, [0, max_duty)
  double max_integral_duty = 0.3;    ///< [duty] bound of the integral term, [0, max_duty]
  double gravity_duty = 0.15;        ///< [duty] added (upwards) while loaded, [0, max_duty)
  double max_duty = 1.0;             ///< [duty] output bound, (0, 1]
  double position_tolerance = 0.001; ///< [m] the move ends (HOLDING) within this of the target, > 0
  double move_timeout = 2.0;         ///< [s] a move may last its trapezoid time bound plus this, > 0
  double speed_window = 0.1;         ///< [s] window of the measured speed (encoder differences), > 0
  double homing_duty = 0.3;          ///< [duty] magnitude driven downwards while homing, (0, max_duty]
  double homing_stall_speed = 50.0;  ///< [ticks/s] homing ends (bottom stop) when slower than this ...
  double homing_stall_time = 0.3;    ///< [s] ... for this long, > 0
  double homing_timeout = 10.0;      ///< [s] homing fails when the stop is not found within this, > 0
  double stall_duty = 0.5;           ///< [duty] a |duty| at least this with no motion ...
  double stall_speed = 100.0;        ///< [ticks/s] (mean speed below this) ...
  double stall_time = 0.5;           ///< [s] ... for this long is a stall: duty 0, FAULT, > 0
  double reverse_duty = 0.3;         ///< [duty] a |duty| at least this while the lift moves the other way ...
  double reverse_speed = 0.005;      ///< [m/s] (faster than this) ...
  double reverse_time = 0.2;         ///< [s] ... for this long is a wrong-polarity FAULT, > 0
  /// Every value within its range (named in `why` with the value found).
  bool valid(std::string* why) const;
};

/// kUnhomed: not homed yet; duty 0, every command but home() is rejected. kIdle: homed, motor off. kHoming: driving down to the stop. kMoving: following
/// the reference to the target. kHolding: at the target, the position loop holds it.
enum class LiftState { kUnhomed, kHoming, kIdle, kMoving, kHolding, kFault };
const char* liftStateName(LiftState s);

/// The values of mbot_msgs/ForkliftState's state constants (IDLE=0, MOVING=1, HOLDING=2,
/// FAULT=3); the node static_asserts they agree.
enum class ForkliftStateCode : uint8_t { kIdle = 0, kMoving = 1, kHolding = 2, kFault = 3 };
/// kUnhomed, kIdle -> IDLE; kHoming, kMoving -> MOVING; kHolding -> HOLDING; kFault -> FAULT.
ForkliftStateCode forkliftStateCode(LiftState s);

/// Everything a user of a lift (the node, PickPlaceMachine) needs, from a DC or a servo lift.
struct LiftStatus {
  LiftState state = LiftState::kUnhomed;
  double height = 0.0;   ///< [m] measured (0 before homing)
  double target = 0.0;   ///< [m] commanded target (after clamping)
  std::string reason;    ///< why it is in kFault ("" otherwise; "not homed" in kUnhomed)
};

/// What setTarget() did with the target.
enum class TargetResult { kAccepted, kClamped, kRejected };

class LiftController {
 public:
  /// Throws std::invalid_argument when the options are invalid.
  explicit LiftController(const LiftOptions& opts = LiftOptions());
  const LiftOptions& options() const { return opts_; }

  /// Starts homing (from any state, also the only way out of kFault): drives down at
  /// homing_duty until the encoder stalls, which is the bottom stop: height 0 there, then kIdle.
  void home();
  /// A target height [m]. Outside [min_height, max_height] it is clamped to the nearer limit
  /// (kClamped, `note` says so); rejected (kRejected, `note` says why, nothing changes) when not
  /// homed, homing, in a fault, or not finite. The reference starts from where it is (a new
  /// target during a move blends in within the limits).
  TargetResult setTarget(double height, std::string* note = nullptr);
  /// Stops the move as soon as the acceleration limit allows and holds that height (kHolding).
  /// Ignored unless kMoving or kHolding.
  void hold();
  /// Motor off now (duty 0), kIdle; a fault stays a fault, an unhomed lift stays unhomed.
  void stop();

  /// One control cycle at time t [s] with the encoder's raw count. `loaded`: a pallet is on the
  /// forks (adds gravity_duty). Returns the motor duty in [-max_duty, max_duty], positive = up.
  /// A time that does not advance returns the previous duty and changes nothing.
  double update(double t, int64_t encoder_ticks, bool loaded);

  LiftState state() const { return state_; }
  LiftStatus status() const;
  double height() const { return height_; }
  double target() const { return target_; }
  /// [m/s] measured over speed_window.
  double measuredSpeed() const { return speed_; }
  double referencePosition() const { return profile_.position(); }
  double referenceVelocity() const { return profile_.velocity(); }
  const std::string& faultReason() const { return reason_; }
  double lastDuty() const { return duty_; }
  /// A fault found outside the controller (no encoder data, the duty not applied by the link):
  /// duty 0 from the next update(), kFault with `reason`; only home() leaves it.
  void reportFault(const std::string& reason) { fault(reason); }

 private:
  double fault(const std::string& reason);
  double homingStep(double t, int64_t ticks);
  double controlStep(double t, double dt, bool loaded);
  /// True when the duty has been at least `duty` in magnitude and the mean speed below
  /// `speed_ticks` for `time` (anchor restarted whenever the duty drops or the lift moves).
  bool stalled(double t, int64_t ticks, double duty_abs, double min_duty, double speed_ticks, double time);

  LiftOptions opts_;
  TrapezoidProfile profile_;
  LiftState state_ = LiftState::kUnhomed;
  std::string reason_;
  bool have_t_ = false;
  double t_prev_ = 0.0;
  int64_t ticks_ = 0;
  int64_t zero_ticks_ = 0;
  double height_ = 0.0, target_ = 0.0, speed_ = 0.0;
  double duty_ = 0.0;
  double integral_ = 0.0;  ///< [duty] the integral term itself
  double move_start_ = 0.0, move_deadline_ = 0.0;
  double homing_start_ = -1.0;  ///< < 0: the homing start time is the next update's
  // stall detection anchor
  bool anchor_valid_ = false;
  double anchor_t_ = 0.0;
  int64_t anchor_ticks_ = 0;
  double reverse_since_ = -1.0;  ///< start of the current "moving against the duty" interval (< 0: none)
  std::deque<std::pair<double, int64_t>> window_;  ///< (t, ticks) over speed_window
};

}  // namespace mbot_forklift

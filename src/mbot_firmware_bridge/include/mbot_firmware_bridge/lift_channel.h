// The forklift lift on the Pico's third motor slot (slot 2 of MOTOR_PWM_CMD, ticks[2] and
// delta_ticks[2] of ENCODERS): the lift duty command with its watchdog, the slot-2 sign
// conversions and the lift telemetry. Core library: no ROS headers.
//
// Sign convention (as for the wheels): "up" is positive in every ROS message; the lift
// polarities convert to and from the firmware's slot-2 signs.
#pragma once

#include <cstdint>
#include <string>

#include "mbot_firmware_bridge/serial_protocol.h"

namespace mbot_firmware_bridge {

/// Index of the lift's motor slot and encoder channel in the firmware's three-element arrays.
constexpr int kLiftSlot = 2;

struct LiftChannelOptions {
  /// Sign from our up-positive duty to the firmware's slot-2 duty (the motor's wiring).
  int motor_polarity = 1;
  /// Sign from the firmware's slot-2 counts to our up-positive counts (the encoder's wiring).
  int encoder_polarity = 1;

  /// False (naming the parameter under `ns`, e.g. "lift/motor_polarity") when a polarity is
  /// not +-1.
  bool valid(std::string* why = nullptr, const std::string& ns = "lift") const;
};

/// The parameter table of LiftChannelOptions under the namespace `ns` ("lift" in the bridge).
template <typename Get>
bool readLiftChannelOptions(Get&& get, LiftChannelOptions* o, std::string* why, const std::string& ns = "lift") {
  const std::string p = ns.empty() ? "" : ns + "/";
  get(p + "motor_polarity", &o->motor_polarity);
  get(p + "encoder_polarity", &o->encoder_polarity);
  return o->valid(why, ns);
}

/// What LiftDutyCommand::set did with a duty.
enum class LiftCommandStatus {
  kApplied,    ///< stored as given, the watchdog refreshed
  kClamped,    ///< beyond +-1: stored clamped, the watchdog refreshed
  kNonFinite,  ///< NaN/Inf: ignored (the previous command keeps ageing)
  kRefused,    ///< the channel is disabled (firmware control mode): ignored
};

/// The latest lift duty (up positive, [-1, 1]) and its watchdog: a duty older than `timeout`
/// is 0. Times are seconds on any monotonic clock.
class LiftDutyCommand {
 public:
  /// `enabled` false: every command is refused (the bridge in firmware control mode, where a
  /// MOTOR_PWM_CMD would switch the stock firmware to PWM mode).
  LiftDutyCommand(const LiftChannelOptions& opts, double timeout, bool enabled);

  /// A new command `duty` received at `now`.
  LiftCommandStatus set(double duty, double now);
  /// The duty applied at `now`: the last accepted one (clamped) while it is no older than the
  /// timeout, else 0.
  double duty(double now) const;
  /// True while an accepted command is no older than the timeout (even a zero duty): the host
  /// keeps sending MOTOR_PWM_CMD then.
  bool active(double now) const;
  /// True exactly once when the latest accepted command has become older than the timeout
  /// (the caller then sends the command that zeroes the lift); the command is forgotten.
  bool checkTimeout(double now);
  /// Age [s] of the latest accepted command at `now` (infinite without one).
  double age(double now) const;
  bool enabled() const { return enabled_; }
  const LiftChannelOptions& options() const { return opts_; }

 private:
  LiftChannelOptions opts_;
  double timeout_;
  bool enabled_;
  bool have_command_ = false;
  double duty_ = 0.0;
  double stamp_ = 0.0;
};

/// Lift telemetry in our convention (up positive): the content of an mbot_msgs/LiftEncoder.
struct LiftTelemetry {
  int64_t ticks = 0;
  int64_t delta_ticks = 0;
  double delta_time = 0.0;  ///< [s]
  double duty = 0.0;        ///< duty applied now (up positive)
};

/// Slot 2 of `enc` times the encoder polarity, delta_time from delta_time_us, and `applied_duty`.
LiftTelemetry toLiftTelemetry(const serial::Encoders& enc, const LiftChannelOptions& opts, double applied_duty);

}  // namespace mbot_firmware_bridge

#include "mbot_firmware_bridge/lift_channel.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "mbot_common/params.h"

namespace mbot_firmware_bridge {

bool LiftChannelOptions::valid(std::string* why, const std::string& ns) const {
  const std::string p = ns.empty() ? "" : ns + "/";
  mbot_common::ParamCheck c(why);
  c.require(motor_polarity == 1 || motor_polarity == -1,
            p + "motor_polarity must be 1 or -1, got " + std::to_string(motor_polarity))
      .require(encoder_polarity == 1 || encoder_polarity == -1,
               p + "encoder_polarity must be 1 or -1, got " + std::to_string(encoder_polarity));
  return c.ok();
}

LiftDutyCommand::LiftDutyCommand(const LiftChannelOptions& opts, double timeout, bool enabled)
    : opts_(opts), timeout_(timeout), enabled_(enabled) {}

LiftCommandStatus LiftDutyCommand::set(double duty, double now) {
  if (!enabled_) return LiftCommandStatus::kRefused;
  if (!std::isfinite(duty)) return LiftCommandStatus::kNonFinite;
  const double d = std::max(-1.0, std::min(1.0, duty));
  duty_ = d;
  stamp_ = now;
  have_command_ = true;
  return d == duty ? LiftCommandStatus::kApplied : LiftCommandStatus::kClamped;
}

double LiftDutyCommand::age(double now) const {
  return have_command_ ? now - stamp_ : std::numeric_limits<double>::infinity();
}

bool LiftDutyCommand::active(double now) const { return have_command_ && age(now) <= timeout_; }

double LiftDutyCommand::duty(double now) const { return active(now) ? duty_ : 0.0; }

bool LiftDutyCommand::checkTimeout(double now) {
  if (!have_command_ || active(now)) return false;
  have_command_ = false;
  duty_ = 0.0;
  return true;
}

LiftTelemetry toLiftTelemetry(const serial::Encoders& enc, const LiftChannelOptions& opts, double applied_duty) {
  LiftTelemetry t;
  t.ticks = opts.encoder_polarity * enc.ticks[kLiftSlot];
  t.delta_ticks = opts.encoder_polarity * static_cast<int64_t>(enc.delta_ticks[kLiftSlot]);
  t.delta_time = 1e-6 * enc.delta_time_us;
  t.duty = applied_duty;
  return t;
}

}  // namespace mbot_firmware_bridge

#include "mbot_bringup/lcm_import.h"

#include <algorithm>
#include <cinttypes>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>

#include "mbot_common/format.h"

namespace mbot_bringup {

using mbot_common::Pose2D;

mbot_firmware_bridge::RobotCalibration LcmImportOptions::stockCalibration() {
  mbot_firmware_bridge::RobotCalibration cal;
  cal[mbot_firmware_bridge::kRight].encoder_polarity = -1;
  cal[mbot_firmware_bridge::kRight].motor_polarity = -1;
  return cal;
}

bool LcmImportOptions::valid(std::string* why) const {
  std::ostringstream m;
  if (!(uneven_tolerance > 0.0 && uneven_tolerance <= 1.0)) {
    m << "--uneven-tolerance must be in (0, 1] (a fraction of the beam step), got " << uneven_tolerance;
  } else if (!(std::isfinite(range_min) && range_min >= 0.0)) {
    m << "--range-min must be finite and >= 0 m, got " << range_min;
  } else if (!(std::isfinite(range_max) && range_max > range_min)) {
    m << "--range-max must be finite and > range-min (" << range_min << " m), got " << range_max;
  } else if (ticks_per_rev <= 0) {
    m << "--ticks-per-rev must be > 0, got " << ticks_per_rev;
  } else {
    std::string cal_why;
    if (!mbot_firmware_bridge::calibrationValid(calibration, &cal_why)) m << "calibration: " << cal_why;
  }
  if (m.str().empty()) return true;
  if (why) *why = m.str();
  return false;
}

float rep117Range(float r) {
  if (r == 0.0f) return std::numeric_limits<float>::infinity();
  if (r < 0.0f) return std::numeric_limits<float>::quiet_NaN();  // -Inf too: only "too close" could be -Inf
  return r;
}

bool scanFromBeams(int64_t stamp_us, int64_t utime, const std::vector<float>& ranges, const std::vector<float>& thetas,
                   const std::vector<int64_t>& times, const LcmImportOptions& opts, mbot_common::LaserScanData* scan,
                   BeamSpacing* spacing, std::string* why) {
  const size_t n = ranges.size();
  auto fail = [why](const std::string& w) {
    if (why) *why = w;
    return false;
  };
  if (thetas.size() != n || times.size() != n) {
    return fail("ranges, thetas and times differ in length (" + std::to_string(n) + ", " +
                std::to_string(thetas.size()) + ", " + std::to_string(times.size()) + ")");
  }
  for (size_t i = 0; i < n; ++i) {
    if (!std::isfinite(thetas[i])) return fail("beam " + std::to_string(i) + " has a non-finite angle");
  }
  // Unwrapped angles: consecutive beams are less than pi apart.
  std::vector<double> u(n);
  for (size_t i = 0; i < n; ++i) {
    u[i] = i == 0 ? thetas[0] : u[i - 1] + mbot_common::wrapAngle(static_cast<double>(thetas[i]) - thetas[i - 1]);
  }
  const double steps = n > 1 ? static_cast<double>(n - 1) : 1.0;
  const double inc = n > 1 ? (u[n - 1] - u[0]) / steps : 0.0;
  if (n > 1 && inc == 0.0) return fail("the " + std::to_string(n) + " beams span no angle");
  const double t_inc_us = n > 1 ? static_cast<double>(times[n - 1] - times[0]) / steps : 0.0;

  mbot_common::LaserScanData s;
  const int64_t first_beam_us = n > 0 && opts.scan_stamp == ScanStamp::kFirstBeam ? times[0] - utime : 0;
  s.stamp = 1e-6 * static_cast<double>(stamp_us + first_beam_us);
  s.angle_min = n > 0 ? mbot_common::wrapAngle(u[0]) : 0.0;
  s.angle_increment = inc;
  s.time_increment = 1e-6 * t_inc_us;
  s.scan_time = static_cast<double>(n) * std::fabs(s.time_increment);
  s.range_min = opts.range_min;
  s.range_max = opts.range_max;
  s.ranges.resize(n);
  for (size_t i = 0; i < n; ++i) s.ranges[i] = rep117Range(ranges[i]);

  BeamSpacing sp;
  const double angle_tol = std::max(opts.uneven_tolerance * std::fabs(inc), 1e-6);
  const double time_tol_us = std::max(opts.uneven_tolerance * std::fabs(t_inc_us), 1.0);  // integer µs
  for (size_t i = 0; i < n; ++i) {
    const double ea = std::fabs(u[i] - (u[0] + static_cast<double>(i) * inc));
    const double et = std::fabs(static_cast<double>(times[i] - times[0]) - static_cast<double>(i) * t_inc_us);
    if (ea > angle_tol) ++sp.uneven_angle_beams;
    if (et > time_tol_us) ++sp.uneven_time_beams;
    sp.max_angle_error = std::max(sp.max_angle_error, ea);
    sp.max_time_error = std::max(sp.max_time_error, 1e-6 * et);
  }
  *scan = std::move(s);
  if (spacing) *spacing = sp;
  return true;
}

Pose2D groundTruthAlignment(const Pose2D& first_odom, const Pose2D& first_gt) {
  return mbot_common::compose(first_odom, mbot_common::inverse(first_gt));
}

bool stampFromMicros(int64_t us, uint32_t* sec, uint32_t* nsec) {
  if (us <= 0 || us / 1000000 > static_cast<int64_t>(std::numeric_limits<uint32_t>::max())) return false;
  *sec = static_cast<uint32_t>(us / 1000000);
  *nsec = static_cast<uint32_t>((us % 1000000) * 1000);
  return true;
}

void ImportStats::addScanSpacing(const BeamSpacing& s, int64_t first_beam_offset_us) {
  if (scans == 0) {
    min_first_beam_offset_us = max_first_beam_offset_us = first_beam_offset_us;
  } else {
    min_first_beam_offset_us = std::min(min_first_beam_offset_us, first_beam_offset_us);
    max_first_beam_offset_us = std::max(max_first_beam_offset_us, first_beam_offset_us);
  }
  ++scans;
  if (!s.even()) ++uneven_scans;
  if (s.uneven_angle_beams > 0) ++uneven_angle_scans;
  if (s.uneven_time_beams > 0) ++uneven_time_scans;
  uneven_angle_beams += s.uneven_angle_beams;
  uneven_time_beams += s.uneven_time_beams;
  max_angle_error = std::max(max_angle_error, s.max_angle_error);
  max_time_error = std::max(max_time_error, s.max_time_error);
}

std::map<std::string, size_t> ImportStats::skippedChannels() const {
  std::map<std::string, size_t> out;
  for (const auto& c : channels) {
    if (c.second.type.empty()) out[c.first] = c.second.events;
  }
  return out;
}

size_t ImportStats::written() const {
  size_t n = 0;
  for (const auto& c : channels) {
    if (!c.second.topic.empty() && c.second.topic[0] == '/') n += c.second.written;  // not MBOT_VEL's "(odom twist)"
  }
  return n;
}

bool ImportStats::truncated() const { return !damage.empty() && damage.back().kind == LogDamage::kTruncatedTail; }

bool ImportStats::corrupt() const {
  for (const auto& d : damage) {
    if (d.kind != LogDamage::kTruncatedTail) return true;
  }
  for (const auto& c : channels) {
    if (c.second.undecodable > 0) return true;
  }
  return false;
}

ExitCode exitCodeFor(const ImportStats& s) {
  if (s.events == 0) return kExitError;
  return s.corrupt() ? kExitPartial : kExitOk;
}

namespace {

using mbot_common::formatString;

std::string seconds(int64_t us) { return formatString("%.6f", 1e-6 * static_cast<double>(us)); }

const char* damageName(LogDamage::Kind k) {
  switch (k) {
    case LogDamage::kGarbage: return "garbage";
    case LogDamage::kUnreadable: return "unreadable event";
    case LogDamage::kTruncatedTail: return "truncated tail";
  }
  return "?";
}

}  // namespace

std::string formatSummary(const ImportStats& s) {
  std::ostringstream o;
  o << "lcm_to_bag: " << s.input << " -> " << s.output << ": " << s.events << " events read, " << s.written()
    << " messages written (+" << s.tf_written << " on /tf)\n";
  if (s.events > 0) {
    o << formatString("  log time %s .. %s (%.3f s)\n", seconds(s.first_log_us).c_str(), seconds(s.last_log_us).c_str(),
                1e-6 * static_cast<double>(s.last_log_us - s.first_log_us));
  }
  o << formatString("  %-20s %-18s %-20s %8s %8s %8s %8s  %s\n", "channel", "type", "topic", "events", "written", "dropped",
              "bad", "stamps [s]");
  for (const auto& c : s.channels) {
    const ChannelStats& x = c.second;
    if (x.type.empty()) continue;
    const std::string span = x.written > 0 ? seconds(x.first_stamp_us) + " .. " + seconds(x.last_stamp_us) : "-";
    o << formatString("  %-20s %-18s %-20s %8zu %8zu %8zu %8zu  %s\n", c.first.c_str(), x.type.c_str(),
                x.topic.empty() ? "-" : x.topic.c_str(), x.events, x.written, x.dropped, x.undecodable, span.c_str());
  }
  const auto skipped = s.skippedChannels();
  if (!skipped.empty()) {
    o << "  skipped channels (not converted):";
    for (const auto& c : skipped) o << " " << c.first << " (" << c.second << ")";
    o << "\n";
  }
  if (s.scans > 0) {
    o << formatString("  LIDAR: %zu scans, %zu with unevenly spaced beams; first beam at utime %+.6f .. %+.6f s\n", s.scans,
                s.uneven_scans, 1e-6 * static_cast<double>(s.min_first_beam_offset_us),
                1e-6 * static_cast<double>(s.max_first_beam_offset_us));
  }
  if (s.ground_truth_aligned) {
    o << formatString("  ground truth aligned to the first odometry pose by (%.4f m, %.4f m, %.4f rad)\n",
                s.ground_truth_alignment.x, s.ground_truth_alignment.y, s.ground_truth_alignment.theta);
  }
  for (const auto& d : s.damage) {
    o << formatString("  damage: %s at byte %" PRId64 " (%" PRId64 " bytes) after %zu valid events\n", damageName(d.kind),
                d.offset, d.bytes, d.events_before);
  }
  return o.str();
}

std::vector<std::string> warnings(const ImportStats& s) {
  std::vector<std::string> w;
  if (s.uneven_scans > 0) {
    w.push_back(formatString(
        "LIDAR: %zu of %zu scans have unevenly spaced beams (angle: %zu scans, %zu beams, up to %.3f deg off; "
        "time: %zu scans, %zu beams, up to %.3f ms off); a LaserScan places beam i at angle_min + i * angle_increment "
        "and stamp + i * time_increment, so those beams are off by that much",
        s.uneven_scans, s.scans, s.uneven_angle_scans, s.uneven_angle_beams, s.max_angle_error * 180.0 / M_PI,
        s.uneven_time_scans, s.uneven_time_beams, 1e3 * s.max_time_error));
  }
  const auto skipped = s.skippedChannels();
  if (!skipped.empty()) {
    std::string l = std::to_string(skipped.size()) + " channel(s) not converted, skipped:";
    for (const auto& c : skipped) l += " " + c.first + " (" + std::to_string(c.second) + " events)";
    w.push_back(l);
  }
  for (const auto& d : s.damage) {
    if (d.kind == LogDamage::kTruncatedTail) {
      w.push_back(formatString("the log is truncated: stopped at byte %" PRId64 " of %" PRId64 " after %zu valid events "
                         "(the last %" PRId64 " bytes hold no complete event)",
                         d.offset, s.file_size, d.events_before, d.bytes));
    } else if (d.kind == LogDamage::kGarbage) {
      w.push_back(formatString("the log is damaged: %" PRId64 " bytes of garbage at byte %" PRId64
                         " (after %zu valid events) skipped to the next event",
                         d.bytes, d.offset, d.events_before));
    } else {
      w.push_back(formatString("the log is damaged: %" PRId64 " bytes from byte %" PRId64
                         " (after %zu valid events) hold no readable event (an invalid event header, or garbage or "
                         "a wrong length after an event); skipped to the next valid event",
                         d.bytes, d.offset, d.events_before));
    }
  }
  for (const auto& c : s.channels) {
    const ChannelStats& x = c.second;
    if (x.undecodable > 0) {
      w.push_back(formatString("%s: %zu of %zu events are not a valid %s, skipped (first: %s)", c.first.c_str(),
                         x.undecodable, x.events, x.type.c_str(), x.first_problem.c_str()));
    } else if (x.dropped > 0) {
      w.push_back(formatString("%s: %zu of %zu messages dropped (first: %s)", c.first.c_str(), x.dropped, x.events,
                         x.first_problem.c_str()));
    }
    if (!s.stamps_from_log && x.written > 0 && std::llabs(x.first_offset_us) > 1000000) {
      w.push_back(formatString("%s: the stamps are %.3f s %s the log time (an unsynced clock?); --stamps log uses the "
                         "logger's receive time",
                         c.first.c_str(), 1e-6 * static_cast<double>(std::llabs(x.first_offset_us)),
                         x.first_offset_us < 0 ? "behind" : "ahead of"));
    }
  }
  for (const auto& n : s.notes) w.push_back(n);
  return w;
}

}  // namespace mbot_bringup

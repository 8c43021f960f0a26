// The core of the MBot LCM log import (`lcm_to_bag`): its options, the lidar beam handling
// (per-beam angles and times -> one evenly spaced LaserScan, with the spacing errors), the ground-truth
// alignment, and the conversion's statistics and summary. Core library mbot_bringup_core: no ROS and
// no LCM headers (the LCM types and the bag are the glue's, src/lcm_import/).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "mbot_common/laser_scan.h"
#include "mbot_common/pose2d.h"
#include "mbot_firmware_bridge/wheel_calibration.h"

namespace mbot_bringup {

/// Where the header stamps come from.
enum class StampSource {
  kMessage,  ///< the message's `utime` (µs since the epoch): the default
  kLog,      ///< the log event's timestamp (the logger's receive time), e.g. when the Pico's clock was not synced
};

/// Where a LaserScan's stamp comes from (before the StampSource is applied).
enum class ScanStamp {
  kUtime,      ///< lidar_t.utime: the default
  kFirstBeam,  ///< utime + (times[0] - utime): the first beam's time, as LaserScan defines its stamp
};

struct LcmImportOptions {
  bool align_ground_truth = false;  ///< move ground truth so that its first pose is the first odometry pose
  StampSource stamps = StampSource::kMessage;
  ScanStamp scan_stamp = ScanStamp::kUtime;
  /// A beam is unevenly spaced when its angle (time) is further than this fraction of the scan's
  /// mean step from angle_min + i * angle_increment (stamp + i * time_increment). (0, 1].
  double uneven_tolerance = 0.5;
  double range_min = 0.15;  ///< LaserScan.range_min [m] (RPLidar A1; as mbot_sim's lidar)
  double range_max = 12.0;  ///< LaserScan.range_max [m], > range_min
  /// Encoder polarities (firmware counts of slots 0/1 -> forward counts of left/right): the stock
  /// MBot Classic's, as mbot_firmware_bridge/config/calibration_robot.yaml (the right motor is mirrored).
  mbot_firmware_bridge::RobotCalibration calibration = stockCalibration();
  int ticks_per_rev = 3744;  ///< encoder counts per wheel revolution (as mbot_firmware_bridge), for WheelState.velocity, > 0
  double gyro_variance = 1e-5;         ///< Imu angular velocity covariance diagonal [(rad/s)^2] (as the bridge)
  double accel_variance = 1e-3;        ///< Imu acceleration covariance diagonal [(m/s^2)^2]
  double orientation_variance = 1e-3;  ///< Imu orientation covariance diagonal [rad^2]
  double odom_variance = 1e-3;         ///< Odometry pose and twist covariance diagonals (the firmware reports none)
  std::string odom_frame = "odom";
  std::string base_frame = "base_link";
  std::string laser_frame = "laser";
  std::string imu_frame = "imu_link";
  std::string map_frame = "map";

  static mbot_firmware_bridge::RobotCalibration stockCalibration();
  /// False (with the reason naming the option) when a value is out of range.
  bool valid(std::string* why) const;
};

/// How far one scan's beams are from even spacing.
struct BeamSpacing {
  size_t uneven_angle_beams = 0;  ///< beams off the even angles by more than the tolerance
  size_t uneven_time_beams = 0;   ///< beams off the even times by more than the tolerance
  double max_angle_error = 0.0;   ///< [rad]
  double max_time_error = 0.0;    ///< [s]
  bool even() const { return uneven_angle_beams == 0 && uneven_time_beams == 0; }
};

/// A lidar reading in REP 117 terms: 0 (the RPLidar's "no measurement") is +Inf (no return), a
/// negative value NaN (erroneous), NaN and +-Inf stay as they are, any other value is kept (consumers
/// use a beam only within [range_min, range_max]).
float rep117Range(float r);

/// One lidar revolution as a LaserScan. The beams stay in the order given (their time order: the
/// per-beam times then map to stamp + i * time_increment); the angles are unwrapped (a step of more
/// than pi is a wrap-around), angle_min is the first beam's angle wrapped to (-pi, pi], angle_increment
/// (last - first) / (n - 1) — negative for a clockwise sweep —, time_increment (times[n-1] -
/// times[0]) / (n - 1) [s], scan_time n * |time_increment|; ranges through rep117Range. `stamp_us` is the
/// scan's stamp before ScanStamp (utime, or the log time). False (with the reason) when the arrays'
/// sizes differ, an angle is not finite, or the beams span no angle.
bool scanFromBeams(int64_t stamp_us, int64_t utime, const std::vector<float>& ranges, const std::vector<float>& thetas,
                   const std::vector<int64_t>& times, const LcmImportOptions& opts, mbot_common::LaserScanData* scan,
                   BeamSpacing* spacing, std::string* why);

/// The transform that moves the first ground-truth pose onto the first odometry pose:
/// compose(alignment, gt) is the aligned ground truth.
mbot_common::Pose2D groundTruthAlignment(const mbot_common::Pose2D& first_odom, const mbot_common::Pose2D& first_gt);

/// A time in µs since the epoch as (sec, nsec) for ros::Time; false when it is not in (0, 2^32 s).
bool stampFromMicros(int64_t us, uint32_t* sec, uint32_t* nsec);

/// One LCM channel of a log.
struct ChannelStats {
  std::string type;           ///< the LCM type it was decoded as ("" for a channel that is not converted)
  std::string topic;          ///< where it went ("" when not written)
  size_t events = 0;          ///< events on the channel
  size_t undecodable = 0;     ///< events that were not a valid message of `type` (wrong fingerprint, bad data)
  size_t dropped = 0;         ///< decoded but not written (non-finite values, bad stamp, unusable scan)
  size_t written = 0;         ///< messages written to `topic`
  int64_t first_stamp_us = 0; ///< first and last stamp written [µs]
  int64_t last_stamp_us = 0;
  /// The first stamp's offset from its log time [µs] (message utime - log timestamp).
  int64_t first_offset_us = 0;
  std::string first_problem;  ///< why the first undecodable or dropped event was refused
};

/// A stretch of the log that held no valid event.
struct LogDamage {
  enum Kind {
    kGarbage,       ///< bytes before a valid event that lcm::LogFile skipped to find its sync word
    kUnreadable,    ///< an event lcm::LogFile refused (invalid header; or not followed by a sync word, e.g.
                    ///< garbage or a wrong length after it), up to the next valid event
    kTruncatedTail  ///< the end of the file holds no complete event (a cut-off last event)
  } kind = kGarbage;
  int64_t offset = 0;        ///< byte offset where it starts
  int64_t bytes = 0;         ///< its length [bytes]
  size_t events_before = 0;  ///< valid events read before it
};

/// What a conversion did: per channel, the damage found, the lidar spacing and the time span.
struct ImportStats {
  std::string input, output;
  int64_t file_size = 0;
  size_t events = 0;                              ///< valid events read
  std::map<std::string, ChannelStats> channels;   ///< every channel seen (converted or not)
  std::vector<LogDamage> damage;                  ///< in log order
  int64_t first_log_us = 0, last_log_us = 0;      ///< log timestamps of the first and last event
  size_t scans = 0, uneven_scans = 0, uneven_angle_scans = 0, uneven_time_scans = 0;
  size_t uneven_angle_beams = 0, uneven_time_beams = 0;
  double max_angle_error = 0.0, max_time_error = 0.0;  ///< [rad], [s] over all scans
  int64_t min_first_beam_offset_us = 0, max_first_beam_offset_us = 0;  ///< times[0] - utime over the scans
  size_t tf_written = 0;
  bool stamps_from_log = false;                   ///< --stamps log was given
  bool ground_truth_aligned = false;
  mbot_common::Pose2D ground_truth_alignment;     ///< the transform applied to ground truth
  std::vector<std::string> notes;                 ///< other warnings (alignment impossible, ...)

  void addScanSpacing(const BeamSpacing& s, int64_t first_beam_offset_us);
  /// Channels that are not converted (unknown or without a conversion), with their event counts.
  std::map<std::string, size_t> skippedChannels() const;
  size_t written() const;  ///< messages written to the bag's topics (without /tf)
  bool truncated() const;  ///< the last damage is a truncated tail
  bool corrupt() const;    ///< damage other than a truncated tail, or undecodable events
};

/// Exit codes of lcm_to_bag.
enum ExitCode : int {
  kExitOk = 0,       ///< converted (unknown channels skipped; a truncated tail is a warning)
  kExitError = 1,    ///< nothing converted: input missing, unreadable, empty or without any valid event; bag not writable
  kExitUsage = 2,    ///< bad command line
  kExitPartial = 3,  ///< converted, but damage inside the log (garbage, bad events, undecodable messages) lost data
};
ExitCode exitCodeFor(const ImportStats& s);

/// The end-of-run report: per channel events in and messages out, skipped channels, damage, the time
/// span; one line per item.
std::string formatSummary(const ImportStats& s);
/// The warnings (one line each, without "warning: "): uneven beams (once, with counts), skipped
/// channels, damage, undecodable and dropped messages, stamps far from the log time, notes.
std::vector<std::string> warnings(const ImportStats& s);

}  // namespace mbot_bringup

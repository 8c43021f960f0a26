// The conversion loop of lcm_to_bag: reads an MBot LCM log with lcm::LogFile, converts the known
// channels (lcm_msg_conversion.h) and writes them with rosbag::Bag; no roscore. ROS glue (library
// mbot_bringup_lcm_import).
#pragma once

#include <cstdint>
#include <functional>
#include <stdexcept>
#include <string>

#include "mbot_bringup/lcm_import.h"

namespace mbot_bringup {

/// The input cannot be converted at all (missing, unreadable, empty, no valid event) or the bag
/// cannot be written; the message names the file and the reason. No bag is left behind.
class LcmImportError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct ImportProgress {
  int64_t bytes = 0;      ///< read so far
  int64_t file_size = 0;
  size_t events = 0;      ///< valid events so far
};

/// Bag topics (absolute, as rosbag record stores them).
struct LcmImportTopics {
  static constexpr const char* kScan = "/scan";
  static constexpr const char* kOdom = "/odom";
  static constexpr const char* kTf = "/tf";
  static constexpr const char* kImu = "/imu";
  static constexpr const char* kWheelState = "/wheel_state";
  static constexpr const char* kGroundTruth = "/ground_truth/odom";
  static constexpr const char* kSlamPose = "/slam_pose";
};

/// Converts the LCM log `input` into the bag `output` (overwritten). Damage in the log is not an
/// exception: what is valid is converted and the damage is in the statistics (exitCodeFor tells
/// the outcome). Throws LcmImportError (with no bag left) when nothing could be converted. `progress` is
/// called every few hundred events and once at the end.
ImportStats convertLcmLog(const std::string& input, const std::string& output, const LcmImportOptions& opts,
                          const std::function<void(const ImportProgress&)>& progress = nullptr);

}  // namespace mbot_bringup

// lcm_to_bag IN.log OUT.bag [options]: an MBot LCM log -> a bag (no roscore). See the README of
// mbot_bringup ("lcm_to_bag") for the channels, options and exit codes.
#include <ros/time.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <string>

#include "lcm_log_converter.h"
#include "mbot_common/tool_args.h"
#include "mbot_common/tool_params.h"

namespace {

const char* const kUsage =
    "usage: lcm_to_bag IN.log OUT.bag [--align-ground-truth] [--stamps message|log]\n"
    "                  [--scan-stamp utime|first-beam] [--uneven-tolerance F] [--range-min M] [--range-max M]\n"
    "                  [--calibration FILE] [--ticks-per-rev N] [--progress | --no-progress]\n"
    "Converts an MBot LCM log (LIDAR, MBOT_ODOMETRY, MBOT_VEL, MBOT_IMU, MBOT_ENCODERS, GROUND_TRUTH_POSE,\n"
    "SLAM_POSE) into a bag (/scan, /odom + /tf, /imu, /wheel_state, /ground_truth/odom, /slam_pose).\n"
    "Exit: 0 converted (a truncated tail is a warning), 1 nothing converted, 2 bad command line,\n"
    "3 converted with damage inside the log.\n";

constexpr int64_t kProgressMinBytes = 16 << 20;  // logs from this size on get a progress bar

/// The progress bar on stderr: redrawn in place on a terminal (at most 5 times a second), else a line
/// per 10 %.
class ProgressBar {
 public:
  void operator()(const mbot_bringup::ImportProgress& p) {
    const double f = p.file_size > 0 ? static_cast<double>(p.bytes) / static_cast<double>(p.file_size) : 1.0;
    const auto now = std::chrono::steady_clock::now();
    const bool done = p.bytes >= p.file_size;
    if (tty_) {
      if (!done && now - last_ < std::chrono::milliseconds(200)) return;
      const int width = 30, filled = static_cast<int>(f * width + 0.5);
      std::fprintf(stderr, "\r[%s%s] %3.0f%%  %.1f / %.1f MB  %zu events", std::string(filled, '#').c_str(),
                   std::string(width - filled, '.').c_str(), 100.0 * f, p.bytes / 1e6, p.file_size / 1e6, p.events);
      if (done) std::fprintf(stderr, "\n");
    } else {
      const int decile = static_cast<int>(10.0 * f);
      if (decile <= last_decile_) return;
      last_decile_ = decile;
      std::fprintf(stderr, "lcm_to_bag: %3d%%  %.1f / %.1f MB  %zu events\n", 10 * decile, p.bytes / 1e6,
                   p.file_size / 1e6, p.events);
    }
    last_ = now;
  }

 private:
  bool tty_ = isatty(fileno(stderr));
  std::chrono::steady_clock::time_point last_{};
  int last_decile_ = 0;
};

long fileSize(const std::string& path) {
  FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) return -1;
  std::fseek(f, 0, SEEK_END);
  const long n = std::ftell(f);
  std::fclose(f);
  return n;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace mbot_bringup;
  LcmImportOptions opts;
  std::string in, out;
  bool show_progress = false;
  try {
    mbot_common::ToolArgs a(argc, argv);
    if (a.flag("--help") || a.flag("-h")) {
      std::printf("%s", kUsage);
      return kExitOk;
    }
    opts.align_ground_truth = a.flag("--align-ground-truth");
    const std::string stamps = a.take("--stamps", "message");
    if (stamps != "message" && stamps != "log") throw mbot_common::ArgError("--stamps must be message or log, got '" + stamps + "'");
    opts.stamps = stamps == "log" ? StampSource::kLog : StampSource::kMessage;
    const std::string scan_stamp = a.take("--scan-stamp", "utime");
    if (scan_stamp != "utime" && scan_stamp != "first-beam") {
      throw mbot_common::ArgError("--scan-stamp must be utime or first-beam, got '" + scan_stamp + "'");
    }
    opts.scan_stamp = scan_stamp == "first-beam" ? ScanStamp::kFirstBeam : ScanStamp::kUtime;
    opts.uneven_tolerance = a.number("--uneven-tolerance", opts.uneven_tolerance);
    opts.range_min = a.number("--range-min", opts.range_min);
    opts.range_max = a.number("--range-max", opts.range_max);
    opts.ticks_per_rev = a.integer("--ticks-per-rev", opts.ticks_per_rev);
    const std::string calibration = a.take("--calibration");
    if (!calibration.empty()) {
      mbot_common::readParamsFile(calibration, &opts.calibration,
                                  [](mbot_common::YamlParams& get, mbot_firmware_bridge::RobotCalibration* cal,
                                     std::string* why) {
                                    // the UMBmark keys of a calibration file are odometry's: accepted, not used
                                    mbot_firmware_bridge::KinematicCalibration odometry_only;
                                    return mbot_firmware_bridge::readCalibration(get, cal, why, "", &odometry_only);
                                  });
    }
    const bool force_progress = a.flag("--progress"), no_progress = a.flag("--no-progress");
    const auto pos = a.positional();  // an unknown --option is an error
    if (pos.size() != 2) throw mbot_common::ArgError("expected IN.log and OUT.bag, got " + std::to_string(pos.size()) + " file argument(s)");
    in = pos[0];
    out = pos[1];
    std::string why;
    if (!opts.valid(&why)) throw mbot_common::ArgError(why);
    show_progress = !no_progress && (force_progress || fileSize(in) >= kProgressMinBytes);
  } catch (const std::exception& e) {  // ArgError, and ParamError from --calibration
    std::fprintf(stderr, "lcm_to_bag: %s\n%s", e.what(), kUsage);
    return kExitUsage;
  }

  try {
    ros::Time::init();
    ProgressBar bar;
    const ImportStats stats =
        show_progress ? convertLcmLog(in, out, opts, [&bar](const ImportProgress& p) { bar(p); }) : convertLcmLog(in, out, opts);
    std::printf("%s", formatSummary(stats).c_str());
    for (const std::string& w : warnings(stats)) std::fprintf(stderr, "lcm_to_bag: warning: %s\n", w.c_str());
    return exitCodeFor(stats);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "lcm_to_bag: error: %s\n", e.what());
    return kExitError;
  }
}

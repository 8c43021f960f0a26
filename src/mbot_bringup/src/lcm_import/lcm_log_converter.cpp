#include "lcm_log_converter.h"

#include <geometry_msgs/PoseStamped.h>
#include <lcm/lcm-cpp.hpp>
#include <mbot_msgs/WheelState.h>
#include <nav_msgs/Odometry.h>
#include <rosbag/bag.h>
#include <rosbag/exceptions.h>
#include <sensor_msgs/Imu.h>
#include <sensor_msgs/LaserScan.h>
#include <tf2_msgs/TFMessage.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sys/stat.h>

#include "lcm_msg_conversion.h"
#include "mbot_common/ros/msg_conversion.h"

namespace mbot_bringup {

namespace {

using mbot_common::Pose2D;

/// Size of an event in the log besides its channel name and data: sync word, event number,
/// timestamp, channel length, data length (LCM log format).
constexpr int64_t kEventHeaderBytes = 4 + 8 + 8 + 4 + 4;

/// True when the last `k` (1..3) bytes of the file are the start of an event's sync word: lcm::LogFile
/// then took them while checking that the last event is followed by another, and they are a cut-off tail.
bool tailIsPartialSyncWord(const std::string& path, int64_t file_size, int64_t k) {
  static const unsigned char kSync[4] = {0xED, 0xA1, 0xDA, 0x01};  // LCM log sync word, big-endian
  if (k < 1 || k > 3) return false;
  std::ifstream in(path, std::ios::binary);
  in.seekg(file_size - k);
  char tail[3] = {0, 0, 0};
  if (!in.read(tail, k)) return false;
  return std::memcmp(tail, kSync, static_cast<size_t>(k)) == 0;
}

/// Decodes the whole event as T; false with the reason when it is not exactly one T.
template <class T>
bool decodeEvent(const lcm::LogEvent& ev, T* msg, std::string* why) {
  int used = -1;
  try {
    used = msg->decode(ev.data, 0, ev.datalen);
  } catch (const std::exception& e) {  // a corrupt array length (std::length_error, std::bad_alloc)
    *why = std::string("decoding failed: ") + e.what();
    return false;
  }
  if (used < 0) {
    *why = std::string("not a ") + T::getTypeName() + " (another type's fingerprint, or too short)";
    return false;
  }
  if (used != ev.datalen) {
    *why = std::to_string(ev.datalen - used) + " bytes after the " + T::getTypeName();
    return false;
  }
  return true;
}

/// The first finite MBOT_ODOMETRY pose of the log (for --align-ground-truth); false when none.
bool firstOdometryPose(const std::string& path, Pose2D* pose) {
  lcm::LogFile log(path, "r");
  if (!log.good()) return false;
  while (const lcm::LogEvent* ev = log.readNextEvent()) {
    if (ev->channel != "MBOT_ODOMETRY") continue;
    mbot_lcm_msgs::pose2D_t m{};
    std::string why;
    if (decodeEvent(*ev, &m, &why) && std::isfinite(m.x) && std::isfinite(m.y) && std::isfinite(m.theta)) {
      *pose = {m.x, m.y, m.theta};
      return true;
    }
  }
  return false;  // also at the first unreadable event: the alignment is then not applied
}

class Converter {
 public:
  Converter(const LcmImportOptions& opts, rosbag::Bag* bag, ImportStats* stats) : o_(opts), bag_(bag), s_(stats) {}

  void setAlignment(const Pose2D& first_odom) {
    align_from_odom_ = true;
    first_odom_ = first_odom;
  }

  void handle(const lcm::LogEvent& ev) {
    const std::string& ch = ev.channel;
    if (ch == "LIDAR") {
      lidar(ev);
    } else if (ch == "MBOT_ODOMETRY") {
      odometry(ev);
    } else if (ch == "MBOT_VEL") {
      velocity(ev);
    } else if (ch == "MBOT_IMU") {
      imu(ev);
    } else if (ch == "MBOT_ENCODERS") {
      encoders(ev);
    } else if (ch == "GROUND_TRUTH_POSE") {
      groundTruth(ev);
    } else if (ch == "SLAM_POSE") {
      slamPose(ev);
    } else {
      ++s_->channels[ch].events;  // not converted: listed in the summary
    }
  }

 private:
  ChannelStats& channel(const lcm::LogEvent& ev, const char* type, const char* topic) {
    ChannelStats& c = s_->channels[ev.channel];
    if (c.type.empty()) {
      c.type = type;
      c.topic = topic;
    }
    ++c.events;
    return c;
  }

  template <class T>
  bool decode(const lcm::LogEvent& ev, ChannelStats& c, T* m) {
    std::string why;
    if (decodeEvent(ev, m, &why)) return true;
    if (c.undecodable++ == 0) c.first_problem = "event " + std::to_string(ev.eventnum) + ": " + why;
    return false;
  }

  void drop(const lcm::LogEvent& ev, ChannelStats& c, const std::string& why) {
    if (c.dropped++ == 0 && c.first_problem.empty()) c.first_problem = "event " + std::to_string(ev.eventnum) + ": " + why;
  }

  int64_t stampOf(const lcm::LogEvent& ev, int64_t utime) const {
    return o_.stamps == StampSource::kMessage ? utime : ev.timestamp;
  }

  /// The bag's receive time: the log's, as rosbag record; the stamp when the log time is unusable.
  ros::Time bagTime(const lcm::LogEvent& ev, const ros::Time& stamp) const {
    ros::Time t;
    return rosTimeFromMicros(ev.timestamp, &t) ? t : stamp;
  }

  template <class M>
  void write(const lcm::LogEvent& ev, ChannelStats& c, const M& msg, const ros::Time& stamp, int64_t stamp_us,
             int64_t utime) {
    bag_->write(c.topic, bagTime(ev, stamp), msg);
    if (c.written++ == 0) {
      c.first_stamp_us = stamp_us;
      c.first_offset_us = utime - ev.timestamp;
    }
    c.last_stamp_us = stamp_us;
  }

  void lidar(const lcm::LogEvent& ev) {
    ChannelStats& c = channel(ev, "lidar_t", LcmImportTopics::kScan);
    mbot_lcm_msgs::lidar_t m{};
    if (!decode(ev, c, &m)) return;
    sensor_msgs::LaserScan scan;
    BeamSpacing spacing;
    std::string why;
    const int64_t stamp_us = stampOf(ev, m.utime);
    if (!lidarToScan(m, stamp_us, o_, &scan, &spacing, &why)) return drop(ev, c, why);
    s_->addScanSpacing(spacing, m.times.empty() ? 0 : m.times[0] - m.utime);
    const int64_t first_us = o_.scan_stamp == ScanStamp::kFirstBeam && !m.times.empty() ? m.times[0] - m.utime : 0;
    write(ev, c, scan, scan.header.stamp, stamp_us + first_us, m.utime);
  }

  void odometry(const lcm::LogEvent& ev) {
    ChannelStats& c = channel(ev, "pose2D_t", LcmImportTopics::kOdom);
    mbot_lcm_msgs::pose2D_t m{};
    if (!decode(ev, c, &m)) return;
    nav_msgs::Odometry odom;
    std::string why;
    const int64_t stamp_us = stampOf(ev, m.utime);
    if (!poseToOdometry(m, stamp_us, o_.odom_frame, o_.base_frame, v_, w_, o_.odom_variance, &odom, &why)) {
      return drop(ev, c, why);
    }
    write(ev, c, odom, odom.header.stamp, stamp_us, m.utime);
    tf2_msgs::TFMessage tf;
    tf.transforms.push_back(
        mbot_common::transformStampedToRos({m.x, m.y, m.theta}, o_.odom_frame, o_.base_frame, odom.header.stamp));
    bag_->write(LcmImportTopics::kTf, bagTime(ev, odom.header.stamp), tf);
    ++s_->tf_written;
  }

  /// MBOT_VEL is not a topic of its own: the latest one is the twist of the next odometry (as the bridge).
  void velocity(const lcm::LogEvent& ev) {
    ChannelStats& c = channel(ev, "twist2D_t", "(odom twist)");
    mbot_lcm_msgs::twist2D_t m{};
    if (!decode(ev, c, &m)) return;
    if (!std::isfinite(m.vx) || !std::isfinite(m.wz)) return drop(ev, c, "non-finite velocity");
    v_ = m.vx;
    w_ = m.wz;
    if (c.written++ == 0) {
      c.first_stamp_us = stampOf(ev, m.utime);
      c.first_offset_us = m.utime - ev.timestamp;
    }
    c.last_stamp_us = stampOf(ev, m.utime);
  }

  void imu(const lcm::LogEvent& ev) {
    ChannelStats& c = channel(ev, "mbot_imu_t", LcmImportTopics::kImu);
    mbot_lcm_msgs::mbot_imu_t m{};
    if (!decode(ev, c, &m)) return;
    sensor_msgs::Imu imu;
    std::string why;
    const int64_t stamp_us = stampOf(ev, m.utime);
    if (!imuToRos(m, stamp_us, o_, &imu, &why)) return drop(ev, c, why);
    write(ev, c, imu, imu.header.stamp, stamp_us, m.utime);
  }

  void encoders(const lcm::LogEvent& ev) {
    ChannelStats& c = channel(ev, "mbot_encoders_t", LcmImportTopics::kWheelState);
    mbot_lcm_msgs::mbot_encoders_t m{};
    if (!decode(ev, c, &m)) return;
    mbot_msgs::WheelState w;
    std::string why;
    const int64_t stamp_us = stampOf(ev, m.utime);
    if (!encodersToWheelState(m, stamp_us, o_, &w, &why)) return drop(ev, c, why);
    write(ev, c, w, w.header.stamp, stamp_us, m.utime);
  }

  void groundTruth(const lcm::LogEvent& ev) {
    ChannelStats& c = channel(ev, "pose2D_t", LcmImportTopics::kGroundTruth);
    mbot_lcm_msgs::pose2D_t m{};
    if (!decode(ev, c, &m)) return;
    if (align_from_odom_ && std::isfinite(m.x) && std::isfinite(m.y) && std::isfinite(m.theta)) {
      if (!s_->ground_truth_aligned) {
        s_->ground_truth_alignment = groundTruthAlignment(first_odom_, {m.x, m.y, m.theta});
        s_->ground_truth_aligned = true;
      }
      const Pose2D p = mbot_common::compose(s_->ground_truth_alignment, {m.x, m.y, m.theta});
      m.x = static_cast<float>(p.x);
      m.y = static_cast<float>(p.y);
      m.theta = static_cast<float>(p.theta);
    }
    nav_msgs::Odometry gt;
    std::string why;
    const int64_t stamp_us = stampOf(ev, m.utime);
    if (!poseToOdometry(m, stamp_us, o_.map_frame, o_.base_frame, 0.0, 0.0, 0.0, &gt, &why)) return drop(ev, c, why);
    write(ev, c, gt, gt.header.stamp, stamp_us, m.utime);
  }

  void slamPose(const lcm::LogEvent& ev) {
    ChannelStats& c = channel(ev, "pose2D_t", LcmImportTopics::kSlamPose);
    mbot_lcm_msgs::pose2D_t m{};
    if (!decode(ev, c, &m)) return;
    geometry_msgs::PoseStamped p;
    std::string why;
    const int64_t stamp_us = stampOf(ev, m.utime);
    if (!poseToPoseStamped(m, stamp_us, o_.map_frame, &p, &why)) return drop(ev, c, why);
    write(ev, c, p, p.header.stamp, stamp_us, m.utime);
  }

  const LcmImportOptions& o_;
  rosbag::Bag* bag_;
  ImportStats* s_;
  double v_ = 0.0, w_ = 0.0;  // latest MBOT_VEL
  bool align_from_odom_ = false;
  Pose2D first_odom_;
};

}  // namespace

ImportStats convertLcmLog(const std::string& input, const std::string& output, const LcmImportOptions& opts,
                          const std::function<void(const ImportProgress&)>& progress) {
  std::string why;
  if (!opts.valid(&why)) throw LcmImportError(why);
  struct stat st;
  if (::stat(input.c_str(), &st) != 0) throw LcmImportError("cannot open " + input + ": " + std::strerror(errno));
  if (S_ISDIR(st.st_mode)) throw LcmImportError(input + " is a directory, not an LCM log");
  struct stat out_st;
  if (::stat(output.c_str(), &out_st) == 0 && out_st.st_dev == st.st_dev && out_st.st_ino == st.st_ino) {
    throw LcmImportError(output + " is the input log itself; give another output path");
  }
  ImportStats stats;
  stats.stamps_from_log = opts.stamps == StampSource::kLog;
  stats.input = input;
  stats.output = output;
  stats.file_size = static_cast<int64_t>(st.st_size);
  if (stats.file_size == 0) throw LcmImportError(input + " is empty: no LCM event to convert");
  lcm::LogFile log(input, "r");
  if (!log.good()) throw LcmImportError("cannot open " + input + ": " + std::strerror(errno));
  FILE* f = log.getFilePtr();

  rosbag::Bag bag;
  try {
    bag.open(output, rosbag::bagmode::Write);
  } catch (const rosbag::BagException& e) {
    throw LcmImportError("cannot write " + output + ": " + e.what());
  }
  Converter conv(opts, &bag, &stats);
  if (opts.align_ground_truth) {
    Pose2D first_odom;
    if (firstOdometryPose(input, &first_odom)) {
      conv.setAlignment(first_odom);
    } else {
      stats.notes.push_back("--align-ground-truth: the log has no valid MBOT_ODOMETRY pose; ground truth is not aligned");
    }
  }

  // Damage is found from the file position around each read. lcm::LogFile (LCM 1.3) skips bytes up
  // to the next sync word by itself (garbage); it returns no event for an invalid header, for an
  // event that is not followed by a sync word or the end of the file (garbage or a wrong length
  // after it: that event is lost), and for a cut-off last event; at the next call it continues
  // from where it stopped.
  bool pending_bad = false;  // an event was refused; its damage ends where the next valid event starts
  LogDamage bad;
  ImportProgress prog;
  prog.file_size = stats.file_size;
  try {
    while (true) {
      const int64_t before = ftello(f);
      const lcm::LogEvent* ev = log.readNextEvent();
      const int64_t after = ftello(f);
      if (!ev) {
        if (pending_bad) {  // nothing valid after the bad header
          bad.bytes = stats.file_size - bad.offset;
          stats.damage.push_back(bad);
          break;
        }
        if (before >= stats.file_size) break;  // the end
        if (after >= stats.file_size) {        // the tail holds no complete event
          stats.damage.push_back({LogDamage::kTruncatedTail, before, stats.file_size - before, stats.events});
          break;
        }
        if (!pending_bad) bad = {LogDamage::kUnreadable, before, 0, stats.events};
        pending_bad = true;
        continue;
      }
      const int64_t expected = kEventHeaderBytes + static_cast<int64_t>(ev->channel.size()) + ev->datalen;
      int64_t start = after - expected;
      if (after == stats.file_size && start > before && tailIsPartialSyncWord(input, stats.file_size, start - before)) {
        // The last complete event, followed by 1-3 bytes of a cut-off one.
        stats.damage.push_back({LogDamage::kTruncatedTail, before + expected, start - before, stats.events + 1});
        start = before;
      }
      if (pending_bad) {
        bad.bytes = start - bad.offset;
        stats.damage.push_back(bad);
        pending_bad = false;
      } else if (start > before) {
        stats.damage.push_back({LogDamage::kGarbage, before, start - before, stats.events});
      }
      if (stats.events == 0) stats.first_log_us = ev->timestamp;
      stats.last_log_us = ev->timestamp;
      ++stats.events;
      conv.handle(*ev);
      if (progress && stats.events % 256 == 0) {
        prog.bytes = after;
        prog.events = stats.events;
        progress(prog);
      }
    }
  } catch (const rosbag::BagException& e) {
    bag.close();
    std::remove(output.c_str());
    throw LcmImportError("cannot write " + output + ": " + e.what());
  }
  bag.close();
  if (progress) {
    prog.bytes = stats.file_size;
    prog.events = stats.events;
    progress(prog);
  }
  if (stats.events == 0) {
    std::remove(output.c_str());
    throw LcmImportError(input + " holds no valid LCM event (" + std::to_string(stats.file_size) +
                         " bytes, not an LCM log or damaged from the start); no bag written");
  }
  return stats;
}

}  // namespace mbot_bringup

// lcm_to_bag on LCM logs the test writes itself with lcm::LogFile and the lcm-gen types: every
// channel's fields, stamps, frames and tf read back from the bag with rosbag; the uneven-beam
// warning; truncated, corrupt (garbage, a bad event header, a bad payload), unknown-channel,
// empty and missing logs; the executable's exit codes and messages. No roscore.
#include <gtest/gtest.h>

#include <geometry_msgs/PoseStamped.h>
#include <lcm/lcm-cpp.hpp>
#include <mbot_lcm_msgs/lidar_t.hpp>
#include <mbot_lcm_msgs/mbot_encoders_t.hpp>
#include <mbot_lcm_msgs/mbot_imu_t.hpp>
#include <mbot_lcm_msgs/pose2D_t.hpp>
#include <mbot_lcm_msgs/twist2D_t.hpp>
#include <mbot_msgs/WheelState.h>
#include <nav_msgs/Odometry.h>
#include <rosbag/bag.h>
#include <rosbag/view.h>
#include <sensor_msgs/Imu.h>
#include <sensor_msgs/LaserScan.h>
#include <sys/wait.h>
#include <tf2_msgs/TFMessage.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <limits>
#include <set>
#include <sstream>

#include "lcm_log_converter.h"
#include "mbot_common/ros/bag_reader.h"
#include "mbot_common/ros/msg_conversion.h"
#include "mbot_common/tool_params.h"

using namespace mbot_bringup;

namespace {

constexpr int64_t kT0 = 1700000000000000;  // µs since the epoch
constexpr int64_t kRecvDelay = 700;        // log time = utime + this [µs]
constexpr size_t kBeams = 8;
const double kStep = 2.0 * M_PI / kBeams;
const float kNaN = std::numeric_limits<float>::quiet_NaN();
const float kInf = std::numeric_limits<float>::infinity();

std::string tmp(const std::string& name) { return ::testing::TempDir() + "/lcm_to_bag_" + name; }

bool exists(const std::string& path) { return std::ifstream(path).good(); }

std::string readFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

void writeFile(const std::string& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary | std::ios::trunc) << bytes;
}

/// Writes an LCM log with lcm::LogFile and remembers where each event starts and ends.
class LogWriter {
 public:
  explicit LogWriter(const std::string& path) : path_(path), log_(path, "w") { EXPECT_TRUE(log_.good()) << path; }

  template <class T>
  void put(const std::string& channel, int64_t log_time, const T& msg) {
    std::vector<uint8_t> buf(msg.getEncodedSize());
    ASSERT_EQ(msg.encode(buf.data(), 0, static_cast<int>(buf.size())), static_cast<int>(buf.size()));
    putRaw(channel, log_time, buf);
  }

  void putRaw(const std::string& channel, int64_t log_time, std::vector<uint8_t> data) {
    lcm::LogEvent ev;
    ev.eventnum = 0;
    ev.timestamp = log_time;
    ev.channel = channel;
    ev.datalen = static_cast<int32_t>(data.size());
    ev.data = data.data();
    starts_.push_back(ftello(log_.getFilePtr()));
    ASSERT_EQ(log_.writeEvent(&ev), 0);
    ends_.push_back(ftello(log_.getFilePtr()));
    channels_.push_back(channel);
  }

  const std::vector<int64_t>& starts() const { return starts_; }
  const std::vector<int64_t>& ends() const { return ends_; }
  const std::vector<std::string>& channels() const { return channels_; }
  size_t size() const { return starts_.size(); }

 private:
  std::string path_;
  lcm::LogFile log_;
  std::vector<int64_t> starts_, ends_;
  std::vector<std::string> channels_;
};

mbot_lcm_msgs::pose2D_t pose(int64_t utime, float x, float y, float theta) {
  mbot_lcm_msgs::pose2D_t p;
  p.utime = utime;
  p.x = x;
  p.y = y;
  p.theta = theta;
  return p;
}

/// A clockwise revolution of kBeams beams as the MBot's driver gives it (thetas falling from 0.3 rad,
/// wrapped to [0, 2 pi)), the first beam 100 µs after utime, one beam per ms; ranges with the
/// driver's 0 (no return), a NaN and a negative value.
mbot_lcm_msgs::lidar_t scan(int64_t utime) {
  mbot_lcm_msgs::lidar_t l;
  l.utime = utime;
  l.num_ranges = kBeams;
  l.ranges = {1.0f, 0.0f, kNaN, -1.0f, 2.5f, 3.0f, kInf, 4.0f};
  for (size_t i = 0; i < kBeams; ++i) {
    double a = std::fmod(0.3 - static_cast<double>(i) * kStep, 2.0 * M_PI);
    if (a < 0.0) a += 2.0 * M_PI;
    l.thetas.push_back(static_cast<float>(a));
    l.times.push_back(utime + 100 + static_cast<int64_t>(i) * 1000);
    l.intensities.push_back(10.0f + static_cast<float>(i));
  }
  return l;
}

mbot_lcm_msgs::mbot_imu_t imu(int64_t utime, bool with_quaternion) {
  mbot_lcm_msgs::mbot_imu_t m;
  m.utime = utime;
  const float gyro[3] = {0.01f, -0.02f, 0.3f}, accel[3] = {0.1f, 0.2f, 9.81f};
  for (int i = 0; i < 3; ++i) {
    m.gyro[i] = gyro[i];
    m.accel[i] = accel[i];
    m.mag[i] = 0.0f;
    m.angles_rpy[i] = 0.0f;
  }
  // [w, x, y, z] of a yaw of 0.4 rad, scaled by 1.1 (the converter normalises it).
  m.angles_quat[0] = with_quaternion ? static_cast<float>(1.1 * std::cos(0.2)) : 0.0f;
  m.angles_quat[1] = m.angles_quat[2] = 0.0f;
  m.angles_quat[3] = with_quaternion ? static_cast<float>(1.1 * std::sin(0.2)) : 0.0f;
  m.temp = 30.0f;
  return m;
}

mbot_lcm_msgs::mbot_encoders_t encoders(int64_t utime, int k) {
  mbot_lcm_msgs::mbot_encoders_t e;
  e.utime = utime;
  e.ticks[0] = 100 * k;
  e.ticks[1] = -200 * k;  // the stock robot's right slot counts down when driving forward
  e.ticks[2] = 7;         // the lift
  e.delta_ticks[0] = 10;
  e.delta_ticks[1] = -20;
  e.delta_ticks[2] = 1;
  e.delta_time = 10000;
  return e;
}

/// Every converted channel: scans at 0, 0.2, 0.4 s (the second with one beam 0.6 of a step off,
/// the third with one beam 0.7 ms late), MBOT_VEL before the odometry, odometry, IMU (the second
/// without orientation), encoders, ground truth offset from the odometry, a SLAM pose.
void writeGoodLog(LogWriter& w) {
  for (int k = 0; k < 3; ++k) {
    const int64_t t = kT0 + k * 200000;
    mbot_lcm_msgs::lidar_t l = scan(t);
    if (k == 1) l.thetas[3] = static_cast<float>(l.thetas[3] + 0.6 * kStep);
    if (k == 2) l.times[5] += 700;
    w.put("LIDAR", t + kRecvDelay, l);
    mbot_lcm_msgs::twist2D_t v;
    v.utime = t + 1000;
    v.vx = 0.3f + 0.1f * k;
    v.vy = 0.0f;
    v.wz = 0.1f;
    w.put("MBOT_VEL", v.utime + kRecvDelay, v);
    w.put("MBOT_ODOMETRY", t + 2000 + kRecvDelay, pose(t + 2000, 1.0f + 0.1f * k, 2.0f, 0.5f));
    if (k < 2) w.put("MBOT_IMU", t + 3000 + kRecvDelay, imu(t + 3000, k == 0));
    if (k < 2) w.put("MBOT_ENCODERS", t + 4000 + kRecvDelay, encoders(t + 4000, k + 1));
    if (k < 2) w.put("GROUND_TRUTH_POSE", t + 5000 + kRecvDelay, pose(t + 5000, 5.0f + 0.1f * k, -1.0f, 2.0f));
  }
  w.put("SLAM_POSE", kT0 + 500000 + kRecvDelay, pose(kT0 + 500000, 0.9f, 2.1f, -0.4f));
}

/// writeGoodLog into the file `path`: where each event starts, its channel, the event count.
struct GoodLog {
  std::vector<int64_t> starts;
  std::vector<std::string> channels;
  size_t events = 0;
};
GoodLog writeGoodLogFile(const std::string& path) {
  LogWriter w(path);
  writeGoodLog(w);
  return GoodLog{w.starts(), w.channels(), w.size()};  // built before w closes the file
}

template <class M>
std::vector<M> readTopic(const std::string& bag_path, const std::string& topic, std::vector<ros::Time>* times = nullptr) {
  rosbag::Bag bag(bag_path, rosbag::bagmode::Read);
  rosbag::View view(bag, rosbag::TopicQuery(std::vector<std::string>{topic}));
  std::vector<M> out;
  for (const rosbag::MessageInstance& m : view) {
    auto p = m.instantiate<M>();
    EXPECT_TRUE(p) << topic << " holds another type";
    if (!p) continue;
    out.push_back(*p);
    if (times) times->push_back(m.getTime());
  }
  return out;
}

std::set<std::string> bagTopics(const std::string& bag_path) {
  rosbag::Bag bag(bag_path, rosbag::bagmode::Read);
  rosbag::View view(bag);
  std::set<std::string> t;
  for (const rosbag::ConnectionInfo* c : view.getConnections()) t.insert(c->topic);
  return t;
}

ros::Time at(int64_t us) { return ros::Time(static_cast<uint32_t>(us / 1000000), static_cast<uint32_t>(us % 1000000) * 1000); }

bool hasWarning(const ImportStats& s, const std::string& text) {
  for (const std::string& w : warnings(s)) {
    if (w.find(text) != std::string::npos) return true;
  }
  return false;
}

struct ToolRun {
  int code = -1;
  std::string out, err;
};

ToolRun runTool(const std::string& args) {
  const std::string out = tmp("tool.out"), err = tmp("tool.err");
  const int status = std::system((std::string(LCM_TO_BAG_EXE) + " " + args + " >" + out + " 2>" + err).c_str());
  ToolRun r;
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = readFile(out);
  r.err = readFile(err);
  return r;
}

size_t count(const std::string& text, const std::string& what) {
  size_t n = 0;
  for (size_t p = text.find(what); p != std::string::npos; p = text.find(what, p + 1)) ++n;
  return n;
}

class LcmToBag : public ::testing::Test {
 protected:
  void SetUp() override { ros::Time::init(); }
};

}  // namespace

TEST_F(LcmToBag, GoodLogEveryChannelAndField) {
  const std::string log = tmp("good.log"), bag = tmp("good.bag");
  {
    LogWriter w(log);
    writeGoodLog(w);
  }
  const ImportStats s = convertLcmLog(log, bag, LcmImportOptions());
  EXPECT_EQ(s.events, 16u);
  EXPECT_TRUE(s.damage.empty());
  EXPECT_EQ(exitCodeFor(s), kExitOk);
  EXPECT_EQ(s.first_log_us, kT0 + kRecvDelay);
  EXPECT_EQ(s.last_log_us, kT0 + 500000 + kRecvDelay);
  EXPECT_EQ(bagTopics(bag), (std::set<std::string>{"/scan", "/odom", "/tf", "/imu", "/wheel_state",
                                                    "/ground_truth/odom", "/slam_pose"}));

  // LIDAR -> /scan
  std::vector<ros::Time> scan_times;
  const auto scans = readTopic<sensor_msgs::LaserScan>(bag, "/scan", &scan_times);
  ASSERT_EQ(scans.size(), 3u);
  for (int k = 0; k < 3; ++k) {
    const sensor_msgs::LaserScan& m = scans[k];
    EXPECT_EQ(m.header.stamp, at(kT0 + k * 200000)) << k;  // the message's utime
    EXPECT_EQ(scan_times[k], at(kT0 + k * 200000 + kRecvDelay)) << k;  // bag time: the log's receive time
    EXPECT_EQ(m.header.frame_id, "laser");
    EXPECT_NEAR(m.angle_min, 0.3, 1e-6);
    EXPECT_NEAR(m.angle_increment, -kStep, 1e-6);  // clockwise, as given
    EXPECT_NEAR(m.angle_max, 0.3 - 7 * kStep, 1e-5);
    EXPECT_NEAR(m.time_increment, 1e-3, 1e-9);  // from the first and last beam (scan 2 too)
    EXPECT_NEAR(m.scan_time, 8e-3, 1e-9);
    EXPECT_FLOAT_EQ(m.range_min, 0.15f);
    EXPECT_FLOAT_EQ(m.range_max, 12.0f);
    ASSERT_EQ(m.ranges.size(), kBeams);
    EXPECT_EQ(m.ranges[0], 1.0f);
    EXPECT_EQ(m.ranges[1], kInf);  // 0: no return (REP 117)
    EXPECT_TRUE(std::isnan(m.ranges[2]));
    EXPECT_TRUE(std::isnan(m.ranges[3]));  // negative: erroneous
    EXPECT_EQ(m.ranges[4], 2.5f);
    EXPECT_EQ(m.ranges[6], kInf);
    ASSERT_EQ(m.intensities.size(), kBeams);
    EXPECT_EQ(m.intensities[7], 17.0f);
  }
  EXPECT_EQ(s.scans, 3u);
  EXPECT_EQ(s.uneven_scans, 2u);
  EXPECT_EQ(s.uneven_angle_scans, 1u);
  EXPECT_EQ(s.uneven_angle_beams, 1u);
  EXPECT_EQ(s.uneven_time_scans, 1u);
  EXPECT_EQ(s.uneven_time_beams, 1u);
  EXPECT_NEAR(s.max_angle_error, 0.6 * kStep, 1e-5);
  EXPECT_NEAR(s.max_time_error, 7e-4, 1e-9);
  EXPECT_EQ(s.min_first_beam_offset_us, 100);
  size_t uneven_lines = 0;
  for (const std::string& w : warnings(s)) uneven_lines += w.find("unevenly spaced") != std::string::npos;
  EXPECT_EQ(uneven_lines, 1u);
  EXPECT_TRUE(hasWarning(s, "2 of 3 scans have unevenly spaced beams (angle: 1 scans, 1 beams"));

  // MBOT_ODOMETRY -> /odom + /tf, twist from the latest MBOT_VEL
  const auto odom = readTopic<nav_msgs::Odometry>(bag, "/odom");
  ASSERT_EQ(odom.size(), 3u);
  for (int k = 0; k < 3; ++k) {
    const nav_msgs::Odometry& o = odom[k];
    EXPECT_EQ(o.header.stamp, at(kT0 + k * 200000 + 2000));
    EXPECT_EQ(o.header.frame_id, "odom");
    EXPECT_EQ(o.child_frame_id, "base_link");
    EXPECT_NEAR(o.pose.pose.position.x, 1.0 + 0.1 * k, 1e-6);
    EXPECT_NEAR(o.pose.pose.position.y, 2.0, 1e-6);
    EXPECT_NEAR(mbot_common::yawFromQuaternion(o.pose.pose.orientation), 0.5, 1e-6);
    EXPECT_NEAR(o.twist.twist.linear.x, 0.3 + 0.1 * k, 1e-6);
    EXPECT_NEAR(o.twist.twist.angular.z, 0.1, 1e-6);
    EXPECT_DOUBLE_EQ(o.pose.covariance[0], 1e-3);
    EXPECT_DOUBLE_EQ(o.twist.covariance[35], 1e-3);
  }
  const auto tf = readTopic<tf2_msgs::TFMessage>(bag, "/tf");
  ASSERT_EQ(tf.size(), 3u);
  EXPECT_EQ(s.tf_written, 3u);
  ASSERT_EQ(tf[1].transforms.size(), 1u);
  const geometry_msgs::TransformStamped& x = tf[1].transforms[0];
  EXPECT_EQ(x.header.frame_id, "odom");
  EXPECT_EQ(x.child_frame_id, "base_link");
  EXPECT_EQ(x.header.stamp, at(kT0 + 200000 + 2000));
  EXPECT_NEAR(x.transform.translation.x, 1.1, 1e-6);
  EXPECT_NEAR(mbot_common::yawFromQuaternion(x.transform.rotation), 0.5, 1e-6);

  // MBOT_IMU -> /imu
  const auto imus = readTopic<sensor_msgs::Imu>(bag, "/imu");
  ASSERT_EQ(imus.size(), 2u);
  EXPECT_EQ(imus[0].header.stamp, at(kT0 + 3000));
  EXPECT_EQ(imus[0].header.frame_id, "imu_link");
  EXPECT_NEAR(imus[0].angular_velocity.z, 0.3, 1e-6);
  EXPECT_NEAR(imus[0].angular_velocity.y, -0.02, 1e-6);
  EXPECT_NEAR(imus[0].linear_acceleration.z, 9.81, 1e-5);
  EXPECT_NEAR(imus[0].linear_acceleration.x, 0.1, 1e-6);
  EXPECT_NEAR(mbot_common::yawFromQuaternion(imus[0].orientation), 0.4, 1e-6);
  EXPECT_NEAR(imus[0].orientation.w, std::cos(0.2), 1e-6);  // normalised
  EXPECT_DOUBLE_EQ(imus[0].orientation_covariance[0], 1e-3);
  EXPECT_DOUBLE_EQ(imus[0].angular_velocity_covariance[8], 1e-5);
  EXPECT_DOUBLE_EQ(imus[0].linear_acceleration_covariance[4], 1e-3);
  EXPECT_DOUBLE_EQ(imus[1].orientation_covariance[0], -1.0);  // zero quaternion: no orientation (REP 145)
  EXPECT_DOUBLE_EQ(imus[1].orientation.w, 1.0);

  // MBOT_ENCODERS -> /wheel_state: slot 0 left, slot 1 right (polarity -1), forward positive
  const auto ws = readTopic<mbot_msgs::WheelState>(bag, "/wheel_state");
  ASSERT_EQ(ws.size(), 2u);
  EXPECT_EQ(ws[1].header.stamp, at(kT0 + 200000 + 4000));
  EXPECT_EQ(ws[1].ticks[mbot_msgs::WheelState::LEFT], 200);
  EXPECT_EQ(ws[1].ticks[mbot_msgs::WheelState::RIGHT], 400);
  EXPECT_EQ(ws[1].delta_ticks[0], 10);
  EXPECT_EQ(ws[1].delta_ticks[1], 20);
  EXPECT_FLOAT_EQ(ws[1].delta_time, 0.01f);
  EXPECT_NEAR(ws[1].velocity[0], 2.0 * M_PI * 10 / (3744 * 0.01), 1e-5);
  EXPECT_NEAR(ws[1].velocity[1], 2.0 * M_PI * 20 / (3744 * 0.01), 1e-5);
  EXPECT_EQ(ws[1].pwm[0], 0.0f);
  EXPECT_EQ(ws[1].command_velocity[1], 0.0f);

  // GROUND_TRUTH_POSE -> /ground_truth/odom (map), not aligned by default
  const auto gt = readTopic<nav_msgs::Odometry>(bag, "/ground_truth/odom");
  ASSERT_EQ(gt.size(), 2u);
  EXPECT_EQ(gt[0].header.stamp, at(kT0 + 5000));
  EXPECT_EQ(gt[0].header.frame_id, "map");
  EXPECT_EQ(gt[0].child_frame_id, "base_link");
  EXPECT_NEAR(gt[0].pose.pose.position.x, 5.0, 1e-6);
  EXPECT_NEAR(gt[1].pose.pose.position.x, 5.1, 1e-6);
  EXPECT_NEAR(mbot_common::yawFromQuaternion(gt[0].pose.pose.orientation), 2.0, 1e-6);
  EXPECT_FALSE(s.ground_truth_aligned);

  // SLAM_POSE -> /slam_pose (map)
  const auto slam = readTopic<geometry_msgs::PoseStamped>(bag, "/slam_pose");
  ASSERT_EQ(slam.size(), 1u);
  EXPECT_EQ(slam[0].header.stamp, at(kT0 + 500000));
  EXPECT_EQ(slam[0].header.frame_id, "map");
  EXPECT_NEAR(slam[0].pose.position.y, 2.1, 1e-6);
  EXPECT_NEAR(mbot_common::yawFromQuaternion(slam[0].pose.orientation), -0.4, 1e-6);

  // Per-channel statistics.
  EXPECT_EQ(s.channels.at("LIDAR").written, 3u);
  EXPECT_EQ(s.channels.at("MBOT_VEL").written, 3u);  // used as the odometry's twist
  EXPECT_EQ(s.channels.at("MBOT_ODOMETRY").topic, "/odom");
  EXPECT_EQ(s.channels.at("MBOT_ODOMETRY").first_offset_us, -kRecvDelay);
  EXPECT_TRUE(s.skippedChannels().empty());
  EXPECT_EQ(s.written(), 3u + 3u + 2u + 2u + 2u + 1u);  // MBOT_VEL is no topic

  // The workspace's bag reader takes the bag as it is.
  mbot_common::BagReadOptions ro;
  ro.bag = bag;
  ro.gt_topic = "/ground_truth/odom";
  const mbot_common::BagData d = mbot_common::readBag(ro);
  EXPECT_EQ(d.scans.size(), 3u);
  EXPECT_EQ(d.laser_frame, "laser");
  EXPECT_EQ(d.odom_messages, 3u);
  EXPECT_EQ(d.truth_messages, 2u);
  EXPECT_NEAR(d.scans[0].time_increment, 1e-3, 1e-9);
}

TEST_F(LcmToBag, AlignGroundTruthAndLogStamps) {
  const std::string log = tmp("align.log"), bag = tmp("align.bag");
  {
    LogWriter w(log);
    w.put("GROUND_TRUTH_POSE", kT0 + 100, pose(kT0, 5.0f, -1.0f, 2.0f));  // before the first odometry
    w.put("MBOT_ODOMETRY", kT0 + 1100, pose(kT0 + 1000, 1.0f, 2.0f, 0.5f));
    w.put("GROUND_TRUTH_POSE", kT0 + 2100, pose(kT0 + 2000, 5.0f + 0.3f * std::cos(2.0f), -1.0f + 0.3f * std::sin(2.0f), 2.1f));
    w.put("MBOT_ODOMETRY", kT0 + 3100, pose(kT0 + 3000, 1.2f, 2.0f, 0.5f));
  }
  LcmImportOptions o;
  o.align_ground_truth = true;
  o.stamps = StampSource::kLog;
  const ImportStats s = convertLcmLog(log, bag, o);
  EXPECT_TRUE(s.ground_truth_aligned);
  const auto gt = readTopic<nav_msgs::Odometry>(bag, "/ground_truth/odom");
  ASSERT_EQ(gt.size(), 2u);
  EXPECT_NEAR(gt[0].pose.pose.position.x, 1.0, 1e-5);  // the first odometry pose
  EXPECT_NEAR(gt[0].pose.pose.position.y, 2.0, 1e-5);
  EXPECT_NEAR(mbot_common::yawFromQuaternion(gt[0].pose.pose.orientation), 0.5, 1e-5);
  // 0.3 m straight ahead of the first pose, turned by 0.1 rad.
  EXPECT_NEAR(gt[1].pose.pose.position.x, 1.0 + 0.3 * std::cos(0.5), 1e-5);
  EXPECT_NEAR(gt[1].pose.pose.position.y, 2.0 + 0.3 * std::sin(0.5), 1e-5);
  EXPECT_NEAR(mbot_common::yawFromQuaternion(gt[1].pose.pose.orientation), 0.6, 1e-5);
  // --stamps log: the logger's receive time.
  EXPECT_EQ(gt[0].header.stamp, at(kT0 + 100));
  const auto odom = readTopic<nav_msgs::Odometry>(bag, "/odom");
  ASSERT_EQ(odom.size(), 2u);
  EXPECT_EQ(odom[1].header.stamp, at(kT0 + 3100));
  EXPECT_EQ(readTopic<tf2_msgs::TFMessage>(bag, "/tf")[1].transforms[0].header.stamp, at(kT0 + 3100));

  // Without any odometry the ground truth stays as it is, with a note.
  const std::string log2 = tmp("align_no_odom.log");
  {
    LogWriter w(log2);
    w.put("GROUND_TRUTH_POSE", kT0 + 100, pose(kT0, 5.0f, -1.0f, 2.0f));
  }
  const ImportStats s2 = convertLcmLog(log2, bag, o);
  EXPECT_FALSE(s2.ground_truth_aligned);
  EXPECT_TRUE(hasWarning(s2, "no valid MBOT_ODOMETRY pose; ground truth is not aligned"));
  EXPECT_NEAR(readTopic<nav_msgs::Odometry>(bag, "/ground_truth/odom")[0].pose.pose.position.x, 5.0, 1e-6);
}

TEST_F(LcmToBag, ScanStampFromTheFirstBeam) {
  const std::string log = tmp("first_beam.log"), bag = tmp("first_beam.bag");
  {
    LogWriter w(log);
    w.put("LIDAR", kT0 + kRecvDelay, scan(kT0));
  }
  LcmImportOptions o;
  o.scan_stamp = ScanStamp::kFirstBeam;
  convertLcmLog(log, bag, o);
  const auto scans = readTopic<sensor_msgs::LaserScan>(bag, "/scan");
  ASSERT_EQ(scans.size(), 1u);
  EXPECT_EQ(scans[0].header.stamp, at(kT0 + 100));
}

TEST_F(LcmToBag, BadValuesAreDroppedNotWritten) {
  const std::string log = tmp("bad_values.log"), bag = tmp("bad_values.bag");
  {
    LogWriter w(log);
    w.put("MBOT_ODOMETRY", kT0 + 100, pose(kT0, kNaN, 0.0f, 0.0f));
    w.put("MBOT_ODOMETRY", kT0 + 200, pose(0, 1.0f, 0.0f, 0.0f));  // no stamp
    w.put("MBOT_ODOMETRY", kT0 + 300, pose(kT0 + 300, 1.0f, 0.0f, 0.0f));
    mbot_lcm_msgs::mbot_imu_t m = imu(kT0 + 400, true);
    m.accel[1] = kInf;
    w.put("MBOT_IMU", kT0 + 400, m);
    mbot_lcm_msgs::lidar_t l = scan(kT0 + 500);
    l.thetas[2] = kNaN;
    w.put("LIDAR", kT0 + 500, l);
  }
  const ImportStats s = convertLcmLog(log, bag, LcmImportOptions());
  EXPECT_EQ(exitCodeFor(s), kExitOk);
  EXPECT_EQ(s.channels.at("MBOT_ODOMETRY").dropped, 2u);
  EXPECT_EQ(s.channels.at("MBOT_ODOMETRY").written, 1u);
  EXPECT_EQ(s.channels.at("MBOT_IMU").dropped, 1u);
  EXPECT_EQ(s.channels.at("LIDAR").dropped, 1u);
  EXPECT_EQ(readTopic<nav_msgs::Odometry>(bag, "/odom").size(), 1u);
  EXPECT_TRUE(readTopic<sensor_msgs::Imu>(bag, "/imu").empty());
  EXPECT_TRUE(hasWarning(s, "MBOT_ODOMETRY: 2 of 3 messages dropped (first: event 0: non-finite pose)"));
  EXPECT_TRUE(hasWarning(s, "LIDAR: 1 of 1 messages dropped (first: event 4: beam 2 has a non-finite angle)"));
}

TEST_F(LcmToBag, TruncatedLogConvertsTheEventsBeforeTheCut) {
  const std::string log = tmp("truncated.log"), bag = tmp("truncated.bag");
  const GoodLog g = writeGoodLogFile(log);
  const std::vector<int64_t>& starts = g.starts;
  const size_t n = g.events;
  const std::string full = readFile(log);
  // Cut in the middle of the last event's data, within its header, within its sync word.
  for (const int64_t cut : {static_cast<int64_t>(full.size()) - 5, starts.back() + 10, starts.back() + 2}) {
    writeFile(log, full.substr(0, cut));
    const ImportStats s = convertLcmLog(log, bag, LcmImportOptions());
    EXPECT_EQ(s.events, n - 1) << cut;
    ASSERT_EQ(s.damage.size(), 1u) << cut;
    EXPECT_EQ(s.damage[0].kind, LogDamage::kTruncatedTail);
    EXPECT_EQ(s.damage[0].offset, starts.back());
    EXPECT_EQ(s.damage[0].bytes, cut - starts.back());
    EXPECT_EQ(s.damage[0].events_before, n - 1);
    EXPECT_TRUE(s.truncated());
    EXPECT_EQ(exitCodeFor(s), kExitOk);
    EXPECT_TRUE(hasWarning(s, "truncated: stopped at byte " + std::to_string(starts.back()) + " of " +
                                  std::to_string(cut) + " after " + std::to_string(n - 1) + " valid events"));
    // The last event was the SLAM pose: everything else is in the bag.
    EXPECT_EQ(readTopic<sensor_msgs::LaserScan>(bag, "/scan").size(), 3u);
    EXPECT_EQ(readTopic<nav_msgs::Odometry>(bag, "/odom").size(), 3u);
    EXPECT_TRUE(readTopic<geometry_msgs::PoseStamped>(bag, "/slam_pose").empty());
  }
}

TEST_F(LcmToBag, GarbageIsSkippedAndReported) {
  const std::string log = tmp("garbage.log"), bag = tmp("garbage.bag");
  const GoodLog g = writeGoodLogFile(log);
  const std::vector<int64_t>& starts = g.starts;
  const std::vector<std::string>& channels = g.channels;
  const size_t n = g.events;
  const std::string full = readFile(log);
  const std::string garbage(37, '\x5a');
  // Before the first event: skipped, no event lost.
  writeFile(log, garbage + full);
  ImportStats s = convertLcmLog(log, bag, LcmImportOptions());
  EXPECT_EQ(s.events, n);
  ASSERT_EQ(s.damage.size(), 1u);
  EXPECT_EQ(s.damage[0].kind, LogDamage::kGarbage);
  EXPECT_EQ(s.damage[0].offset, 0);
  EXPECT_EQ(s.damage[0].bytes, 37);
  EXPECT_EQ(s.damage[0].events_before, 0u);
  EXPECT_EQ(exitCodeFor(s), kExitPartial);
  EXPECT_TRUE(hasWarning(s, "37 bytes of garbage at byte 0 (after 0 valid events)"));
  // Between events 4 and 5: lcm::LogFile refuses event 4, which is not followed by a sync word;
  // the rest is converted.
  ASSERT_EQ(channels[4], "MBOT_ENCODERS");
  writeFile(log, full.substr(0, starts[5]) + garbage + full.substr(starts[5]));
  s = convertLcmLog(log, bag, LcmImportOptions());
  EXPECT_EQ(s.events, n - 1);
  ASSERT_EQ(s.damage.size(), 1u);
  EXPECT_EQ(s.damage[0].kind, LogDamage::kUnreadable);
  EXPECT_EQ(s.damage[0].offset, starts[4]);
  EXPECT_EQ(s.damage[0].bytes, starts[5] + 37 - starts[4]);
  EXPECT_EQ(s.damage[0].events_before, 4u);
  EXPECT_EQ(exitCodeFor(s), kExitPartial);
  EXPECT_TRUE(hasWarning(s, std::to_string(starts[5] + 37 - starts[4]) + " bytes from byte " + std::to_string(starts[4]) +
                                " (after 4 valid events) hold no readable event"));
  EXPECT_EQ(readTopic<mbot_msgs::WheelState>(bag, "/wheel_state").size(), 1u);  // the lost event
  EXPECT_EQ(readTopic<nav_msgs::Odometry>(bag, "/odom").size(), 3u);
  EXPECT_EQ(readTopic<nav_msgs::Odometry>(bag, "/ground_truth/odom").size(), 2u);
}

TEST_F(LcmToBag, BadEventHeaderIsSkippedToTheNextEvent) {
  const std::string log = tmp("bad_header.log"), bag = tmp("bad_header.bag");
  const GoodLog g = writeGoodLogFile(log);
  const std::vector<int64_t>& starts = g.starts;
  const std::vector<std::string>& channels = g.channels;
  const size_t n = g.events;
  ASSERT_EQ(channels[2], "MBOT_ODOMETRY");
  std::string bytes = readFile(log);
  // The channel length of event 2 (after sync, event number and timestamp) becomes 5000 (> 999).
  const size_t len_at = static_cast<size_t>(starts[2]) + 4 + 8 + 8;
  bytes[len_at] = 0;
  bytes[len_at + 1] = 0;
  bytes[len_at + 2] = static_cast<char>(0x13);
  bytes[len_at + 3] = static_cast<char>(0x88);
  writeFile(log, bytes);
  const ImportStats s = convertLcmLog(log, bag, LcmImportOptions());
  EXPECT_EQ(s.events, n - 1);
  ASSERT_EQ(s.damage.size(), 1u);
  EXPECT_EQ(s.damage[0].kind, LogDamage::kUnreadable);
  EXPECT_EQ(s.damage[0].offset, starts[2]);
  EXPECT_EQ(s.damage[0].bytes, starts[3] - starts[2]);
  EXPECT_EQ(s.damage[0].events_before, 2u);
  EXPECT_EQ(exitCodeFor(s), kExitPartial);
  EXPECT_TRUE(hasWarning(s, std::to_string(starts[3] - starts[2]) + " bytes from byte " + std::to_string(starts[2]) +
                                " (after 2 valid events) hold no readable event"));
  EXPECT_EQ(readTopic<nav_msgs::Odometry>(bag, "/odom").size(), 2u);  // the first odometry is lost
  EXPECT_EQ(readTopic<sensor_msgs::LaserScan>(bag, "/scan").size(), 3u);
}

TEST_F(LcmToBag, BadPayloadIsUndecodable) {
  const std::string log = tmp("bad_payload.log"), bag = tmp("bad_payload.bag");
  {
    LogWriter w(log);
    w.put("MBOT_ODOMETRY", kT0 + 100, pose(kT0, 1.0f, 2.0f, 0.5f));
    // Another type on the channel (its fingerprint differs), and a pose with a byte too many.
    w.put("MBOT_ODOMETRY", kT0 + 200, encoders(kT0 + 200, 1));
    mbot_lcm_msgs::pose2D_t p = pose(kT0 + 300, 1.0f, 2.0f, 0.5f);
    std::vector<uint8_t> buf(p.getEncodedSize() + 1);
    p.encode(buf.data(), 0, static_cast<int>(buf.size()));
    w.putRaw("MBOT_ODOMETRY", kT0 + 300, buf);
    // A scan whose beam count is negative.
    mbot_lcm_msgs::lidar_t l = scan(kT0 + 400);
    std::vector<uint8_t> lb(l.getEncodedSize());
    l.encode(lb.data(), 0, static_cast<int>(lb.size()));
    lb[8 + 8] = static_cast<uint8_t>(0xff);  // after the fingerprint and utime: num_ranges < 0
    w.putRaw("LIDAR", kT0 + 400, lb);
    w.put("MBOT_ODOMETRY", kT0 + 500, pose(kT0 + 500, 1.1f, 2.0f, 0.5f));
  }
  const ImportStats s = convertLcmLog(log, bag, LcmImportOptions());
  EXPECT_EQ(s.events, 5u);
  EXPECT_EQ(s.channels.at("MBOT_ODOMETRY").undecodable, 2u);
  EXPECT_EQ(s.channels.at("MBOT_ODOMETRY").written, 2u);
  EXPECT_EQ(s.channels.at("LIDAR").undecodable, 1u);
  EXPECT_EQ(exitCodeFor(s), kExitPartial);
  EXPECT_TRUE(hasWarning(s, "MBOT_ODOMETRY: 2 of 4 events are not a valid pose2D_t, skipped (first: event 1: not a "
                            "pose2D_t (another type's fingerprint"));
  EXPECT_EQ(readTopic<nav_msgs::Odometry>(bag, "/odom").size(), 2u);
}

TEST_F(LcmToBag, UnknownChannelsAreListedAndSkipped) {
  const std::string log = tmp("unknown.log"), bag = tmp("unknown.bag");
  {
    LogWriter w(log);
    w.put("MBOT_TIMESYNC", kT0 + 50, pose(kT0, 0.0f, 0.0f, 0.0f));
    w.put("MBOT_ODOMETRY", kT0 + 100, pose(kT0 + 100, 1.0f, 2.0f, 0.5f));
    w.putRaw("SOME_OTHER_ROBOT", kT0 + 150, {1, 2, 3});
    w.put("MBOT_TIMESYNC", kT0 + 200, pose(kT0, 0.0f, 0.0f, 0.0f));
    w.put("MBOT_VEL_CMD", kT0 + 250, pose(kT0, 0.0f, 0.0f, 0.0f));
  }
  const ImportStats s = convertLcmLog(log, bag, LcmImportOptions());
  EXPECT_EQ(s.events, 5u);
  EXPECT_EQ(s.skippedChannels(),
            (std::map<std::string, size_t>{{"MBOT_TIMESYNC", 2}, {"MBOT_VEL_CMD", 1}, {"SOME_OTHER_ROBOT", 1}}));
  EXPECT_EQ(exitCodeFor(s), kExitOk);
  EXPECT_TRUE(hasWarning(s, "3 channel(s) not converted, skipped: MBOT_TIMESYNC (2 events) MBOT_VEL_CMD (1 events) "
                            "SOME_OTHER_ROBOT (1 events)"));
  EXPECT_NE(formatSummary(s).find("skipped channels (not converted): MBOT_TIMESYNC (2) MBOT_VEL_CMD (1) SOME_OTHER_ROBOT (1)"),
            std::string::npos);
  EXPECT_EQ(bagTopics(bag), (std::set<std::string>{"/odom", "/tf"}));
}

TEST_F(LcmToBag, EmptyMissingAndForeignFilesAreClearErrors) {
  const std::string bag = tmp("none.bag");
  auto error = [&](const std::string& in) {
    std::remove(bag.c_str());
    try {
      convertLcmLog(in, bag, LcmImportOptions());
    } catch (const LcmImportError& e) {
      EXPECT_FALSE(exists(bag)) << "a bag was left behind for " << in;
      return std::string(e.what());
    }
    return std::string("no error");
  };
  const std::string empty = tmp("empty.log"), text = tmp("text.log");
  writeFile(empty, "");
  writeFile(text, "this is not an LCM log\n");
  EXPECT_NE(error(tmp("missing.log")).find("cannot open " + tmp("missing.log") + ": No such file"), std::string::npos);
  EXPECT_NE(error(empty).find("is empty"), std::string::npos) << error(empty);
  EXPECT_NE(error(text).find("holds no valid LCM event (23 bytes"), std::string::npos) << error(text);
  EXPECT_NE(error(::testing::TempDir()).find("is a directory"), std::string::npos);
  // The output is the input: refused before anything is written.
  const std::string same = tmp("same.log");
  {
    LogWriter w(same);
    w.put("MBOT_ODOMETRY", kT0 + 100, pose(kT0 + 100, 1.0f, 2.0f, 0.5f));
  }
  const std::string before = readFile(same);
  try {
    convertLcmLog(same, same, LcmImportOptions());
    ADD_FAILURE() << "no error";
  } catch (const LcmImportError& e) {
    EXPECT_NE(std::string(e.what()).find("is the input log itself"), std::string::npos) << e.what();
  }
  EXPECT_EQ(readFile(same), before);
  // An unwritable bag.
  const std::string log = tmp("for_unwritable.log");
  {
    LogWriter w(log);
    w.put("MBOT_ODOMETRY", kT0 + 100, pose(kT0 + 100, 1.0f, 2.0f, 0.5f));
  }
  try {
    convertLcmLog(log, "/nonexistent_dir/out.bag", LcmImportOptions());
    ADD_FAILURE() << "no error";
  } catch (const LcmImportError& e) {
    EXPECT_NE(std::string(e.what()).find("cannot write /nonexistent_dir/out.bag"), std::string::npos) << e.what();
  }
}

TEST_F(LcmToBag, ProgressIsReportedToTheEnd) {
  const std::string log = tmp("progress.log"), bag = tmp("progress.bag");
  {
    LogWriter w(log);
    for (int i = 0; i < 1000; ++i) w.put("MBOT_ODOMETRY", kT0 + 1000 * i, pose(kT0 + 1000 * i, 0.001f * i, 0.0f, 0.0f));
  }
  std::vector<ImportProgress> calls;
  convertLcmLog(log, bag, LcmImportOptions(), [&calls](const ImportProgress& p) { calls.push_back(p); });
  ASSERT_GE(calls.size(), 4u);  // every 256 events and at the end
  for (size_t i = 1; i < calls.size(); ++i) EXPECT_GE(calls[i].bytes, calls[i - 1].bytes);
  EXPECT_EQ(calls.front().events, 256u);
  EXPECT_EQ(calls.back().events, 1000u);
  EXPECT_EQ(calls.back().bytes, calls.back().file_size);
}

TEST_F(LcmToBag, DefaultEncoderPolaritiesAreTheStockRobotCalibration) {
  mbot_firmware_bridge::RobotCalibration cal;
  mbot_common::readParamsFile(CALIBRATION_ROBOT_YAML, &cal,
                              [](mbot_common::YamlParams& get, mbot_firmware_bridge::RobotCalibration* c, std::string* why) {
                                return mbot_firmware_bridge::readCalibration(get, c, why);
                              });
  const LcmImportOptions o;
  for (int i = 0; i < 2; ++i) EXPECT_EQ(o.calibration[i].encoder_polarity, cal[i].encoder_polarity) << i;
}

TEST_F(LcmToBag, ExecutableExitCodesAndMessages) {
  const std::string log = tmp("exe.log"), bag = tmp("exe.bag");
  std::vector<int64_t> starts;
  {
    LogWriter w(log);
    writeGoodLog(w);
    w.put("MBOT_TIMESYNC", kT0 + 600000, pose(kT0, 0.0f, 0.0f, 0.0f));
    starts = w.starts();
  }
  ToolRun r = runTool(log + " " + bag + " --align-ground-truth --progress");
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("17 events read, 13 messages written (+3 on /tf)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("skipped channels (not converted): MBOT_TIMESYNC (1)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("ground truth aligned"), std::string::npos) << r.out;
  EXPECT_EQ(count(r.err, "unevenly spaced"), 1u) << r.err;  // the warning comes once, with counts
  EXPECT_NE(r.err.find("warning: LIDAR: 2 of 3 scans"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("100%"), std::string::npos) << r.err;  // --progress
  EXPECT_NEAR(readTopic<nav_msgs::Odometry>(bag, "/ground_truth/odom")[0].pose.pose.position.x, 1.0, 1e-5);

  // Truncated tail: 0 with a warning.
  const std::string full = readFile(log);
  const std::string cut = tmp("exe_cut.log");
  writeFile(cut, full.substr(0, full.size() - 3));
  r = runTool(cut + " " + bag);
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("warning: the log is truncated: stopped at byte " + std::to_string(starts.back())),
            std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("100%"), std::string::npos) << r.err;  // a short log has no progress bar

  // Damage inside: 3.
  const std::string damaged = tmp("exe_damaged.log");
  writeFile(damaged, full.substr(0, starts[4]) + "garbage" + full.substr(starts[4]));
  r = runTool(damaged + " " + bag);
  EXPECT_EQ(r.code, 3) << r.err;
  EXPECT_NE(r.err.find("warning: the log is damaged: " + std::to_string(starts[4] + 7 - starts[3]) + " bytes from byte " +
                       std::to_string(starts[3])),
            std::string::npos) << r.err;

  // Nothing to convert: 1, no bag.
  std::remove(bag.c_str());
  r = runTool(tmp("exe_missing.log") + " " + bag);
  EXPECT_EQ(r.code, 1);
  EXPECT_NE(r.err.find("lcm_to_bag: error: cannot open"), std::string::npos) << r.err;
  EXPECT_FALSE(exists(bag));

  // Bad command lines: 2 with the usage.
  for (const std::string& args : {std::string(""), log, log + " " + bag + " --stamps wall", log + " " + bag + " --frobnicate",
                                  log + " " + bag + " --uneven-tolerance 2", log + " " + bag + " --calibration /nonexistent.yaml"}) {
    r = runTool(args);
    EXPECT_EQ(r.code, 2) << args << ": " << r.err;
    EXPECT_NE(r.err.find("usage: lcm_to_bag IN.log OUT.bag"), std::string::npos) << args;
  }
  r = runTool("--help");
  EXPECT_EQ(r.code, 0);
  EXPECT_NE(r.out.find("usage:"), std::string::npos);

  // A calibration file with UMBmark's kinematic keys (odometry's) converts like any other; a
  // bad kinematic value is still a bad command line.
  const std::string kin = tmp("exe_umbmark_calibration.yaml");
  writeFile(kin, "encoder_polarity: [1, -1]\nwheel_radius: [0.0418, 0.0420]\ntrack: 0.172\n");
  r = runTool(log + " " + bag + " --calibration " + kin);
  EXPECT_EQ(r.code, 0) << r.err;
  writeFile(kin, "wheel_radius: [0.0418, 0.0420]\ntrack: -1.0\n");
  r = runTool(log + " " + bag + " --calibration " + kin);
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("track"), std::string::npos) << r.err;
}

// Test helper: writes an MBot LCM log (lcm::LogFile, the lcm-gen types) from one of the
// project's simulator bags, as the robot's own LCM programs would have logged the drive:
// LIDAR (per-beam angles and times), MBOT_ODOMETRY (from `odom`), GROUND_TRUTH_POSE (from
// `ground_truth/odom`), MBOT_IMU (from `imu`, when the bag has it). Times are shifted by
// --offset seconds (the simulator's clock starts at 0; an LCM utime is since the epoch).
// test/test_replay_lcm_log.py converts the log back with lcm_to_bag and replays it through
// replay.launch: the course-log path end to end.
//
//   bag_to_lcm_for_test IN.bag OUT.log [--offset S]
#include <lcm/lcm-cpp.hpp>
#include <mbot_lcm_msgs/lidar_t.hpp>
#include <mbot_lcm_msgs/mbot_imu_t.hpp>
#include <mbot_lcm_msgs/pose2D_t.hpp>
#include <nav_msgs/Odometry.h>
#include <rosbag/bag.h>
#include <rosbag/view.h>
#include <sensor_msgs/Imu.h>
#include <sensor_msgs/LaserScan.h>

#include <cmath>
#include <cstdio>
#include <iostream>
#include <string>
#include <vector>

#include "mbot_common/ros/msg_conversion.h"

namespace {

int64_t utime(const ros::Time& t, double offset) { return static_cast<int64_t>(std::llround((t.toSec() + offset) * 1e6)); }

template <class T>
bool put(lcm::LogFile* log, const std::string& channel, int64_t when, const T& msg) {
  std::vector<uint8_t> buf(msg.getEncodedSize());
  if (msg.encode(buf.data(), 0, static_cast<int>(buf.size())) != static_cast<int>(buf.size())) return false;
  lcm::LogEvent ev;
  ev.eventnum = 0;
  ev.timestamp = when;
  ev.channel = channel;
  ev.datalen = static_cast<int32_t>(buf.size());
  ev.data = buf.data();
  return log->writeEvent(&ev) == 0;
}

mbot_lcm_msgs::pose2D_t pose2D(const nav_msgs::Odometry& m, double offset) {
  const mbot_common::Pose2D p = mbot_common::poseFromRos(m.pose.pose);
  mbot_lcm_msgs::pose2D_t out;
  out.utime = utime(m.header.stamp, offset);
  out.x = static_cast<float>(p.x);
  out.y = static_cast<float>(p.y);
  out.theta = static_cast<float>(p.theta);
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3 && !(argc == 5 && std::string(argv[3]) == "--offset")) {
    std::cerr << "usage: bag_to_lcm_for_test IN.bag OUT.log [--offset S]\n";
    return 2;
  }
  const double offset = argc == 5 ? std::stod(argv[4]) : 1.0e9;
  try {
    rosbag::Bag bag(argv[1], rosbag::bagmode::Read);
    lcm::LogFile log(argv[2], "w");
    if (!log.good()) {
      std::cerr << "bag_to_lcm_for_test: cannot write " << argv[2] << "\n";
      return 1;
    }
    size_t scans = 0, odom = 0, truth = 0, imu = 0;
    rosbag::View view(bag, rosbag::TopicQuery(std::vector<std::string>{"/scan", "/odom", "/ground_truth/odom", "/imu"}));
    for (const rosbag::MessageInstance& m : view) {
      const int64_t when = utime(m.getTime(), offset);
      bool ok = true;
      if (auto s = m.instantiate<sensor_msgs::LaserScan>()) {
        mbot_lcm_msgs::lidar_t l;
        l.utime = utime(s->header.stamp, offset);
        l.num_ranges = static_cast<int32_t>(s->ranges.size());
        for (size_t i = 0; i < s->ranges.size(); ++i) {
          double a = std::fmod(s->angle_min + static_cast<double>(i) * s->angle_increment, 2.0 * M_PI);
          if (a < 0.0) a += 2.0 * M_PI;
          const float r = s->ranges[i];
          l.ranges.push_back(std::isfinite(r) && r >= s->range_min && r <= s->range_max ? r : 0.0f);  // the driver's 0: no return
          l.thetas.push_back(static_cast<float>(a));
          l.times.push_back(l.utime + std::llround(static_cast<double>(i) * s->time_increment * 1e6));
          l.intensities.push_back(i < s->intensities.size() ? s->intensities[i] : 0.0f);
        }
        ok = put(&log, "LIDAR", when, l);
        ++scans;
      } else if (auto o = m.instantiate<nav_msgs::Odometry>()) {
        const bool gt = m.getTopic() == "/ground_truth/odom";
        ok = put(&log, gt ? "GROUND_TRUTH_POSE" : "MBOT_ODOMETRY", when, pose2D(*o, offset));
        ++(gt ? truth : odom);
      } else if (auto g = m.instantiate<sensor_msgs::Imu>()) {
        mbot_lcm_msgs::mbot_imu_t u{};
        u.utime = utime(g->header.stamp, offset);
        u.gyro[0] = static_cast<float>(g->angular_velocity.x);
        u.gyro[1] = static_cast<float>(g->angular_velocity.y);
        u.gyro[2] = static_cast<float>(g->angular_velocity.z);
        u.accel[0] = static_cast<float>(g->linear_acceleration.x);
        u.accel[1] = static_cast<float>(g->linear_acceleration.y);
        u.accel[2] = static_cast<float>(g->linear_acceleration.z);
        u.temp = 25.0f;
        ok = put(&log, "MBOT_IMU", when, u);
        ++imu;
      }
      if (!ok) {
        std::cerr << "bag_to_lcm_for_test: cannot encode or write an event\n";
        return 1;
      }
    }
    std::cout << "bag_to_lcm_for_test: " << scans << " LIDAR, " << odom << " MBOT_ODOMETRY, " << truth
              << " GROUND_TRUTH_POSE, " << imu << " MBOT_IMU events\n";
  } catch (const std::exception& e) {
    std::cerr << "bag_to_lcm_for_test: " << e.what() << "\n";
    return 1;
  }
  return 0;
}

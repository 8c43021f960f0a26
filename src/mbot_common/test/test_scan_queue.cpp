#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "mbot_common/ros/scan_queue.h"

using namespace mbot_common;

namespace {
sensor_msgs::LaserScan::ConstPtr scanAt(double stamp, size_t beams = 360, double sweep = 0.1) {
  sensor_msgs::LaserScan::Ptr s(new sensor_msgs::LaserScan);
  s->header.stamp = ros::Time(stamp);
  s->angle_min = 0.0f;
  s->angle_increment = static_cast<float>(2.0 * M_PI / beams);
  s->time_increment = beams > 1 ? static_cast<float>(sweep / (beams - 1)) : 0.0f;
  s->range_min = 0.1f;
  s->range_max = 12.0f;
  s->ranges.assign(beams, 1.0f);
  return s;
}

// A pose source that knows the robot (x = t) up to `known_until`.
struct FakeOdometry {
  double known_until = 0.0;
  int give_up_calls = 0;
  ScanQueue::PoseAt source() {
    return [this](const ros::Time& t, bool give_up, Pose2D* p) {
      if (give_up) ++give_up_calls;
      if (t.toSec() > known_until + 1e-9) return false;
      *p = {t.toSec(), 0.0, 0.0};
      return true;
    };
  }
};
}  // namespace

TEST(ScanQueue, LastBeamStampAndUnusableScans) {
  EXPECT_NEAR(lastBeamStamp(*scanAt(5.0, 360, 0.1)).toSec(), 5.1, 1e-6);
  EXPECT_NEAR(lastBeamStamp(*scanAt(5.0, 1, 0.1)).toSec(), 5.0, 1e-9);
  sensor_msgs::LaserScan s = *scanAt(5.0);
  s.time_increment = -0.001f;
  EXPECT_NEAR(lastBeamStamp(s).toSec(), 5.0, 1e-9);  // negative: no sweep
  EXPECT_EQ(unusableScanReason(*scanAt(5.0)), nullptr);
  s = *scanAt(5.0);
  s.ranges.clear();
  EXPECT_NE(unusableScanReason(s), nullptr);
  s = *scanAt(5.0);
  s.angle_increment = std::numeric_limits<float>::quiet_NaN();
  EXPECT_NE(unusableScanReason(s), nullptr);
  s = *scanAt(5.0);
  s.range_max = 0.0f;
  EXPECT_NE(unusableScanReason(s), nullptr);
}

TEST(ScanQueue, WaitsForTheLastBeamThenUsesScansInOrder) {
  ros::Time::init();
  ScanQueue q("test", 20, 0.5);
  FakeOdometry odo;
  std::vector<double> used;
  const ScanQueue::Use use = [&](const sensor_msgs::LaserScan& s, const Pose2D& a, const Pose2D& b) {
    used.push_back(s.header.stamp.toSec());
    EXPECT_NEAR(a.x, s.header.stamp.toSec(), 1e-6);  // the pose at the first beam ...
    EXPECT_NEAR(b.x, s.header.stamp.toSec() + 0.1, 1e-6);  // ... and at the last
  };
  q.push(scanAt(1.0));
  q.push(scanAt(1.1));
  odo.known_until = 1.05;  // covers the first scan's first beam only
  q.process(ros::Time(1.15), odo.source(), use);
  EXPECT_TRUE(used.empty());
  EXPECT_EQ(q.size(), 2u);
  odo.known_until = 1.1001;  // the first scan's last beam (1.1, as float steps)
  q.process(ros::Time(1.2), odo.source(), use);
  ASSERT_EQ(used.size(), 1u);
  EXPECT_DOUBLE_EQ(used[0], 1.0);
  odo.known_until = 1.3;
  q.process(ros::Time(1.3), odo.source(), use);
  ASSERT_EQ(used.size(), 2u);
  EXPECT_DOUBLE_EQ(used[1], 1.1);
  EXPECT_EQ(q.size(), 0u);
  EXPECT_EQ(q.used(), 2u);
  EXPECT_EQ(q.droppedLate(), 0u);
  EXPECT_EQ(odo.give_up_calls, 0);  // never a last try: no warning from the source
}

TEST(ScanQueue, DropsAScanThatWaitedTooLongAndKeepsTheNext) {
  ros::Time::init();
  ScanQueue q("test", 20, 0.5);
  FakeOdometry odo;
  std::vector<double> used;
  const ScanQueue::Use use = [&](const sensor_msgs::LaserScan& s, const Pose2D&, const Pose2D&) {
    used.push_back(s.header.stamp.toSec());
  };
  // The first scan's poses never come (a gap in the odometry), the second's do.
  const ScanQueue::PoseAt gap = [&](const ros::Time& t, bool give_up, Pose2D* p) {
    if (give_up) ++odo.give_up_calls;
    if (t.toSec() < 1.5) return false;
    *p = {t.toSec(), 0.0, 0.0};
    return true;
  };
  q.push(scanAt(1.0));
  q.push(scanAt(1.5));
  q.process(ros::Time(1.5), gap, use);  // 0.4 s after the first scan's last beam: still waits
  EXPECT_TRUE(used.empty());
  EXPECT_EQ(q.size(), 2u);
  q.process(ros::Time(1.65), gap, use);  // 0.55 s: dropped; the second is used
  EXPECT_EQ(q.droppedLate(), 1u);
  ASSERT_EQ(used.size(), 1u);
  EXPECT_DOUBLE_EQ(used[0], 1.5);
  EXPECT_GE(odo.give_up_calls, 1);  // the source was told it is the last try
}

TEST(ScanQueue, FullQueueDropsTheOldest) {
  ros::Time::init();
  ScanQueue q("test", 3, 10.0);
  for (int i = 0; i < 5; ++i) q.push(scanAt(1.0 + 0.1 * i));
  EXPECT_EQ(q.size(), 3u);
  EXPECT_EQ(q.droppedFull(), 2u);
  FakeOdometry odo;
  odo.known_until = 100.0;
  std::vector<double> used;
  q.process(ros::Time(2.0), odo.source(),
            [&](const sensor_msgs::LaserScan& s, const Pose2D&, const Pose2D&) { used.push_back(s.header.stamp.toSec()); });
  ASSERT_EQ(used.size(), 3u);
  EXPECT_NEAR(used[0], 1.2, 1e-6);  // the two oldest went
  q.push(scanAt(3.0));
  q.clear();
  EXPECT_EQ(q.size(), 0u);
}

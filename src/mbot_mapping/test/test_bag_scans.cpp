// The bag tools' adapter over mbot_common::readBag (src/bag_scans.h) on bags the test writes:
// scans with the base poses at their first and last beam from an Odometry topic or from tf, the
// laser's mounting from tf, the counters, and the errors.
#include <gtest/gtest.h>

#include <nav_msgs/Odometry.h>
#include <rosbag/bag.h>
#include <sensor_msgs/LaserScan.h>
#include <tf2_msgs/TFMessage.h>

#include <cmath>
#include <stdexcept>

#include "bag_scans.h"
#include "mbot_common/ros/msg_conversion.h"

using namespace mbot_mapping;
using mbot_common::Pose2D;

namespace {
geometry_msgs::TransformStamped tf(const std::string& parent, const std::string& child, double t, const Pose2D& p) {
  return mbot_common::transformStampedToRos(p, parent, child, ros::Time(t));
}

// 2 s of a robot turning on the spot at 1 rad/s while driving along +x at 0.5 m/s, from
// t = 1 s: poses on /ground_truth/odom and on tf map -> base_link at 50 Hz (tf from t = 1.2 s
// only), scans at 10 Hz with 0.1 s between first and last beam, the laser 0.1 m ahead.
std::string writeBag(const std::string& name, bool with_odom) {
  const std::string path = ::testing::TempDir() + "/" + name;
  rosbag::Bag bag(path, rosbag::bagmode::Write);
  tf2_msgs::TFMessage st;
  st.transforms.push_back(tf("base_link", "laser", 1.0, {0.1, 0.0, 0.0}));
  bag.write("/tf_static", ros::Time(1.0), st);
  for (int i = 0; i <= 100; ++i) {
    const double t = 1.0 + 0.02 * i;
    const Pose2D p{0.5 * (t - 1.0), 0.0, t - 1.0};
    if (with_odom) {
      nav_msgs::Odometry o;
      o.header.stamp = ros::Time(t);
      o.header.frame_id = "map";
      o.pose.pose = mbot_common::poseToRos(p);
      bag.write("/ground_truth/odom", ros::Time(t), o);
    }
    if (t >= 1.2 - 1e-9) {
      tf2_msgs::TFMessage m;
      m.transforms.push_back(tf("map", "base_link", t, p));
      bag.write("/tf", ros::Time(t), m);
    }
    if (i % 5 == 0) {
      sensor_msgs::LaserScan s;
      s.header.stamp = ros::Time(t);
      s.header.frame_id = "laser";
      s.angle_increment = 0.1f;
      s.time_increment = 0.002f;
      s.range_max = 10.0f;
      s.ranges.assign(51, 2.0f);  // beams at t .. t + 0.1 s
      bag.write("/scan", ros::Time(t), s);
    }
  }
  return path;
}
}  // namespace

TEST(BagScans, PosesFromTheTopicAtFirstAndLastBeam) {
  ros::Time::init();
  BagScanOptions o;
  o.bag = writeBag("topic.bag", true);
  double last = -1.0;
  const BagScans d = readBagScans(o, [&](double f) { last = f; });
  EXPECT_DOUBLE_EQ(last, 1.0);
  EXPECT_EQ(d.scans_in_bag, 21u);
  EXPECT_EQ(d.pose_messages, 101u);
  // The last scan's last beam (t = 3.1 s) is beyond the poses (3.0 s) by more than the tolerance.
  ASSERT_EQ(d.scans.size(), 20u);
  EXPECT_EQ(d.scans_without_pose, 1u);
  EXPECT_EQ(d.laser_frame, "laser");
  EXPECT_TRUE(d.laser_from_tf);
  EXPECT_NEAR(d.base_to_laser.x, 0.1, 1e-12);
  EXPECT_NEAR(d.duration, 2.0, 1e-9);
  const ScanWithPoses& s = d.scans[3];  // stamp 1.3 s
  EXPECT_NEAR(s.scan.stamp, 1.3, 1e-9);
  EXPECT_NEAR(s.base_start.x, 0.15, 1e-6);
  EXPECT_NEAR(s.base_start.theta, 0.3, 1e-6);
  EXPECT_NEAR(s.base_end.x, 0.2, 1e-6);
  EXPECT_NEAR(s.base_end.theta, 0.4, 1e-6);
}

TEST(BagScans, PosesFromTf) {
  ros::Time::init();
  BagScanOptions o;
  o.bag = writeBag("tf.bag", false);  // no Odometry at all: tf only
  o.pose_tf_frame = "map";
  const BagScans d = readBagScans(o);
  EXPECT_EQ(d.scans_in_bag, 21u);
  EXPECT_EQ(d.pose_messages, 0u);
  // tf starts at 1.2 s: the scans at 1.0 and 1.1 s have no pose; those at 2.9 and 3.0 s end
  // after the last transform (3.0 s; tf has no tolerance).
  EXPECT_EQ(d.scans_without_pose, 4u);
  ASSERT_EQ(d.scans.size(), 17u);
  EXPECT_NEAR(d.scans.front().scan.stamp, 1.2, 1e-9);
  const ScanWithPoses& s = d.scans[1];  // stamp 1.3 s
  EXPECT_NEAR(s.base_start.x, 0.15, 1e-6);
  EXPECT_NEAR(s.base_end.theta, 0.4, 1e-6);
  o.pose_tf_frame = "/map";  // a leading slash names the same frame
  EXPECT_EQ(readBagScans(o).scans.size(), 17u);
}

TEST(BagScans, ClearErrors) {
  ros::Time::init();
  BagScanOptions o;
  o.bag = ::testing::TempDir() + "/no_such.bag";
  EXPECT_THROW(readBagScans(o), std::runtime_error);
  o.bag = writeBag("no_odom.bag", false);
  try {
    readBagScans(o);  // poses from /ground_truth/odom, which the bag does not have
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/ground_truth/odom"), std::string::npos) << e.what();
  }
  o.scan_topic = "/no_scans";
  o.pose_tf_frame = "map";
  try {
    readBagScans(o);
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/no_scans"), std::string::npos) << e.what();
  }
}

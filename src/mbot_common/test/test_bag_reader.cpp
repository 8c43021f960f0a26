#include <gtest/gtest.h>

#include <nav_msgs/Odometry.h>
#include <rosbag/bag.h>
#include <sensor_msgs/LaserScan.h>
#include <tf2_msgs/TFMessage.h>

#include <cmath>
#include <fstream>

#include "mbot_common/ros/bag_reader.h"
#include "mbot_common/ros/msg_conversion.h"

using namespace mbot_common;

namespace {
geometry_msgs::TransformStamped tf(const std::string& parent, const std::string& child, double t, const Pose2D& p) {
  return transformStampedToRos(p, parent, child, ros::Time(t));
}

// 2 s of a robot driving along +x at 0.5 m/s: odometry on tf at 50 Hz, ground truth 0.1 m
// off in y on /ground_truth/odom, scans at 10 Hz, the laser 0.05 m ahead of base_link.
std::string writeBag(const std::string& name, bool with_tf_odom, bool with_scans) {
  const std::string path = ::testing::TempDir() + "/" + name;
  rosbag::Bag bag(path, rosbag::bagmode::Write);
  tf2_msgs::TFMessage st;
  st.transforms.push_back(tf("base_link", "laser", 1.0, {0.05, 0.0, 0.0}));
  bag.write("/tf_static", ros::Time(1.0), st);
  for (int i = 0; i <= 100; ++i) {
    const double t = 1.0 + 0.02 * i;
    const Pose2D p{0.5 * (t - 1.0), 0.0, 0.0};
    if (with_tf_odom) {
      tf2_msgs::TFMessage m;
      m.transforms.push_back(tf("/odom", "base_link", t, p));
      bag.write("/tf", ros::Time(t), m);
    }
    nav_msgs::Odometry gt;
    gt.header.stamp = ros::Time(t);
    gt.header.frame_id = "map";
    gt.pose.pose = poseToRos({p.x, 0.1, 0.0});
    bag.write("/ground_truth/odom", ros::Time(t), gt);
    if (with_scans && i % 5 == 0) {
      sensor_msgs::LaserScan s;
      s.header.stamp = ros::Time(t);
      s.header.frame_id = "/laser";
      s.angle_increment = 0.1f;
      s.range_max = 10.0f;
      s.ranges.assign(i % 10 == 0 ? 60 : 61, 2.0f);  // beam counts change
      bag.write("/scan", ros::Time(t), s);
    }
  }
  return path;
}
}  // namespace

TEST(BagReader, ScansOdometryFromTfTruthAndLaserOffset) {
  ros::Time::init();
  BagReadOptions o;
  o.bag = writeBag("good.bag", true, true);
  o.gt_topic = "/ground_truth/odom";
  double last_progress = -1.0;
  const BagData d = readBag(o, [&](double f) { last_progress = f; });
  EXPECT_DOUBLE_EQ(last_progress, 1.0);
  ASSERT_EQ(d.scans.size(), 21u);
  EXPECT_EQ(d.scans_in_bag, 21u);
  EXPECT_EQ(d.scans[0].ranges.size(), 60u);
  EXPECT_EQ(d.scans[1].ranges.size(), 61u);
  EXPECT_EQ(d.laser_frame, "laser");
  EXPECT_TRUE(d.laser_from_tf);
  EXPECT_NEAR(d.base_to_laser.x, 0.05, 1e-12);
  EXPECT_EQ(d.odom_source, "tf odom -> base_link");
  EXPECT_EQ(d.odom.size(), 101u);
  Pose2D p;
  ASSERT_TRUE(d.odom.at(1.51, &p));
  EXPECT_NEAR(p.x, 0.255, 1e-9);
  ASSERT_TRUE(d.truth.at(1.51, &p));
  EXPECT_NEAR(p.y, 0.1, 1e-12);
  EXPECT_EQ(d.truth_messages, 101u);
  ASSERT_TRUE(d.tfPose("odom", "laser", 2.0, &p));
  EXPECT_NEAR(p.x, 0.55, 1e-9);
  EXPECT_NEAR(d.duration, 2.0, 1e-9);
}

TEST(BagReader, OdometryTopicWinsOverTf) {
  ros::Time::init();
  BagReadOptions o;
  o.bag = writeBag("topic.bag", true, true);
  o.odom_topic = "/ground_truth/odom";  // any Odometry topic
  const BagData d = readBag(o);
  EXPECT_EQ(d.odom_source, "topic /ground_truth/odom");
  Pose2D p;
  ASSERT_TRUE(d.odom.at(1.5, &p));
  EXPECT_NEAR(p.y, 0.1, 1e-12);
}

TEST(BagReader, ClearErrors) {
  ros::Time::init();
  BagReadOptions o;
  o.bag = ::testing::TempDir() + "/does_not_exist.bag";
  EXPECT_THROW(readBag(o), std::runtime_error);
  o.bag = ::testing::TempDir() + "/corrupt.bag";
  {
    std::ofstream f(o.bag);
    f << "#ROSBAG V2.0\nthis is not a bag";
  }
  EXPECT_THROW(readBag(o), std::runtime_error);
  o.bag = writeBag("noscans.bag", true, false);
  try {
    readBag(o);
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("LaserScan"), std::string::npos) << e.what();
  }
  o.bag = writeBag("noodom.bag", false, true);
  try {
    readBag(o);
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("no odometry"), std::string::npos) << e.what();
  }
  o.require_odom = false;
  EXPECT_NO_THROW(readBag(o));
  o.gt_topic = "/missing_truth";
  EXPECT_THROW(readBag(o), std::runtime_error);
}

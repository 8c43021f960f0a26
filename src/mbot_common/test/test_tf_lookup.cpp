#include <gtest/gtest.h>

#include <cmath>

#include "mbot_common/ros/msg_conversion.h"
#include "mbot_common/ros/tf_lookup.h"

using namespace mbot_common;

namespace {
geometry_msgs::TransformStamped tf(const std::string& parent, const std::string& child, double t, const Pose2D& p) {
  return transformStampedToRos(p, parent, child, ros::Time(t));
}
}  // namespace

TEST(TfPoseLookup, FindsComposedPose) {
  ros::Time::init();
  tf2_ros::Buffer buffer;
  buffer.setTransform(tf("map", "odom", 10.0, {1.0, 0.0, M_PI / 2}), "test");
  buffer.setTransform(tf("odom", "base_link", 10.0, {1.0, 0.0, 0.0}), "test");
  TfPoseLookup lookup(buffer, "test_node");
  const auto r = lookup.lookup("map", "base_link", ros::Time(10.0));
  ASSERT_TRUE(r.ok()) << r.message;
  EXPECT_NEAR(r.pose.x, 1.0, 1e-9);
  EXPECT_NEAR(r.pose.y, 1.0, 1e-9);
  EXPECT_NEAR(r.pose.theta, M_PI / 2, 1e-9);
  EXPECT_DOUBLE_EQ(r.stamp.toSec(), 10.0);
  EXPECT_TRUE(lookup.lookup("map", "base_link", ros::Time(0)).ok());  // latest
}

TEST(TfPoseLookup, TypedFailures) {
  ros::Time::init();
  tf2_ros::Buffer buffer;
  buffer.setTransform(tf("map", "odom", 10.0, {1.0, 0.0, 0.0}), "test");
  TfPoseLookup lookup(buffer, "test_node", 0.0);
  const auto missing = lookup.lookup("map", "base_link", ros::Time(10.0));
  EXPECT_FALSE(missing.ok());
  EXPECT_EQ(missing.error, TfError::kLookup);
  EXPECT_NE(missing.message.find("base_link"), std::string::npos);
  const auto future = lookup.lookup("map", "odom", ros::Time(20.0));
  EXPECT_EQ(future.error, TfError::kLookup);  // extrapolation
  EXPECT_STREQ(tfErrorName(future.error), "Lookup");
}

TEST(TfPoseLookup, LookupThroughUsesEachLinksLatestTransform) {
  ros::Time::init();
  tf2_ros::Buffer buffer;
  // A slow correction (map -> odom at 10 s) over fresh odometry (odom -> base_link up to 12 s).
  buffer.setTransform(tf("map", "odom", 10.0, {1.0, 0.0, M_PI / 2}), "test");
  buffer.setTransform(tf("odom", "base_link", 11.0, {0.5, 0.0, 0.0}), "test");
  buffer.setTransform(tf("odom", "base_link", 12.0, {1.0, 0.0, 0.0}), "test");
  TfPoseLookup lookup(buffer, "test_node", 0.0);
  // tf's own latest common time is the correction's: the odometry of 10 s (extrapolated back).
  const auto plain = lookup.lookup("map", "base_link", ros::Time(0));
  EXPECT_LE(plain.stamp.toSec(), 10.0 + 1e-9);
  ros::Time upper;
  const auto r = lookup.lookupThrough("map", "odom", "base_link", &upper);
  ASSERT_TRUE(r.ok()) << r.message;
  EXPECT_NEAR(r.pose.x, 1.0, 1e-9);  // (1, 0, 90 deg) x (1, 0, 0)
  EXPECT_NEAR(r.pose.y, 1.0, 1e-9);
  EXPECT_NEAR(r.pose.theta, M_PI / 2, 1e-9);
  EXPECT_DOUBLE_EQ(r.stamp.toSec(), 12.0);
  EXPECT_DOUBLE_EQ(upper.toSec(), 10.0);
  const auto missing = lookup.lookupThrough("map", "odom", "laser", nullptr, false);
  EXPECT_EQ(missing.error, TfError::kLookup);
  EXPECT_NE(missing.message.find("laser"), std::string::npos);
}

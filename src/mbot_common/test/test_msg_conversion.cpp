#include <gtest/gtest.h>

#include <cmath>

#include "mbot_common/ros/msg_conversion.h"

using namespace mbot_common;

namespace {
geometry_msgs::Quaternion quat(double x, double y, double z, double w) {
  geometry_msgs::Quaternion q;
  q.x = x;
  q.y = y;
  q.z = z;
  q.w = w;
  return q;
}

nav_msgs::OccupancyGrid grid(int w, int h) {
  nav_msgs::OccupancyGrid m;
  m.info.width = w;
  m.info.height = h;
  m.info.resolution = 0.05f;
  m.info.origin.position.x = -1.0;
  m.info.origin.position.y = 2.0;
  m.info.origin.orientation.w = 1.0;
  m.data.assign(static_cast<size_t>(w) * h, -1);
  return m;
}
}  // namespace

TEST(Quaternion, YawRoundTripAndNormalisation) {
  for (double yaw : {0.0, 0.3, -1.2, 3.0, M_PI}) {
    EXPECT_NEAR(yawFromQuaternion(quaternionFromYaw(yaw)), yaw, 1e-12) << yaw;
  }
  const auto q = quaternionFromYaw(0.7);
  EXPECT_NEAR(yawFromQuaternion(quat(3 * q.x, 3 * q.y, 3 * q.z, 3 * q.w)), 0.7, 1e-12);  // not unit
}

TEST(Quaternion, DegenerateHasNoYaw) {
  EXPECT_TRUE(std::isnan(yawFromQuaternion(quat(0, 0, 0, 0))));
  EXPECT_TRUE(std::isnan(yawFromQuaternion(quat(NAN, 0, 0, 1))));
  EXPECT_TRUE(std::isnan(yawFromQuaternion(quat(0, 0, INFINITY, 1))));
  EXPECT_TRUE(orientationUnset(quat(0, 0, 0, 0)));
  EXPECT_FALSE(orientationUnset(quat(0, 0, 0, 1)));
  geometry_msgs::Pose p;  // default-constructed: all-zero quaternion
  EXPECT_TRUE(std::isnan(poseFromRos(p).theta));
}

TEST(Pose, RoundTripThroughPoseAndTransform) {
  const Pose2D p{1.5, -2.0, 2.5};
  const Pose2D a = poseFromRos(poseToRos(p));
  const Pose2D b = poseFromRos(transformToRos(p));
  EXPECT_DOUBLE_EQ(a.x, 1.5);
  EXPECT_DOUBLE_EQ(b.y, -2.0);
  EXPECT_NEAR(a.theta, 2.5, 1e-12);
  EXPECT_NEAR(b.theta, 2.5, 1e-12);
}

TEST(Pose, TransformStamped) {
  const auto t = transformStampedToRos({1.0, 2.0, 0.5}, "map", "odom", ros::Time(4.0));
  EXPECT_EQ(t.header.frame_id, "map");
  EXPECT_EQ(t.child_frame_id, "odom");
  EXPECT_DOUBLE_EQ(t.header.stamp.toSec(), 4.0);
  EXPECT_NEAR(poseFromRos(t.transform).theta, 0.5, 1e-12);
  EXPECT_DOUBLE_EQ(t.transform.translation.y, 2.0);
}

TEST(Scan, CopiesEveryField) {
  sensor_msgs::LaserScan m;
  m.header.stamp = ros::Time(12.5);
  m.angle_min = -1.0f;
  m.angle_increment = 0.01f;
  m.time_increment = 0.001f;
  m.scan_time = 0.125f;
  m.range_min = 0.15f;
  m.range_max = 12.0f;
  m.ranges = {1.0f, NAN, INFINITY, 20.0f, 0.1f};
  const LaserScanData s = scanFromRos(m);
  EXPECT_DOUBLE_EQ(s.stamp, 12.5);
  EXPECT_EQ(s.ranges.size(), 5u);
  EXPECT_NEAR(s.beamTime(4), 12.504, 1e-6);
  EXPECT_TRUE(s.validRange(0));
  EXPECT_FALSE(s.validRange(1));
  EXPECT_FALSE(s.validRange(2));
  EXPECT_FALSE(s.validRange(3));
  EXPECT_FALSE(s.validRange(4));
}

TEST(Grid, OneRuleSet) {
  GridGeometry g;
  std::string why;
  auto m = grid(4, 3);
  ASSERT_TRUE(gridGeometryFromRos(m, &g, &why)) << why;
  EXPECT_EQ(g.width, 4);
  EXPECT_EQ(g.height, 3);
  EXPECT_EQ(g.resolution, 0.05);  // the shortest decimal, not 0.0500000007
  EXPECT_DOUBLE_EQ(g.origin_x, -1.0);

  m.info.origin.orientation = quat(0, 0, 0, 0);  // unset: unrotated
  EXPECT_TRUE(gridGeometryFromRos(m, &g, &why)) << why;

  m.info.origin.orientation = quaternionFromYaw(0.3);
  EXPECT_FALSE(gridGeometryFromRos(m, &g, &why));
  EXPECT_NE(why.find("rotated"), std::string::npos);
  EXPECT_THROW(gridGeometryFromRos(m), GridConversionError);

  m = grid(4, 3);
  m.info.origin.orientation = quat(NAN, 0, 0, 1);
  EXPECT_FALSE(gridGeometryFromRos(m, &g, &why));
  m = grid(4, 3);
  m.info.origin.orientation = quat(1, 0, 0, 0);  // rolled over: not a 2D map
  EXPECT_FALSE(gridGeometryFromRos(m, &g, &why));
  m = grid(4, 3);
  m.info.origin.position.x = NAN;
  EXPECT_FALSE(gridGeometryFromRos(m, &g, &why));
  EXPECT_NE(why.find("origin"), std::string::npos);
  m = grid(4, 3);
  m.info.resolution = 0.0f;
  EXPECT_FALSE(gridGeometryFromRos(m, &g, &why));
  m.info.resolution = NAN;
  EXPECT_FALSE(gridGeometryFromRos(m, &g, &why));
  m = grid(4, 3);
  m.data.pop_back();
  EXPECT_FALSE(gridGeometryFromRos(m, &g, &why));
  EXPECT_NE(why.find("size"), std::string::npos);
}

TEST(Grid, ToRosRoundTrip) {
  GridGeometry g;
  g.width = 3;
  g.height = 2;
  g.resolution = 0.025;
  g.origin_x = 0.5;
  g.origin_y = -0.25;
  const std::vector<int8_t> data{-1, 0, 100, 50, 0, -1};
  const auto m = gridToRos(g, data, "map", ros::Time(3.0));
  EXPECT_EQ(m.header.frame_id, "map");
  EXPECT_EQ(gridGeometryFromRos(m), g);
  EXPECT_EQ(m.data, data);
  EXPECT_THROW(gridToRos(g, {1, 2}, "map", ros::Time(0)), GridConversionError);
}

// OccupancyMap <-> nav_msgs/OccupancyGrid (include/mbot_mapping/ros/msg_conversion.h) with
// mbot_common's grid rules: round trips, and a rotated or non-finite origin, a bad resolution or
// size is an error in both directions.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "mbot_mapping/ros/msg_conversion.h"

using namespace mbot_mapping;
using mbot_common::GridConversionError;

namespace {
OccupancyMap smallMap() {
  OccupancyMap m;
  m.width = 3;
  m.height = 2;
  m.resolution = 0.05;
  m.origin_x = -1.25;
  m.origin_y = 2.5;
  m.data = {100, 0, -1, 50, 0, 100};
  return m;
}

template <typename F>
void expectGridError(F f, const std::string& part) {
  try {
    f();
    ADD_FAILURE() << "no error (expected one containing '" << part << "')";
  } catch (const GridConversionError& e) {
    EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
  }
}
}  // namespace

TEST(MsgConversion, RoundTrip) {
  const OccupancyMap m = smallMap();
  const nav_msgs::OccupancyGrid g = toRos(m, "map", ros::Time(12.5));
  EXPECT_EQ(g.header.frame_id, "map");
  EXPECT_DOUBLE_EQ(g.header.stamp.toSec(), 12.5);
  EXPECT_DOUBLE_EQ(g.info.map_load_time.toSec(), 12.5);
  EXPECT_EQ(g.info.width, 3u);
  EXPECT_EQ(g.info.height, 2u);
  EXPECT_FLOAT_EQ(g.info.resolution, 0.05f);
  EXPECT_DOUBLE_EQ(g.info.origin.position.x, -1.25);
  EXPECT_DOUBLE_EQ(g.info.origin.orientation.w, 1.0);
  EXPECT_DOUBLE_EQ(g.info.origin.orientation.z, 0.0);
  EXPECT_EQ(g.data, m.data);
  const OccupancyMap r = fromRos(g);
  EXPECT_EQ(r.width, 3);
  EXPECT_EQ(r.height, 2);
  EXPECT_EQ(r.resolution, 0.05);  // the float resolution read back as its shortest decimal
  EXPECT_EQ(r.origin_x, -1.25);
  EXPECT_EQ(r.origin_y, 2.5);
  EXPECT_EQ(r.origin_yaw, 0.0);
  EXPECT_EQ(r.data, m.data);
  const OccupancyGrid grid = gridFromRos(g);
  EXPECT_EQ(grid.width(), 3);
  EXPECT_EQ(grid.cellClass(0, 0), CellClass::kOccupied);
  EXPECT_EQ(grid.cellClass(1, 0), CellClass::kFree);
  EXPECT_EQ(grid.cellClass(2, 0), CellClass::kUnknown);
  EXPECT_EQ(grid.cellClass(0, 1), CellClass::kUnknown);  // 50 = p 0.5
}

TEST(MsgConversion, DefaultConstructedOrientationCountsAsUnrotated) {
  nav_msgs::OccupancyGrid g = toRos(smallMap(), "map");
  g.info.origin.orientation = geometry_msgs::Quaternion();  // all zero
  EXPECT_NO_THROW(fromRos(g));
}

TEST(MsgConversion, RotatedOrBrokenMapsAreErrors) {
  OccupancyMap m = smallMap();
  m.origin_yaw = 0.3;  // a rotated map_server file
  expectGridError([&] { toRos(m, "map"); }, "rotated");
  m.origin_yaw = std::numeric_limits<double>::quiet_NaN();
  expectGridError([&] { toRos(m, "map"); }, "rotated");
  m = smallMap();
  m.origin_x = std::numeric_limits<double>::infinity();
  expectGridError([&] { toRos(m, "map"); }, "origin");
  m = smallMap();
  m.resolution = 0.0;
  expectGridError([&] { toRos(m, "map"); }, "resolution");
  m = smallMap();
  m.data.pop_back();
  expectGridError([&] { toRos(m, "map"); }, "size");

  const nav_msgs::OccupancyGrid good = toRos(smallMap(), "map");
  nav_msgs::OccupancyGrid g = good;
  g.info.origin.orientation.z = std::sin(0.15);
  g.info.origin.orientation.w = std::cos(0.15);
  expectGridError([&] { fromRos(g); }, "rotated");
  expectGridError([&] { gridFromRos(g); }, "rotated");
  OccupancyMap out;
  std::string why;
  EXPECT_FALSE(fromRos(g, &out, &why));
  EXPECT_NE(why.find("rotated"), std::string::npos) << why;
  g = good;
  g.info.origin.orientation.x = std::numeric_limits<double>::quiet_NaN();
  expectGridError([&] { fromRos(g); }, "orientation");
  g = good;
  g.info.origin.position.y = std::numeric_limits<double>::quiet_NaN();
  expectGridError([&] { fromRos(g); }, "origin");
  g = good;
  g.info.resolution = 0.0f;
  expectGridError([&] { fromRos(g); }, "resolution");
  g = good;
  g.data.push_back(0);
  expectGridError([&] { fromRos(g); }, "size");
}

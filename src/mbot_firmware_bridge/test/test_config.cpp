// The shipped config files against the nodes' parameter tables: every key of
// config/<node>.yaml is read by the node's table (no unknown key), every parameter is in the
// file with the code default's value, and the README documents every parameter of every node.
// The calibration files load through the calibration table and are valid calibrations.
#include <gtest/gtest.h>

#include <string>

#include "bridge_options.h"
#include "calibrate_wheels_options.h"
#include "mbot_common/testing/config_check.h"
#include "mbot_common/yaml_params.h"
#include "mbot_firmware_bridge/wheel_calibration.h"
#include "odometry_options.h"

using namespace mbot_firmware_bridge;  // NOLINT
namespace cc = mbot_common::config_check;

namespace {
const std::string kDir = PACKAGE_DIR;
const std::string kReadme = kDir + "/README.md";

// config/bridge.yaml holds everything of the bridge but ~calibration (a calibration file).
auto readBridgeYaml = [](auto& get, BridgeNodeConfig* c, std::string* why) {
  return readBridgeOptions(get, &c->bridge, why) && readControllerOptions(get, &c->controller, why, "controller") &&
         readLiftChannelOptions(get, &c->lift, why, "lift");
};
auto readBridgeAll = [](auto& get, BridgeNodeConfig* c, std::string* why) { return readBridgeNodeConfig(get, c, why); };
// config/odometry.yaml holds everything of the odometry but ~calibration (a calibration file).
auto readOdometryYamlPart = [](auto& get, OdometryNodeConfig* c, std::string* why) {
  return readOdometryYaml(get, c, why);
};
auto readOdometryAll = [](auto& get, OdometryNodeConfig* c, std::string* why) {
  return readOdometryNodeConfig(get, c, why);
};
auto readCalibrateYaml = [](auto& get, CalibrateWheelsConfig* c, std::string* why) {
  return readCalibrateWheelsOptions(get, &c->tool, why);
};
auto readCalibrateAll = [](auto& get, CalibrateWheelsConfig* c, std::string* why) {
  return readCalibrateWheelsConfig(get, c, why);
};
}  // namespace

TEST(Config, BridgeYamlMatchesDefaults) {
  cc::expectYamlMatchesDefaults<BridgeNodeConfig>(kDir + "/config/bridge.yaml", readBridgeYaml);
}

TEST(Config, OdometryYamlMatchesDefaults) {
  cc::expectYamlMatchesDefaults<OdometryNodeConfig>(kDir + "/config/odometry.yaml", readOdometryYamlPart);
}

TEST(Config, CalibrateWheelsYamlMatchesDefaults) {
  cc::expectYamlMatchesDefaults<CalibrateWheelsConfig>(kDir + "/config/calibrate_wheels.yaml", readCalibrateYaml);
}

TEST(Config, ReadmeDocumentsEveryParameter) {
  cc::expectReadmeDocuments<BridgeNodeConfig>(kReadme, readBridgeAll);
  cc::expectReadmeDocuments<OdometryNodeConfig>(kReadme, readOdometryAll);
  cc::expectReadmeDocuments<CalibrateWheelsConfig>(kReadme, readCalibrateAll);
}

// Each calibration file has only the calibration table's keys, every motor key, and is a valid
// calibration; the kinematic keys (UMBmark) are optional, and in calibration_sim.yaml.
TEST(Config, CalibrationFilesLoadAndAreValid) {
  for (const char* name : {"calibration_default.yaml", "calibration_robot.yaml", "calibration_sim.yaml"}) {
    SCOPED_TRACE(name);
    mbot_common::YamlParams yp(kDir + "/config/" + name);
    RobotCalibration cal;
    KinematicCalibration kin;
    std::string why;
    EXPECT_TRUE(readCalibration(yp, &cal, &why, "", &kin)) << why;
    EXPECT_TRUE(yp.unusedKeys().empty()) << "unknown key " << yp.unusedKeys().front();
    mbot_common::ParamRecorder names;  // the motor keys: all required
    RobotCalibration d;
    ASSERT_TRUE(readCalibration(names, &d, &why));
    for (const auto& k : names.names()) EXPECT_TRUE(yp.has(k)) << k << " missing";
    const bool sim = std::string(name) == "calibration_sim.yaml";
    EXPECT_EQ(kin.hasTrack(), sim);
    EXPECT_EQ(kin.hasWheelRadius(), sim);
  }
  // The stock robot: the firmware's right motor slot is mirrored.
  mbot_common::YamlParams robot(kDir + "/config/calibration_robot.yaml");
  RobotCalibration cal;
  std::string why;
  ASSERT_TRUE(readCalibration(robot, &cal, &why)) << why;
  EXPECT_EQ(cal[kRight].motor_polarity, -1);
  EXPECT_EQ(cal[kRight].encoder_polarity, -1);
  EXPECT_EQ(cal[kLeft].motor_polarity, 1);
}

// calibrationToYaml writes what readCalibration reads.
TEST(Config, CalibrationYamlRoundTrip) {
  RobotCalibration cal;
  cal[kRight].motor_polarity = -1;
  cal[kLeft].slope_pos = 0.0712;
  cal[kRight].intercept_neg = -0.051;
  auto yp = mbot_common::YamlParams::fromString(calibrationToYaml(cal, "two\nlines"), "round trip");
  RobotCalibration back;
  std::string why;
  ASSERT_TRUE(readCalibration(yp, &back, &why)) << why;
  EXPECT_TRUE(yp.unusedKeys().empty());
  EXPECT_EQ(back[kRight].motor_polarity, -1);
  EXPECT_DOUBLE_EQ(back[kLeft].slope_pos, 0.0712);
  EXPECT_DOUBLE_EQ(back[kRight].intercept_neg, -0.051);
}

// The tables name the parameter in their errors, under its namespace.
TEST(Config, TableErrorsNameTheParameter) {
  std::string why;
  RobotCalibration cal;
  auto bad_cal = mbot_common::YamlParams::fromString("calibration: {slope_pos: [-1.0, 0.06]}");
  EXPECT_FALSE(readCalibration(bad_cal, &cal, &why, "calibration"));
  EXPECT_NE(why.find("slope_pos"), std::string::npos) << why;
  EXPECT_NE(why.find("calibration"), std::string::npos) << why;
  WheelControllerOptions c;
  auto bad_ctl = mbot_common::YamlParams::fromString("controller: {max_duty: 1.5}");
  EXPECT_FALSE(readControllerOptions(bad_ctl, &c, &why, "controller"));
  EXPECT_EQ(why.rfind("controller/max_duty", 0), 0u) << why;
  BridgeNodeConfig b;
  auto bad_lift = mbot_common::YamlParams::fromString("lift: {encoder_polarity: 0}");
  EXPECT_FALSE(readBridgeNodeConfig(bad_lift, &b, &why));
  EXPECT_EQ(why.rfind("lift/encoder_polarity must be 1 or -1", 0), 0u) << why;
  OdometryNodeConfig o;
  auto same_frames = mbot_common::YamlParams::fromString("odom_frame: base_link");
  EXPECT_FALSE(readOdometryNodeConfig(same_frames, &o, &why));
  EXPECT_NE(why.find("odom_frame"), std::string::npos) << why;
}

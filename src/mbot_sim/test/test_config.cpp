// The shipped config against the node's parameter table: every key of config/sim.yaml is read
// by the table (no unknown key), every parameter but ~calibration (a calibration file) is in
// it with the code default's value, and the README documents every parameter. The test's
// calibration file loads through the bridge's calibration table and is valid.
#include <gtest/gtest.h>

#include <string>

#include "mbot_common/testing/config_check.h"
#include "mbot_common/yaml_params.h"
#include "sim_node_options.h"

using namespace mbot_sim;  // NOLINT
namespace cc = mbot_common::config_check;

namespace {
const std::string kDir = PACKAGE_DIR;

auto readSimYaml = [](auto& get, SimNodeConfig* c, std::string* why) {
  return readSimNodeOptions(get, &c->node, why) && readMazeOptions(get, &c->maze, why) &&
         readCameraNodeOptions(get, &c->camera, why) && readSimulatorOptions(get, &c->sim, why);
};
auto readAll = [](auto& get, SimNodeConfig* c, std::string* why) { return readSimNodeConfig(get, c, why); };
}  // namespace

TEST(Config, SimYamlMatchesDefaults) {
  cc::expectYamlMatchesDefaults<SimNodeConfig>(kDir + "/config/sim.yaml", readSimYaml);
}

TEST(Config, ReadmeDocumentsEveryParameter) {
  cc::expectReadmeDocuments<SimNodeConfig>(kDir + "/README.md", readAll);
}

TEST(Config, TestCalibrationLoadsAndIsValid) {
  mbot_common::YamlParams yp(kDir + "/test/calibration_truth.yaml");
  mbot_firmware_bridge::RobotCalibration cal;
  std::string why;
  EXPECT_TRUE(mbot_firmware_bridge::readCalibration(yp, &cal, &why)) << why;
  EXPECT_TRUE(yp.unusedKeys().empty());
}

// Errors name the parameter as the user knows it.
TEST(Config, TableErrorsNameTheParameter) {
  SimNodeConfig c;
  std::string why;
  auto speedup = mbot_common::YamlParams::fromString("speedup: -3.0");
  EXPECT_FALSE(readAll(speedup, &c, &why));
  EXPECT_EQ(why.rfind("speedup", 0), 0u) << why;
  SimNodeConfig d;
  auto pair = mbot_common::YamlParams::fromString("motor_truth: {slope_pos: [0.07]}");
  EXPECT_THROW(readAll(pair, &d, &why), mbot_common::ParamError);
  SimNodeConfig e;
  auto beams = mbot_common::YamlParams::fromString("lidar: {beams: 2}");
  EXPECT_FALSE(readAll(beams, &e, &why));
  EXPECT_NE(why.find("beams"), std::string::npos) << why;
  SimNodeConfig f;
  SimNodeConfig g;
  auto rate = mbot_common::YamlParams::fromString("camera_rate: 0.0");
  EXPECT_FALSE(readAll(rate, &g, &why));
  EXPECT_NE(why.find("camera_rate"), std::string::npos) << why;
  SimNodeConfig h;
  auto sigma = mbot_common::YamlParams::fromString("camera_noise_sigma: -2.0");
  EXPECT_FALSE(readAll(sigma, &h, &why));
  EXPECT_NE(why.find("camera_noise_sigma"), std::string::npos) << why;
  auto seed = mbot_common::YamlParams::fromString("seed: -1");
  EXPECT_FALSE(readAll(seed, &f, &why));
  EXPECT_NE(why.find("seed"), std::string::npos) << why;
}

// The panel's status texts (no ROS, no Qt).
#include <cmath>

#include <gtest/gtest.h>

#include "mbot_rviz/status_text.h"

using namespace mbot_rviz;

TEST(LocalizationText, NothingArrived) { EXPECT_EQ(localizationText({}), "no localization"); }

TEST(LocalizationText, Mcl) {
  LocalizationInput in;
  in.have_status = true;
  in.publisher = "/mcl_node";
  in.state = 2;
  in.state_name = "localized";
  in.fit = 0.834;
  in.particles = 500;
  EXPECT_EQ(localizationText(in), "MCL: localized (fit 0.83, 500 particles)");
  in.publisher = "/robot1/mcl";
  EXPECT_EQ(localizationText(in), "MCL: localized (fit 0.83, 500 particles)");
  in.publisher = "/amcl_other";  // a node named otherwise is shown by name
  in.publisher = "/my_localizer";
  EXPECT_EQ(localizationText(in), "my_localizer: localized (fit 0.83, 500 particles)");
}

TEST(LocalizationText, StaleIsNoLocalization) {
  LocalizationInput in;
  in.have_status = true;
  in.publisher = "/mcl_node";
  in.state = 2;
  in.status_age_s = kStaleAfterS + 1.0;
  EXPECT_EQ(localizationText(in).rfind("no localization", 0), 0u) << localizationText(in);
  in.status_age_s = kStaleAfterS - 0.5;
  EXPECT_EQ(localizationText(in).rfind("MCL: localized", 0), 0u) << localizationText(in);
}

TEST(LocalizationText, SlamModes) {
  LocalizationInput in;
  in.have_slam_mode = true;
  in.slam_mode = "full";
  EXPECT_EQ(localizationText(in), "SLAM (mapping)");
  in.slam_mode = "mapping_only";
  EXPECT_EQ(localizationText(in), "SLAM mapping only (no localization)");
  in.slam_mode = "localization_only";
  EXPECT_EQ(localizationText(in), "SLAM localization-only: no status yet");
  in.have_status = true;
  in.publisher = "/slam_node";
  in.state = 2;
  in.fit = 0.83;
  EXPECT_EQ(localizationText(in), "SLAM localization-only: localized (fit 0.83)");
  in.have_slam_mode = false;  // slam_node's status without slam_mode (yet)
  EXPECT_EQ(localizationText(in), "SLAM localization-only: localized (fit 0.83)");
  in.state = 3;
  in.state_name = "";
  EXPECT_EQ(localizationText(in), "SLAM localization-only: lost (fit 0.83)");
}

TEST(ExplorationText, States) {
  EXPECT_EQ(explorationText({}), "no exploration status");
  ExplorationInput in;
  in.have = true;
  in.state = 0;
  in.frontier_count = 5;
  in.explored_area = 12.345;
  EXPECT_EQ(explorationText(in), "exploring: 5 frontiers, 12.3 m^2 known");
  in.reason = "exploring";  // explore_node's reason while running: not repeated
  EXPECT_EQ(explorationText(in), "exploring: 5 frontiers, 12.3 m^2 known");
  in.state = 4;
  in.reason = "stopped by explore/stop";
  EXPECT_EQ(explorationText(in), "idle: 5 frontiers, 12.3 m^2 known (stopped by explore/stop)");
  in.state = 3;
  in.reason = "no path home";
  EXPECT_EQ(explorationText(in), "FAILED: 5 frontiers, 12.3 m^2 known (no path home)");
  in.age_s = 10.0;
  EXPECT_NE(explorationText(in).find("no update for 10 s"), std::string::npos);
  for (int s = 0; s <= 4; ++s) EXPECT_EQ(explorationStateWord(s).find("state"), std::string::npos);
}

TEST(BatteryText, VoltageAndPercentage) {
  EXPECT_EQ(batteryText({}), "no battery status");
  BatteryInput in;
  in.have = true;
  in.voltage = 7.423;
  in.percentage = std::nan("");
  EXPECT_EQ(batteryText(in), "7.42 V");
  in.percentage = 0.85;
  EXPECT_EQ(batteryText(in), "7.42 V (85 %)");
}

TEST(LinkText, LevelsAndRates) {
  EXPECT_EQ(linkText({}), "no serial link status");
  LinkInput in;
  in.have = true;
  in.frames_per_second = "200.0";
  in.rejected_frames_per_second = "1.5";
  in.connected = "true";
  in.message = "link up";
  EXPECT_EQ(linkText(in), "OK: 200.0 frames/s, 1.5 rejected/s");
  in.level = 2;
  in.connected = "false";
  in.message = "serial port closed";
  EXPECT_EQ(linkText(in), "ERROR: 200.0 frames/s, 1.5 rejected/s, not connected (serial port closed)");
  EXPECT_TRUE(isSerialLinkStatus("mbot_bridge_node: serial link"));
  EXPECT_TRUE(isSerialLinkStatus("/robot1/mbot_bridge_node: serial link"));
  EXPECT_FALSE(isSerialLinkStatus("mcl_node: localization"));
  EXPECT_FALSE(isSerialLinkStatus("serial link monitor"));
}

TEST(ForkliftText, StatesAndPhase) {
  EXPECT_EQ(forkliftText({}), "no forklift status");
  ForkliftInput in;
  in.have = true;
  in.state = 2;
  in.height = 0.05;
  in.carrying = true;
  EXPECT_EQ(forkliftText(in), "holding at 0.050 m, carrying");
  in.state = 1;
  in.target_height = 0.08;
  in.carrying = false;
  in.goal_active = true;
  EXPECT_EQ(forkliftText(in), "moving at 0.050 m (to 0.080 m), goal running");
  in.have_phase = true;
  in.phase = 3;
  EXPECT_EQ(forkliftText(in), "moving at 0.050 m (to 0.080 m), goal: lifting");
  in.goal_active = false;
  in.state = 3;
  in.reason = "stall: lift did not move";
  EXPECT_EQ(forkliftText(in), "FAULT: stall: lift did not move");
  for (int p = 0; p <= 7; ++p) EXPECT_EQ(forkliftPhaseWord(p).find("phase"), std::string::npos);
  EXPECT_EQ(forkliftCommandWord(2), "SET_HEIGHT");
}

TEST(BaseName, StripsNamespace) {
  EXPECT_EQ(baseName("/robot1/slam_node"), "slam_node");
  EXPECT_EQ(baseName("mcl_node"), "mcl_node");
  EXPECT_EQ(format("%d-%s", 3, "x"), "3-x");
}

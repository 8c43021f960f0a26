// The MBot panel's status texts: what each label says for the values the nodes report. No ROS,
// no Qt: the panel widget copies the message fields into these structs (the enum values are the
// mbot_msgs constants, static_assert-ed in mbot_panel_widget.cpp) and shows the returned text.
#pragma once

#include <cstdint>
#include <string>

namespace mbot_rviz {

/// Seconds after which a status that is published continuously counts as gone.
constexpr double kStaleAfterS = 3.0;

/// localization_status (mbot_msgs/LocalizationStatus) and slam_mode (std_msgs/String).
struct LocalizationInput {
  bool have_status = false;     // a localization_status arrived
  double status_age_s = 0.0;    // seconds since it arrived
  std::string publisher;        // its publisher's node name ("/mcl_node", "/robot1/slam_node")
  int state = 0;                // LocalizationStatus.state (UNINITIALIZED=0 GLOBAL=1 LOCALIZED=2 LOST=3)
  std::string state_name;       // LocalizationStatus.state_name
  double fit = 0.0;             // [0, 1]
  unsigned particles = 0;       // [count]
  bool have_slam_mode = false;  // slam_mode arrived and its publisher is still there
  std::string slam_mode;        // "full", "localization_only", "mapping_only"
};
std::string localizationText(const LocalizationInput& in);
/// The state as a word ("localized", ...): state_name when given, else from the number.
std::string localizationStateWord(int state, const std::string& state_name);

/// exploration_status (mbot_msgs/ExplorationStatus).
struct ExplorationInput {
  bool have = false;
  double age_s = 0.0;
  int state = 4;  // IN_PROGRESS=0 RETURNING_HOME=1 COMPLETE=2 FAILED=3 IDLE=4
  unsigned frontier_count = 0;
  double explored_area = 0.0;  // [m^2]
  std::string reason;
};
std::string explorationText(const ExplorationInput& in);
std::string explorationStateWord(int state);

/// battery_state (sensor_msgs/BatteryState).
struct BatteryInput {
  bool have = false;
  double age_s = 0.0;
  double voltage = 0.0;     // [V]
  double percentage = 0.0;  // [0, 1], NaN when unknown
};
std::string batteryText(const BatteryInput& in);

/// The bridge's "<node>: serial link" status in /diagnostics (diagnostic_msgs/DiagnosticStatus).
struct LinkInput {
  bool have = false;
  double age_s = 0.0;
  int level = 0;  // OK=0 WARN=1 ERROR=2 STALE=3
  std::string message;
  std::string frames_per_second;           // the value of "frames per second" (empty: missing)
  std::string rejected_frames_per_second;  // the value of "rejected frames per second"
  std::string connected;                   // the value of "connected" ("true" / "false")
};
std::string linkText(const LinkInput& in);
std::string diagnosticLevelWord(int level);
/// True for a DiagnosticStatus name of the bridge's link status (ends in ": serial link", or is
/// "serial link").
bool isSerialLinkStatus(const std::string& status_name);

/// forklift_state (mbot_msgs/ForkliftState) and the running goal's feedback phase.
struct ForkliftInput {
  bool have = false;
  double age_s = 0.0;
  int state = 0;  // IDLE=0 MOVING=1 HOLDING=2 FAULT=3
  double height = 0.0;         // [m]
  double target_height = 0.0;  // [m]
  bool carrying = false;
  std::string reason;
  bool goal_active = false;  // a forklift goal runs (forklift/status)
  bool have_phase = false;   // its feedback arrived
  int phase = 0;             // SEARCHING=0 APPROACHING=1 ALIGNING=2 LIFTING=3 CARRYING=4 LOWERING=5 BACKING_OFF=6 INSERTING=7
};
std::string forkliftText(const ForkliftInput& in);
std::string forkliftStateWord(int state);
std::string forkliftPhaseWord(int phase);
/// "PICK", "PLACE", "SET_HEIGHT", "APPROACH" (Forklift.action's command constants).
std::string forkliftCommandWord(int command);

/// The node's name without its namespace ("/robot1/slam_node" -> "slam_node").
std::string baseName(const std::string& node_name);
/// printf-style formatting into a std::string.
std::string format(const char* fmt, ...) __attribute__((format(printf, 1, 2)));

}  // namespace mbot_rviz

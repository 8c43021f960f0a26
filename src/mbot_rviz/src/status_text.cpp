#include "mbot_rviz/status_text.h"

#include <cctype>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <vector>

namespace mbot_rviz {

std::string format(const char* fmt, ...) {
  va_list args;
  va_start(args, fmt);
  va_list copy;
  va_copy(copy, args);
  const int n = std::vsnprintf(nullptr, 0, fmt, copy);
  va_end(copy);
  std::vector<char> buf(static_cast<size_t>(n > 0 ? n : 0) + 1);
  std::vsnprintf(buf.data(), buf.size(), fmt, args);
  va_end(args);
  return std::string(buf.data());
}

std::string baseName(const std::string& node_name) {
  const size_t slash = node_name.find_last_of('/');
  return slash == std::string::npos ? node_name : node_name.substr(slash + 1);
}

namespace {
std::string staleNote(double age_s) { return format(" [no update for %.0f s]", age_s); }

bool sameWord(const std::string& a, const std::string& b) {
  if (a.size() != b.size()) return false;
  for (size_t i = 0; i < a.size(); ++i) {
    if (std::tolower(static_cast<unsigned char>(a[i])) != std::tolower(static_cast<unsigned char>(b[i]))) return false;
  }
  return true;
}
}  // namespace

std::string localizationStateWord(int state, const std::string& state_name) {
  if (!state_name.empty()) return state_name;
  switch (state) {
    case 0: return "uninitialized";
    case 1: return "global";
    case 2: return "localized";
    case 3: return "lost";
    default: return format("state %d", state);
  }
}

std::string localizationText(const LocalizationInput& in) {
  const bool fresh = in.have_status && in.status_age_s <= kStaleAfterS;
  if (in.have_slam_mode && in.slam_mode == "full") return "SLAM (mapping)";
  if (in.have_slam_mode && in.slam_mode == "mapping_only") return "SLAM mapping only (no localization)";
  const std::string node = baseName(in.publisher);
  const bool slam = node.find("slam") != std::string::npos ||
                    (in.have_slam_mode && in.slam_mode == "localization_only");
  if (fresh) {
    const std::string word = localizationStateWord(in.state, in.state_name);
    if (slam) return format("SLAM localization-only: %s (fit %.2f)", word.c_str(), in.fit);
    const std::string who = node.find("mcl") != std::string::npos || node.empty() ? "MCL" : node;
    return format("%s: %s (fit %.2f, %u particles)", who.c_str(), word.c_str(), in.fit, in.particles);
  }
  if (in.have_slam_mode && in.slam_mode == "localization_only") return "SLAM localization-only: no status yet";
  if (in.have_status) return "no localization" + staleNote(in.status_age_s);
  return "no localization";
}

std::string explorationStateWord(int state) {
  switch (state) {
    case 0: return "exploring";
    case 1: return "returning home";
    case 2: return "complete";
    case 3: return "FAILED";
    case 4: return "idle";
    default: return format("state %d", state);
  }
}

std::string explorationText(const ExplorationInput& in) {
  if (!in.have) return "no exploration status";
  std::string s = format("%s: %u frontiers, %.1f m^2 known", explorationStateWord(in.state).c_str(),
                         in.frontier_count, in.explored_area);
  // explore_node's reason while running is the state's name ("exploring"): not repeated
  if (!in.reason.empty() && !sameWord(in.reason, explorationStateWord(in.state))) s += " (" + in.reason + ")";
  if (in.age_s > kStaleAfterS) s += staleNote(in.age_s);
  return s;
}

std::string batteryText(const BatteryInput& in) {
  if (!in.have) return "no battery status";
  std::string s = format("%.2f V", in.voltage);
  if (std::isfinite(in.percentage) && in.percentage >= 0.0 && in.percentage <= 1.0) {
    s += format(" (%.0f %%)", 100.0 * in.percentage);
  }
  if (in.age_s > kStaleAfterS) s += staleNote(in.age_s);
  return s;
}

std::string diagnosticLevelWord(int level) {
  switch (level) {
    case 0: return "OK";
    case 1: return "WARN";
    case 2: return "ERROR";
    case 3: return "STALE";
    default: return format("level %d", level);
  }
}

bool isSerialLinkStatus(const std::string& status_name) {
  static const std::string suffix = ": serial link";
  if (status_name == "serial link") return true;
  return status_name.size() >= suffix.size() &&
         status_name.compare(status_name.size() - suffix.size(), suffix.size(), suffix) == 0;
}

std::string linkText(const LinkInput& in) {
  if (!in.have) return "no serial link status";
  const std::string fps = in.frames_per_second.empty() ? "?" : in.frames_per_second;
  const std::string rej = in.rejected_frames_per_second.empty() ? "?" : in.rejected_frames_per_second;
  std::string s = format("%s: %s frames/s, %s rejected/s", diagnosticLevelWord(in.level).c_str(), fps.c_str(), rej.c_str());
  if (in.connected == "false") s += ", not connected";
  if (in.level != 0 && !in.message.empty()) s += " (" + in.message + ")";
  if (in.age_s > kStaleAfterS) s += staleNote(in.age_s);
  return s;
}

std::string forkliftStateWord(int state) {
  switch (state) {
    case 0: return "idle";
    case 1: return "moving";
    case 2: return "holding";
    case 3: return "FAULT";
    default: return format("state %d", state);
  }
}

std::string forkliftPhaseWord(int phase) {
  switch (phase) {
    case 0: return "searching";
    case 1: return "approaching";
    case 2: return "aligning";
    case 3: return "lifting";
    case 4: return "carrying";
    case 5: return "lowering";
    case 6: return "backing off";
    case 7: return "inserting";
    default: return format("phase %d", phase);
  }
}

std::string forkliftCommandWord(int command) {
  switch (command) {
    case 0: return "PICK";
    case 1: return "PLACE";
    case 2: return "SET_HEIGHT";
    case 3: return "APPROACH";
    default: return format("command %d", command);
  }
}

std::string forkliftText(const ForkliftInput& in) {
  std::string s;
  if (!in.have) {
    s = "no forklift status";
  } else if (in.state == 3) {
    s = "FAULT: " + (in.reason.empty() ? std::string("no reason given") : in.reason);
  } else {
    s = format("%s at %.3f m", forkliftStateWord(in.state).c_str(), in.height);
    if (in.state == 1) s += format(" (to %.3f m)", in.target_height);
    if (in.carrying) s += ", carrying";
  }
  if (in.goal_active) s += in.have_phase ? ", goal: " + forkliftPhaseWord(in.phase) : ", goal running";
  if (in.have && in.age_s > kStaleAfterS) s += staleNote(in.age_s);
  return s;
}

}  // namespace mbot_rviz

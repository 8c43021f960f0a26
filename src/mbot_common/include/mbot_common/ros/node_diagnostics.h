// A node's diagnostics: a diagnostic_updater::Updater on /diagnostics, force-updated every
// `period` wall seconds (a paused or slow sim clock does not stop the reports). ROS glue.
#pragma once

#include <diagnostic_updater/diagnostic_updater.h>
#include <ros/ros.h>

#include <string>

namespace mbot_common {

class NodeDiagnostics {
 public:
  /// Sets the hardware id, adds the task `name` (obj->fn fills it) and starts the timer. More
  /// tasks: updater.add(...).
  template <class T>
  void start(ros::NodeHandle& nh, const std::string& hardware_id, const std::string& name, T* obj,
             void (T::*fn)(diagnostic_updater::DiagnosticStatusWrapper&), double period = 1.0) {
    updater.setHardwareID(hardware_id);
    updater.add(name, obj, fn);
    timer_ = nh.createWallTimer(ros::WallDuration(period), [this](const ros::WallTimerEvent&) { updater.force_update(); });
  }

  diagnostic_updater::Updater updater;

 private:
  ros::WallTimer timer_;
};

}  // namespace mbot_common

// motion_controller_node's options and their parameter table (mbot_common/params.h): the Pure
// Pursuit table plus the node's own fields. No ROS, so the config test reads the shipped YAML
// with it.
#pragma once

#include <string>

#include "mbot_common/params.h"
#include "mbot_planner/params.h"

namespace mbot_planner {

struct MotionControllerNodeOptions {
  PurePursuitOptions pursuit;
  double rate = 20.0;         ///< [Hz] control rate, [1, 1000]
  double pose_timeout = 0.5;  ///< [s] older poses stop the robot, (0, 10]
  std::string map_frame = "map";
  std::string base_frame = "base_link";
  /// When map -> base_link is older than pose_timeout, the pose is composed from the latest
  /// map -> odom (SLAM's correction, at most correction_timeout old) and the latest
  /// odom -> base_link (at most pose_timeout old). Empty: map -> base_link only.
  std::string odom_frame = "odom";
  double correction_timeout = 2.0;  ///< [s] oldest usable map -> odom, (0, 60]

  bool valid(std::string* why) const {
    mbot_common::ParamCheck c(why);
    c.range("rate", rate, 1.0, 1000.0, "Hz")
        .rangeOpenLow("pose_timeout", pose_timeout, 0.0, 10.0, "s")
        .notEmpty("map_frame", map_frame)
        .notEmpty("base_frame", base_frame)
        .rangeOpenLow("correction_timeout", correction_timeout, 0.0, 60.0, "s");
    return c.ok();
  }
};

template <typename Get>
bool readMotionControllerNodeOptions(Get&& get, MotionControllerNodeOptions* o, std::string* why) {
  if (!readPurePursuitOptions(get, &o->pursuit, why)) return false;
  get("rate", &o->rate);
  get("pose_timeout", &o->pose_timeout);
  get("map_frame", &o->map_frame);
  get("base_frame", &o->base_frame);
  get("odom_frame", &o->odom_frame);
  get("correction_timeout", &o->correction_timeout);
  return o->valid(why);
}

}  // namespace mbot_planner

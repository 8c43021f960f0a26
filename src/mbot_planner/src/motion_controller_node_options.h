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

  bool valid(std::string* why) const {
    mbot_common::ParamCheck c(why);
    c.range("rate", rate, 1.0, 1000.0, "Hz")
        .rangeOpenLow("pose_timeout", pose_timeout, 0.0, 10.0, "s")
        .notEmpty("map_frame", map_frame)
        .notEmpty("base_frame", base_frame);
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
  return o->valid(why);
}

}  // namespace mbot_planner

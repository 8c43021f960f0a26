// forklift_node's options and its one parameter table (mbot_common/params.h): the core's table
// (readForkliftOptions: the approach and pick/place options flat, the lift's under `lift/`) plus
// the node's own fields. No ROS: the config gtest reads the shipped YAML with it.
#pragma once

#include <string>

#include "mbot_common/params.h"
#include "mbot_forklift/params.h"

namespace mbot_forklift {

struct ForkliftNodeOptions {
  ForkliftOptions core;
  std::string map_frame = "map";         ///< frame of the planner and of PLACE's place pose (a goal in another frame is transformed)
  std::string odom_frame = "odom";       ///< frame of `odom` (the approach and the straight moves run in it)
  std::string base_frame = "base_link";
  double rate = 50.0;                    ///< [Hz] control cycles of the pick / place machine, (0, 1000]
  double state_rate = 10.0;              ///< [Hz] forklift_state, action feedback and markers, (0, 100]
  bool home_on_start = true;             ///< home the lift when its first encoder message arrives
  double encoder_timeout = 0.5;          ///< [s] no forklift/lift_encoder for this long while the lift is driven: lift fault, > 0
  double duty_check_time = 0.2;          ///< [s] the link reports duty 0 while |commanded| >= 0.1 for this long: lift fault ("not applied"), (0, lift/homing_stall_time)
  double camera_timeout = 1.0;           ///< [s] SEARCH turns only while a tag_detections message is at most this old, > 0
  double odom_timeout = 0.5;             ///< [s] no odom for this long during a task: the robot is stopped and the task waits, > 0
  double tf_timeout = 0.1;               ///< [s] wait this long for tf at an image's stamp (camera -> base_link), [0, 5]
  double plan_tolerance = 0.0;           ///< [m] plan_path tolerance for PLACE's run-in pose (0: exactly there), >= 0
  double stale_timeout = 2.0;            ///< [s] the follower reports a stale pose this long: PLACE's DRIVE fails, > 0
  double follow_start_timeout = 3.0;     ///< [s] the follower must start following within this after a plan, > 0

  bool valid(std::string* why) const {
    mbot_common::ParamCheck c(why);
    c.notEmpty("map_frame", map_frame)
        .notEmpty("odom_frame", odom_frame)
        .notEmpty("base_frame", base_frame)
        .rangeOpenLow("rate", rate, 0.0, 1000.0, "Hz")
        .rangeOpenLow("state_rate", state_rate, 0.0, 100.0, "Hz")
        .above("encoder_timeout", encoder_timeout, 0.0, "s")
        .above("duty_check_time", duty_check_time, 0.0, "s")
        // Homing takes a standstill this long for the bottom stop: a duty the link does not apply
        // must be caught first.
        .require(duty_check_time < core.lift.homing_stall_time,
                 "duty_check_time (" + mbot_common::ParamRecorder::number(duty_check_time) +
                     " s) must be below lift/homing_stall_time (" +
                     mbot_common::ParamRecorder::number(core.lift.homing_stall_time) + " s)")
        .above("camera_timeout", camera_timeout, 0.0, "s")
        .above("odom_timeout", odom_timeout, 0.0, "s")
        .range("tf_timeout", tf_timeout, 0.0, 5.0, "s")
        .atLeast("plan_tolerance", plan_tolerance, 0.0, "m")
        .above("stale_timeout", stale_timeout, 0.0, "s")
        .above("follow_start_timeout", follow_start_timeout, 0.0, "s");
    return c.ok();
  }
};

template <typename Get>
bool readForkliftNodeOptions(Get&& get, ForkliftNodeOptions* o, std::string* why) {
  if (!readForkliftOptions(get, &o->core, why)) return false;
  get("map_frame", &o->map_frame);
  get("odom_frame", &o->odom_frame);
  get("base_frame", &o->base_frame);
  get("rate", &o->rate);
  get("state_rate", &o->state_rate);
  get("home_on_start", &o->home_on_start);
  get("encoder_timeout", &o->encoder_timeout);
  get("duty_check_time", &o->duty_check_time);
  get("camera_timeout", &o->camera_timeout);
  get("odom_timeout", &o->odom_timeout);
  get("tf_timeout", &o->tf_timeout);
  get("plan_tolerance", &o->plan_tolerance);
  get("stale_timeout", &o->stale_timeout);
  get("follow_start_timeout", &o->follow_start_timeout);
  return o->valid(why);
}

}  // namespace mbot_forklift

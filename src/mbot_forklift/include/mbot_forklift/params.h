// The parameter tables of the core options (the convention of mbot_common/params.h): every
// parameter is named once, its name is the field's name and its default is the field's initial
// value. readForkliftOptions is the whole core's table as the node will read it from its private
// parameters (mbot_common::readRosParams): the approach and pick/place options flat (`~standoff`,
// `~tag_timeout`, `~max_retries`, as the issue names them; the two tables share no name), the
// lift's under the sub-namespace `lift/` (`~lift/meters_per_tick`). Offline tools feed the same
// tables from a YAML file (mbot_common::YamlParams); the tests from mbot_common::ParamRecorder
// (the README documents every name). Core library: no ROS.
#pragma once

#include <string>

#include "mbot_forklift/approach_controller.h"
#include "mbot_forklift/lift_controller.h"
#include "mbot_forklift/pick_place.h"

namespace mbot_forklift {

template <typename Get>
bool readLiftOptions(Get&& get, LiftOptions* o, std::string* why) {
  get("meters_per_tick", &o->meters_per_tick);
  get("min_height", &o->min_height);
  get("max_height", &o->max_height);
  get("limit_margin", &o->limit_margin);
  get("max_speed", &o->max_speed);
  get("max_accel", &o->max_accel);
  get("kp", &o->kp);
  get("ki", &o->ki);
  get("kd", &o->kd);
  get("kv", &o->kv);
  get("ka", &o->ka);
  get("friction_duty", &o->friction_duty);
  get("max_integral_duty", &o->max_integral_duty);
  get("gravity_duty", &o->gravity_duty);
  get("max_duty", &o->max_duty);
  get("position_tolerance", &o->position_tolerance);
  get("move_timeout", &o->move_timeout);
  get("speed_window", &o->speed_window);
  get("homing_duty", &o->homing_duty);
  get("homing_stall_speed", &o->homing_stall_speed);
  get("homing_stall_time", &o->homing_stall_time);
  get("homing_timeout", &o->homing_timeout);
  get("stall_duty", &o->stall_duty);
  get("stall_speed", &o->stall_speed);
  get("stall_time", &o->stall_time);
  get("reverse_duty", &o->reverse_duty);
  get("reverse_speed", &o->reverse_speed);
  get("reverse_time", &o->reverse_time);
  return o->valid(why);
}

template <typename Get>
bool readApproachOptions(Get&& get, ApproachOptions* o, std::string* why) {
  get("standoff", &o->standoff);
  get("k_rho", &o->k_rho);
  get("k_alpha", &o->k_alpha);
  get("k_beta", &o->k_beta);
  get("max_linear", &o->max_linear);
  get("min_linear", &o->min_linear);
  get("max_angular", &o->max_angular);
  get("max_linear_accel", &o->max_linear_accel);
  get("max_angular_accel", &o->max_angular_accel);
  get("yaw_gain", &o->yaw_gain);
  get("axis_tolerance", &o->axis_tolerance);
  get("lateral_tolerance", &o->lateral_tolerance);
  get("yaw_tolerance", &o->yaw_tolerance);
  get("tag_timeout", &o->tag_timeout);
  get("max_tag_bearing", &o->max_tag_bearing);
  get("tag_half_width", &o->tag_half_width);
  get("camera_x", &o->camera_x);
  get("view_gain", &o->view_gain);
  return o->valid(why);
}

template <typename Get>
bool readPickPlaceOptions(Get&& get, PickPlaceOptions* o, std::string* why) {
  get("insert_height", &o->insert_height);
  get("carry_height", &o->carry_height);
  get("place_height", &o->place_height);
  get("lift_tolerance", &o->lift_tolerance);
  get("insertion_depth", &o->insertion_depth);
  get("back_out_distance", &o->back_out_distance);
  get("retry_back_off", &o->retry_back_off);
  get("max_retries", &o->max_retries);
  get("search_angular", &o->search_angular);
  get("straight_speed", &o->straight_speed);
  get("straight_min_speed", &o->straight_min_speed);
  get("straight_accel", &o->straight_accel);
  get("heading_gain", &o->heading_gain);
  get("distance_tolerance", &o->distance_tolerance);
  get("align_settle_time", &o->align_settle_time);
  get("search_timeout", &o->search_timeout);
  get("approach_timeout", &o->approach_timeout);
  get("align_timeout", &o->align_timeout);
  get("retreat_timeout", &o->retreat_timeout);
  get("lower_timeout", &o->lower_timeout);
  get("insert_timeout", &o->insert_timeout);
  get("lift_timeout", &o->lift_timeout);
  get("drive_timeout", &o->drive_timeout);
  get("back_out_timeout", &o->back_out_timeout);
  get("pallet_depth", &o->pallet_depth);
  get("place_run_in", &o->place_run_in);
  get("place_lateral_tolerance", &o->place_lateral_tolerance);
  get("place_align_timeout", &o->place_align_timeout);
  return o->valid(why);
}

/// The options of the whole core, as one node would hold them.
struct ForkliftOptions {
  LiftOptions lift;
  ApproachOptions approach;
  PickPlaceOptions pick_place;
};

template <typename Get>
bool readForkliftOptions(Get&& get, ForkliftOptions* o, std::string* why) {
  auto lift_get = [&get](const std::string& name, auto* value) { get("lift/" + name, value); };
  std::string w;
  if (!readLiftOptions(lift_get, &o->lift, &w)) {
    if (why) *why = "lift/" + w;
    return false;
  }
  return readApproachOptions(get, &o->approach, why) && readPickPlaceOptions(get, &o->pick_place, why);
}

}  // namespace mbot_forklift

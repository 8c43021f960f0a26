// Small plant models for the core tests: a DC lift (first-order motor, lead screw, hard bottom
// stop, optional jam / reversed wiring / gravity load) and a unicycle robot with tag sightings
// from a known tag pose.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "mbot_common/pose2d.h"

namespace mbot_forklift {
namespace testing {

/// The lift: duty -> steady-state speed (duty - dead band - load) * speed_per_duty, reached with
/// the time constant tau; the height is stopped hard at 0 (bottom) and at top_stop; the encoder
/// counts height / meters_per_tick from an arbitrary offset.
struct LiftPlant {
  double meters_per_tick = 1.0e-5;  ///< [m/tick]
  double speed_per_duty = 0.1;      ///< [m/s] at duty 1
  double tau = 0.05;                ///< [s] motor time constant
  double dead_band = 0.03;          ///< [duty] static friction
  double load_duty = 0.15;          ///< [duty] a pallet's weight, in duty
  double top_stop = 0.1;            ///< [m] hard stop at the top
  int64_t offset = 123456;          ///< [ticks] encoder count at height 0
  bool loaded = false;
  bool jammed = false;              ///< the screw does not turn (height frozen)
  bool reversed_motor = false;      ///< the motor's wires swapped
  double height = 0.03;             ///< [m] true height
  double speed = 0.0;               ///< [m/s]

  void step(double duty, double dt) {
    double d = reversed_motor ? -duty : duty;
    d -= loaded ? load_duty : 0.0;
    if (std::abs(d) <= dead_band) d = 0.0; else d -= d > 0 ? dead_band : -dead_band;
    const double v_ss = d * speed_per_duty;
    speed += (v_ss - speed) * (1.0 - std::exp(-dt / tau));
    if (jammed) speed = 0.0;
    height += speed * dt;
    if (height <= 0.0) {
      height = 0.0;
      speed = std::max(0.0, speed);
    }
    if (height >= top_stop) {
      height = top_stop;
      speed = std::min(0.0, speed);
    }
  }
  int64_t ticks() const { return offset + static_cast<int64_t>(std::floor(height / meters_per_tick)); }
};

/// An ideal unicycle.
struct Unicycle {
  mbot_common::Pose2D pose;
  void step(double v, double w, double dt) { pose = mbot_common::integrateArc(pose, v * dt, w * dt); }
};

/// A camera that sees a tag when it is in front within the field of view and range, and the
/// robot is on the side its face looks at (not too obliquely). Returns the tag face in base_link.
struct TagCamera {
  double half_fov = 0.6;     ///< [rad]
  double min_range = 0.15;   ///< [m]
  double max_range = 3.0;    ///< [m]
  double max_oblique = 1.2;  ///< [rad] between the face normal and the direction to the camera
  bool sees(const mbot_common::Pose2D& robot, const mbot_common::Pose2D& tag, mbot_common::Pose2D* tag_in_base) const {
    const mbot_common::Pose2D rel = mbot_common::between(robot, tag);
    const double range = std::hypot(rel.x, rel.y);
    if (range < min_range || range > max_range || rel.x <= 0.0) return false;
    if (std::abs(std::atan2(rel.y, rel.x)) > half_fov) return false;
    // The robot in the tag's frame: in front of the face (x > 0), within max_oblique.
    const mbot_common::Pose2D cam = mbot_common::between(tag, robot);
    if (cam.x <= 0.0 || std::abs(std::atan2(cam.y, cam.x)) > max_oblique) return false;
    *tag_in_base = rel;
    return true;
  }
};

}  // namespace testing
}  // namespace mbot_forklift

// Drives the robot from wherever it sees a pallet's tag to the standoff pose in front of the tag
// face: a smooth pose controller in polar coordinates (Astolfi 1999; Siegwart, Nourbakhsh &
// Scaramuzza, "Introduction to Autonomous Mobile Robots", 3.6.2.4) whose forward speed is
// limited by the remaining distance along the approach axis, so that the robot never drives
// past the standoff line. Between sightings the last tag estimate is kept in the odom frame and
// brought back to base_link with the current odometry. Core library: no ROS.
//
// Frames: the tag pose is given in base_link as (x, y, theta) where theta is the yaw of the tag
// face's outward normal (pointing from the face towards the side it is seen from; a tag seen
// head-on straight ahead has theta = pi). The standoff pose is `standoff` along that normal,
// facing the tag. Its frame, the "goal frame", has +x pointing at the tag: the robot is before
// the standoff line while its x in the goal frame is negative.
#pragma once

#include <string>

#include "mbot_common/pose2d.h"

namespace mbot_forklift {

struct ApproachOptions {
  double standoff = 0.25;            ///< [m] distance of the standoff pose from the tag face along its normal, > 0
  double k_rho = 0.8;                ///< [1/s] forward gain (v = k_rho * distance to the standoff line), > 0
  double k_alpha = 2.5;              ///< [1/s] gain on the bearing of the goal, > k_rho
  double k_beta = -0.8;              ///< [1/s] gain on the goal heading error, < 0
  double max_linear = 0.15;          ///< [m/s] forward speed limit, > 0
  double min_linear = 0.01;          ///< [m/s] creep speed before the standoff line (motor dead-band), [0, max_linear]
  double max_angular = 1.5;          ///< [rad/s] turn rate limit, > 0
  double max_linear_accel = 0.3;     ///< [m/s^2] speed-up limit (slowing down is never limited), > 0
  double max_angular_accel = 3.0;    ///< [rad/s^2] turn rate change limit, > 0
  double yaw_gain = 2.0;             ///< [1/s] in-place yaw correction at the standoff line, > 0
  double axis_tolerance = 0.005;     ///< [m] at the standoff line when closer than this along the axis, > 0
  double lateral_tolerance = 0.01;   ///< [m] aligned when the lateral offset is within this, > 0
  double yaw_tolerance = 0.0349;     ///< [rad] aligned when the yaw error is within this (2 deg), (0, pi)
  double tag_timeout = 2.0;          ///< [s] lost (stop) when the tag was not seen for longer than this, > 0
  double max_tag_bearing = 0.5;     ///< [rad] keep the tag's outer edge within this bearing from the camera (its half view, minus a margin): the turn rate is limited so that it does not leave, [0, pi/2) (0: off)
  double tag_half_width = 0.05;     ///< [m] half the width of what must stay in view (the tag with its white border), >= 0
  double camera_x = 0.08;           ///< [m] the camera's x in base_link (URDF camera_joint), where the bearing is measured from
  double view_gain = 3.0;           ///< [1/s] turn rate per rad of bearing beyond max_tag_bearing, >= 0
  bool valid(std::string* why) const;
};

/// kNoTag: never seen since reset(). kApproaching: driving (or turning in place at the line).
/// kAligned: at the standoff within the lateral tolerance and half the yaw tolerance, stopped. kMisaligned: at the
/// standoff line with the lateral offset out of tolerance, stopped (back off and retry).
/// kLost: not seen for longer than tag_timeout, stopped.
enum class ApproachStatus { kNoTag, kApproaching, kAligned, kMisaligned, kLost };
const char* approachStatusName(ApproachStatus s);

/// The robot's pose relative to the standoff pose (the goal frame).
struct ApproachErrors {
  double distance = 0.0;  ///< [m] remaining distance to the standoff line along the axis (< 0: past it)
  double lateral = 0.0;   ///< [m] offset across the axis (goal-frame y)
  double yaw = 0.0;       ///< [rad] heading error (goal-frame theta), (-pi, pi]
  double rho = 0.0;       ///< [m] distance to the standoff pose
};

struct ApproachCommand {
  double v = 0.0;  ///< [m/s]
  double w = 0.0;  ///< [rad/s]
  ApproachStatus status = ApproachStatus::kNoTag;
  ApproachErrors errors;         ///< from the current tag estimate (zeros with kNoTag)
  double since_seen = 0.0;       ///< [s] since the last sighting
};

class ApproachController {
 public:
  /// Throws std::invalid_argument when the options are invalid.
  explicit ApproachController(const ApproachOptions& opts = ApproachOptions());
  const ApproachOptions& options() const { return opts_; }

  /// Forgets the tag and the command history.
  void reset();
  /// A sighting at time t: the tag face in base_link, and the odometry pose at the image's time
  /// (the node interpolates it from its pose history; the current pose when latency is small).
  void observeTag(double t, const mbot_common::Pose2D& tag_in_base, const mbot_common::Pose2D& odom_at_image);
  bool hasTag() const { return have_tag_; }
  /// The tag estimate in odom / in base_link for the odometry pose `odom`.
  const mbot_common::Pose2D& tagInOdom() const { return tag_odom_; }
  mbot_common::Pose2D tagInBase(const mbot_common::Pose2D& odom) const;
  /// The standoff pose in odom (meaningful when hasTag()).
  mbot_common::Pose2D standoffInOdom() const;
  /// The errors for the robot at `odom` (zeros without a tag).
  ApproachErrors errors(const mbot_common::Pose2D& odom) const;
  /// Within lateral and yaw tolerance, and within axis_tolerance of the standoff line.
  bool withinTolerance(const ApproachErrors& e) const;

  /// One control cycle at time t with the current odometry pose.
  ApproachCommand update(double t, const mbot_common::Pose2D& odom);

 private:
  ApproachCommand stopped(ApproachStatus s, const ApproachErrors& e, double since);
  /// The turn rate `w` limited so that the tag does not leave the camera's view (max_tag_bearing).
  double keepInView(const mbot_common::Pose2D& odom, double v, double w) const;

  ApproachOptions opts_;
  bool have_tag_ = false;
  mbot_common::Pose2D tag_odom_;
  double seen_t_ = 0.0;
  bool have_t_ = false;
  double t_prev_ = 0.0;
  double v_prev_ = 0.0, w_prev_ = 0.0;
};

}  // namespace mbot_forklift

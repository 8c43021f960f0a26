// Pallets (movable boxes with one fork pocket through them and an AprilTag on the front face),
// the robot's fork plate, and the planar geometry the simulator's contact checks, the lidar and
// the camera share (oriented rectangles). Core library: no ROS headers.
#pragma once

#include <array>
#include <string>

#include "mbot_common/pose2d.h"

namespace mbot_sim {

/// A rectangle in the plane: centre, direction of its x axis, half extents along its axes.
struct OrientedRect {
  double cx = 0.0, cy = 0.0;  ///< centre [m]
  double c = 1.0, s = 0.0;    ///< cos and sin of the x axis's direction
  double hx = 0.0, hy = 0.0;  ///< half extents along the rectangle's x and y axes [m]

  /// The rectangle of half extents (hx, hy) centred at (ox, oy) in the frame `frame`.
  static OrientedRect inFrame(const mbot_common::Pose2D& frame, double ox, double oy, double hx, double hy);
  /// Half diagonal: every point of the rectangle is within this of the centre [m].
  double radius() const;
};

/// Distance [m] from (x, y) along the unit direction (dx, dy) to the rectangle (slab method):
/// 0 when (x, y) is inside, +Inf when the ray misses it.
double rayRectDistance(const OrientedRect& r, double x, double y, double dx, double dy);
/// Signed distance [m] from (x, y) to the rectangle: > 0 outside (the Euclidean distance),
/// <= 0 inside (minus the distance to the nearest edge).
double signedDistance(const OrientedRect& r, double x, double y);
/// Separating-axis test: > 0 when the rectangles overlap (their smallest overlap along the
/// four edge normals [m]), <= 0 when they are apart or touch (minus a separation along one).
double rectOverlap(const OrientedRect& a, const OrientedRect& b);

/// One pallet of a world file (`pallets: [{tag_id, x, y, yaw, ...}]`): a box of `width` (across
/// the front face) x `depth` (along its normal) x `height`, standing on the floor; one fork pocket
/// through the whole depth, centred across, `pocket_width` wide and `pocket_height` high from the
/// floor; an AprilTag (tag36h11, `tag_size` = black square) on the front face, centred across,
/// its centre at z = (pocket_height + height) / 2, 1.5 mm in front of the face.
struct PalletSpec {
  int tag_id = -1;                ///< tag36h11 id on the front face, 0..586; -1 = no tag
  double x = 0.0, y = 0.0;        ///< resting pose: centre of the footprint [m]
  double yaw = 0.0;               ///< the front (tag) face's outward normal [rad]
  double width = 0.20;            ///< [m] across the front face
  double depth = 0.12;            ///< [m] along the front face's normal
  double height = 0.12;           ///< [m]
  double pocket_width = 0.12;     ///< [m] fork pocket, centred across, through the depth
  double pocket_height = 0.03;    ///< [m] fork pocket, from the floor
  double tag_size = 0.07;         ///< [m] the tag's black square
  double load_duty = 0.15;        ///< [duty] its weight on the lift while carried

  /// Sizes positive, the pocket inside the face, the tag (with its white border, 10/8 of
  /// tag_size) on the face above the pocket, load_duty in [0, 1], tag_id in -1..586.
  bool valid(std::string* why = nullptr) const;
  mbot_common::Pose2D restingPose() const { return {x, y, yaw}; }
  /// The footprint at `pose`.
  OrientedRect footprint(const mbot_common::Pose2D& pose) const;
  /// The solid parts beside the pocket (the pallet's only parts from the floor up to
  /// pocket_height) at `pose`: the -y side, the +y side.
  std::array<OrientedRect, 2> sideBlocks(const mbot_common::Pose2D& pose) const;
  /// The tag's centre height above the pallet's underside [m].
  double tagCentreZ() const { return 0.5 * (pocket_height + height); }
};

/// Where a pallet is now.
struct PalletState {
  mbot_common::Pose2D pose;  ///< centre of the footprint; theta = the front face's normal
  double lift = 0.0;         ///< height of its underside above the floor [m] (0 resting)
  bool carried = false;      ///< on the forks and lifted: it moves rigidly with the robot
};

/// The forks: one plate in base_link, its back edge at x, centred across; its underside
/// base_height above the floor at lift height 0.
struct ForkOptions {
  double x = 0.10;             ///< [m] back edge of the plate in base_link
  double length = 0.06;        ///< [m] along base_link x
  double width = 0.08;         ///< [m] across
  double thickness = 0.004;    ///< [m]
  double base_height = 0.005;  ///< [m] underside above the floor at lift height 0
  /// [m] the forks are *in* a pallet (lifting lifts it) when the plate lies laterally inside
  /// its pocket and the tip is at least this far past the face it entered by.
  double engage_depth = 0.03;

  bool valid(std::string* why = nullptr) const;
  /// The plate for the robot at `robot`.
  OrientedRect plate(const mbot_common::Pose2D& robot) const;
};

/// True when the fork plate of the robot at `robot` lies laterally inside the pallet's pocket
/// (every corner within pocket_width / 2 of its centre line) and its tip is at least
/// engage_depth past the front face (forks pointing into the front) or the back face (into the
/// back: the pocket goes through). Heights are not checked.
bool forksEngaged(const ForkOptions& forks, const mbot_common::Pose2D& robot, const PalletSpec& pallet,
                  const mbot_common::Pose2D& pallet_pose);

}  // namespace mbot_sim

// What the simulated camera sees besides the grid: the wall height, AprilTags, coloured cones,
// distractors (coloured wall patches and floor marks) and pallets (which the lidar and the
// physics see too). Read from the optional keys of a world's map YAML (or of an extra scene
// file) or built into a built-in world, so ground truth is known. Core library: no ROS headers.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "mbot_sim/pallet.h"
#include "mbot_sim/world.h"

namespace mbot_sim {

/// An sRGB colour.
struct Rgb {
  uint8_t r = 0, g = 0, b = 0;
};

/// The cone colours (exactly these names in a world file).
enum class ConeColour { kRed, kOrange, kYellow, kGreen, kBlue, kViolet };
/// "red", "orange", "yellow", "green", "blue", "violet".
const char* coneColourName(ConeColour c);
/// False for any other name.
bool parseConeColour(const std::string& name, ConeColour* c);
/// The paint's sRGB colour: red (200, 30, 30), orange (240, 120, 20), yellow (230, 210, 30),
/// green (40, 160, 60), blue (30, 70, 200), violet (130, 50, 170).
Rgb coneColourRgb(ConeColour c);
/// All six, in the order above.
std::vector<ConeColour> allConeColours();

/// A tag36h11 AprilTag: a planar square standing vertically. `size` is the edge of the black
/// square [m] (as mbot_msgs/AprilTagDetection.size); the rendered quad includes the white
/// border, 10/8 of it. (x, y, z) is the tag's centre in the world [m]; its face (normal) points
/// toward `yaw` [rad]. Seen from the front, the tag's top is up (+z) and its right is
/// (-sin yaw, cos yaw, 0).
struct SceneTag {
  int id = 0;  ///< 0..586
  double size = 0.08;
  double x = 0.0, y = 0.0, z = 0.10, yaw = 0.0;
};

/// A right circular cone standing on the floor at (x, y) [m].
struct SceneCone {
  ConeColour colour = ConeColour::kRed;
  double x = 0.0, y = 0.0;
  double height = 0.15;  ///< [m]
  double radius = 0.05;  ///< base radius [m]
};

/// A coloured vertical rectangle (a poster, a stain): centre (x, y, z) [m], face toward `yaw`
/// [rad], `width` horizontal and `height` vertical [m].
struct WallPatch {
  double x = 0.0, y = 0.0, z = 0.1, yaw = 0.0;
  double width = 0.1, height = 0.1;
  Rgb colour;
};

/// A coloured rectangle on the floor: centre (x, y) [m], `length` along `yaw` [rad], `width`
/// across [m].
struct FloorMark {
  double x = 0.0, y = 0.0, width = 0.05, length = 0.3, yaw = 0.0;
  Rgb colour;
};

struct Scene {
  double wall_height = 0.25;  ///< walls are the occupied cells from z = 0 to this [m]
  double cone_height = 0.15;  ///< default cone height [m]
  double cone_radius = 0.05;  ///< default cone base radius [m]
  std::vector<SceneTag> tags;
  std::vector<SceneCone> cones;
  std::vector<WallPatch> wall_patches;
  std::vector<FloorMark> floor_marks;
  std::vector<PalletSpec> pallets;  ///< at their resting poses (the simulator moves them)
};

/// Number of codes of tag36h11 (valid ids 0..586).
constexpr int kTag36h11Codes = 587;

/// The optional scene keys of a map YAML: `wall_height`, `cone_height`, `cone_radius`,
/// `tags: [{id, size, x, y, z, yaw}]`, `cones: [{colour, x, y, [height], [radius]}]`,
/// `wall_patches: [{x, y, z, yaw, width, height, colour: [r, g, b]}]`,
/// `floor_marks: [{x, y, width, length, yaw, colour: [r, g, b]}]`,
/// `pallets: [{tag_id, x, y, yaw, [width], [depth], [height], [pocket_width], [pocket_height],
/// [tag_size], [load_duty]}]` (PalletSpec's defaults). Absent keys: defaults and no objects.
/// Throws WorldError naming the file (as "<what> '<path>'"), the key and the index of a
/// malformed entry (missing or mistyped field, unknown field, a colour name not in the list, an
/// id outside 0..586, a non-positive size, a pallet whose pocket or tag does not fit).
Scene loadSceneYaml(const std::string& yaml_path, const std::string& what = "map file");

/// Appends the objects of `extra` (tags, cones, wall patches, floor marks, pallets) to `scene`;
/// `scene`'s wall and default cone sizes stay.
void addSceneObjects(const Scene& extra, Scene* scene);

/// The scene of a built-in world on its grid `world`. `maze`: four tags (ids 0-3, 0.08 m,
/// centre 0.10 m high) 1.5 mm in front of wall faces the robot sees while exploring, placed by
/// ray casting on `world` so they sit on the rasterised face at any resolution, and six cones
/// (one of each colour) at cell centres, >= 0.2 m from every wall. The other built-in worlds
/// have no objects.
Scene builtinScene(const std::string& name, const GridWorld& world);

/// The scene of the world `spec` names (as makeWorld: a built-in name or a map YAML path).
Scene makeScene(const std::string& spec, const GridWorld& world);

/// Where a tag on a wall goes: from (x, y) cast a ray along `angle` [rad] on `world` to the
/// first wall face; the tag's centre is `standoff` [m] before the face (along the ray), its
/// face toward the ray's origin. Throws WorldError when no wall is within 10 m.
SceneTag tagOnWall(const GridWorld& world, int id, double size, double z, double x, double y, double angle,
                   double standoff = 0.0015);

}  // namespace mbot_sim

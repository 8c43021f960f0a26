// The simulated camera: renders what a pinhole camera on the robot sees of the world (floor,
// walls extruded from the grid, AprilTags with their true tag36h11 patterns, coloured cones,
// wall patches, floor marks and pallets with their tags, where they are now) into an rgb8
// image, with optional pixel noise, exposure changes and motion blur. Also: the camera's calibration file (ROS camera_calibration YAML) and its
// mount on the robot (from the URDF or from four numbers). Core library: no ROS headers.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "mbot_common/pose2d.h"
#include "mbot_sim/scene.h"
#include "mbot_sim/world.h"

namespace mbot_sim {

/// Thrown on a bad camera_info file or URDF; the message names the file (or text) and the key.
class CameraError : public std::runtime_error {
 public:
  explicit CameraError(const std::string& what) : std::runtime_error(what) {}
};

/// Pinhole intrinsics without distortion; pixel (u, v) has its centre at integer coordinates,
/// u to the right, v down (so the image centre of a 640 x 480 image is (319.5, 239.5)).
struct CameraIntrinsics {
  int width = 640;
  int height = 480;
  double fx = 500.0, fy = 500.0;  ///< [px]
  double cx = 319.5, cy = 239.5;  ///< [px]
};

/// The content of a ROS camera_calibration YAML (sensor_msgs/CameraInfo's fields).
struct CameraInfoFile {
  CameraIntrinsics intrinsics;  ///< from image_width, image_height and camera_matrix
  std::string camera_name;
  std::string distortion_model = "plumb_bob";
  std::vector<double> distortion;  ///< D
  std::array<double, 9> camera_matrix{};         ///< K, row-major
  std::array<double, 9> rectification_matrix{};  ///< R
  std::array<double, 12> projection_matrix{};    ///< P
};

/// Reads image_width, image_height, camera_name, camera_matrix, distortion_model,
/// distortion_coefficients, rectification_matrix and projection_matrix (each matrix with rows,
/// cols, data). The renderer has no distortion, so every distortion coefficient must be 0; K
/// must be a pinhole matrix (zero skew) and P's focal lengths and centre equal K's. Throws
/// CameraError naming the file and the key.
CameraInfoFile loadCameraInfoYaml(const std::string& path);
/// The file the defaults of CameraIntrinsics describe (config/camera_info.yaml's content).
CameraInfoFile defaultCameraInfo();

/// A rigid transform: p_parent = rotation * p_child + translation; rotation row-major.
struct Transform3 {
  std::array<double, 9> rotation{{1, 0, 0, 0, 1, 0, 0, 0, 1}};
  std::array<double, 3> translation{{0, 0, 0}};
};
/// URDF convention: rotation = Rz(yaw) Ry(pitch) Rx(roll).
Transform3 transformFromXyzRpy(double x, double y, double z, double roll, double pitch, double yaw);
Transform3 compose(const Transform3& a, const Transform3& b);  ///< a * b

/// camera_link in base_link (the URDF's camera_joint: xyz (0.08, 0, 0.10), no rotation by
/// default); camera_optical is camera_link rotated rpy (-pi/2, 0, -pi/2).
struct CameraMount {
  double x = 0.08, y = 0.0, z = 0.10;  ///< [m]
  double pitch = 0.0;                  ///< [rad], positive looks down (a rotation about y)
  /// base_link -> camera_optical.
  Transform3 baseToOptical() const;
};

/// base_link -> camera_optical from a URDF's text: the origins of the joint whose child is
/// `camera_link` (parent base_link) and of the joint whose child is `camera_optical` (parent
/// camera_link), xyz and rpy (absent = 0). Throws CameraError naming the joint and attribute.
Transform3 cameraFromUrdf(const std::string& urdf_xml);

/// The optical frame's pose in the world for the robot at `robot` (z = 0 is the floor).
Transform3 cameraPoseInWorld(const mbot_common::Pose2D& robot, const Transform3& base_to_optical);

struct CameraRendererOptions {
  CameraIntrinsics intrinsics;
  Rgb floor_colour{150, 138, 120};      ///< a light wooden floor
  Rgb wall_colour{215, 212, 205};       ///< white-ish wall faces
  Rgb background_colour{95, 100, 110};  ///< everything above the walls
  Rgb pallet_colour{176, 128, 72};      ///< a pallet's wood
  Rgb pocket_colour{38, 30, 24};        ///< a pallet's fork pocket opening (dark)
  double floor_texture = 6.0;   ///< amplitude of the floor's smooth grain [grey levels], 0 = uniform
  double noise_sigma = 2.0;     ///< Gaussian pixel noise [grey levels], 0 = off
  double exposure_jitter = 0.05;  ///< std dev of the per-frame gain around 1, 0 = off
  /// Exposure time [s] for motion blur, 0 = off (the default: it adds ~1 ms to a ~2 ms
  /// frame): a horizontal box blur over the image shift a
  /// pure yaw rotation at the given yaw rate makes during the exposure (centred on the stamp).
  double exposure_time = 0.0;
  int seed = 1;  ///< noise and exposure generator seed (frame k of a seed is always the same)

  bool valid(std::string* why) const;
};

/// Per-pixel surface labels (ground truth for tests and tools).
enum class PixelLabel : uint8_t { kBackground = 0, kFloor, kWall, kTag, kWallPatch, kFloorMark, kCone, kPallet };

class CameraRenderer {
 public:
  /// Keeps references to `world` and `scene`; both must outlive the renderer. Throws
  /// std::invalid_argument on invalid options.
  CameraRenderer(const CameraRendererOptions& opts, const GridWorld& world, const Scene& scene);
  ~CameraRenderer();

  /// Renders the view of the optical frame at `camera` (camera_optical in the world) into
  /// `rgb` (width * height * 3 bytes, rgb8, row-major, top row first). `yaw_rate` [rad/s] is
  /// the robot's for motion blur. Noise and exposure are drawn from the frame counter's
  /// generator (frame 0, 1, ... of a seed); `labels` (optional) receives the surface of each
  /// pixel's centre. `pallets`: where the scene's pallets are now (one per scene pallet, e.g.
  /// Simulator::palletStates(); nullptr: all at their resting poses): each is drawn as a box
  /// (four faces and the top, the bottom when lifted, shaded like the walls) with its pocket's
  /// openings dark on the front and back faces and its tag 1.5 mm in front of the front face.
  /// One call at a time (it uses the renderer's buffers); it only reads `world` (the grid,
  /// never its distance field), `scene` and `pallets`, so it may run on another thread than the
  /// one stepping the simulator.
  void render(const Transform3& camera, double yaw_rate, std::vector<uint8_t>* rgb,
              std::vector<uint8_t>* labels = nullptr, const std::vector<PalletState>* pallets = nullptr);

  const CameraRendererOptions& options() const { return opts_; }
  uint64_t framesRendered() const { return frame_; }

 private:
  struct Impl;
  CameraRendererOptions opts_;
  const GridWorld& world_;
  const Scene& scene_;
  std::unique_ptr<Impl> impl_;
  uint64_t frame_ = 0;
};

/// The tag36h11 pattern of `id` from libapriltag: 10 x 10 cells, row 0 at the top as printed,
/// 1 = white, 0 = black (outer ring white, next ring black, 6 x 6 data bits).
std::array<uint8_t, 100> tag36h11Pattern(int id);

}  // namespace mbot_sim

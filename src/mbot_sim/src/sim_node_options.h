// Parameters of mbot_sim_node: the node's own options and its whole parameter table (no ROS,
// so the config test reads config/sim.yaml through the same tables).
#pragma once

#include <string>

#include "mbot_common/params.h"
#include "mbot_firmware_bridge/wheel_calibration.h"
#include "mbot_sim/camera_renderer.h"
#include "mbot_sim/maze_generator.h"
#include "mbot_sim/simulator.h"
#include "mbot_sim/simulator_params.h"

namespace mbot_sim {

/// Parameters of the node itself (the core's are SimulatorOptions).
struct SimNodeOptions {
  std::string world = "maze";   ///< built-in world name or map YAML path
  double resolution = 0.01;     ///< built-in world resolution [m]
  bool unknown_is_wall = true;  ///< a map YAML's unknown cells (neither free nor occupied) are walls
  double speedup = 1.0;         ///< simulated s per wall s; 0 = as fast as possible
  double clock_rate = 200.0;    ///< /clock publication rate in simulated time [Hz]
  std::string map_frame = "map";
  std::string base_frame = "base_link";
  std::string laser_frame = "laser";
  std::string imu_frame = "imu_link";
  bool publish_world_map = true;  ///< latched `ground_truth/map` (the world as an OccupancyGrid)
  /// A scene YAML (a world file's scene keys: tags, cones, wall_patches, floor_marks, pallets)
  /// whose objects are added to the world's scene; "" = none.
  std::string scene_file;

  bool valid(std::string* why) const {
    mbot_common::ParamCheck c(why);
    c.require(speedup >= 0.0 && speedup <= 10000.0,
              "speedup must be in [0, 10000] (0 = as fast as possible), got " + mbot_common::ParamRecorder::number(speedup))
        .range("clock_rate", clock_rate, 1.0, 100000.0, "Hz")
        .range("resolution", resolution, 0.005, 0.1, "m");
    return c.ok();
  }
};

template <typename Get>
bool readSimNodeOptions(Get&& get, SimNodeOptions* o, std::string* why) {
  get("world", &o->world);
  get("resolution", &o->resolution);
  get("unknown_is_wall", &o->unknown_is_wall);
  get("speedup", &o->speedup);
  get("clock_rate", &o->clock_rate);
  get("map_frame", &o->map_frame);
  get("base_frame", &o->base_frame);
  get("laser_frame", &o->laser_frame);
  get("imu_frame", &o->imu_frame);
  get("publish_world_map", &o->publish_world_map);
  get("scene_file", &o->scene_file);
  return o->valid(why);
}

/// The simulated camera's node parameters (`camera_*`); the renderer's own options are
/// CameraRendererOptions (noise, exposure, motion blur; the intrinsics come from the file).
struct CameraNodeOptions {
  bool enabled = true;              ///< publish camera/camera_info, and camera/image_raw when subscribed
  double rate = 10.0;               ///< images per simulated second [Hz]
  std::string info_file;            ///< camera_calibration YAML; "" = mbot_sim's config/camera_info.yaml
  std::string frame = "camera_optical";
  /// camera_link on base_link when ~robot_description has no camera joints (the URDF's values).
  CameraMount mount;
  CameraRendererOptions render;

  bool valid(std::string* why) const {
    mbot_common::ParamCheck c(why);
    c.range("camera_rate", rate, 0.1, 100.0, "Hz")
        .notEmpty("camera_frame", frame)
        .finite("camera_x", mount.x, "m")
        .finite("camera_y", mount.y, "m")
        .range("camera_z", mount.z, 0.0, 10.0, "m")
        .range("camera_pitch", mount.pitch, -1.5, 1.5, "rad");
    return c.ok() && render.valid(why);
  }
};

template <typename Get>
bool readCameraNodeOptions(Get&& get, CameraNodeOptions* o, std::string* why) {
  get("camera_enabled", &o->enabled);
  get("camera_rate", &o->rate);
  get("camera_info_file", &o->info_file);
  get("camera_frame", &o->frame);
  get("camera_x", &o->mount.x);
  get("camera_y", &o->mount.y);
  get("camera_z", &o->mount.z);
  get("camera_pitch", &o->mount.pitch);
  get("camera_noise_sigma", &o->render.noise_sigma);
  get("camera_exposure_jitter", &o->render.exposure_jitter);
  get("camera_exposure_time", &o->render.exposure_time);
  return o->valid(why);
}

/// Everything mbot_sim_node reads.
struct SimNodeConfig {
  SimNodeOptions node;
  MazeOptions maze;  ///< the `maze_gen` world (read whatever ~world is, so a typo is caught)
  CameraNodeOptions camera;
  SimulatorOptions sim;
};

/// The node's whole table: its options, the maze generator's (~maze_*), ~calibration/* (what
/// the virtual firmware believes, loaded from a calibration file; the bridge's table) and the
/// simulator's options (everything else: config/sim.yaml).
/// A calibration file with UMBmark's kinematic keys (wheel_radius, track: what odometry
/// believes) is accepted and checked; the simulator's own kinematics are `kinematics_truth`.
template <typename Get>
bool readSimNodeConfig(Get&& get, SimNodeConfig* c, std::string* why) {
  mbot_firmware_bridge::KinematicCalibration odometry_only;
  return readSimNodeOptions(get, &c->node, why) && readMazeOptions(get, &c->maze, why) &&
         readCameraNodeOptions(get, &c->camera, why) &&
         mbot_firmware_bridge::readCalibration(get, &c->sim.calibration, why, "calibration", &odometry_only) &&
         readSimulatorOptions(get, &c->sim, why);
}

}  // namespace mbot_sim

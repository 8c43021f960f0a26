// render_camera --world W --pose "x y theta" --out IMG.ppm [--camera-info F] [--seed N] [--no-noise]
//               [--resolution R] [--urdf F] [--scene F]
// Renders the simulated camera's image (the simulator's renderer, world and scene) for the
// robot at pose (x, y, theta) [m, m, rad] in world W (a built-in name or a map YAML, as the
// simulator's ~world) and writes it as a binary PPM (P6). No roscore. Exit 2 on a bad command
// line, world or pose (in a wall or outside the world), 1 on other errors.
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "mbot_common/tool_args.h"
#include "mbot_sim/camera_renderer.h"
#include "mbot_sim/scene.h"
#include "mbot_sim/world.h"

namespace {

const char* kUsage =
    "usage: render_camera --world W --pose \"x y theta\" --out IMG.ppm [--camera-info F] [--seed N] [--no-noise]\n"
    "                     [--resolution R] [--urdf F] [--scene F]\n"
    "  W: a built-in world (empty, convex, maze, maze_gen, corridor_loop, large_floor) or a map YAML\n"
    "  --camera-info: ROS camera_calibration YAML (default: 640x480, fx = fy = 500, the shipped config)\n"
    "  --seed: noise and exposure seed (default 1); --no-noise: no pixel noise, no exposure change\n"
    "  --resolution: built-in world grid [m] (default 0.01); --urdf: camera mount from this URDF\n"
    "    (default: camera_link at (0.08, 0, 0.10) on base_link, as mbot_bringup's URDF)\n"
    "  --scene: a scene YAML whose objects (tags, cones, pallets, ...) are added, as the simulator's ~scene_file\n";

struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

std::vector<double> parsePose(const std::string& text) {
  std::istringstream in(text);
  std::vector<double> v;
  std::string tok;
  while (in >> tok) v.push_back(mbot_common::ToolArgs::parseNumber(tok, "--pose"));
  if (v.size() != 3) throw UsageError("--pose must be three numbers \"x y theta\", got \"" + text + "\"");
  return v;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace mbot_sim;  // NOLINT
  std::string out_path;
  CameraRendererOptions opts;
  GridWorld world;
  Scene scene;
  Transform3 mount = CameraMount().baseToOptical();
  mbot_common::Pose2D pose;
  try {
    mbot_common::ToolArgs a(argc, argv);
    if (a.flag("--help") || a.flag("-h")) {
      std::fputs(kUsage, stdout);
      return 0;
    }
    const std::string world_spec = a.take("--world");
    const std::string pose_text = a.take("--pose");
    out_path = a.take("--out");
    const std::string info_path = a.take("--camera-info");
    const std::string urdf_path = a.take("--urdf");
    const std::string scene_path = a.take("--scene");
    opts.seed = a.integer("--seed", 1);
    const double resolution = a.number("--resolution", 0.01);
    if (a.flag("--no-noise")) {
      opts.noise_sigma = 0.0;
      opts.exposure_jitter = 0.0;
    }
    a.done();
    if (world_spec.empty() || pose_text.empty() || out_path.empty()) {
      throw UsageError("--world, --pose and --out are required");
    }
    if (opts.seed < 0) throw UsageError("--seed must be >= 0");
    const std::vector<double> p = parsePose(pose_text);
    pose = {p[0], p[1], p[2]};
    world = makeWorld(world_spec, resolution);
    scene = makeScene(world_spec, world);
    if (!scene_path.empty()) addSceneObjects(loadSceneYaml(scene_path, "scene file"), &scene);
    int cx, cy;
    if (!world.worldToCell(pose.x, pose.y, &cx, &cy)) {
      throw UsageError("--pose (" + pose_text + ") is outside the world");
    }
    if (world.occupied(cx, cy)) throw UsageError("--pose (" + pose_text + ") is inside a wall");
    opts.intrinsics = info_path.empty() ? defaultCameraInfo().intrinsics : loadCameraInfoYaml(info_path).intrinsics;
    if (!urdf_path.empty()) {
      std::ifstream f(urdf_path);
      if (!f) throw UsageError("--urdf: cannot open '" + urdf_path + "'");
      std::stringstream ss;
      ss << f.rdbuf();
      mount = cameraFromUrdf(ss.str());
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "render_camera: error: %s\n%s", e.what(), kUsage);
    return 2;
  }
  try {
    CameraRenderer renderer(opts, world, scene);
    std::vector<uint8_t> rgb;
    renderer.render(cameraPoseInWorld(pose, mount), 0.0, &rgb);
    std::ofstream out(out_path, std::ios::binary);
    if (!out) throw std::runtime_error("cannot write '" + out_path + "'");
    out << "P6\n" << opts.intrinsics.width << " " << opts.intrinsics.height << "\n255\n";
    out.write(reinterpret_cast<const char*>(rgb.data()), static_cast<std::streamsize>(rgb.size()));
    if (!out) throw std::runtime_error("write to '" + out_path + "' failed");
    std::printf("render_camera: %s: %d x %d, world '%s' (%zu tags, %zu cones), pose (%g, %g, %g)\n", out_path.c_str(),
                opts.intrinsics.width, opts.intrinsics.height, world.name().c_str(), scene.tags.size(),
                scene.cones.size(), pose.x, pose.y, pose.theta);
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "render_camera: error: %s\n", e.what());
    return 1;
  }
}

// Benchmark (not a test): simulated seconds per wall second of the simulator core on one
// thread, driving a fixed command pattern, in the built-in maze, a generated 8 x 8 maze
// (maze_gen), a BotLab-sized map file (800 x 800 cells at 0.025 m, unknown cells as walls) and
// the empty arena with two pallets (one of them carried); then the camera: render time per
// frame and the simulator with the camera on. Prints tables.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include <algorithm>

#include "mbot_sim/camera_renderer.h"
#include "mbot_sim/maze_generator.h"
#include "mbot_sim/scene.h"
#include "mbot_sim/simulator.h"
#include "mbot_sim/world.h"

namespace {

struct Config {
  std::string world;  // a built-in name or a map YAML
  int beams;
  double lidar_rate;
  double resolution;  // of a built-in world; a map file has its own
  std::string label;
  int pallets = 0;     // 0, or 2: one with its pocket on the forks (carry: lifted), one aside
  bool carry = false;
};

// Two pallets in the empty arena: one whose pocket the forks are in when the robot starts at
// (0.14, 0) facing +x, one 1.2 m away.
std::vector<mbot_sim::PalletSpec> benchPallets() {
  mbot_sim::PalletSpec a, b;
  a.tag_id = 0;
  a.x = 0.31;
  a.yaw = M_PI;
  b.tag_id = 1;
  b.x = -0.8;
  b.y = 0.8;
  return {a, b};
}

// An 8 x 8 maze of 0.6 m cells with a few loops (the explorer's benchmark mazes).
mbot_sim::MazeOptions benchMaze() {
  mbot_sim::MazeOptions m;
  m.maze_seed = 3;
  m.maze_cells = 8;
  m.maze_loops = 0.1;
  m.maze_rooms = 1;
  return m;
}

// A map like a BotLab SLAM map: 800 x 800 cells at 0.025 m (20 x 20 m) with a generated maze
// (6 x 6 cells, walls occupied, inside free) in an unknown (205) outside; written once to /tmp.
std::string writeBotlabMap() {
  mbot_sim::MazeOptions mo;
  mo.maze_seed = 7;
  const mbot_sim::GridWorld maze = mbot_sim::makeMazeWorld(mo, 0.025);
  const mbot_common::GridGeometry geo{800, 800, 0.025, -10.0, -10.0};
  std::vector<int8_t> cells(geo.size(), -1);
  for (int cy = 0; cy < geo.height; ++cy) {
    for (int cx = 0; cx < geo.width; ++cx) {
      const double x = geo.cellCentreX(cx), y = geo.cellCentreY(cy);
      int mx, my;
      if (maze.worldToCell(x, y, &mx, &my) && maze.occupied(mx, my)) {
        cells[geo.index(cx, cy)] = 100;
      } else if (std::abs(x - 1.5) < 1.775 && std::abs(y - 1.5) < 1.775) {  // inside the outer wall
        cells[geo.index(cx, cy)] = 0;
      }
    }
  }
  const std::string path = "/tmp/mbot_sim_bench_botlab_800.yaml";
  mbot_sim::saveMapYaml(path, geo, cells);
  return path;
}

double runOnce(const Config& c, double sim_seconds, size_t* scans_out, double* setup_ms) {
  mbot_sim::SimulatorOptions o;
  o.lidar.beams = c.beams;
  o.lidar.rate = c.lidar_rate;
  o.seed = 7;
  if (c.pallets > 0) o.start.x = 0.14;
  const auto t_setup = std::chrono::steady_clock::now();
  mbot_sim::Simulator sim(o, mbot_sim::makeWorld(c.world, c.resolution, benchMaze(), true),
                          c.pallets > 0 ? benchPallets() : std::vector<mbot_sim::PalletSpec>{});
  mbot_sim::SimOutputs out;
  size_t scans = 0;
  const auto t0 = std::chrono::steady_clock::now();
  *setup_ms = std::chrono::duration<double, std::milli>(t0 - t_setup).count();
  const int64_t step = sim.physicsStepNs();
  const int64_t end = static_cast<int64_t>(sim_seconds * 1e9);
  while (sim.timeNs() < end) {
    // A slow spin with a little forward motion keeps the robot in its maze cell.
    const double t = sim.time();
    sim.commandVelocity(0.05 * std::sin(t), 1.0);
    // Carrying: up until the pallet is lifted, then the duty that holds it (its weight).
    if (c.carry) sim.commandLift(sim.palletStates()[0].lift < 0.01 ? 0.5 : 0.15);
    out.clear();
    sim.advanceTo(sim.timeNs() + step, &out);
    scans += out.scans.size();
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  *scans_out = scans;
  return sim_seconds / wall;
}

// The simulator in the built-in maze with the camera rendering at `camera_rate` (0 = off) of
// simulated time, at the pose of each image; simulated s per wall s, and each frame's time.
double runWithCamera(double sim_seconds, double camera_rate, std::vector<double>* frame_ms) {
  mbot_sim::SimulatorOptions o;
  o.seed = 7;
  mbot_sim::Simulator sim(o, mbot_sim::makeWorld("maze", 0.01));
  const mbot_sim::Scene scene = mbot_sim::makeScene("maze", sim.world());
  mbot_sim::CameraRendererOptions co;  // the defaults: noise and exposure jitter, no motion blur
  mbot_sim::CameraRenderer renderer(co, sim.world(), scene);
  const mbot_sim::Transform3 mount = mbot_sim::CameraMount().baseToOptical();
  std::vector<uint8_t> rgb;
  mbot_sim::SimOutputs out;
  int64_t index = 0;
  const int64_t step = sim.physicsStepNs();
  const int64_t end = static_cast<int64_t>(sim_seconds * 1e9);
  const auto t0 = std::chrono::steady_clock::now();
  while (sim.timeNs() < end) {
    sim.commandVelocity(0.05 * std::sin(sim.time()), 1.0);
    out.clear();
    sim.advanceTo(sim.timeNs() + step, &out);
    if (camera_rate > 0.0 && sim.timeNs() >= static_cast<int64_t>(std::llround(index * 1e9 / camera_rate))) {
      ++index;
      const auto f0 = std::chrono::steady_clock::now();
      renderer.render(mbot_sim::cameraPoseInWorld(sim.pose(), mount), sim.yawRate(), &rgb);
      frame_ms->push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - f0).count());
    }
  }
  return sim_seconds / std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// Render time per frame [ms] over a fixed set of maze views (every cell centre, 8 headings).
// effects 0: none; 1: the defaults (noise, exposure); 2: also motion blur (8 ms at 1 rad/s);
// 3: the defaults at the start pose only (camera_rtf.sh's view: wall and tag 0, 22 % of the
// image, no floor), 400 times; 4: the defaults, the empty arena with a pallet at the standoff
// (its face and tag fill most of the image) and one 1.2 m away, 400 times.
std::vector<double> renderTimes(int effects) {
  const mbot_sim::GridWorld world = mbot_sim::makeWorld(effects == 4 ? "empty" : "maze", 0.01);
  mbot_sim::Scene scene = mbot_sim::makeScene(effects == 4 ? "empty" : "maze", world);
  if (effects == 4) scene.pallets = benchPallets();
  mbot_sim::CameraRendererOptions co;
  if (effects == 0) co.noise_sigma = co.exposure_jitter = 0.0;
  if (effects == 2) co.exposure_time = 0.008;
  mbot_sim::CameraRenderer renderer(co, world, scene);
  const mbot_sim::Transform3 mount = mbot_sim::CameraMount().baseToOptical();
  std::vector<uint8_t> rgb;
  std::vector<double> ms;
  if (effects >= 3) {
    for (int k = 0; k < 400; ++k) {
      const auto f0 = std::chrono::steady_clock::now();
      renderer.render(mbot_sim::cameraPoseInWorld(mbot_common::Pose2D{0.0, 0.0, 0.0}, mount), 0.0, &rgb);
      ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - f0).count());
    }
    return ms;
  }
  for (int rep = 0; rep < 2; ++rep) {
    for (int c = 0; c < 5; ++c) {
      for (int r = 0; r < 5; ++r) {
        for (int k = 0; k < 8; ++k) {
          const mbot_common::Pose2D p{0.6 * c, 0.6 * (r - 2), k * M_PI / 4};
          const auto f0 = std::chrono::steady_clock::now();
          renderer.render(mbot_sim::cameraPoseInWorld(p, mount), 1.0, &rgb);
          ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - f0).count());
        }
      }
    }
  }
  return ms;
}

double percentile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v[std::min(v.size() - 1, static_cast<size_t>(q * (v.size() - 1) + 0.5))];
}

}  // namespace

int main(int argc, char** argv) {
  const double sim_seconds = argc > 1 ? std::atof(argv[1]) : 60.0;
  const std::string botlab = writeBotlabMap();
  const std::vector<Config> configs = {
      {"maze", 360, 8.0, 0.01, "maze"},
      {"maze", 720, 8.0, 0.01, "maze"},
      {"maze", 360, 8.0, 0.05, "maze"},
      {"maze", 720, 8.0, 0.05, "maze"},
      {"maze", 360, 15.0, 0.01, "maze"},
      {"empty", 360, 8.0, 0.01, "empty"},
      {"maze_gen", 360, 8.0, 0.01, "maze_gen 8x8"},
      {"maze_gen", 720, 8.0, 0.01, "maze_gen 8x8"},
      {botlab, 360, 8.0, 0.025, "botlab 800x800"},
      {botlab, 720, 8.0, 0.025, "botlab 800x800"},
      {"empty", 360, 8.0, 0.01, "empty 2 pallets", 2, false},
      {"empty", 360, 8.0, 0.01, "empty 2, carry", 2, true},
  };
  std::printf("mbot_sim core benchmark: %.0f simulated s per configuration, one thread\n", sim_seconds);
  std::printf("physics 1000 Hz, firmware 220 Hz, IMU 200 Hz, ground truth 50 Hz (target >= 20x)\n\n");
  std::printf("| world          | cells     | beams | lidar Hz | resolution m | setup ms | scans | sim s / wall s |\n");
  std::printf("|----------------|-----------|-------|----------|--------------|----------|-------|----------------|\n");
  for (const auto& c : configs) {
    size_t scans = 0;
    double setup_ms = 0.0;
    const double factor = runOnce(c, sim_seconds, &scans, &setup_ms);
    const mbot_sim::GridWorld w = mbot_sim::makeWorld(c.world, c.resolution, benchMaze(), true);
    const std::string cells = std::to_string(w.width()) + "x" + std::to_string(w.height());
    std::printf("| %-14s | %-9s | %5d | %8.1f | %12.3f | %8.1f | %5zu | %14.1f |\n", c.label.c_str(), cells.c_str(),
                c.beams, c.lidar_rate, w.resolution(), setup_ms, scans, factor);
    std::fflush(stdout);
  }

  std::printf("\ncamera: 640 x 480 rgb8 in the built-in maze (4 tags, 6 cones), one thread\n\n");
  std::printf("| camera render                                  | frames | median ms | p95 ms |\n");
  std::printf("|------------------------------------------------|--------|-----------|--------|\n");
  const char* labels[] = {"200 maze views x2, no effects", "200 maze views x2, defaults (noise, exposure)",
                          "200 maze views x2, defaults + 8 ms blur", "start view (tag 0 close), defaults",
                          "empty, pallet at the standoff + 1, defaults"};
  for (int effects : {0, 1, 2, 3, 4}) {
    const auto ms = renderTimes(effects);
    std::printf("| %-46s | %6zu | %9.2f | %6.2f |\n", labels[effects], ms.size(), percentile(ms, 0.5),
                percentile(ms, 0.95));
  }
  std::printf("\n| simulator in the maze (360 beams, 8 Hz) | frames | median ms | p95 ms | sim s / wall s |\n");
  std::printf("|-----------------------------------------|--------|-----------|--------|----------------|\n");
  for (double rate : {0.0, 10.0}) {
    std::vector<double> ms;
    const double factor = runWithCamera(sim_seconds, rate, &ms);
    std::printf("| %-39s | %6zu | %9.2f | %6.2f | %14.1f |\n", rate > 0 ? "camera on (defaults), 10 Hz, every frame" : "camera off",
                ms.size(), percentile(ms, 0.5), percentile(ms, 0.95), factor);
    std::fflush(stdout);
  }
  return 0;
}

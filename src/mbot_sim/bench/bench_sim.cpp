// Benchmark (not a test): simulated seconds per wall second of the simulator core on one
// thread, driving a fixed command pattern, in the built-in maze, a generated 8 x 8 maze
// (maze_gen) and a BotLab-sized map file (800 x 800 cells at 0.025 m, unknown cells as walls).
// Prints a table.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "mbot_sim/maze_generator.h"
#include "mbot_sim/simulator.h"
#include "mbot_sim/world.h"

namespace {

struct Config {
  std::string world;  // a built-in name or a map YAML
  int beams;
  double lidar_rate;
  double resolution;  // of a built-in world; a map file has its own
  std::string label;
};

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
  const auto t_setup = std::chrono::steady_clock::now();
  mbot_sim::Simulator sim(o, mbot_sim::makeWorld(c.world, c.resolution, benchMaze(), true));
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
    out.clear();
    sim.advanceTo(sim.timeNs() + step, &out);
    scans += out.scans.size();
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  *scans_out = scans;
  return sim_seconds / wall;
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
  return 0;
}

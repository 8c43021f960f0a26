// Benchmark (not a test): simulated seconds per wall second of the simulator core on one
// thread, in the maze world, driving a fixed command pattern. Prints a table.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "mbot_sim/simulator.h"
#include "mbot_sim/world.h"

namespace {

struct Config {
  std::string world;
  int beams;
  double lidar_rate;
  double resolution;
};

double runOnce(const Config& c, double sim_seconds, size_t* scans_out) {
  mbot_sim::SimulatorOptions o;
  o.lidar.beams = c.beams;
  o.lidar.rate = c.lidar_rate;
  o.seed = 7;
  mbot_sim::Simulator sim(o, mbot_sim::makeBuiltinWorld(c.world, c.resolution));
  mbot_sim::SimOutputs out;
  size_t scans = 0;
  const auto t0 = std::chrono::steady_clock::now();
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
  const std::vector<Config> configs = {
      {"maze", 360, 8.0, 0.01},  {"maze", 720, 8.0, 0.01},  {"maze", 360, 8.0, 0.05},
      {"maze", 720, 8.0, 0.05},  {"maze", 360, 15.0, 0.01}, {"empty", 360, 8.0, 0.01},
  };
  std::printf("mbot_sim core benchmark: %.0f simulated s per configuration, one thread\n", sim_seconds);
  std::printf("physics 1000 Hz, firmware 220 Hz, IMU 200 Hz, ground truth 50 Hz (target >= 20x)\n\n");
  std::printf("| world | beams | lidar Hz | resolution m | scans | sim s / wall s |\n");
  std::printf("|-------|-------|----------|--------------|-------|----------------|\n");
  for (const auto& c : configs) {
    size_t scans = 0;
    const double factor = runOnce(c, sim_seconds, &scans);
    std::printf("| %-5s | %5d | %8.1f | %12.3f | %5zu | %14.1f |\n", c.world.c_str(), c.beams,
                c.lidar_rate, c.resolution, scans, factor);
    std::fflush(stdout);
  }
  return 0;
}

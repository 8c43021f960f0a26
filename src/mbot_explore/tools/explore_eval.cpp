// explore_eval: coverage of a map against the world it was made in (no roscore).
//   explore_eval --world WORLD.yaml --map MAP.yaml --start X Y [--robot-radius 0.1]
//                [--occupied-threshold 50] [--wall-tolerance M (default: the map's resolution)]
// Prints one JSON line {"coverage": c, "known": k, "reachable_area_m2": a, "covered_area_m2": b,
// "band_area_m2": w, "wall_tolerance_m": t}; exit 0 (see mbot_explore/coverage.h).
// An unreadable map, a start off the reachable floor or a bad argument: the reason on stderr,
// exit 1 (2 for a bad command line).
#include <cstdio>
#include <iostream>
#include <string>

#include "mbot_common/grid_geometry.h"
#include "mbot_common/tool_args.h"
#include "mbot_common/tool_params.h"
#include "mbot_explore/coverage.h"
#include "mbot_mapping/map_io.h"

namespace {
struct LoadedMap {
  mbot_common::GridGeometry geometry;
  std::vector<int8_t> values;
};

LoadedMap load(const std::string& path) {
  const mbot_mapping::OccupancyMap m = mbot_mapping::loadMapServer(path);
  if (m.origin_yaw != 0.0) throw std::runtime_error(path + ": a rotated map is not supported");
  LoadedMap out;
  out.geometry = m.geometry();
  out.values = m.data;
  return out;
}
}  // namespace

int main(int argc, char** argv) {
  std::string world_path, map_path;
  std::vector<double> start;
  double radius = 0.1;
  int threshold = 50;
  double tolerance = -1.0;  // the map's resolution
  try {
    mbot_common::ToolArgs a(argc, argv);
    if (a.flag("--help") || argc < 2) {
      std::cout << "usage: explore_eval --world WORLD.yaml --map MAP.yaml --start X Y [--robot-radius 0.1]\n"
                   "                    [--occupied-threshold 50] [--wall-tolerance M (default: the map's resolution)]\n";
      return argc < 2 ? 2 : 0;
    }
    world_path = a.take("--world");
    map_path = a.take("--map");
    start = a.numbers("--start", 2);
    radius = a.number("--robot-radius", radius);
    threshold = a.integer("--occupied-threshold", threshold);
    tolerance = a.number("--wall-tolerance", tolerance);
    mbot_common::expectNoMoreArgs(a);
    if (world_path.empty() || map_path.empty() || start.size() != 2) {
      throw mbot_common::ArgError("--world, --map and --start are required");
    }
    if (!(radius > 0.0) || threshold < 1 || threshold > 100) {
      throw mbot_common::ArgError("--robot-radius must be > 0 m and --occupied-threshold in [1, 100]");
    }
  } catch (const std::exception& e) {
    std::cerr << "explore_eval: " << e.what() << "\n";
    return 2;
  }
  try {
    const LoadedMap world = load(world_path), map = load(map_path);
    if (tolerance < 0.0) tolerance = map.geometry.resolution;
    const mbot_explore::CoverageResult r = mbot_explore::coverage(world.geometry, world.values, start[0], start[1],
                                                                  map.geometry, map.values, radius, threshold, tolerance);
    if (!r.ok) throw std::runtime_error(r.error);
    const double cell = world.geometry.resolution * world.geometry.resolution;
    const double known = r.reachable_cells ? static_cast<double>(r.known_cells) / r.reachable_cells : 0.0;
    std::printf("{\"coverage\": %.6f, \"known\": %.6f, \"reachable_area_m2\": %.4f, \"covered_area_m2\": %.4f, "
                "\"band_area_m2\": %.4f, \"wall_tolerance_m\": %.4f}\n",
                r.coverage, known, r.reachable_area_m2, static_cast<double>(r.covered_cells) * cell,
                static_cast<double>(r.band_cells) * cell, tolerance);
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "explore_eval: " << e.what() << "\n";
    return 1;
  }
}

// astar_cli: batch A* planning on a map file, no roscore.
//   astar_cli --map M(.yaml|.map) --robot-radius R --start X Y --goal X Y [--repeat N]
//   astar_cli --map M --robot-radius R --cases FILE
// Prints one JSON line per query; exit 0 found (all cases passed), 3 no path (a case failed),
// 2 bad input.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "mbot_mapping/map_io.h"
#include "mbot_planner/astar_planner.h"
#include "mbot_planner/obstacle_distance_grid.h"

namespace mp = mbot_planner;

namespace {

const char* kUsage =
    "usage: astar_cli --map M(.yaml|.map) --robot-radius R (--start X Y --goal X Y [--repeat N] | --cases FILE)\n"
    "                 [--margin M] [--max-distance-with-cost D] [--cost-factor F] [--cost-exponent E]\n"
    "                 [--allow-goal-adjust] [--unknown-free] [--no-simplify] [--max-expansions N]\n"
    "  prints one JSON line per query: found, path, length_m, min_clearance_m, expansions, time_us_mean, error\n"
    "  exit 0 when found (every case passed), 3 when no path (a case failed), 2 on bad input\n";

int badInput(const std::string& why) {
  std::cerr << "astar_cli: " << why << "\n" << kUsage;
  return 2;
}

bool parseDouble(const char* s, double* v) {
  char* end = nullptr;
  *v = std::strtod(s, &end);
  return end != s && *end == '\0' && std::isfinite(*v);
}

bool parseInt(const char* s, int* v) {
  char* end = nullptr;
  const long l = std::strtol(s, &end, 10);
  if (end == s || *end != '\0' || l < 0 || l > 1000000000L) return false;
  *v = static_cast<int>(l);
  return true;
}

double prepare_ms = 0.0;

std::string jsonResult(const mp::PlanResult& r, double time_us_mean) {
  std::ostringstream o;
  o.precision(6);
  o << "{\"found\": " << (r.found() ? "true" : "false") << ", \"path\": [";
  for (size_t i = 0; i < r.path.size(); ++i) o << (i ? ", " : "") << "[" << r.path[i].x << ", " << r.path[i].y << "]";
  o << "], \"length_m\": " << r.length_m << ", \"min_clearance_m\": " << (r.found() ? r.min_clearance_m : 0.0)
    << ", \"expansions\": " << r.expansions << ", \"time_us_mean\": " << time_us_mean << ", \"error\": ";
  if (r.found()) {
    o << "null";
  } else {
    o << "\"" << mp::planErrorName(r.error) << "\"";
  }
 o << ", \"prepare_ms\": " << prepare_ms << ", \"start_adjusted\": " << (r.start_adjusted ? "true" : "false")
    << ", \"goal_adjusted\": " << (r.goal_adjusted ? "true" : "false") << ", \"message\": \"";
  for (char c : r.message) o << (c == '"' || c == '\\' ? '\'' : c);
  o << "\"}";
  return o.str();
}

}  // namespace

int main(int argc, char** argv) {
  std::string map_path, cases_path;
  double radius = -1.0;
  double start[2] = {NAN, NAN}, goal[2] = {NAN, NAN};
  int repeat = 1;
  mp::AStarOptions opts;
  mp::ObstacleDistanceGridOptions dopts;
  bool have_start = false, have_goal = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto need = [&](int n) { return i + n < argc; };
    if (a == "--map" && need(1)) {
      map_path = argv[++i];
    } else if (a == "--cases" && need(1)) {
      cases_path = argv[++i];
    } else if (a == "--robot-radius" && need(1)) {
      if (!parseDouble(argv[++i], &radius)) return badInput("--robot-radius needs a number");
    } else if (a == "--start" && need(2)) {
      if (!parseDouble(argv[i + 1], &start[0]) || !parseDouble(argv[i + 2], &start[1]))
        return badInput("--start needs two numbers");
      i += 2;
      have_start = true;
    } else if (a == "--goal" && need(2)) {
      if (!parseDouble(argv[i + 1], &goal[0]) || !parseDouble(argv[i + 2], &goal[1]))
        return badInput("--goal needs two numbers");
      i += 2;
      have_goal = true;
    } else if (a == "--repeat" && need(1)) {
      if (!parseInt(argv[++i], &repeat) || repeat < 1) return badInput("--repeat needs an integer >= 1");
    } else if (a == "--margin" && need(1)) {
      if (!parseDouble(argv[++i], &opts.safety_margin)) return badInput("--margin needs a number");
    } else if (a == "--max-distance-with-cost" && need(1)) {
      if (!parseDouble(argv[++i], &opts.max_distance_with_cost)) return badInput("--max-distance-with-cost needs a number");
    } else if (a == "--cost-factor" && need(1)) {
      if (!parseDouble(argv[++i], &opts.cost_factor)) return badInput("--cost-factor needs a number");
    } else if (a == "--cost-exponent" && need(1)) {
      if (!parseDouble(argv[++i], &opts.cost_exponent)) return badInput("--cost-exponent needs a number");
    } else if (a == "--max-expansions" && need(1)) {
      if (!parseInt(argv[++i], &opts.max_expansions)) return badInput("--max-expansions needs an integer >= 0");
    } else if (a == "--allow-goal-adjust") {
      opts.allow_goal_adjust = true;
    } else if (a == "--unknown-free") {
      dopts.unknown_is_obstacle = false;
    } else if (a == "--no-simplify") {
      opts.simplify = false;
    } else if (a == "--help" || a == "-h") {
      std::cout << kUsage;
      return 0;
    } else {
      return badInput("unknown or incomplete argument '" + a + "'");
    }
  }
  if (map_path.empty()) return badInput("--map is required");
  if (!(radius > 0.0)) return badInput("--robot-radius R (> 0 m) is required");
  if (cases_path.empty() && !(have_start && have_goal)) return badInput("--start X Y and --goal X Y (or --cases FILE) are required");
  opts.robot_radius = radius;
  std::string why;
  if (!opts.valid(&why)) return badInput(why);

  // Map: map_server YAML (values -1/0..100) or BotLab .map (log-odds > 0 occupied, 0 unknown).
  mp::GridGeometry geom;
  std::vector<int8_t> values;
  try {
    mbot_mapping::OccupancyMap m;
    const std::string ext = map_path.size() >= 4 ? map_path.substr(map_path.size() - 4) : "";
    if (ext == ".map") {
      m = mbot_mapping::toOccupancyMap(mbot_mapping::loadBotlabMap(map_path));
    } else {
      m = mbot_mapping::loadMapServer(map_path);
    }
    if (std::abs(m.origin_yaw) > 1e-9) return badInput("maps with a rotated origin (yaw != 0) are not supported");
    geom.width = m.width;
    geom.height = m.height;
    geom.resolution = m.resolution;
    geom.origin_x = m.origin_x;
    geom.origin_y = m.origin_y;
    values = m.data;
  } catch (const std::exception& e) {
    return badInput(std::string("cannot load the map: ") + e.what());
  }
  const auto tp = std::chrono::steady_clock::now();
  mp::ObstacleDistanceGrid grid(dopts);
  grid.build(geom, values);
  mp::AStarPlanner planner(opts);
  planner.prepare(grid);  // once per map: distance grid, move masks, landmarks (not in time_us_mean)
  prepare_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - tp).count();

  auto run = [&](double sx, double sy, double gx, double gy, int n, double* us) {
    mp::PlanResult r;
    const auto t0 = std::chrono::steady_clock::now();
    for (int k = 0; k < n; ++k) r = planner.plan(grid, {sx, sy}, {gx, gy});
    *us = std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count() / n;
    return r;
  };

  if (cases_path.empty()) {
    double us = 0.0;
    const mp::PlanResult r = run(start[0], start[1], goal[0], goal[1], repeat, &us);
    std::cout << jsonResult(r, us) << std::endl;
    return r.found() ? 0 : 3;
  }

  // BotLab A* case file: N, then N lines "start_x start_y goal_x goal_y should_exist".
  std::ifstream in(cases_path);
  if (!in) return badInput("cannot open the case file '" + cases_path + "'");
  int n = -1;
  if (!(in >> n) || n < 0) return badInput(cases_path + ": the first line must be the number of cases");
  struct Case {
    double sx, sy, gx, gy;
    int should;
  };
  std::vector<Case> cases;
  for (int k = 0; k < n; ++k) {
    Case c;
    if (!(in >> c.sx >> c.sy >> c.gx >> c.gy >> c.should) || (c.should != 0 && c.should != 1)) {
      return badInput(cases_path + ": case " + std::to_string(k + 1) +
                      " must be 'start_x start_y goal_x goal_y should_exist(0|1)'");
    }
    cases.push_back(c);
  }
  int passed = 0, failed = 0;
  for (size_t k = 0; k < cases.size(); ++k) {
    const Case& c = cases[k];
    double us = 0.0;
    const mp::PlanResult r = run(c.sx, c.sy, c.gx, c.gy, repeat, &us);
    bool ok = r.found() == (c.should == 1);
    if (r.found()) {
      // A path counts when it has more than one pose and ends in the goal cell; it must keep
      // the robot radius at every waypoint and along every segment.
      int gcx, gcy, ecx, ecy;
      geom.worldToCell(c.gx, c.gy, &gcx, &gcy);
      geom.worldToCell(r.path.back().x, r.path.back().y, &ecx, &ecy);
      const bool ends_in_goal = gcx == ecx && gcy == ecy;
      const bool safe = mp::pathClearance(grid, r.path) >= radius;
      if (c.should == 1) ok = ok && r.path.size() > 1 && ends_in_goal && safe;
    }
    std::string j = jsonResult(r, us);
    j.pop_back();
    std::cout << j << ", \"case\": " << k + 1 << ", \"should_exist\": " << c.should
              << ", \"passed\": " << (ok ? "true" : "false") << "}" << std::endl;
    (ok ? passed : failed)++;
  }
  std::cout << passed << " passed, " << failed << " failed" << std::endl;
  return failed == 0 ? 0 : 3;
}

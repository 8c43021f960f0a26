// astar_cli: batch A* planning on a map file, no roscore.
//   astar_cli --map M(.yaml|.map) --robot-radius R --start X Y --goal X Y [--repeat N]
//   astar_cli --map M --robot-radius R --cases FILE
// Prints one JSON line per query; exit 0 found (all cases passed), 3 no path (a case failed),
// 2 bad input.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "mbot_common/tool_args.h"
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

// A finite number (non-finite values are bad input, as before ToolArgs).
double finiteNumber(double v, const std::string& name) {
  if (!std::isfinite(v)) throw mbot_common::ArgError(name + " needs a finite number");
  return v;
}

// An integer in [lo, 1e9].
int boundedInteger(mbot_common::ToolArgs& args, const std::string& name, int def, int lo) {
  const int v = args.integer(name, def);
  if (v < lo || v > 1000000000) throw mbot_common::ArgError(name + " needs an integer >= " + std::to_string(lo));
  return v;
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
  std::vector<double> start, goal;
  int repeat = 1;
  mp::AStarOptions opts;
  opts.max_time_s = 0.0;  // no wall-clock budget: --max-expansions is the CLI's budget
  mp::ObstacleDistanceGridOptions dopts;
  dopts.distance_cap = 0.0;  // exact distances everywhere (min_clearance_m is reported)
  try {
    mbot_common::ToolArgs args(argc, argv);
    if (args.flag("--help") || args.flag("-h")) {
      std::cout << kUsage;
      return 0;
    }
    map_path = args.take("--map");
    cases_path = args.take("--cases");
    radius = finiteNumber(args.number("--robot-radius", radius), "--robot-radius");
    start = args.numbers("--start", 2);
    goal = args.numbers("--goal", 2);
    for (double v : start) finiteNumber(v, "--start");
    for (double v : goal) finiteNumber(v, "--goal");
    repeat = boundedInteger(args, "--repeat", repeat, 1);
    opts.safety_margin = finiteNumber(args.number("--margin", opts.safety_margin), "--margin");
    opts.max_distance_with_cost =
        finiteNumber(args.number("--max-distance-with-cost", opts.max_distance_with_cost), "--max-distance-with-cost");
    opts.cost_factor = finiteNumber(args.number("--cost-factor", opts.cost_factor), "--cost-factor");
    opts.cost_exponent = finiteNumber(args.number("--cost-exponent", opts.cost_exponent), "--cost-exponent");
    opts.max_expansions = boundedInteger(args, "--max-expansions", opts.max_expansions, 0);
    if (args.flag("--allow-goal-adjust")) opts.allow_goal_adjust = true;
    if (args.flag("--unknown-free")) dopts.unknown_is_obstacle = false;
    if (args.flag("--no-simplify")) opts.simplify = false;
    args.done();
  } catch (const mbot_common::ArgError& e) {
    return badInput(e.what());
  }
  const bool have_start = !start.empty(), have_goal = !goal.empty();
  if (map_path.empty()) return badInput("--map is required");
  if (!(radius > 0.0)) return badInput("--robot-radius R (> 0 m) is required");
  if (cases_path.empty() && !(have_start && have_goal)) return badInput("--start X Y and --goal X Y (or --cases FILE) are required");
  opts.robot_radius = radius;
  std::string why;
  if (!opts.valid(&why)) return badInput(why);

  // Map: map_server YAML (values -1/0..100) or BotLab .map (log-odds > 0 occupied, 0 unknown).
  mbot_common::GridGeometry geom;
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

// A* on an obstacle-distance grid with a clearance cost, and path post-processing.
// Core library: no ROS.
#pragma once

#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "mbot_planner/obstacle_distance_grid.h"
#include "mbot_planner/radix_heap.h"

namespace mbot_planner {

struct Point2 {
  double x = 0.0;
  double y = 0.0;
};

/// Why a plan failed. kNone when a path was found.
enum class PlanError { kNone, kStartOutsideMap, kGoalOutsideMap, kStartNotSafe, kGoalNotSafe, kNoPath, kTimeout };
/// "StartOutsideMap", "GoalOutsideMap", "StartNotSafe", "GoalNotSafe", "NoPath", "Timeout" ("" for kNone).
const char* planErrorName(PlanError e);

struct AStarOptions {
  double robot_radius = 0.1;            ///< [m] > 0
  double safety_margin = 0.02;          ///< [m] >= 0; cells with distance < radius + margin are not traversable
  double max_distance_with_cost = 0.3;  ///< [m] >= 0; clearance cost applies below this distance
  double cost_factor = 5.0;             ///< >= 0; cost per metre = 1 + factor * (max - d)^exponent
  double cost_exponent = 1.0;           ///< > 0
  int max_expansions = 0;               ///< 0 = unlimited, else Timeout after this many expansions
  double max_time_s = 0.5;              ///< [s] 0 = unlimited, else Timeout after this wall time
  double max_start_adjust = 0.3;        ///< [m] >= 0; how far to look for a safe cell near an unsafe start
  bool allow_goal_adjust = false;       ///< goal not safe: use the nearest safe cell instead of failing
  double max_goal_adjust = 0.3;         ///< [m] >= 0; how far to look for it
  bool simplify = true;                 ///< drop collinear waypoints and shortcut by line of sight
  /// Landmarks for the ALT heuristic (0 = octile only), 0..16. Per grid version, prepare() runs
  /// one Dijkstra per landmark (farthest-point placement) over the safe cells; the heuristic
  /// max(octile, d(L, goal) - d(L, n)) stays admissible and consistent, and cells in another
  /// connected component than the goal are pruned at once.
  int landmarks = 4;
  /// On a changing map the landmark distances are kept valid incrementally (see prepare()); they
  /// may then be those of a relaxed graph (cells that were ever free stay free for them), which
  /// keeps A* exact but weakens the heuristic. After this many plans on an unchanged map they are
  /// recomputed from scratch (0 = never), >= 0. The refresh runs in plan(), before the search;
  /// max_time_s counts the search only.
  int landmark_refresh_plans = 20;
  /// [m] a shortcut segment must keep min(this, the clearance of the path it replaces) and at
  /// least radius + margin everywhere.
  double shortcut_clearance = 0.25;
  bool valid(std::string* why) const;
  double safeDistance() const { return robot_radius + safety_margin; }
};

struct PlanResult {
  PlanError error = PlanError::kNone;
  std::string message;         ///< human-readable detail (also on success: adjustments)
  std::vector<Point2> path;    ///< waypoints [m], start first, goal last
  double length_m = 0.0;       ///< length of `path`
  double cost = 0.0;           ///< A* cost of the grid path (before simplification)
  double min_clearance_m = 0.0;  ///< pathClearance() of `path`
  int expansions = 0;
  bool start_adjusted = false;
  bool goal_adjusted = false;
  Point2 start;  ///< the start used (adjusted or not)
  Point2 goal;   ///< the goal used
  bool found() const { return error == PlanError::kNone; }
};

/// Dijkstra from `start` over the prepared grid with exactly plan()'s moves and costs:
/// cost[i] = the A* cost from start to cell i (before simplification), +inf where not
/// reachable or beyond max_cost. start adjusted like plan() (max_start_adjust).
struct CostField {
  PlanError error = PlanError::kNone;  // kStartOutsideMap / kStartNotSafe, else kNone
  mbot_common::GridGeometry geometry;
  std::vector<float> cost;  // row-major, geometry.size()
  Point2 start;             // the start used
  double at(double x, double y) const;  // cost of the cell containing (x, y); +inf outside
};

/// Clearance of a point: the distance-grid value of the cell that contains it (0 outside).
/// Of a segment: the minimum over every cell the segment passes through (exact grid
/// traversal, Amanatides & Woo). Of a polyline: the minimum over its segments.
double pathClearance(const ObstacleDistanceGrid& grid, const std::vector<Point2>& path);
double segmentClearance(const ObstacleDistanceGrid& grid, const Point2& a, const Point2& b);
/// Same, stopping early (returning a value < `need`) as soon as a cell below `need` is met.
double segmentClearance(const ObstacleDistanceGrid& grid, const Point2& a, const Point2& b, double need);
double pathLength(const std::vector<Point2>& path);

/// Removes the intermediate vertices that lie on the line of their neighbours (within 1e-9 m).
std::vector<Point2> dropCollinear(const std::vector<Point2>& path);
/// Greedy line-of-sight shortcut: from each kept vertex jump to the farthest following vertex
/// whose straight segment keeps at least max(safe, min(preferred, clearance of the skipped
/// vertices)), so a shortcut never trades the clearance the path had at its corners for
/// length. Stops at the first segment that fails. Every vertex of the result is a vertex of
/// the input.
std::vector<Point2> shortcutPath(const ObstacleDistanceGrid& grid, const std::vector<Point2>& path, double safe,
                                 double preferred);

/// The planner's cost of moving `length` metres into a cell with obstacle distance d [m]:
/// length * (1 + cost_factor * (max_distance_with_cost - d)^cost_exponent) below
/// max_distance_with_cost, else length (AStarPlanner::stepCost; other searches that must price
/// steps like the planner use this).
inline double clearanceStepCost(const AStarOptions& o, double length, double d) {
  if (d >= o.max_distance_with_cost) return length;
  const double e = o.max_distance_with_cost - d;
  const double p = o.cost_exponent == 1.0 ? e : std::pow(e, o.cost_exponent);
  return length * (1.0 + o.cost_factor * p);
}

class AStarPlanner {
 public:
  /// Throws std::invalid_argument when the options are invalid.
  explicit AStarPlanner(const AStarOptions& opts = AStarOptions());
  const AStarOptions& options() const { return opts_; }

  /// Plans from start to goal [m] on `grid`. Never throws for a bad query: the error is in the
  /// result.
  PlanResult plan(const ObstacleDistanceGrid& grid, const Point2& start, const Point2& goal);
  /// The same with a goal tolerance for this call only [m]: when > 0 (and finite) an unsafe goal
  /// moves to the nearest safe cell within it, as with allow_goal_adjust and max_goal_adjust =
  /// goal_tolerance; otherwise the options' own goal rule. Uses the prepared costs and
  /// landmarks (no preparation is redone): the result equals that of a planner built with those
  /// two options.
  PlanResult plan(const ObstacleDistanceGrid& grid, const Point2& start, const Point2& goal, double goal_tolerance);

  /// Cost of moving `length` metres into a cell with obstacle distance d [m].
  double stepCost(double length, double d) const { return clearanceStepCost(opts_, length, d); }
  bool traversable(float d) const { return d >= safe_; }

  /// Dijkstra from `start` over the prepared grid with exactly plan()'s moves and costs (see
  /// CostField): cost.at(goal) == plan(start, goal).cost up to float rounding (1e-7 relative)
  /// for every safe goal plan() reaches, +inf for the others. The start is adjusted like plan()
  /// (max_start_adjust; error kStartOutsideMap / kStartNotSafe and an empty `cost` otherwise).
  /// Cells are settled in cost order and the search stops at the first cost > max_cost, so a
  /// finite max_cost bounds the work. No expansion or time budget applies. Uses the costs and
  /// moves of prepare(grid) when they are for this grid version, else computes them for this
  /// call (a const planner never changes its prepared state).
  CostField costField(const ObstacleDistanceGrid& grid, const Point2& start,
                      double max_cost = std::numeric_limits<double>::infinity()) const;

  /// Per-cell cost per metre, allowed moves and landmark distances for `grid`, cached per grid
  /// version (plan() calls it; call it ahead to keep the first plan of a new map fast).
  ///
  /// Incremental: when the planner was last prepared on an earlier version of the same grid and
  /// the grid knows the box changed since (ObstacleDistanceGrid::changedSince: updateRegion()
  /// calls only), costs are recomputed in that box and moves in the box + 1 cell. Landmarks (the
  /// rule): their distances are the exact distances of a *relaxed* graph whose every edge costs no
  /// more than the current one (per cell the lowest cost since the last landmark search, moves
  /// their union), so max(octile, ALT) stays admissible and consistent and the component pruning
  /// sound (the current graph's components lie inside the relaxed graph's). A cell that became
  /// more expensive or blocked changes nothing. A cell that became cheaper or free lowers the
  /// relaxed graph, and a decrease-only Dijkstra seeded at the changed edges lowers the landmark
  /// distances — unless it settles more than kLandmarkUpdateBudget x (the box + 2)'s cells + 256
  /// per landmark (a reveal that reconnects large regions): then the landmarks are dropped and
  /// plans use the octile heuristic alone (a map changing that much is cheaper without them).
  /// Dropped or relaxed landmarks are searched again from scratch after landmark_refresh_plans
  /// plans on an unchanged map. Anything else (a build(), another grid, a too old version) is a
  /// full preparation.
  void prepare(const ObstacleDistanceGrid& grid);
  /// Landmarks the next plan uses (0 while dropped, see prepare()).
  int numLandmarks() const { return lm_usable_ ? num_landmarks_ : 0; }
  static constexpr int kLandmarkUpdateBudget = 4;
  /// How often prepare() rebuilt the per-grid data (costs, moves, landmarks) from scratch so far.
  uint64_t preparations() const { return preparations_; }
  /// How often prepare() updated a changed box only.
  uint64_t incrementalPreparations() const { return incremental_preparations_; }
  /// How many Dijkstra searches the landmark placement ran so far (landmarks + 1 per full
  /// landmark search: full preparations and refreshes).
  uint64_t landmarkSearches() const { return landmark_searches_; }
  /// Full landmark searches of the refresh rule (landmark_refresh_plans) so far.
  uint64_t landmarkRefreshes() const { return landmark_refreshes_; }
  /// True when the landmark distances are those of a relaxed graph, dropped or missing (a refresh
  /// is due after landmark_refresh_plans plans on an unchanged map).
  bool landmarksRelaxed() const { return lm_relaxed_; }
  /// How often an incremental update dropped the landmarks (over budget) so far.
  uint64_t landmarkDrops() const { return landmark_drops_; }

 private:
  PlanResult planWithGoalRule(const ObstacleDistanceGrid& grid, const Point2& start, const Point2& goal,
                              bool allow_goal_adjust, double max_goal_adjust);
  /// cost[i] (cost per metre of entering cell i, -1 when not traversable) for the cells of
  /// [x0, x1] x [y0, y1] (clipped to the grid); `cost` has the grid's size.
  void fillCosts(const ObstacleDistanceGrid& grid, int x0, int y0, int x1, int y1, std::vector<float>* cost) const;
  /// Allowed moves of the cells of [x0, x1] x [y0, y1] (clipped) from `cost`: inside the grid,
  /// into a traversable cell, diagonals only with both side cells traversable.
  static void fillMoves(const mbot_common::GridGeometry& g, const std::vector<float>& cost, int x0, int y0, int x1,
                        int y1, std::vector<uint8_t>* moves);
  /// Farthest-point landmark placement and one Dijkstra per landmark on the current costs/moves.
  void buildLandmarks(const mbot_common::GridGeometry& g);
  /// The incremental part of prepare() for the changed box [x0, x1] x [y0, y1].
  void updatePrepared(const ObstacleDistanceGrid& grid, int x0, int y0, int x1, int y1);
  /// Costs [m-equivalent] from `src` to every cell over the allowed moves (+inf unreachable).
  void dijkstra(int32_t src, int width, double res, std::vector<double>* out);
  /// Nearest cell (Euclidean, centre to centre) to (cx, cy) with distance >= safe within
  /// `radius_m`; false when none.
  bool nearestSafeCell(const ObstacleDistanceGrid& grid, int cx, int cy, double radius_m, int* ox, int* oy) const;

  AStarOptions opts_;
  float safe_ = 0.0f;
  // Per-search state, reused between calls (stamped so nothing is cleared per call).
  struct CellState {
    double g;        ///< cost from the start
    int32_t parent;  ///< previous cell, -1 at the start
    uint32_t mark;   ///< 2 * stamp: open this search; 2 * stamp + 1: closed; else unseen
  };
  std::vector<CellState> cells_;
  uint32_t stamp_ = 0;  ///< search counter (< 2^31)
  std::vector<float> cost_;
  std::vector<uint8_t> moves_;  ///< per cell: bit k = move k allowed
  std::vector<float> lm_;       ///< per cell, num_landmarks_ consecutive: d(L_i, cell), +inf unreachable
  std::vector<double> lmd_;     ///< the same in double (incremental updates never accumulate float rounding)
  std::vector<float> rcost_;    ///< relaxed graph of the landmark distances: lowest cost per cell (-1 never free)
  std::vector<uint8_t> rmoves_;  ///< relaxed graph: union of the moves
  int num_landmarks_ = 0;
  bool lm_relaxed_ = false;
  bool lm_usable_ = false;  ///< lm_ holds exact relaxed-graph distances (else octile only)
  uint64_t landmark_drops_ = 0;
  int plans_since_change_ = 0;
  uint64_t cost_version_ = 0;
  uint64_t preparations_ = 0;
  uint64_t incremental_preparations_ = 0;
  uint64_t landmark_searches_ = 0;
  uint64_t landmark_refreshes_ = 0;
  /// Open cells keyed by f in micrometres << 16 | straight-line deviation (tie-breaker); lazy
  /// deletion (a cell may be queued more than once, the first pop closes it).
  RadixHeap open_;
};

}  // namespace mbot_planner

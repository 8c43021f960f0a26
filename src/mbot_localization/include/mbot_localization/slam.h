// SLAM as in the BotLab report: localize with the particle filter against the map being built
// and insert each scan at the estimated pose; optionally refine each estimate by scan-to-map
// matching before inserting. Modes: mapping only (poses given), localization only (map given),
// full SLAM. Core library: no ROS headers.
#pragma once

#include <array>
#include <deque>
#include <string>
#include <utility>
#include <vector>

#include "mbot_common/laser_scan.h"
#include "mbot_common/pose2d.h"
#include "mbot_localization/particle_filter.h"
#include "mbot_localization/pose_graph.h"
#include "mbot_localization/scan_matcher.h"
#include "mbot_mapping/mapper.h"

namespace mbot_localization {

enum class SlamMode { kMappingOnly, kLocalizationOnly, kFull };
bool parseSlamMode(const std::string& s, SlamMode* m);
const char* slamModeName(SlamMode m);

struct SlamOptions {
  SlamMode mode = SlamMode::kFull;
  ParticleFilterOptions filter;
  mbot_mapping::MapperOptions mapper;
  bool refine = true;             ///< scan-to-map refinement of each estimate (false: the report's design)
  int refine_iterations = 40;     ///< hill-climbing steps, >= 1
  double refine_step_xy = 0.02;   ///< initial step [m], > 0
  double refine_step_theta = 0.01;  ///< initial step [rad], > 0
  double refine_min_step_xy = 0.001;  ///< stop below this step [m], > 0
  int field_update_interval = 1;  ///< rebuild the tracking map's likelihood field every n map updates, >= 1
  // Pose-graph SLAM (graph: true): the filter tracks against a map of every scan, rebuilt from
  // the last nodes after each loop closure; a node every node_distance / node_angle; loop
  // closures by correlative matching of a node's scan against a submap of nearby older nodes;
  // Gauss-Newton on the graph. graph: false is one growing map that the filter tracks against
  // (the report's design, with refine: false).
  bool graph = true;
  double node_distance = 0.2;     ///< new node after this translation [m], > 0
  double node_angle = 0.2;        ///< ... or this rotation [rad], > 0
  int local_map_nodes = 30;       ///< the tracking map holds the scans of the last n nodes, >= 1
  /// The tracking map is rebuilt from those scans every n-th node and after each loop closure;
  /// in between the node's scan is added like any other (it then holds up to n - 1 older nodes
  /// too). A rebuild re-inserts every scan of local_map_nodes nodes: with 15 m beams the
  /// 99th-percentile scan time. >= 1 (1: at every node).
  int local_map_rebuild_nodes = 5;
  /// After the refinement, hill-climb the interpolated score exp(-d^2 / 2 polish_sigma^2) of the
  /// scan's hit points on the tracking map (sub-cell precision; the likelihood field is
  /// constant within a cell).
  bool polish = true;
  /// A scan whose polished score (mean exp(-d^2 / 2 polish_sigma^2) of its hit points on the
  /// tracking map) is below this matched weakly; the share of such scans is reported.
  double weak_match_score = 0.3;
  /// After the polish, look at the score's covariance around the estimate (every hit point
  /// counted, match_cov_step_*, match_cov_half): in a direction where its std exceeds
  /// frontend_degenerate_std the score is flat (along a featureless corridor) and the position
  /// there is taken from odometry's prediction since the last scan; elsewhere the match's is
  /// kept (solution remapping, Zhang et al. 2016). The heading stays the match's.
  bool frontend_odom_fusion = true;
  double frontend_degenerate_std = 0.02;  ///< [m], > 0
  double polish_sigma = 0.05;     ///< [m], > 0
  double polish_step_xy = 0.01;   ///< first step [m], > 0
  double polish_step_theta = 0.005;  ///< first step [rad], > 0
  double odom_sigma_xy = 0.02;    ///< std of a node-to-node edge in x and y [m], > 0
  double odom_sigma_theta = 0.01;  ///< ... in heading [rad], > 0
  /// The stds above are those of an edge of node_distance (or node_angle); an edge's own scale
  /// with its motion: sigma_xy x sqrt(max(d / node_distance, 0.05)), sigma_theta x
  /// sqrt(max(d / node_distance, |dtheta| / node_angle, 0.05)). A turn in place then barely
  /// bends in x and y, so a chain of turn nodes cannot absorb a wrong loop closure.
  bool odom_sigma_scaled = true;
  /// Node-to-node edges also carry the scan match's own uncertainty: the covariance of the
  /// node's pose from the score's shape on the tracking map (ScanMatcher::covariance), fused
  /// with the odometry stds above in information form. Across a corridor the edge is then stiff
  /// and along it as soft as odometry; in a well-structured place it is far stiffer than the
  /// odometry stds, so a loop closure that would bend it by a corridor's width is rejected.
  bool match_covariance = true;
  double match_cov_step_xy = 0.02;     ///< grid step of that evaluation [m], > 0
  double match_cov_step_theta = 0.005;  ///< ... in heading [rad], > 0
  int match_cov_half = 3;              ///< ... (2 half + 1)^3 poses, >= 1
  double match_cov_points = 5.0;       ///< a scan counts as this many independent points, > 0
  bool loop_closure = true;
  double loop_search_radius = 3.0;  ///< older nodes within this of the new node are candidates [m], > 0
  double loop_min_path = 5.0;     ///< ... when the robot travelled at least this between them [m], >= 0
  int loop_submap_nodes = 30;     ///< the closure's submap: the n candidates nearest the new node, >= 1
  int loop_every = 1;             ///< try a closure at every n-th node, >= 1
  double loop_min_score = 0.55;   ///< accept a match with at least this fine score, (0, 1]
  /// A loop shorter than loop_short_path [m] (path travelled between the two nodes, >= 0) needs
  /// a fine score of at least loop_short_min_score, in [loop_min_score, 1]: over a short loop the
  /// front end has drifted less than the bias of a match that only partly overlaps the old
  /// nodes' submap, so only a well-overlapping match may move the graph.
  double loop_short_path = 50.0;
  double loop_short_min_score = 0.7;
  double loop_sigma_xy = 0.03;    ///< std of a loop edge in x and y [m], > 0
  double loop_sigma_theta = 0.01;  ///< ... in heading [rad], > 0
  double loop_max_chi2 = 30.0;    ///< undo a loop edge whose own chi^2 after optimising exceeds this, > 0
  double loop_max_chi2_increase = 30.0;  ///< ... or that raises the other edges' chi^2 by more, > 0
  double loop_window_base = 0.15;  ///< search half-width in x, y for a closure [m] ...
  double loop_window_per_m = 0.01;  ///< ... plus this per metre travelled between the nodes, up to matcher.window_xy
  /// > 0: the closure's search half-width is this many standard deviations of the two nodes'
  /// relative position, compounded along the graph's chain of node-to-node edges (odometry and
  /// the full match information), at least loop_window_base and at most matcher.window_xy;
  /// 0 (default): the linear rule above. (2 gave ACES 0.037-0.039 m instead of 0.040-0.048,
  /// but its windows grew to 0.6 m in the simulator's explorations and aliased maze cells.)
  double loop_window_sigmas = 0.0;
  ScanMatcherOptions matcher;
  PoseGraphOptions pose_graph;
  bool valid(std::string* why) const;
};

/// SLAM's defaults: the filter with 100 particles, the likelihood field, no random injection
/// (there is no map to inject into yet), the sensor-dependent values left at 0 (from the sensor,
/// resolveSensorDefaults), the tracking field rebuilt every 5th scan between nodes, closure
/// windows up to 1 m; the mapper's defaults otherwise. One configuration for the MBot's maze
/// bag, the simulator and the SICK datasets (README).
SlamOptions defaultSlamOptions();

/// Fills the options left at 0 ("from the sensor") from a scan of the laser:
/// - filter.sensor.max_range = min(range_max, 15 m) (15 m when range_max is not a usable
///   positive number): beyond 15 m indoor returns are sparse and their angular spacing exceeds
///   the map's cells;
/// - mapper.insert.max_range = the sensor model's max_range;
/// - filter.sensor.sigma_hit = max(0.6 x map resolution, 0.02 m) (the map's quantisation dominates the
///   range noise of indoor lidars at 0.05 m cells);
/// - filter.sensor.beam_stride = max(1, round(1 degree / angle_increment)) (a 0.5 degree
///   laser uses every other beam, a 1 degree laser every beam).
/// `scan` null: the values of a laser with a 15 m range_max and 1 degree steps. Values set
/// explicitly (not 0) are kept. Returns a one-line summary of the values and where each came from.
std::string resolveSensorDefaults(const SlamOptions& requested, const mbot_common::LaserScanData* scan, SlamOptions* resolved);

/// What one scan did.
struct SlamStep {
  bool localized_update = false;  ///< the filter's sensor model ran
  bool inserted = false;          ///< the scan went into the map (graph mode: became a node)
  bool loop_closed = false;       ///< graph mode: a loop closure moved the graph
  mbot_common::Pose2D pose;                    ///< robot pose at the scan's first beam (map frame)
  double match_score = -1.0;      ///< graph mode with polish: the scan's score on the tracking map, [0, 1]; -1 not scored
};

/// How much to trust a SLAM run so far (SlamHealth::doubts names what looks wrong).
struct SlamHealth {
  size_t scans = 0, scored_scans = 0, weak_scans = 0;  ///< weak: score below weak_match_score
  size_t degenerate_scans = 0;  ///< scans whose position followed odometry in a flat direction
  size_t nodes = 0, loops_accepted = 0, loops_rejected = 0, loop_attempts = 0;
  double normalized_chi2 = 0.0;   ///< the pose graph's chi^2 per degree of freedom
  double map_width_m = 0.0, map_height_m = 0.0;
  double path_width_m = 0.0, path_height_m = 0.0;  ///< bounding box of the trajectory
  double weakShare() const { return scored_scans ? static_cast<double>(weak_scans) / scored_scans : 0.0; }
  /// Empty when nothing looks wrong; else one sentence per doubt: more than 20% of the scans
  /// matched weakly, a normalised chi^2 above 5 (edges contradict each other), more than half
  /// of the closure matches undone as inconsistent (at least 10 undone), or a map wider or
  /// taller than the trajectory by more than 4 sensor ranges + 20 m.
  std::vector<std::string> doubts(double max_range) const;
};

class Slam {
 public:
  /// Throws std::invalid_argument when the options are invalid.
  explicit Slam(const SlamOptions& opts);
  /// The options in use: those given, with the sensor-dependent ones resolved at the first scan
  /// (before it: from a nominal laser).
  const SlamOptions& options() const { return opts_; }
  /// What resolveSensorDefaults chose at the first scan ("" before it).
  const std::string& sensorSummary() const { return sensor_summary_; }
  /// Localization-only mode: the fixed map; the filter starts at `start`.
  void setMap(const mbot_mapping::OccupancyGrid& grid);
  /// Where the map frame lies at the first scan (full and localization only; call before it):
  /// the first pose is `map_to_odom` composed with that scan's odometry. The default identity
  /// puts the map frame at the first odometry pose. A mode switch passes the old mapToOdom(), so
  /// the map frame stays where it was. Localization only: the filter starts as a Gaussian cloud
  /// with `std_xy` [m] and `std_theta` [rad] there (full SLAM starts without spread).
  void setStart(const mbot_common::Pose2D& map_to_odom, double std_xy = 0.0, double std_theta = 0.0);
  /// One scan. Full / localization: `odom_*` drive the filter. Mapping only: `given_start` /
  /// `given_end` (robot poses in the map frame at the first and last beam) must be non-null.
  SlamStep addScan(const mbot_common::LaserScanData& scan, const mbot_common::Pose2D& odom_start, const mbot_common::Pose2D& odom_end,
                   const mbot_common::Pose2D& base_to_laser, const mbot_common::Pose2D* given_start = nullptr, const mbot_common::Pose2D* given_end = nullptr);
  /// The map (graph mode: built from every node at its optimised pose, rebuilt lazily after
  /// an optimisation).
  const mbot_mapping::OccupancyGrid& grid() const;
  const mbot_mapping::OccupancyGrid& localizationMap() const { return fixed_map_; }
  const ParticleFilter& filter() const { return filter_; }
  /// map -> odom after the last scan (identity in mapping-only mode).
  mbot_common::Pose2D mapToOdom() const;
  size_t scans() const { return scans_; }
  size_t inserted() const { return inserted_; }
  /// Clears map and filter (e.g. time jump).
  void reset();
  /// The robot pose at every scan given to addScan so far, in order; in graph mode through the
  /// optimised graph (the pose of the scan's node composed with the scan's offset from it).
  std::vector<mbot_common::Pose2D> trajectory() const;
  const PoseGraph& poseGraph() const { return graph_; }
  size_t loopClosures() const { return loops_; }
  size_t loopAttempts() const { return loop_attempts_; }
  size_t loopsRejected() const { return loops_rejected_; }
  /// The run's health (builds the map in graph mode, like grid()).
  SlamHealth health() const;

 private:
  /// At the first scan: the sensor-dependent options from it, the grids centred on the first
  /// pose, and every part rebuilt with them.
  void applySensorDefaults(const mbot_common::LaserScanData& scan, const mbot_common::Pose2D& first);
  SlamOptions requested_;  ///< as given (0 = from the sensor)
  SlamOptions opts_;       ///< in use
  std::string sensor_summary_;
  bool sensor_resolved_ = false;
  mbot_mapping::Mapper mapper_;
  ParticleFilter filter_;
  mbot_mapping::OccupancyGrid fixed_map_;
  bool have_fixed_map_ = false;
  bool started_ = false;
  mbot_common::Pose2D start_map_to_odom_;  ///< setStart: the map frame at the first scan
  double start_std_xy_ = 0.0, start_std_theta_ = 0.0;
  size_t scans_ = 0, inserted_ = 0, map_updates_ = 0;
  mbot_common::Pose2D last_map_to_odom_;

  // Graph mode.
  struct Node {
    mbot_common::LaserScanData scan;
    mbot_common::Pose2D end;          ///< robot pose at the last beam in the frame of the first
    std::vector<std::pair<float, float>> points;  ///< hit end points, robot frame
    double path = 0.0;   ///< distance travelled up to this node [m]
    std::array<double, 9> edge_cov{};  ///< covariance of the edge from the previous node (this node's frame)
  };
  struct ScanRef {
    int node;    ///< -1: `rel` is the pose itself (not graph mode)
    mbot_common::Pose2D rel;  ///< pose in the frame of the node
  };
  SlamStep addScanGraph(const mbot_common::LaserScanData& scan, const mbot_common::Pose2D& odom_start, const mbot_common::Pose2D& odom_end,
                        const mbot_common::Pose2D& base_to_laser);
  void addNode(const mbot_common::LaserScanData& scan, const mbot_common::Pose2D& pose, const mbot_common::Pose2D& odom_start, const mbot_common::Pose2D& odom_end);
  bool tryLoopClosure(int node);
  /// Covariance (x, y in the graph frame, then heading) of node k relative to node j < k along
  /// the chain of node-to-node edges.
  std::array<double, 9> chainCovariance(int j, int k) const;
  /// A fixed grid of the nodes `ids` at their graph poses.
  mbot_mapping::OccupancyGrid buildGrid(const std::vector<int>& ids) const;
  void rebuildLocalMap();
  PoseGraph graph_;
  ScanMatcher matcher_;
  ScanMatcher polisher_;  ///< the tracking map's interpolated score (polish)
  std::vector<Node> nodes_;
  std::vector<ScanRef> refs_;
  mbot_common::Pose2D base_to_laser_;
  mbot_common::Pose2D last_pose_;  ///< last estimate (graph frame), for the travelled distance
  size_t loops_ = 0, loop_attempts_ = 0, loops_rejected_ = 0;
  size_t scored_scans_ = 0, weak_scans_ = 0, degenerate_scans_ = 0;
  int nodes_since_rebuild_ = 0;
  bool have_prev_ = false;
  mbot_common::Pose2D prev_pose_, prev_odom_;  ///< the last updated scan's estimate and odometry (fusion)
  struct TrackScan {
    mbot_common::LaserScanData scan;
    int node;     ///< the node the scan is placed through
    mbot_common::Pose2D rel;   ///< its pose in the node's frame
    mbot_common::Pose2D end;   ///< robot pose at the last beam in the frame of the first
  };
  std::deque<TrackScan> track_scans_;  ///< every updated scan of the last local_map_nodes nodes
  mbot_mapping::Mapper track_;  ///< the filter's map, built from track_scans_
  mutable mbot_mapping::Mapper global_;
  mutable size_t global_nodes_ = 0;  ///< nodes in global_ (graph mode)
  mutable bool global_stale_ = false;  ///< the graph moved since global_ was built
};

}  // namespace mbot_localization

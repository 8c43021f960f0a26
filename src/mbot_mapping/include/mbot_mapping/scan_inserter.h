// Laser scan insertion into an OccupancyGrid (log-odds update along each beam) and per-beam
// motion de-skew. Core library: no ROS.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "mbot_common/laser_scan.h"
#include "mbot_common/pose2d.h"
#include "mbot_mapping/occupancy_grid.h"
#include "mbot_mapping/ray_traversal.h"

namespace mbot_mapping {

struct ScanInserterOptions {
  int hit_odds = 3;        ///< log-odds added to the cell where a beam ends, [1, 127]
  int miss_odds = 1;       ///< log-odds removed from each cell a beam passes, [0, 127]
  double max_range = 5.5;  ///< usable range [m], > 0: longer beams clear up to it, no hit
  /// +Inf (no return, REP 117) clears free space up to max_range. Off by default: the RPLidar
  /// and the simulator report dropouts as +Inf even with a wall in range, which would clear
  /// cells behind walls.
  bool inf_clears = false;
  RayMethod ray_method = RayMethod::kBresenham;
  double step_cells = 0.5;  ///< step of the divide-and-step traversal [cells], (0, 10]
  bool valid(std::string* why) const;
};

/// What happened to the beams of one scan.
struct InsertStats {
  size_t beams = 0;             ///< beams in the scan
  size_t hits = 0;              ///< beams that ended on an obstacle within max_range
  size_t cleared_long = 0;      ///< finite beams beyond max_range: cleared up to it, no hit
  size_t cleared_inf = 0;       ///< +Inf beams that cleared up to max_range
  size_t dropped_nan = 0;       ///< NaN beams (dropped)
  size_t dropped_invalid = 0;   ///< -Inf, +Inf when not clearing, finite outside [range_min, range_max], bad pose
  size_t clipped = 0;           ///< beams that left a fixed-size grid (updated up to the edge)
  InsertStats& operator+=(const InsertStats& o);
};

class ScanInserter {
 public:
  /// Throws std::invalid_argument when the options are invalid.
  explicit ScanInserter(const ScanInserterOptions& opts = ScanInserterOptions());
  const ScanInserterOptions& options() const { return opts_; }

  /// Inserts a scan taken from one sensor pose (map frame) for every beam.
  InsertStats insert(const mbot_common::LaserScanData& scan, const mbot_common::Pose2D& sensor_pose, OccupancyGrid* grid) const;
  /// Inserts a scan with one sensor pose per beam (`beam_poses.size()` must equal the beam
  /// count; otherwise throws std::invalid_argument).
  InsertStats insert(const mbot_common::LaserScanData& scan, const std::vector<mbot_common::Pose2D>& beam_poses, OccupancyGrid* grid) const;
  /// The same as insert(scan, deskewBeamPoses(scan, base_at_start, base_at_end, base_to_laser))
  /// without building the pose vector and with one sine/cosine per scan instead of one per beam.
  InsertStats insertDeskewed(const mbot_common::LaserScanData& scan, const mbot_common::Pose2D& base_at_start, const mbot_common::Pose2D& base_at_end,
                             const mbot_common::Pose2D& base_to_laser, OccupancyGrid* grid) const;

 private:
  /// Sensor origin and heading (cosine, sine) of one beam.
  struct BeamOrigin {
    double x, y, c, s;
  };
  template <typename OriginOf>
  InsertStats insertImpl(const mbot_common::LaserScanData& scan, OriginOf origin_of, OccupancyGrid* grid) const;
  void updateAngleTable(const mbot_common::LaserScanData& scan) const;

  ScanInserterOptions opts_;
  std::unique_ptr<RayTraversal> traversal_;
  mutable std::vector<Cell> ray_;
  struct Beam {
    int use;  // 0 drop, 1 hit, 2 clear
    double x0, y0, x1, y1;
  };
  mutable std::vector<Beam> beams_;
  /// One beam's update, prepared before any cell changes: the misses along its line clipped
  /// to the grid (32.32 fixed-point raster line) and its end cell, or the general path.
  struct Run {
    int kind;
    long count;            // cells missed
    uint64_t z;            // y-major: cell index << 32 + accumulator; x-major: accumulator
    uint64_t step;         // the change of z per cell
    long first;            // x-major: index of the first cell at minor offset 0
    long minor;            // x-major: memory step of one minor-axis cell
    int8_t* end;           // end cell, or a scratch byte when clipped
    const int8_t* end_lut; // update of the end cell: value -> new value
    size_t beam;           // general path: index into beams_
  };
  mutable std::vector<Run> runs_;
  mutable std::vector<double> cos_, sin_;  ///< beam angles in the laser frame
  mutable size_t table_n_ = 0;
  mutable double table_min_ = 0.0, table_inc_ = 0.0;
};

/// Per-beam de-skew: the sensor pose of each beam, from the robot (base) poses at the times of
/// the first and last beam, interpolated at each beam's own time (stamp + i * time_increment),
/// then composed with the base-to-laser mounting pose. With one beam or time_increment == 0
/// every beam gets the start pose.
std::vector<mbot_common::Pose2D> deskewBeamPoses(const mbot_common::LaserScanData& scan, const mbot_common::Pose2D& base_at_start,
                                    const mbot_common::Pose2D& base_at_end, const mbot_common::Pose2D& base_to_laser);

}  // namespace mbot_mapping

// The mapping loop without ROS: a grid plus a scan inserter, fed with scans and the robot's
// poses at each scan's first and last beam. Used by mapping_node and the offline tools.
#pragma once

#include <string>

#include "mbot_common/laser_scan.h"
#include "mbot_common/pose2d.h"
#include "mbot_mapping/occupancy_grid.h"
#include "mbot_mapping/scan_inserter.h"

namespace mbot_mapping {

struct MapperOptions {
  OccupancyGridOptions grid;
  ScanInserterOptions insert;
  /// true: each beam from its own interpolated pose; false: every beam from the pose at the
  /// scan's stamp (first beam), as a mapper without de-skew would do.
  bool deskew = true;
  bool valid(std::string* why) const;
};

class Mapper {
 public:
  /// Throws std::invalid_argument when the options are invalid.
  explicit Mapper(const MapperOptions& opts);
  /// Inserts one scan; `base_at_start` / `base_at_end` are the base_link poses in the map frame
  /// at the scan's first and last beam, `base_to_laser` the laser's mounting pose.
  InsertStats addScan(const mbot_common::LaserScanData& scan, const mbot_common::Pose2D& base_at_start, const mbot_common::Pose2D& base_at_end,
                      const mbot_common::Pose2D& base_to_laser);
  /// Wall sharpness check: re-projects the scan's hits (valid beams within max_range) with the
  /// same poses as addScan into the current grid and counts those ending in an occupied cell.
  /// Adds to `in_occupied` and `hits`. With consistent poses nearly every hit of every scan
  /// lands on the final map's thin walls; with drifting poses walls smear and many do not.
  void countConsistentHits(const mbot_common::LaserScanData& scan, const mbot_common::Pose2D& base_at_start, const mbot_common::Pose2D& base_at_end,
                           const mbot_common::Pose2D& base_to_laser, size_t* in_occupied, size_t* hits) const;
  const OccupancyGrid& grid() const { return grid_; }
  const MapperOptions& options() const { return opts_; }
  size_t scanCount() const { return scans_; }
  const InsertStats& totals() const { return totals_; }

 private:
  MapperOptions opts_;
  OccupancyGrid grid_;
  ScanInserter inserter_;
  size_t scans_ = 0;
  InsertStats totals_;
};

}  // namespace mbot_mapping

// The MRPT reference: the same scans and poses inserted into an MRPT COccupancyGridMap2D, and
// its conversion back to our grid through mrpt-ros1bridge (nav_msgs/OccupancyGrid).
#pragma once

#include <mrpt/maps/COccupancyGridMap2D.h>
#include <mrpt/obs/CObservation2DRangeScan.h>

#include <vector>

#include "mbot_common/laser_scan.h"
#include "mbot_common/pose2d.h"
#include "mbot_mapping/occupancy_grid.h"
#include "mbot_mapping/scan_inserter.h"

namespace mbot_mapping {

/// An MRPT grid covering the same area as `like`, with insertion options matching ours:
/// max insertion distance = max_range, invalid ranges never clear unless inf_clears, the
/// occupied / free update certainties chosen so their log-odds have our hit : miss ratio.
/// `logodds_per_unit`: natural log-odds of one of our int8 units for MRPT's update certainties.
void configureMrptGrid(const OccupancyGrid& like, const ScanInserterOptions& ins, mrpt::maps::COccupancyGridMap2D* grid,
                       double logodds_per_unit = 1.0 / 16.0);

/// Our scan as an MRPT 2D range scan: beams from angle_min counter-clockwise, the sensor pose
/// on the robot = base_to_laser turned to the scan's centre angle; NaN, +-Inf and ranges
/// outside [range_min, range_max] are invalid.
void toMrptScan(const mbot_common::LaserScanData& scan, const mbot_common::Pose2D& base_to_laser, mrpt::obs::CObservation2DRangeScan* obs);

/// Inserts one scan into the MRPT grid beam by beam, each beam from its own sensor pose (the
/// per-beam de-skew poses), as a 3-beam observation whose outer beams are invalid. This gives
/// MRPT exactly the poses our de-skewed insertion uses.
void insertPerBeam(const mbot_common::LaserScanData& scan, const std::vector<mbot_common::Pose2D>& sensor_poses,
                   mrpt::maps::COccupancyGridMap2D* grid);

/// MRPT grid -> nav_msgs/OccupancyGrid (mrpt-ros1bridge) -> our grid (0..100 through
/// occupancyValueToLogOdds, -1 unknown).
OccupancyGrid fromMrptGrid(const mrpt::maps::COccupancyGridMap2D& grid);

}  // namespace mbot_mapping

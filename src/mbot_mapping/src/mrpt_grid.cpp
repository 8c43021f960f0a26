#include "mrpt_grid.h"

#include <mrpt/poses/CPose3D.h>
#include <mrpt/ros1bridge/map.h>
#include <nav_msgs/OccupancyGrid.h>

#include <cmath>
#include <stdexcept>

#include "mbot_mapping/ros/msg_conversion.h"

namespace mbot_mapping {

using mbot_common::LaserScanData;
using mbot_common::Pose2D;

void configureMrptGrid(const OccupancyGrid& like, const ScanInserterOptions& ins, mrpt::maps::COccupancyGridMap2D* g,
                       double logodds_per_unit) {
  const double r = like.resolution();
  g->setSize(static_cast<float>(like.originX()), static_cast<float>(like.originX() + like.width() * r),
             static_cast<float>(like.originY()), static_cast<float>(like.originY() + like.height() * r),
             static_cast<float>(r), 0.5f);
  auto& o = g->insertionOptions;
  o.maxDistanceInsertion = static_cast<float>(ins.max_range);
  // Log-odds per update proportional to ours: hit -> logit 0.2 * hit, miss -> 0.2 * miss.
  const double k = logodds_per_unit;
  o.maxOccupancyUpdateCertainty = static_cast<float>(1.0 / (1.0 + std::exp(-k * ins.hit_odds)));
  o.maxFreenessUpdateCertainty = static_cast<float>(1.0 / (1.0 + std::exp(-k * std::max(ins.miss_odds, 1))));
  o.considerInvalidRangesAsFreeSpace = ins.inf_clears;
  o.wideningBeamsWithDistance = false;
  o.decimation = 1;
}

void toMrptScan(const LaserScanData& s, const Pose2D& base_to_laser, mrpt::obs::CObservation2DRangeScan* obs) {
  const size_t n = s.ranges.size();
  if (n < 2) throw std::invalid_argument("toMrptScan: need at least 2 beams");
  obs->resizeScan(n);
  obs->aperture = static_cast<float>(s.angle_increment * static_cast<double>(n - 1));
  obs->rightToLeft = true;
  obs->maxRange = static_cast<float>(s.range_max);
  const double centre = s.angle_min + 0.5 * s.angle_increment * static_cast<double>(n - 1);
  obs->sensorPose = mrpt::poses::CPose3D(base_to_laser.x, base_to_laser.y, 0.0, base_to_laser.theta + centre, 0.0, 0.0);
  for (size_t i = 0; i < n; ++i) {
    const float r = s.ranges[i];
    const bool ok = std::isfinite(r) && r >= s.range_min && r <= s.range_max;
    obs->setScanRange(i, ok ? r : static_cast<float>(s.range_max));
    obs->setScanRangeValidity(i, ok);
  }
}

void insertPerBeam(const LaserScanData& s, const std::vector<Pose2D>& poses, mrpt::maps::COccupancyGridMap2D* grid) {
  if (poses.size() != s.ranges.size()) throw std::invalid_argument("insertPerBeam: one pose per beam needed");
  mrpt::obs::CObservation2DRangeScan obs;
  obs.resizeScan(3);
  obs.aperture = 2e-6f;  // beams at -1e-6, 0, +1e-6 rad; only the middle one is valid
  obs.rightToLeft = true;
  obs.maxRange = static_cast<float>(s.range_max);
  obs.setScanRangeValidity(0, false);
  obs.setScanRangeValidity(2, false);
  obs.setScanRange(0, static_cast<float>(s.range_max));
  obs.setScanRange(2, static_cast<float>(s.range_max));
  const mrpt::poses::CPose3D origin;  // sensor poses are given in the map frame
  for (size_t i = 0; i < s.ranges.size(); ++i) {
    const float r = s.ranges[i];
    if (!(std::isfinite(r) && r >= s.range_min && r <= s.range_max)) continue;
    const Pose2D& p = poses[i];
    obs.sensorPose = mrpt::poses::CPose3D(p.x, p.y, 0.0, p.theta + s.angle_min + static_cast<double>(i) * s.angle_increment, 0.0, 0.0);
    obs.setScanRange(1, r);
    obs.setScanRangeValidity(1, true);
    grid->insertObservation(obs, origin);
  }
}

OccupancyGrid fromMrptGrid(const mrpt::maps::COccupancyGridMap2D& grid) {
  nav_msgs::OccupancyGrid msg;
  if (!mrpt::ros1bridge::toROS(grid, msg)) throw std::runtime_error("mrpt::ros1bridge::toROS failed");
  OccupancyMap m = fromRos(msg);
  // MRPT's grid origin is a float: snap it to the nearest 1e-6 m.
  m.origin_x = std::round(m.origin_x * 1e6) / 1e6;
  m.origin_y = std::round(m.origin_y * 1e6) / 1e6;
  return fromOccupancyMap(m);
}

}  // namespace mbot_mapping

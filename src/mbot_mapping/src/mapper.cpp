#include "mbot_mapping/mapper.h"

#include <cmath>
#include <stdexcept>

namespace mbot_mapping {

using mbot_common::compose;
using mbot_common::LaserScanData;
using mbot_common::Pose2D;

bool MapperOptions::valid(std::string* why) const { return grid.valid(why) && insert.valid(why); }

Mapper::Mapper(const MapperOptions& opts) : opts_(opts), grid_(opts.grid), inserter_(opts.insert) {}

InsertStats Mapper::addScan(const LaserScanData& scan, const Pose2D& base_at_start, const Pose2D& base_at_end,
                            const Pose2D& base_to_laser) {
  InsertStats st;
  if (opts_.deskew) {
    st = inserter_.insertDeskewed(scan, base_at_start, base_at_end, base_to_laser, &grid_);
  } else {
    st = inserter_.insert(scan, compose(base_at_start, base_to_laser), &grid_);
  }
  ++scans_;
  totals_ += st;
  return st;
}

void Mapper::countConsistentHits(const LaserScanData& scan, const Pose2D& base_at_start, const Pose2D& base_at_end,
                                 const Pose2D& base_to_laser, size_t* in_occupied, size_t* hits) const {
  const std::vector<Pose2D> poses =
      opts_.deskew ? deskewBeamPoses(scan, base_at_start, base_at_end, base_to_laser)
                   : std::vector<Pose2D>(scan.ranges.size(), compose(base_at_start, base_to_laser));
  for (size_t i = 0; i < scan.ranges.size(); ++i) {
    const float r = scan.ranges[i];
    if (!std::isfinite(r) || r < scan.range_min || r > scan.range_max || r > opts_.insert.max_range) continue;
    const Pose2D& p = poses[i];
    const double a = p.theta + scan.angle_min + static_cast<double>(i) * scan.angle_increment;
    int cx, cy;
    grid_.worldToCell(p.x + r * std::cos(a), p.y + r * std::sin(a), &cx, &cy);
    ++*hits;
    if (grid_.cellClass(cx, cy) == CellClass::kOccupied) ++*in_occupied;
  }
}

}  // namespace mbot_mapping

#include "mbot_mapping/mapper.h"

#include <stdexcept>

namespace mbot_mapping {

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

}  // namespace mbot_mapping

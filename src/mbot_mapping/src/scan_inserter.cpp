#include "mbot_mapping/scan_inserter.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace mbot_mapping {

bool ScanInserterOptions::valid(std::string* why) const {
  std::ostringstream m;
  if (hit_odds < 1 || hit_odds > 127) {
    m << "hit_odds must be in [1, 127], got " << hit_odds;
  } else if (miss_odds < 0 || miss_odds > 127) {
    m << "miss_odds must be in [0, 127], got " << miss_odds;
  } else if (!(max_range > 0.0 && max_range < 1000.0)) {
    m << "max_range must be in (0, 1000) m, got " << max_range;
  } else if (!(step_cells > 0.0 && step_cells <= 10.0)) {
    m << "step_cells must be in (0, 10] cells, got " << step_cells;
  } else {
    return true;
  }
  if (why) *why = m.str();
  return false;
}

InsertStats& InsertStats::operator+=(const InsertStats& o) {
  beams += o.beams;
  hits += o.hits;
  cleared_long += o.cleared_long;
  cleared_inf += o.cleared_inf;
  dropped_nan += o.dropped_nan;
  dropped_invalid += o.dropped_invalid;
  clipped += o.clipped;
  return *this;
}

ScanInserter::ScanInserter(const ScanInserterOptions& opts) : opts_(opts) {
  std::string why;
  if (!opts_.valid(&why)) throw std::invalid_argument("ScanInserter: " + why);
  traversal_ = makeRayTraversal(opts_.ray_method, opts_.step_cells);
}

namespace {
enum class BeamUse { kDrop, kHit, kClear };
}  // namespace

template <typename PoseOf>
InsertStats ScanInserter::insertImpl(const LaserScanData& scan, PoseOf pose_of, OccupancyGrid* grid) const {
  InsertStats st;
  const size_t n = scan.ranges.size();
  st.beams = n;
  if (n == 0) return st;
  const double clear_range = std::min(opts_.max_range, scan.range_max > 0.0 ? scan.range_max : opts_.max_range);

  // Pass 1: classify the beams, compute their end points and the box they cover.
  struct Beam {
    BeamUse use;
    double x0, y0, x1, y1;
  };
  std::vector<Beam> beams(n);
  double bx0 = std::numeric_limits<double>::infinity(), by0 = bx0, bx1 = -bx0, by1 = -bx0;
  for (size_t i = 0; i < n; ++i) {
    const float r = scan.ranges[i];
    Beam& b = beams[i];
    b.use = BeamUse::kDrop;
    double len = 0.0;
    if (std::isnan(r)) {
      ++st.dropped_nan;
      continue;
    } else if (std::isinf(r)) {
      if (r < 0 || !opts_.inf_clears) {
        ++st.dropped_invalid;
        continue;
      }
      b.use = BeamUse::kClear;
      len = clear_range;
      ++st.cleared_inf;
    } else if (r < scan.range_min || r > scan.range_max) {
      ++st.dropped_invalid;
      continue;
    } else if (r > opts_.max_range) {
      b.use = BeamUse::kClear;
      len = opts_.max_range;
      ++st.cleared_long;
    } else {
      b.use = BeamUse::kHit;
      len = r;
    }
    const Pose2D p = pose_of(i);
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.theta)) {
      if (b.use == BeamUse::kHit) {
        // counted below as invalid
      } else if (std::isinf(r)) {
        --st.cleared_inf;
      } else {
        --st.cleared_long;
      }
      b.use = BeamUse::kDrop;
      ++st.dropped_invalid;
      continue;
    }
    const double a = p.theta + scan.angle_min + static_cast<double>(i) * scan.angle_increment;
    b.x0 = p.x;
    b.y0 = p.y;
    b.x1 = p.x + len * std::cos(a);
    b.y1 = p.y + len * std::sin(a);
    bx0 = std::min({bx0, b.x0, b.x1});
    by0 = std::min({by0, b.y0, b.y1});
    bx1 = std::max({bx1, b.x0, b.x1});
    by1 = std::max({by1, b.y0, b.y1});
  }
  if (std::isfinite(bx0)) grid->ensureCovers(bx0, by0, bx1, by1);

  // Pass 2: update along each beam.
  const int miss = -opts_.miss_odds;
  for (size_t i = 0; i < n; ++i) {
    const Beam& b = beams[i];
    if (b.use == BeamUse::kDrop) continue;
    traversal_->traverse(grid->toGridX(b.x0), grid->toGridY(b.y0), grid->toGridX(b.x1), grid->toGridY(b.y1), &ray_);
    bool clipped = false;
    const size_t last = ray_.size() - 1;
    for (size_t k = 0; k < last; ++k) {
      if (!grid->add(ray_[k].x, ray_[k].y, miss)) clipped = true;
    }
    const int end_delta = b.use == BeamUse::kHit ? opts_.hit_odds : miss;
    if (!grid->add(ray_[last].x, ray_[last].y, end_delta)) clipped = true;
    if (b.use == BeamUse::kHit && !clipped) ++st.hits;
    if (clipped) ++st.clipped;
  }
  return st;
}

InsertStats ScanInserter::insert(const LaserScanData& scan, const Pose2D& sensor_pose, OccupancyGrid* grid) const {
  return insertImpl(scan, [&sensor_pose](size_t) { return sensor_pose; }, grid);
}

InsertStats ScanInserter::insert(const LaserScanData& scan, const std::vector<Pose2D>& beam_poses,
                                 OccupancyGrid* grid) const {
  if (beam_poses.size() != scan.ranges.size()) {
    std::ostringstream m;
    m << "ScanInserter: " << beam_poses.size() << " beam poses for " << scan.ranges.size() << " beams";
    throw std::invalid_argument(m.str());
  }
  return insertImpl(scan, [&beam_poses](size_t i) { return beam_poses[i]; }, grid);
}

std::vector<Pose2D> deskewBeamPoses(const LaserScanData& scan, const Pose2D& base_at_start,
                                    const Pose2D& base_at_end, const Pose2D& base_to_laser) {
  const size_t n = scan.ranges.size();
  std::vector<Pose2D> out(n);
  const double t0 = scan.stamp, t1 = scan.endTime();
  const bool moving = n > 1 && t1 > t0;
  for (size_t i = 0; i < n; ++i) {
    const double s = moving ? (scan.beamTime(i) - t0) / (t1 - t0) : 0.0;
    out[i] = compose(interpolate(base_at_start, base_at_end, s), base_to_laser);
  }
  return out;
}

}  // namespace mbot_mapping

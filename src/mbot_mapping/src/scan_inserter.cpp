#include "mbot_mapping/scan_inserter.h"

#include <algorithm>
#include <cstdint>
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
constexpr int kDrop = 0, kHit = 1, kClear = 2;

inline void saturatingAdd(int8_t* c, int d) {  // NOLINT
  const int v = static_cast<int>(*c) + d;
  *c = static_cast<int8_t>(v > OccupancyGrid::kMaxLogOdds ? OccupancyGrid::kMaxLogOdds
                                                          : (v < OccupancyGrid::kMinLogOdds ? OccupancyGrid::kMinLogOdds : v));
}

// floor() without a libm call (baseline x86-64 has no rounding instruction); |v| < 2^31.
inline int floorToInt(double v) {
  const int i = static_cast<int>(v);
  return i - (v < static_cast<double>(i));
}
}  // namespace

void ScanInserter::updateAngleTable(const LaserScanData& scan) const {
  const size_t n = scan.ranges.size();
  if (n == table_n_ && scan.angle_min == table_min_ && scan.angle_increment == table_inc_) return;
  cos_.resize(n);
  sin_.resize(n);
  for (size_t i = 0; i < n; ++i) {
    const double a = scan.angle_min + static_cast<double>(i) * scan.angle_increment;
    cos_[i] = std::cos(a);
    sin_[i] = std::sin(a);
  }
  table_n_ = n;
  table_min_ = scan.angle_min;
  table_inc_ = scan.angle_increment;
}

template <typename OriginOf>
InsertStats ScanInserter::insertImpl(const LaserScanData& scan, OriginOf origin_of, OccupancyGrid* grid) const {
  InsertStats st;
  const size_t n = scan.ranges.size();
  st.beams = n;
  if (n == 0) return st;
  updateAngleTable(scan);
  const double clear_range = std::min(opts_.max_range, scan.range_max > 0.0 ? scan.range_max : opts_.max_range);

  // Pass 1: classify the beams, compute their end points and the box they cover.
  beams_.resize(n);
  double bx0 = std::numeric_limits<double>::infinity(), by0 = bx0, bx1 = -bx0, by1 = -bx0;
  for (size_t i = 0; i < n; ++i) {
    const float r = scan.ranges[i];
    Beam& b = beams_[i];
    b.use = kDrop;
    double len;
    if (std::isnan(r)) {
      ++st.dropped_nan;
      continue;
    }
    if (std::isinf(r)) {
      if (r < 0 || !opts_.inf_clears) {
        ++st.dropped_invalid;
        continue;
      }
      b.use = kClear;
      len = clear_range;
    } else if (r < scan.range_min || r > scan.range_max) {
      ++st.dropped_invalid;
      continue;
    } else if (r > opts_.max_range) {
      b.use = kClear;
      len = opts_.max_range;
    } else {
      b.use = kHit;
      len = r;
    }
    const BeamOrigin o = origin_of(i);
    if (!std::isfinite(o.x) || !std::isfinite(o.y) || !std::isfinite(o.c) || !std::isfinite(o.s)) {
      b.use = kDrop;
      ++st.dropped_invalid;
      continue;
    }
    if (b.use == kClear) ++(std::isinf(r) ? st.cleared_inf : st.cleared_long);
    // Beam direction = sensor heading rotated by the beam angle.
    const double dc = o.c * cos_[i] - o.s * sin_[i];
    const double ds = o.s * cos_[i] + o.c * sin_[i];
    b.x0 = o.x;
    b.y0 = o.y;
    b.x1 = o.x + len * dc;
    b.y1 = o.y + len * ds;
    bx0 = std::min(bx0, std::min(b.x0, b.x1));
    by0 = std::min(by0, std::min(b.y0, b.y1));
    bx1 = std::max(bx1, std::max(b.x0, b.x1));
    by1 = std::max(by1, std::max(b.y0, b.y1));
  }
  if (std::isfinite(bx0)) grid->ensureCovers(bx0, by0, bx1, by1);

  // Pass 2: update along each beam.
  const int miss = -opts_.miss_odds;
  // miss_lut[(uint8_t) v] = max(v - miss_odds, -127): one table load per free cell.
  int8_t miss_lut[256];
  for (int v = -128; v <= 127; ++v) {
    miss_lut[static_cast<uint8_t>(static_cast<int8_t>(v))] =
        static_cast<int8_t>(std::max(v - opts_.miss_odds, static_cast<int>(OccupancyGrid::kMinLogOdds)));
  }
  const double ox = grid->originX(), oy = grid->originY(), inv_res = 1.0 / grid->resolution();
  const int w = grid->width(), h = grid->height();
  int8_t* cells = grid->mutableCells().data();
  const bool bresenham = opts_.ray_method == RayMethod::kBresenham;
  for (size_t i = 0; i < n; ++i) {
    const Beam& b = beams_[i];
    if (b.use == kDrop) continue;
    const int end_delta = b.use == kHit ? opts_.hit_odds : miss;
    const double gx0 = (b.x0 - ox) * inv_res, gy0 = (b.y0 - oy) * inv_res;
    const double gx1 = (b.x1 - ox) * inv_res, gy1 = (b.y1 - oy) * inv_res;
    // Far outside the grid (|g| >= 2^30 cells) the integer conversion is not used.
    const bool small = std::abs(gx0) < 1e9 && std::abs(gy0) < 1e9 && std::abs(gx1) < 1e9 && std::abs(gy1) < 1e9;
    const int x0 = small ? floorToInt(gx0) : -1, y0 = small ? floorToInt(gy0) : -1;
    const int x1 = small ? floorToInt(gx1) : -1, y1 = small ? floorToInt(gy1) : -1;
    const bool inside = small && x0 >= 0 && y0 >= 0 && x0 < w && y0 < h && x1 >= 0 && y1 >= 0 && x1 < w && y1 < h;
    if (bresenham && inside) {
      // Both ends inside a rectangle: so is every cell between them. Walk raw memory with the
      // closed form of Bresenham's line: at step k along the major axis (M cells, m on the
      // minor axis) the minor offset is floor(k m / M + 1/2). In 32.32 fixed point with the
      // slope rounded up this is exact for M < 2^19 (the fractional part of k m / M + 1/2 is a
      // multiple of 1 / (2M), larger than the rounding error k / 2^32), and every step is
      // independent of the previous one, unlike the error-accumulating loop.
      const int adx = std::abs(x1 - x0), ady = std::abs(y1 - y0);
      const long sx = x0 < x1 ? 1 : -1;
      const long sy = y0 < y1 ? w : -w;
      const bool x_major = adx >= ady;
      const int M = x_major ? adx : ady, m = x_major ? ady : adx;
      const long major_step = x_major ? sx : sy, minor_step = x_major ? sy : sx;
      int8_t* p = cells + static_cast<long>(y0) * w + x0;
      if (M > 0) {
        const uint64_t slope = ((static_cast<uint64_t>(m) << 32) + static_cast<uint64_t>(M) - 1) / static_cast<uint64_t>(M);
        uint64_t acc = 1ull << 31;  // k * slope + 1/2
        int8_t* q = p;              // cell at minor offset 0, step k
        // Locals: an int8_t store may alias anything, so members would be reloaded per cell.
        const int8_t* const lut = miss_lut;
        const long mstep = minor_step, jstep = major_step;
        for (int k = 0; k < M; ++k) {
          int8_t* c = q + static_cast<long>(acc >> 32) * mstep;
          // A miss only lowers the value: clamp at the bottom only (branch-free).
          *c = lut[static_cast<uint8_t>(*c)];
          acc += slope;
          q += jstep;
        }
        p += static_cast<long>(M) * major_step + static_cast<long>(m) * minor_step;
      }
      saturatingAdd(p, end_delta);
      if (b.use == kHit) ++st.hits;
      continue;
    }
    traversal_->traverse(gx0, gy0, gx1, gy1, &ray_);
    bool clipped = false;
    const size_t last = ray_.size() - 1;
    for (size_t k = 0; k < last; ++k) {
      if (!grid->add(ray_[k].x, ray_[k].y, miss)) clipped = true;
    }
    if (!grid->add(ray_[last].x, ray_[last].y, end_delta)) clipped = true;
    if (b.use == kHit && !clipped) ++st.hits;
    if (clipped) ++st.clipped;
  }
  return st;
}

InsertStats ScanInserter::insert(const LaserScanData& scan, const Pose2D& sensor_pose, OccupancyGrid* grid) const {
  const BeamOrigin o{sensor_pose.x, sensor_pose.y, std::cos(sensor_pose.theta), std::sin(sensor_pose.theta)};
  return insertImpl(scan, [&o](size_t) { return o; }, grid);
}

InsertStats ScanInserter::insert(const LaserScanData& scan, const std::vector<Pose2D>& beam_poses,
                                 OccupancyGrid* grid) const {
  if (beam_poses.size() != scan.ranges.size()) {
    std::ostringstream m;
    m << "ScanInserter: " << beam_poses.size() << " beam poses for " << scan.ranges.size() << " beams";
    throw std::invalid_argument(m.str());
  }
  return insertImpl(
      scan,
      [&beam_poses](size_t i) {
        const Pose2D& p = beam_poses[i];
        return BeamOrigin{p.x, p.y, std::cos(p.theta), std::sin(p.theta)};
      },
      grid);
}

InsertStats ScanInserter::insertDeskewed(const LaserScanData& scan, const Pose2D& a, const Pose2D& b,
                                         const Pose2D& base_to_laser, OccupancyGrid* grid) const {
  const size_t n = scan.ranges.size();
  const double t0 = scan.stamp, t1 = scan.endTime();
  const bool moving = n > 1 && t1 > t0;
  // Beam i is at fraction s_i = (t_i - t0) / (t1 - t0) = i / (n - 1) of the scan (uniform
  // time_increment), so position and heading change by the same step from beam to beam.
  const double ds = moving ? 1.0 / static_cast<double>(n - 1) : 0.0;
  const double dth = wrapAngle(b.theta - a.theta) * ds;
  const double dx = (b.x - a.x) * ds, dy = (b.y - a.y) * ds;
  const double cstep = std::cos(dth), sstep = std::sin(dth);
  const double cl = std::cos(base_to_laser.theta), sl = std::sin(base_to_laser.theta);
  // State for the beam currently asked for; origin_of is called with increasing i.
  double c = std::cos(a.theta), s = std::sin(a.theta);
  size_t at = 0;
  auto origin_of = [&](size_t i) {
    while (at < i) {  // advance the heading by whole steps (rotation recurrence)
      const double cn = c * cstep - s * sstep;
      s = s * cstep + c * sstep;
      c = cn;
      ++at;
    }
    const double bx = a.x + dx * static_cast<double>(i), by = a.y + dy * static_cast<double>(i);
    return BeamOrigin{bx + c * base_to_laser.x - s * base_to_laser.y, by + s * base_to_laser.x + c * base_to_laser.y,
                      c * cl - s * sl, s * cl + c * sl};
  };
  return insertImpl(scan, origin_of, grid);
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

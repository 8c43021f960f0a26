#include "mbot_mapping/scan_inserter.h"

#include "miss_runs.h"

#include <algorithm>
#include <cstdint>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace mbot_mapping {

using mbot_common::compose;
using mbot_common::interpolate;
using mbot_common::LaserScanData;
using mbot_common::Pose2D;
using mbot_common::wrapAngle;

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
// Run kinds (ScanInserter::Run): y-major lines (minor step +-1), x-major lines going +x or -x,
// and the general path (traversal object, bounds-checked adds).
constexpr int kYMajor = 0, kXMajorPlus = 1, kXMajorMinus = 2, kGeneralPath = 3;
// Longest line (major-axis steps) of the fast path; longer ones take the general path.
constexpr int kMaxFastSteps = 1 << 14;

// floor() without a libm call (baseline x86-64 has no rounding instruction); |v| < 2^31.
inline int floorToInt(double v) {
  const int i = static_cast<int>(v);
  return i - (v < static_cast<double>(i));
}

// Bresenham's line in closed form: from cell (x0, y0) to (x1, y1), M = max(|dx|, |dy|) steps
// along the major axis and m on the minor one; at step k (0..M) the minor offset is
// floor(k m / M + 1/2). In 32.32 fixed point, j(k) = (2^31 + k * slope) >> 32 with a slope
// s in [m / M, m / M + 3 / 2^32] (scaled by 2^32): exact for M < 2^14. The fractional part of
// k m / M + 1/2 is a multiple of 1 / (2M), so it is at most 1 - 1 / (2M) below the next
// integer, more than the error k (s - m / M) <= 3 M / 2^32 < 1 / (2M) when 6 M^2 < 2^32.
// Every step is independent of the previous one (no error accumulation, no loop-carried
// dependency but the counters).
struct RasterLine {
  int M = 0, m = 0;
  uint64_t slope = 0;     // m / M in 0.32 fixed point, rounded up by at most 3 units
  long major_step = 0;    // memory step of one major-axis cell
  long minor_step = 0;    // memory step of one minor-axis cell
  bool x_major = true;
  uint64_t acc(long k) const { return (1ull << 31) + static_cast<uint64_t>(k) * slope; }
  long minorAt(long k) const { return static_cast<long>(acc(k) >> 32); }
};

// First k in [lo, hi] with minorAt(k) >= t (minorAt is non-decreasing); hi + 1 when none.
inline long firstMinorAtLeast(const RasterLine& r, long lo, long hi, long t) {
  long a = lo, b = hi + 1;
  while (a < b) {
    const long mid = a + (b - a) / 2;
    if (r.minorAt(mid) >= t) b = mid; else a = mid + 1;
  }
  return a;
}

inline void applyLut(int8_t* c, const int8_t* lut) { *c = lut[static_cast<uint8_t>(*c)]; }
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

  // Grid coordinates and the update tables: lut[(uint8_t) v] = v + delta saturated to
  // [-127, 127] (a loaded -128 counts as -128).
  const int miss = -opts_.miss_odds;
  int8_t miss_lut[256], hit_lut[256];
  for (int v = -128; v <= 127; ++v) {
    const auto sat = [](int x) {
      return static_cast<int8_t>(std::max(static_cast<int>(OccupancyGrid::kMinLogOdds),
                                          std::min(static_cast<int>(OccupancyGrid::kMaxLogOdds), x)));
    };
    miss_lut[static_cast<uint8_t>(static_cast<int8_t>(v))] = sat(v + miss);
    hit_lut[static_cast<uint8_t>(static_cast<int8_t>(v))] = sat(v + opts_.hit_odds);
  }
  int8_t scratch = 0;  // the target of updates that must not happen (no branch for them)
  const double ox = grid->originX(), oy = grid->originY(), inv_res = 1.0 / grid->resolution();
  const int w = grid->width(), h = grid->height();
  int8_t* cells = grid->mutableCells().data();
  const bool bresenham = opts_.ray_method == RayMethod::kBresenham;
  // Pass 2: per beam, the clipped raster line (or the general path).
  runs_.resize(n);
  size_t nruns = 0;
  for (size_t i = 0; i < n; ++i) {
    const Beam& b = beams_[i];
    if (b.use == kDrop) continue;
    const double gx0 = (b.x0 - ox) * inv_res, gy0 = (b.y0 - oy) * inv_res;
    const double gx1 = (b.x1 - ox) * inv_res, gy1 = (b.y1 - oy) * inv_res;
    // Far outside the grid (|g| >= 2^30 cells) the integer conversion is not used.
    const bool small = std::abs(gx0) < 1e9 && std::abs(gy0) < 1e9 && std::abs(gx1) < 1e9 && std::abs(gy1) < 1e9;
    const int x0 = small ? floorToInt(gx0) : -1, y0 = small ? floorToInt(gy0) : -1;
    const int x1 = small ? floorToInt(gx1) : -1, y1 = small ? floorToInt(gy1) : -1;
    if (bresenham && small) {
      RasterLine r;
      const int adx = std::abs(x1 - x0), ady = std::abs(y1 - y0);
      const long sx = x0 < x1 ? 1 : -1, sy = y0 < y1 ? w : -w;
      r.x_major = adx >= ady;
      r.M = r.x_major ? adx : ady;
      r.m = r.x_major ? ady : adx;
      r.major_step = r.x_major ? sx : sy;
      r.minor_step = r.x_major ? sy : sx;
      if (r.M < kMaxFastSteps) {
        if (r.M > 0) {
          // m / M * 2^32 in double (error < 2^-20), rounded down, plus 2: in [m / M, m / M + 3]
          // units (see RasterLine). A double division pipelines; a 64-bit integer one does not.
          const double q = static_cast<double>(r.m) * 4294967296.0 / static_cast<double>(r.M);
          r.slope = static_cast<uint64_t>(q) + 2;
        }
        // Steps [ka, kb] of 0..M (M = the end cell) inside the grid. Both coordinates are
        // monotone along the line, so the cells inside the rectangle are one interval: clip
        // the line to it once and walk that interval without bounds checks.
        long ka = 0, kb = r.M;
        const bool ends_inside = x0 >= 0 && y0 >= 0 && x0 < w && y0 < h && x1 >= 0 && y1 >= 0 && x1 < w && y1 < h;
        if (!ends_inside) {
          // Major axis: c(k) = c0 + k * dir within [0, size).
          const long c0 = r.x_major ? x0 : y0, size = r.x_major ? w : h;
          const long dir = r.x_major ? sx : (sy > 0 ? 1 : -1);
          if (dir > 0) {
            ka = std::max(ka, -c0);
            kb = std::min(kb, size - 1 - c0);
          } else {
            ka = std::max(ka, c0 - (size - 1));
            kb = std::min(kb, c0);
          }
          // Minor axis: d(k) = d0 + mdir * minorAt(k) within [0, msize); minorAt is monotone.
          const long d0 = r.x_major ? y0 : x0, msize = r.x_major ? h : w;
          const long mdir = r.x_major ? (sy > 0 ? 1 : -1) : sx;
          const long tlo = mdir > 0 ? -d0 : d0 - (msize - 1);  // minorAt(k) >= tlo
          const long thi = mdir > 0 ? msize - 1 - d0 : d0;     // minorAt(k) <= thi
          if (ka <= kb) {
            ka = firstMinorAtLeast(r, ka, kb, tlo);
            if (ka <= kb) kb = firstMinorAtLeast(r, ka, kb, thi + 1) - 1;
          }
        }
        if (ka <= kb) {
          // Cell index arithmetic in long: the line's minor-offset-0 cells may be outside.
          const long base = static_cast<long>(y0) * w + x0;
          const long first = base + ka * r.major_step;  // step ka at minor offset 0
          const uint64_t a = r.acc(ka);
          Run& run = runs_[nruns++];
          run.count = std::max(0L, std::min(kb, static_cast<long>(r.M) - 1) - ka + 1);
          if (!r.x_major) {
            run.kind = kYMajor;
            const uint64_t major_hi = static_cast<uint64_t>(r.major_step) << 32;
            if (r.minor_step == 1) {
              run.z = (static_cast<uint64_t>(first) << 32) + a;
              run.step = major_hi + r.slope;
            } else {
              run.z = (static_cast<uint64_t>(first + 1) << 32) + ~a;
              run.step = major_hi - r.slope;
            }
          } else {
            run.kind = r.major_step > 0 ? kXMajorPlus : kXMajorMinus;
            run.first = first;
            run.z = a;
            run.step = r.slope;
            run.minor = r.minor_step;
          }
          run.end = kb == r.M ? cells + (base + r.M * r.major_step + r.minorAt(r.M) * r.minor_step) : &scratch;
          run.end_lut = b.use == kHit ? hit_lut : miss_lut;
        }
        const bool clipped = ka != 0 || kb != r.M;
        if (clipped) ++st.clipped;
        else if (b.use == kHit) ++st.hits;
        continue;
      }
    }
    Run& run = runs_[nruns++];
    run.kind = kGeneralPath;
    run.beam = i;
  }

  // Pass 3: the updates, beam after beam (the order matters where a hit meets a miss). The
  // set-up above runs for all beams first: its arithmetic overlaps across beams instead of
  // delaying each beam's loop.
  for (size_t j = 0; j < nruns; ++j) {
    const Run& run = runs_[j];
    if (run.kind != kGeneralPath) {
      if (run.kind == kYMajor) {
        detail::missYMajor(cells, run.z, run.step, run.count, miss_lut, &scratch);
      } else if (run.kind == kXMajorPlus) {
        detail::missXMajor(1, cells, run.first, run.z, run.step, run.minor, run.count, miss_lut, &scratch);
      } else {
        detail::missXMajor(-1, cells, run.first, run.z, run.step, run.minor, run.count, miss_lut, &scratch);
      }
      applyLut(run.end, run.end_lut);
      continue;
    }
    const Beam& b = beams_[run.beam];
    const int end_delta = b.use == kHit ? opts_.hit_odds : miss;
    const double gx0 = (b.x0 - ox) * inv_res, gy0 = (b.y0 - oy) * inv_res;
    const double gx1 = (b.x1 - ox) * inv_res, gy1 = (b.y1 - oy) * inv_res;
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

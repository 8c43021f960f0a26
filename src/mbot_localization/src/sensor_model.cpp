#include "mbot_localization/sensor_model.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace mbot_localization {

namespace {
constexpr float kRayOccupied = -1.0f;  // ray table: occupied cell
constexpr float kRayOutside = -3.0f;   // ray table: border outside the map
}  // namespace

using mbot_common::Pose2D;
using mbot_common::compose;
using mbot_common::interpolate;
using mbot_common::wrapAngle;

bool parseSensorModelType(const std::string& s, SensorModelType* t) {
  if (s == "beam") {
    *t = SensorModelType::kBeam;
  } else if (s == "likelihood" || s == "likelihood_field") {
    *t = SensorModelType::kLikelihoodField;
  } else {
    return false;
  }
  return true;
}

const char* sensorModelTypeName(SensorModelType t) { return t == SensorModelType::kBeam ? "beam" : "likelihood"; }

bool SensorModelOptions::valid(std::string* why, bool allow_unset) const {
  auto bad = [&](const std::string& m) {
    *why = m;
    return false;
  };
  auto unit = [](double v) { return v >= 0.0 && v <= 1.0; };
  const char* unset = allow_unset ? ", or 0 (from the laser)" : "";
  if (!(beam_stride >= 1 || (allow_unset && beam_stride == 0))) return bad(std::string("beam_stride must be >= 1") + unset);
  if (!((max_range > 0.0 && std::isfinite(max_range)) || (allow_unset && max_range == 0.0)))
    return bad(std::string("max_range must be > 0 m") + unset);
  if (!(sigma_hit > 0.0 || (allow_unset && sigma_hit == 0.0))) return bad(std::string("sigma_hit must be > 0 m") + unset);
  if (!unit(z_hit)) return bad("z_hit must be in [0, 1]");
  if (!unit(z_rand)) return bad("z_rand must be in [0, 1]");
  if (!unit(z_max)) return bad("z_max must be in [0, 1]");
  if (!(z_hit + z_rand > 0.0)) return bad("z_hit + z_rand must be > 0");
  if (!(field_max_distance > 0.0)) return bad("field_max_distance must be > 0 m");
  if (!(beam_on_tolerance > 0.0)) return bad("beam_on_tolerance must be > 0 m");
  if (!(beam_z_on >= 0.0)) return bad("beam_z_on must be >= 0");
  if (!(beam_z_before >= beam_z_on)) return bad("beam_z_before must be >= beam_z_on");
  if (!(beam_z_after >= beam_z_on)) return bad("beam_z_after must be >= beam_z_on");
  if (!(log_likelihood_scale > 0.0 && log_likelihood_scale <= 1.0)) return bad("log_likelihood_scale must be in (0, 1]");
  return true;
}

std::string resolveSensorModelDefaults(const SensorModelOptions& requested, const mbot_common::LaserScanData* scan,
                                       double map_resolution, const SensorDefaultsRule& rule, SensorModelOptions* out) {
  *out = requested;
  std::string summary;
  char buf[160];
  auto note = [&](const char* name, double v, const char* unit, bool derived) {
    std::snprintf(buf, sizeof(buf), "%s%s %.3g%s (%s)", summary.empty() ? "" : ", ", name, v, unit, derived ? "derived" : "set");
    summary += buf;
  };
  const bool auto_range = out->max_range == 0.0;
  if (auto_range) {
    const double rmax = scan ? scan->range_max : rule.range_cap;
    out->max_range = (std::isfinite(rmax) && rmax > 0.0) ? std::min(rmax, rule.range_cap) : rule.range_cap;
  }
  note("max_range", out->max_range, " m", auto_range);
  const bool auto_sigma = out->sigma_hit == 0.0;
  if (auto_sigma) out->sigma_hit = std::max(rule.sigma_floor, rule.sigma_per_cell * (map_resolution > 0.0 ? map_resolution : 0.05));
  note("sigma_hit", out->sigma_hit, " m", auto_sigma);
  const bool auto_stride = out->beam_stride == 0;
  if (auto_stride) {
    double ratio = 1.0;
    if (scan && rule.stride_step > 0.0) {
      ratio = rule.stride_step / std::abs(scan->angle_increment);
    } else if (scan && rule.target_beams > 0) {
      ratio = static_cast<double>(scan->ranges.size()) / rule.target_beams;
    }
    out->beam_stride = std::isfinite(ratio) ? std::max(1, static_cast<int>(std::lround(ratio))) : 1;
  }
  note("beam_stride", out->beam_stride, "", auto_stride);
  return summary;
}

std::string describeLaser(const mbot_common::LaserScanData& scan) {
  char buf[160];
  std::snprintf(buf, sizeof(buf), "%zu beams, %.3g deg steps, range %.3g .. %.3g m", scan.ranges.size(),
                scan.angle_increment * 180.0 / M_PI, scan.range_min, scan.range_max);
  return buf;
}

std::vector<PreparedBeam> prepareScan(const mbot_common::LaserScanData& scan, const Pose2D& base_at_start,
                                      const Pose2D& base_at_end, const Pose2D& base_to_laser,
                                      const SensorModelOptions& opts, BeamCounts* counts) {
  // Unset (0) values as for a nominal laser: every beam, 15 m (ParticleFilter resolves them first).
  const int stride = std::max(1, opts.beam_stride);
  const double range_cap = opts.max_range > 0.0 ? opts.max_range : SensorDefaultsRule().range_cap;
  std::vector<PreparedBeam> out;
  BeamCounts c;
  const size_t n = scan.ranges.size();
  c.total = n;
  out.reserve(n / stride + 1);
  // Base motion during the scan, expressed in the start frame.
  const double c0 = std::cos(base_at_start.theta), s0 = std::sin(base_at_start.theta);
  const double ddx = base_at_end.x - base_at_start.x, ddy = base_at_end.y - base_at_start.y;
  const Pose2D end_rel{c0 * ddx + s0 * ddy, -s0 * ddx + c0 * ddy, wrapAngle(base_at_end.theta - base_at_start.theta)};
  const bool skew = n > 1 && (end_rel.x != 0.0 || end_rel.y != 0.0 || end_rel.theta != 0.0);
  const double limit = std::min<double>(range_cap, scan.range_max > 0.0 ? scan.range_max : range_cap);
  for (size_t i = 0; i < n; ++i) {
    if (i % static_cast<size_t>(stride) != 0) {
      ++c.strided_out;
      continue;
    }
    const float r = scan.ranges[i];
    bool max_range = false;
    double range = r;
    if (std::isnan(r)) {
      ++c.nan;
      continue;
    } else if (std::isinf(r)) {
      if (r < 0) {
        ++c.neg_inf;
        continue;
      }
      max_range = true;  // REP 117: +Inf = no return within range
    } else if (r < scan.range_min || r > scan.range_max) {
      ++c.out_of_range;
      continue;
    } else if (r >= range_cap) {
      max_range = true;
    }
    if (max_range) {
      if (!opts.use_max_range) {
        ++c.max_range;
        continue;
      }
      range = limit;
      ++c.max_range;
    }
    const Pose2D base_i = skew ? interpolate(Pose2D(), end_rel, static_cast<double>(i) / static_cast<double>(n - 1))
                               : Pose2D();
    const Pose2D sensor = compose(base_i, base_to_laser);
    const double a = sensor.theta + scan.angle_min + static_cast<double>(i) * scan.angle_increment;
    PreparedBeam b;
    b.ox = static_cast<float>(sensor.x);
    b.oy = static_cast<float>(sensor.y);
    b.ex = static_cast<float>(sensor.x + range * std::cos(a));
    b.ey = static_cast<float>(sensor.y + range * std::sin(a));
    b.range = static_cast<float>(range);
    b.max_range = max_range;
    out.push_back(b);
  }
  c.used = out.size();
  if (counts) *counts = c;
  return out;
}

namespace {
// Unset (0) values: those of a nominal laser (no scan, 0.05 m cells).
SensorModelOptions completed(const SensorModelOptions& o) {
  std::string why;
  if (!o.valid(&why, true)) throw std::invalid_argument(why);
  SensorModelOptions r;
  resolveSensorModelDefaults(o, nullptr, 0.05, SensorDefaultsRule(), &r);
  return r;
}
}  // namespace

SensorModel::SensorModel(const SensorModelOptions& opts) : opts_(completed(opts)) {
  std::string why;
  if (!opts_.valid(&why)) throw std::invalid_argument(why);
  const double norm = 1.0 / (std::sqrt(2.0 * M_PI) * opts_.sigma_hit);
  const double rand = opts_.z_rand / opts_.max_range;
  const int steps = 2048;
  hit_step_ = opts_.field_max_distance / (steps - 1);
  hit_log_.resize(steps);
  for (int k = 0; k < steps; ++k) {
    const double d = k * hit_step_;
    hit_log_[k] = static_cast<float>(
        std::log(opts_.z_hit * norm * std::exp(-0.5 * d * d / (opts_.sigma_hit * opts_.sigma_hit)) + rand));
  }
  log_max_ = std::log(opts_.z_max + rand);
  const double l2pi = 0.5 * std::log(2.0 * M_PI);
  beam_on_ = -0.5 * opts_.beam_z_on * opts_.beam_z_on - l2pi;
  beam_before_ = -0.5 * opts_.beam_z_before * opts_.beam_z_before - l2pi;
  beam_after_ = -0.5 * opts_.beam_z_after * opts_.beam_z_after - l2pi;
}

void SensorModel::setMap(const mbot_mapping::OccupancyGrid& grid, bool rebuild_field) {
  grid_ = grid;
  // Both models use the distance field: the likelihood field scores with it, the beam model's
  // ray casting steps through free space by it.
  if (rebuild_field || field_.empty()) {
    field_ = ObstacleDistanceField(grid_, opts_.field_max_distance);
    field_origin_x_ = grid_.originX();
    field_origin_y_ = grid_.originY();
    buildCellLog();
  }
  ray_table_ok_ = false;  // the beam model's table is rebuilt at its next cast
  have_map_ = true;
}

void SensorModel::buildCellLog() {
  const int last = static_cast<int>(hit_log_.size()) - 1;
  auto lookup = [&](float d) { return hit_log_[std::min(last, static_cast<int>(d / hit_step_ + 0.5))]; };
  cell_log_.resize(static_cast<size_t>(field_.width()) * field_.height());
  for (int cy = 0; cy < field_.height(); ++cy)
    for (int cx = 0; cx < field_.width(); ++cx) cell_log_[static_cast<size_t>(cy) * field_.width() + cx] = lookup(field_.at(cx, cy));
  outside_log_ = lookup(static_cast<float>(field_.maxDistance()));
}

void SensorModel::ensureRayTable() const {
  if (ray_table_ok_) return;
  // Per cell the clearance of the whole cell square: the smallest distance [cells] from any point
  // of the cell to any point of an occupied cell. For cells whose centres are (dx, dy) apart that
  // is hypot(max(|dx| - 1, 0), max(|dy| - 1, 0)), i.e. the centre distance to the nearest cell of
  // the occupied set dilated by one cell (3 x 3), an exact Euclidean distance transform of the
  // dilated grid (capped at field_max_distance, a lower bound beyond it). A ray from any point
  // of the cell may advance that far without entering an occupied cell. Occupied cells are
  // marked, and a border of one cell all round marks "outside the map" (coordinates are clamped
  // onto it), so the cast needs no bounds test.
  const int w = grid_.width(), h = grid_.height(), pw = w + 2;
  const double inv = 1.0 / grid_.resolution();
  const auto& cells = grid_.cells();
  mbot_mapping::OccupancyGrid dilated = grid_;
  for (int cy = 0; cy < h; ++cy) {
    for (int cx = 0; cx < w; ++cx) {
      if (cells[static_cast<size_t>(cy) * w + cx] <= 0) continue;
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) dilated.set(cx + dx, cy + dy, 1);  // false (ignored) outside
    }
  }
  const ObstacleDistanceField clearance(dilated, opts_.field_max_distance);
  ray_step_.assign(static_cast<size_t>(pw) * (h + 2), kRayOutside);
  for (int cy = 0; cy < h; ++cy) {
    for (int cx = 0; cx < w; ++cx) {
      const size_t i = static_cast<size_t>(cy) * w + cx;
      ray_step_[static_cast<size_t>(cy + 1) * pw + cx + 1] =
          cells[i] > 0 ? kRayOccupied : static_cast<float>(clearance.at(cx, cy) * inv);
    }
  }
  ray_table_ok_ = true;
}

namespace {
// Exact cell walk: a ray at (fx, fy) in cell (ix, iy) leaves the cell after
// min((ix + bx - fx) kx, (iy + by - fy) ky) more: bx = 1, kx = 1 / c when c >= 0 (the cell's right
// edge), bx = 0, kx = 1 / c when c < 0 (its left edge); the same in y. Relative to the position
// the lookup used, so the edge found is that cell's. A (nearly) zero component gets
// k = +-1e30 (never the nearer edge).
struct WalkSetup {
  float bx, by, kx, ky;
};
inline WalkSetup walkSetup(float c, float s) {
  WalkSetup w;
  w.bx = c >= 0.0f ? 1.0f : 0.0f;
  w.by = s >= 0.0f ? 1.0f : 0.0f;
  w.kx = std::fabs(c) > 1e-12f ? 1.0f / c : (c >= 0.0f ? 1e30f : -1e30f);
  w.ky = std::fabs(s) > 1e-12f ? 1.0f / s : (s >= 0.0f ? 1e30f : -1e30f);
  return w;
}
// Every step goes this much [cells] further than the clearance or the cell's edge, so that the
// walk always advances and the next lookup lands in the next cell. The found entry into the
// first occupied cell is therefore up to this late, and a ray that cuts an occupied cell's
// corner by less than this misses it.
constexpr float kEdgeStep = 1e-3f;
}  // namespace

float SensorModel::castCells(float gx0, float gy0, float c, float s, float limit) const {
  // Sphere tracing by the cell clearance where it is large, else an exact cell walk: each step
  // goes to the larger of the clearance and the exit from the current cell (+ kEdgeStep).
  const float* step = ray_step_.data();
  const int pw = grid_.width() + 2;
  const float xmax = static_cast<float>(pw) - 0.5f, ymax = static_cast<float>(grid_.height() + 2) - 0.5f;
  const float gx = gx0 + 1.0f, gy = gy0 + 1.0f;  // +1: the border
  const WalkSetup ws = walkSetup(c, s);
  for (float t = 0.0f; t <= limit;) {
    // Clamped coordinates outside the map land on the border.
    const float fx = std::min(std::max(gx + t * c, 0.0f), xmax);
    const float fy = std::min(std::max(gy + t * s, 0.0f), ymax);
    const int ix = static_cast<int>(fx), iy = static_cast<int>(fy);
    const float v = step[static_cast<size_t>(iy) * pw + ix];
    if (v == kRayOccupied) return t;
    if (v < 0.0f) return -1.0f;  // left the map: no obstacle
    const float exit = std::min((static_cast<float>(ix) + ws.bx - fx) * ws.kx, (static_cast<float>(iy) + ws.by - fy) * ws.ky);
    t += std::max(v, exit) + kEdgeStep;
  }
  return -1.0f;
}

double SensorModel::castRay(double x, double y, double c, double s, double limit) const {
  // Exact: the distance at which the ray enters the first occupied cell (to kEdgeStep).
  if (!have_map_) throw std::logic_error("SensorModel: no map");
  ensureRayTable();
  const double inv = 1.0 / grid_.resolution();
  const float t = castCells(static_cast<float>((x - grid_.originX()) * inv), static_cast<float>((y - grid_.originY()) * inv),
                            static_cast<float>(c), static_cast<float>(s), static_cast<float>(limit * inv));
  return t < 0.0f ? limit : std::min(limit, static_cast<double>(t) * grid_.resolution());
}

void SensorModel::perBeamLogRange(double* lo, double* hi) const {
  if (opts_.type == SensorModelType::kBeam) {
    *lo = std::min(beam_before_, beam_after_);
    *hi = beam_on_;
    return;
  }
  *lo = hit_log_.back();
  *hi = hit_log_.front();
  if (std::isfinite(log_max_)) {
    *lo = std::min(*lo, log_max_);
    *hi = std::max(*hi, log_max_);
  }
}

double SensorModel::fieldLog(const std::vector<PreparedBeam>& beams, const Pose2D& pose) const {
  // One table lookup per beam: cell_log_ holds log p(hit) for a beam ending in each cell.
  const double inv_res = 1.0 / grid_.resolution();
  const double c = std::cos(pose.theta) * inv_res, s = std::sin(pose.theta) * inv_res;
  const double gx0 = (pose.x - field_origin_x_) * inv_res, gy0 = (pose.y - field_origin_y_) * inv_res;
  const int w = field_.width(), h = field_.height();
  const float* table = cell_log_.data();
  double sum = 0.0;
  for (const PreparedBeam& b : beams) {
    if (b.max_range) {
      sum += log_max_;
      continue;
    }
    const double gx = gx0 + c * b.ex - s * b.ey;
    const double gy = gy0 + s * b.ex + c * b.ey;
    if (gx >= 0.0 && gy >= 0.0 && gx < w && gy < h) {
      sum += table[static_cast<size_t>(static_cast<int>(gy)) * w + static_cast<int>(gx)];
    } else {
      sum += outside_log_;
    }
  }
  return sum;
}

void SensorModel::prepareRays(const std::vector<PreparedBeam>& beams) const {
  ensureRayTable();
  rays_.clear();
  rays_.reserve(beams.size());
  for (const PreparedBeam& b : beams) {
    const double dx = b.ex - b.ox, dy = b.ey - b.oy;
    const double len = std::hypot(dx, dy);
    if (!(len > 0.0)) continue;  // a zero-length beam says nothing
    rays_.push_back({b.ox, b.oy, static_cast<float>(dx / len), static_cast<float>(dy / len), b.range, b.max_range});
  }
}

double SensorModel::beamScore(const RayBeam& b, float hit, float inv, float tol, float max_cells) const {
  // Only the first obstacle up to range + tol matters (hit before range - tol: "after"; within
  // tol of range: "on"; none: "before"); for a max-range reading only up to max_range - tol
  // (hit before: "after"; else "on").
  if (b.max_range) return (hit < 0.0f || hit >= max_cells - tol) ? beam_on_ : beam_after_;
  if (hit < 0.0f) return beam_before_;  // no obstacle up to range + tol: the beam ends before it
  const float e = b.range * inv - hit;
  return std::fabs(e) <= tol ? beam_on_ : (e < 0.0f ? beam_before_ : beam_after_);
}

#if defined(__SSE2__)
namespace {
// Four rays (one per lane) of the vectorised cast: castCells' float operations, in its order.
struct Ray4 {
  __m128 gx, gy, dc, ds, bx, by, kx, ky, t, hit, active;
};
inline Ray4 setupRay4(__m128 vc, __m128 vs, __m128 vpx, __m128 vpy, __m128 vinv, float ox, float oy, float ux,
                      float uy, bool cast) {
  const __m128 one = _mm_set1_ps(1.0f), zero = _mm_setzero_ps(), sign = _mm_set1_ps(-0.0f);
  const __m128 tiny = _mm_set1_ps(1e-12f), big = _mm_set1_ps(1e30f);
  const __m128 box = _mm_set1_ps(ox), boy = _mm_set1_ps(oy), bux = _mm_set1_ps(ux), buy = _mm_set1_ps(uy);
  Ray4 r;
  r.gx = _mm_add_ps(_mm_add_ps(vpx, _mm_mul_ps(_mm_sub_ps(_mm_mul_ps(vc, box), _mm_mul_ps(vs, boy)), vinv)), one);
  r.gy = _mm_add_ps(_mm_add_ps(vpy, _mm_mul_ps(_mm_add_ps(_mm_mul_ps(vs, box), _mm_mul_ps(vc, boy)), vinv)), one);
  r.dc = _mm_sub_ps(_mm_mul_ps(vc, bux), _mm_mul_ps(vs, buy));
  r.ds = _mm_add_ps(_mm_mul_ps(vs, bux), _mm_mul_ps(vc, buy));
  // walkSetup per lane: b = 1 where the component is >= 0; k = 1 / component, or +-1e30.
  const __m128 cpos = _mm_cmpge_ps(r.dc, zero), spos = _mm_cmpge_ps(r.ds, zero);
  r.bx = _mm_and_ps(cpos, one);
  r.by = _mm_and_ps(spos, one);
  const __m128 cbig = _mm_cmpgt_ps(_mm_andnot_ps(sign, r.dc), tiny), sbig = _mm_cmpgt_ps(_mm_andnot_ps(sign, r.ds), tiny);
  r.kx = _mm_or_ps(_mm_and_ps(cbig, _mm_div_ps(one, r.dc)), _mm_andnot_ps(cbig, _mm_or_ps(big, _mm_andnot_ps(cpos, sign))));
  r.ky = _mm_or_ps(_mm_and_ps(sbig, _mm_div_ps(one, r.ds)), _mm_andnot_ps(sbig, _mm_or_ps(big, _mm_andnot_ps(spos, sign))));
  r.t = zero;
  r.hit = _mm_set1_ps(-1.0f);
  r.active = cast ? _mm_castsi128_ps(_mm_set1_epi32(-1)) : zero;  // a negative limit casts nothing
  return r;
}
// One step of every active lane (castCells' loop body).
inline void stepRay4(Ray4* r, const float* step, __m128 xmax, __m128 ymax, __m128 vpw, __m128 vlimit) {
  const __m128 zero = _mm_setzero_ps();
  alignas(16) int32_t idx[4];
  // Clamped coordinates outside the map land on the border.
  const __m128 fx = _mm_min_ps(xmax, _mm_max_ps(zero, _mm_add_ps(r->gx, _mm_mul_ps(r->t, r->dc))));
  const __m128 fy = _mm_min_ps(ymax, _mm_max_ps(zero, _mm_add_ps(r->gy, _mm_mul_ps(r->t, r->ds))));
  const __m128 ixf = _mm_cvtepi32_ps(_mm_cvttps_epi32(fx)), iyf = _mm_cvtepi32_ps(_mm_cvttps_epi32(fy));
  // iy * pw + ix, exact in float (the table has fewer than 2^24 cells: see beamLogGroup).
  _mm_store_si128(reinterpret_cast<__m128i*>(idx), _mm_cvttps_epi32(_mm_add_ps(_mm_mul_ps(iyf, vpw), ixf)));
  const __m128 v = _mm_setr_ps(step[idx[0]], step[idx[1]], step[idx[2]], step[idx[3]]);
  const __m128 found = _mm_and_ps(r->active, _mm_cmpeq_ps(v, _mm_set1_ps(kRayOccupied)));  // the first obstacle
  r->hit = _mm_or_ps(_mm_and_ps(found, r->t), _mm_andnot_ps(found, r->hit));
  const __m128 go = _mm_and_ps(r->active, _mm_cmpge_ps(v, zero));
  const __m128 ex = _mm_mul_ps(_mm_sub_ps(_mm_add_ps(ixf, r->bx), fx), r->kx);
  const __m128 ey = _mm_mul_ps(_mm_sub_ps(_mm_add_ps(iyf, r->by), fy), r->ky);
  r->t = _mm_add_ps(r->t, _mm_and_ps(go, _mm_add_ps(_mm_max_ps(_mm_min_ps(ey, ex), v), _mm_set1_ps(kEdgeStep))));
  r->active = _mm_and_ps(go, _mm_cmple_ps(r->t, vlimit));
}
}  // namespace
#endif

void SensorModel::beamLogGroup(const Pose2D* poses, int count, double* out) const {
  // Per beam: cast from the beam's origin in the map to the first obstacle (castCells), only as
  // far as the score needs (range + tol, or max_range - tol for a max-range reading). Up to
  // kGroup poses are cast together, one lane per pose and the same beam in all lanes: the
  // particles of a filter lie close together, so their rays for one beam take about the same
  // number of steps. With SSE2 the lanes are two vectors of four, stepped in turn so that their
  // table lookups overlap (the same float operations, in the same order, as castCells, so the
  // hits are identical); elsewhere castCells per lane.
  const float inv = static_cast<float>(1.0 / grid_.resolution());
  const float tol = static_cast<float>(opts_.beam_on_tolerance * inv);
  const float max_cells = static_cast<float>(opts_.max_range * inv);
  alignas(16) float pc[kGroup], ps[kGroup], px[kGroup], py[kGroup];
  for (int l = 0; l < kGroup; ++l) {
    const Pose2D& p = poses[l < count ? l : 0];  // unused lanes repeat the first pose
    pc[l] = static_cast<float>(std::cos(p.theta));
    ps[l] = static_cast<float>(std::sin(p.theta));
    px[l] = static_cast<float>((p.x - grid_.originX()) * inv);
    py[l] = static_cast<float>((p.y - grid_.originY()) * inv);
  }
  double sum[kGroup] = {};
  alignas(16) float hits[kGroup];
#if defined(__SSE2__)
  static_assert(kGroup == 8, "two vectors of four lanes");
  const float* step = ray_step_.data();
  const int pw = grid_.width() + 2;
  const __m128 vinv = _mm_set1_ps(inv);
  const __m128 xmax = _mm_set1_ps(static_cast<float>(pw) - 0.5f), ymax = _mm_set1_ps(static_cast<float>(grid_.height() + 2) - 0.5f);
  const __m128 vpw = _mm_set1_ps(static_cast<float>(pw));
  const __m128 vc0 = _mm_load_ps(pc), vs0 = _mm_load_ps(ps), vpx0 = _mm_load_ps(px), vpy0 = _mm_load_ps(py);
  const __m128 vc1 = _mm_load_ps(pc + 4), vs1 = _mm_load_ps(ps + 4), vpx1 = _mm_load_ps(px + 4), vpy1 = _mm_load_ps(py + 4);
  // The vector code computes table indices in float: exact below 2^24 cells.
  const bool simd = ray_step_.size() < (size_t{1} << 24);
#endif
  for (const RayBeam& b : rays_) {
    const float limit = b.max_range ? max_cells - tol : b.range * inv + tol;
#if defined(__SSE2__)
    if (simd) {
      Ray4 r0 = setupRay4(vc0, vs0, vpx0, vpy0, vinv, b.ox, b.oy, b.ux, b.uy, limit >= 0.0f);
      Ray4 r1 = setupRay4(vc1, vs1, vpx1, vpy1, vinv, b.ox, b.oy, b.ux, b.uy, limit >= 0.0f && count > 4);
      const __m128 vlimit = _mm_set1_ps(limit);
      while (_mm_movemask_ps(_mm_or_ps(r0.active, r1.active)) != 0) {
        stepRay4(&r0, step, xmax, ymax, vpw, vlimit);
        stepRay4(&r1, step, xmax, ymax, vpw, vlimit);
      }
      _mm_store_ps(hits, r0.hit);
      _mm_store_ps(hits + 4, r1.hit);
    } else  // NOLINT
#endif
    {
      for (int l = 0; l < count; ++l) {
        const float gx0 = px[l] + (pc[l] * b.ox - ps[l] * b.oy) * inv, gy0 = py[l] + (ps[l] * b.ox + pc[l] * b.oy) * inv;
        hits[l] = castCells(gx0, gy0, pc[l] * b.ux - ps[l] * b.uy, ps[l] * b.ux + pc[l] * b.uy, limit);
      }
    }
    for (int l = 0; l < count; ++l) sum[l] += beamScore(b, hits[l], inv, tol, max_cells);
  }
  for (int l = 0; l < count; ++l) out[l] = sum[l];
}

double SensorModel::logLikelihood(const std::vector<PreparedBeam>& beams, const Pose2D& pose) const {
  if (!have_map_) throw std::logic_error("SensorModel: no map");
  if (opts_.type == SensorModelType::kBeam) {
    prepareRays(beams);
    double l = 0.0;
    beamLogGroup(&pose, 1, &l);
    return l * opts_.log_likelihood_scale;
  }
  return fieldLog(beams, pose) * opts_.log_likelihood_scale;
}

double SensorModel::weigh(const std::vector<PreparedBeam>& beams, ParticleSet* particles) const {
  if (!have_map_) throw std::logic_error("SensorModel: no map");
  if (beams.empty() || particles->empty()) return 0.0;
  const bool beam = opts_.type == SensorModelType::kBeam;
  const double inv_n = 1.0 / static_cast<double>(beams.size());
  double mean = 0.0;
  if (beam) {
    prepareRays(beams);
    const size_t n = particles->size();
    Pose2D poses[kGroup];
    double l[kGroup];
    for (size_t i = 0; i < n; i += kGroup) {
      const int count = static_cast<int>(std::min<size_t>(kGroup, n - i));
      for (int k = 0; k < count; ++k) poses[k] = (*particles)[i + k].pose();
      beamLogGroup(poses, count, l);
      for (int k = 0; k < count; ++k) {
        (*particles)[i + k].log_w += l[k] * opts_.log_likelihood_scale;
        mean += std::exp(l[k] * inv_n);
      }
    }
  } else {
    for (Particle& p : *particles) {
      const double l = fieldLog(beams, p.pose());
      p.log_w += l * opts_.log_likelihood_scale;
      mean += std::exp(l * inv_n);
    }
  }
  return mean / static_cast<double>(particles->size());
}

}  // namespace mbot_localization

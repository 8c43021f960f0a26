#include "mbot_localization/sensor_model.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace mbot_localization {

namespace {
constexpr float kRayOccupied = -1.0f;  // ray table: occupied cell
constexpr float kRayOutside = -3.0f;   // ray table: border outside the map
}  // namespace

using mbot_mapping::compose;
using mbot_mapping::interpolate;
using mbot_mapping::wrapAngle;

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

bool SensorModelOptions::valid(std::string* why) const {
  auto bad = [&](const std::string& m) {
    *why = m;
    return false;
  };
  auto unit = [](double v) { return v >= 0.0 && v <= 1.0; };
  if (beam_stride < 1) return bad("beam_stride must be >= 1");
  if (!(max_range > 0.0) || !std::isfinite(max_range)) return bad("max_range must be > 0 m");
  if (!(sigma_hit > 0.0)) return bad("sigma_hit must be > 0 m");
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

std::vector<PreparedBeam> prepareScan(const mbot_mapping::LaserScanData& scan, const Pose2D& base_at_start,
                                      const Pose2D& base_at_end, const Pose2D& base_to_laser,
                                      const SensorModelOptions& opts, BeamCounts* counts) {
  std::vector<PreparedBeam> out;
  BeamCounts c;
  const size_t n = scan.ranges.size();
  c.total = n;
  out.reserve(n / std::max(1, opts.beam_stride) + 1);
  // Base motion during the scan, expressed in the start frame.
  const double c0 = std::cos(base_at_start.theta), s0 = std::sin(base_at_start.theta);
  const double ddx = base_at_end.x - base_at_start.x, ddy = base_at_end.y - base_at_start.y;
  const Pose2D end_rel{c0 * ddx + s0 * ddy, -s0 * ddx + c0 * ddy, wrapAngle(base_at_end.theta - base_at_start.theta)};
  const bool skew = n > 1 && (end_rel.x != 0.0 || end_rel.y != 0.0 || end_rel.theta != 0.0);
  const double limit = std::min<double>(opts.max_range, scan.range_max > 0.0 ? scan.range_max : opts.max_range);
  for (size_t i = 0; i < n; ++i) {
    if (i % static_cast<size_t>(opts.beam_stride) != 0) {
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
    } else if (r >= opts.max_range) {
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

SensorModel::SensorModel(const SensorModelOptions& opts) : opts_(opts) {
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
  // Sphere tracing on the distance field: from a point whose cell centre lies d from the nearest
  // occupied cell centre, no obstacle is nearer than d - 1.5 cells (the cell diagonal, with
  // margin), so the ray may advance by that much, or by half a cell near obstacles; an occupied
  // cell stops it. One table lookup per step. The table has a border of one cell all round
  // marking "outside the map" (coordinates are clamped onto it), so no bounds test is needed.
  const int w = grid_.width(), h = grid_.height(), pw = w + 2;
  const double inv = 1.0 / grid_.resolution();
  const auto& cells = grid_.cells();
  ray_step_.assign(static_cast<size_t>(pw) * (h + 2), kRayOutside);
  for (int cy = 0; cy < h; ++cy) {
    for (int cx = 0; cx < w; ++cx) {
      const size_t i = static_cast<size_t>(cy) * w + cx;
      ray_step_[static_cast<size_t>(cy + 1) * pw + cx + 1] =
          cells[i] > 0 ? kRayOccupied : static_cast<float>(std::max(0.5, field_.at(cx, cy) * inv - 1.5));
    }
  }
  ray_table_ok_ = true;
}

float SensorModel::castCells(float gx0, float gy0, float c, float s, float limit) const {
  const float* step = ray_step_.data();
  const int pw = grid_.width() + 2;
  const float xmax = static_cast<float>(pw) - 0.5f, ymax = static_cast<float>(grid_.height() + 2) - 0.5f;
  for (float t = 0.0f; t <= limit;) {
    // +1: the border; clamped coordinates outside the map land on it.
    const int ix = static_cast<int>(std::min(std::max(gx0 + t * c + 1.0f, 0.0f), xmax));
    const int iy = static_cast<int>(std::min(std::max(gy0 + t * s + 1.0f, 0.0f), ymax));
    const float v = step[static_cast<size_t>(iy) * pw + ix];
    if (v == kRayOccupied) return t;
    if (v < 0.0f) return -1.0f;  // left the map: no obstacle
    t += v;
  }
  return -1.0f;
}

double SensorModel::castRay(double x, double y, double c, double s, double limit) const {
  // The first occupied cell is found to within half a cell.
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

double SensorModel::beamLog(const Pose2D& pose) const {
  // Per beam: cast from the beam's origin in the map; only the first obstacle up to range + tol
  // matters (hit before range - tol: "after"; within tol of range: "on"; none: "before"), and for
  // a max-range reading only up to max_range - tol (hit before: "after"; else "on").
  // The rays of one pose are traced together, one sphere-tracing step per ray and pass (the same
  // steps as castCells): a single ray's steps wait on each other's table lookups, independent
  // rays overlap. Finished rays drop out of the active list without a branch.
  const float inv = static_cast<float>(1.0 / grid_.resolution());
  const float c = static_cast<float>(std::cos(pose.theta)), s = static_cast<float>(std::sin(pose.theta));
  const float px = static_cast<float>((pose.x - grid_.originX()) * inv), py = static_cast<float>((pose.y - grid_.originY()) * inv);
  const float tol = static_cast<float>(opts_.beam_on_tolerance * inv);
  const float max_cells = static_cast<float>(opts_.max_range * inv);
  const size_t n = rays_.size();
  trace_.resize(n);
  active_.resize(n);
  for (size_t i = 0; i < n; ++i) {
    const RayBeam& b = rays_[i];
    RayTrace& r = trace_[i];
    r.gx = px + (c * b.ox - s * b.oy) * inv;
    r.gy = py + (s * b.ox + c * b.oy) * inv;
    r.c = c * b.ux - s * b.uy;
    r.s = s * b.ux + c * b.uy;
    r.limit = b.max_range ? max_cells - tol : b.range * inv + tol;
    r.t = 0.0f;
    r.hit = -1.0f;
    active_[i] = static_cast<uint32_t>(i);
  }
  const float* step = ray_step_.data();
  const int pw = grid_.width() + 2;
  const float xmax = static_cast<float>(pw) - 0.5f, ymax = static_cast<float>(grid_.height() + 2) - 0.5f;
  size_t m = 0;
  for (size_t i = 0; i < n; ++i) {  // a ray whose limit is negative casts nothing
    trace_[i].gx += 1.0f;  // into the bordered table's coordinates
    trace_[i].gy += 1.0f;
    active_[m] = static_cast<uint32_t>(i);
    m += trace_[i].limit >= 0.0f;
  }
  while (m > 0) {
    size_t k = 0;
    for (size_t j = 0; j < m; ++j) {
      const uint32_t i = active_[j];
      RayTrace& r = trace_[i];
      const int ix = static_cast<int>(std::min(std::max(r.gx + r.t * r.c, 0.0f), xmax));
      const int iy = static_cast<int>(std::min(std::max(r.gy + r.t * r.s, 0.0f), ymax));
      const float v = step[static_cast<size_t>(iy) * pw + ix];
      const bool go = v > 0.0f;
      r.hit = (v < 0.0f) & (v > kRayOutside) ? r.t : -1.0f;  // occupied (-1): the first obstacle
      r.t += go ? v : 0.0f;
      active_[k] = i;
      k += static_cast<size_t>(go & (r.t <= r.limit));
    }
    m = k;
  }
  double sum = 0.0;
  for (size_t i = 0; i < n; ++i) {
    const RayBeam& b = rays_[i];
    const float hit = trace_[i].hit;
    if (b.max_range) {
      sum += (hit < 0.0f || hit >= max_cells - tol) ? beam_on_ : beam_after_;
    } else if (hit < 0.0f) {
      sum += beam_before_;  // no obstacle up to range + tol: the beam ends before it
    } else {
      const float e = b.range * inv - hit;
      sum += std::fabs(e) <= tol ? beam_on_ : (e < 0.0f ? beam_before_ : beam_after_);
    }
  }
  return sum;
}

double SensorModel::logLikelihood(const std::vector<PreparedBeam>& beams, const Pose2D& pose) const {
  if (!have_map_) throw std::logic_error("SensorModel: no map");
  if (opts_.type == SensorModelType::kBeam) {
    prepareRays(beams);
    return beamLog(pose) * opts_.log_likelihood_scale;
  }
  return fieldLog(beams, pose) * opts_.log_likelihood_scale;
}

double SensorModel::weigh(const std::vector<PreparedBeam>& beams, ParticleSet* particles) const {
  if (!have_map_) throw std::logic_error("SensorModel: no map");
  if (beams.empty() || particles->empty()) return 0.0;
  const bool beam = opts_.type == SensorModelType::kBeam;
  if (beam) prepareRays(beams);
  const double inv_n = 1.0 / static_cast<double>(beams.size());
  double mean = 0.0;
  for (Particle& p : *particles) {
    const double l = beam ? beamLog(p.pose()) : fieldLog(beams, p.pose());
    p.log_w += l * opts_.log_likelihood_scale;
    mean += std::exp(l * inv_n);
  }
  return mean / static_cast<double>(particles->size());
}

}  // namespace mbot_localization

#include "mbot_localization/scan_matcher.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "mbot_localization/distance_field.h"

namespace mbot_localization {

using mbot_common::Pose2D;
using mbot_common::wrapAngle;

namespace {

constexpr int kLogSteps = 4096;

/// log(0.9 v + 0.1), the point log-likelihood of covariance(), for a score v in [0, 1] (clamped;
/// NaN as 0) by linear interpolation in a table of kLogSteps steps: at most 81 h^2 / 8 = 6e-7
/// off (the curvature is largest at v = 0), where std::log took an eighth of a SLAM run.
double pointLogLikelihood(double v) {
  static const std::array<double, kLogSteps + 1> table = [] {
    std::array<double, kLogSteps + 1> t{};
    for (int i = 0; i <= kLogSteps; ++i) t[static_cast<size_t>(i)] = std::log(0.9 * i / kLogSteps + 0.1);
    return t;
  }();
  if (!(v > 0.0)) return table[0];
  if (v >= 1.0) return table[kLogSteps];
  const double f = v * kLogSteps;
  const int i = static_cast<int>(f);
  return table[static_cast<size_t>(i)] + (f - i) * (table[static_cast<size_t>(i) + 1] - table[static_cast<size_t>(i)]);
}

}  // namespace

bool ScanMatcherOptions::valid(std::string* why) const {
  if (!(window_xy >= 0.0) || !(window_theta >= 0.0)) {
    *why = "loop_window_xy and loop_window_theta must be >= 0";
    return false;
  }
  if (!(coarse_sigma > 0.0) || !(fine_sigma > 0.0)) {
    *why = "loop_coarse_sigma and loop_fine_sigma must be > 0";
    return false;
  }
  if (coarse_step_cells < 1 || !(coarse_step_theta > 0.0) || candidates < 1 || max_points < 10) {
    *why = "scan matcher: coarse_step_cells >= 1, coarse_step_theta > 0, candidates >= 1, max_points >= 10";
    return false;
  }
  if (!(ambiguity_distance >= 0.0) || !(ambiguity_ratio > 0.0 && ambiguity_ratio <= 1.0)) {
    *why = "loop_ambiguity_distance must be >= 0 and loop_ambiguity_ratio in (0, 1]";
    return false;
  }
  return true;
}

ScanMatcher::ScanMatcher(const ScanMatcherOptions& opts) : opts_(opts) {
  std::string why;
  if (!opts_.valid(&why)) throw std::invalid_argument(why);
}

void ScanMatcher::setGrid(const mbot_mapping::OccupancyGrid& grid) {
  width_ = grid.width();
  height_ = grid.height();
  res_ = grid.resolution();
  origin_x_ = grid.originX();
  origin_y_ = grid.originY();
  const ObstacleDistanceField field(grid, 3.0 * std::max(opts_.coarse_sigma, opts_.fine_sigma));
  const size_t n = static_cast<size_t>(width_) * height_;
  coarse_.assign(n, 0.0f);
  fine_.assign(n, 0.0f);
  const double kc = -0.5 / (opts_.coarse_sigma * opts_.coarse_sigma), kf = -0.5 / (opts_.fine_sigma * opts_.fine_sigma);
  const double cap = field.maxDistance() * 0.999;
  for (int y = 0; y < height_; ++y) {
    for (int x = 0; x < width_; ++x) {
      const double d = field.at(x, y);
      if (d >= cap) continue;  // nothing near: score 0
      const size_t i = static_cast<size_t>(y) * width_ + x;
      coarse_[i] = static_cast<float>(std::exp(kc * d * d));
      fine_[i] = static_cast<float>(std::exp(kf * d * d));
    }
  }
}

bool ScanMatcher::interpolate(const std::vector<float>& table, double wx, double wy, double* value) const {
  const double gx = (wx - origin_x_) / res_ - 0.5, gy = (wy - origin_y_) / res_ - 0.5;
  const int ix = static_cast<int>(std::floor(gx)), iy = static_cast<int>(std::floor(gy));
  if (ix < 0 || iy < 0 || ix + 1 >= width_ || iy + 1 >= height_) return false;
  const double fx = gx - ix, fy = gy - iy;
  const size_t i = static_cast<size_t>(iy) * width_ + ix;
  const double v0 = table[i] * (1.0 - fx) + table[i + 1] * fx;
  const double v1 = table[i + width_] * (1.0 - fx) + table[i + width_ + 1] * fx;
  *value = v0 * (1.0 - fy) + v1 * fy;
  return true;
}

std::vector<std::pair<float, float>> ScanMatcher::subsample(const std::vector<std::pair<float, float>>& points) const {
  std::vector<std::pair<float, float>> pts;
  const size_t step = std::max<size_t>(1, (points.size() + opts_.max_points - 1) / static_cast<size_t>(opts_.max_points));
  for (size_t i = 0; i < points.size(); i += step) pts.push_back(points[i]);
  return pts;
}

// Mean bilinear-interpolated score of the points at a continuous pose.
double ScanMatcher::scoreAt(const std::vector<float>& table, const std::vector<std::pair<float, float>>& pts, double x,
                            double y, double theta) const {
  if (pts.empty() || width_ < 2 || height_ < 2) return 0.0;
  const double c = std::cos(theta), s = std::sin(theta);
  double sum = 0.0;
  for (const auto& p : pts) {
    double v;
    if (interpolate(table, x + c * p.first - s * p.second, y + s * p.first + c * p.second, &v)) sum += v;
  }
  return sum / static_cast<double>(pts.size());
}

double ScanMatcher::score(const std::vector<std::pair<float, float>>& points, const Pose2D& pose) const {
  return scoreAt(fine_, points, pose.x, pose.y, pose.theta);
}

Pose2D ScanMatcher::polish(const std::vector<std::pair<float, float>>& points, const Pose2D& start, double step_xy,
                           double step_theta, double* final_score, double max_shift_xy, double max_shift_theta) const {
  Pose2D b = start;
  auto inside = [&](const Pose2D& p) {
    return (max_shift_xy <= 0.0 || (std::abs(p.x - start.x) <= max_shift_xy && std::abs(p.y - start.y) <= max_shift_xy)) &&
           (max_shift_theta <= 0.0 || std::abs(p.theta - start.theta) <= max_shift_theta);
  };
  double bs = scoreAt(fine_, points, b.x, b.y, b.theta);
  const double stop = 0.02 * res_;
  for (int k = 0; k < 40 && step_xy > stop; ++k) {
    const Pose2D cand[6] = {{b.x + step_xy, b.y, b.theta}, {b.x - step_xy, b.y, b.theta}, {b.x, b.y + step_xy, b.theta},
                            {b.x, b.y - step_xy, b.theta}, {b.x, b.y, b.theta + step_theta}, {b.x, b.y, b.theta - step_theta}};
    int arg = -1;
    for (int q = 0; q < 6; ++q) {
      if (!inside(cand[q])) continue;
      const double v = scoreAt(fine_, points, cand[q].x, cand[q].y, cand[q].theta);
      if (v > bs) {
        bs = v;
        arg = q;
      }
    }
    if (arg >= 0) {
      b = cand[arg];
    } else {
      step_xy *= 0.5;
      step_theta *= 0.5;
    }
  }
  b.theta = wrapAngle(b.theta);
  if (final_score) *final_score = bs;
  return b;
}

std::array<double, 9> ScanMatcher::covariance(const std::vector<std::pair<float, float>>& points, const Pose2D& pose,
                                              double step_xy, double step_theta, int half,
                                              double independent_points) const {
  const std::vector<std::pair<float, float>> pts = subsample(points);  // as match() uses
  const double w = pts.empty() ? 0.0 : std::min(1.0, independent_points / static_cast<double>(pts.size()));
  const int n = 2 * half + 1;
  std::vector<double> logl(static_cast<size_t>(n) * n * n, 0.0);
  double best = -std::numeric_limits<double>::infinity();
  for (int it = 0; it < n; ++it) {
    const double theta = pose.theta + (it - half) * step_theta;
    const double c = std::cos(theta), s = std::sin(theta);
    for (int iy = 0; iy < n; ++iy) {
      for (int ix = 0; ix < n; ++ix) {
        const double x = pose.x + (ix - half) * step_xy, y = pose.y + (iy - half) * step_xy;
        double l = 0.0;
        for (const auto& p : pts) {
          double v = 0.0;
          interpolate(fine_, x + c * p.first - s * p.second, y + s * p.first + c * p.second, &v);
          l += pointLogLikelihood(v);
        }
        l *= w;
        logl[(static_cast<size_t>(it) * n + iy) * n + ix] = l;
        best = std::max(best, l);
      }
    }
  }
  // Moments of exp(logl - best) over the grid.
  double sw = 0.0, m[3] = {0, 0, 0}, mm[3][3] = {{0, 0, 0}, {0, 0, 0}, {0, 0, 0}};
  for (int it = 0; it < n; ++it) {
    for (int iy = 0; iy < n; ++iy) {
      for (int ix = 0; ix < n; ++ix) {
        const double p = std::exp(logl[(static_cast<size_t>(it) * n + iy) * n + ix] - best);
        const double v[3] = {(ix - half) * step_xy, (iy - half) * step_xy, (it - half) * step_theta};
        sw += p;
        for (int a = 0; a < 3; ++a) {
          m[a] += p * v[a];
          for (int b = 0; b < 3; ++b) mm[a][b] += p * v[a] * v[b];
        }
      }
    }
  }
  std::array<double, 9> cov{};
  for (int a = 0; a < 3; ++a) {
    for (int b = 0; b < 3; ++b) cov[static_cast<size_t>(3 * a + b)] = mm[a][b] / sw - (m[a] / sw) * (m[b] / sw);
  }
  // The grid's resolution floor: a distribution narrower than one step still has the variance of
  // a step-wide uniform one (the true peak lies somewhere between the samples).
  cov[0] += step_xy * step_xy / 12.0;
  cov[4] += step_xy * step_xy / 12.0;
  cov[8] += step_theta * step_theta / 12.0;
  return cov;
}

ScanMatch ScanMatcher::match(const std::vector<std::pair<float, float>>& points, const Pose2D& guess,
                             double window_xy) const {
  ScanMatch out;
  if (!hasGrid() || points.empty()) return out;
  const std::vector<std::pair<float, float>> pts = subsample(points);
  out.points = static_cast<int>(pts.size());
  const double inv_n = 1.0 / static_cast<double>(pts.size());

  const int wc = static_cast<int>(std::ceil((window_xy < 0.0 ? opts_.window_xy : window_xy) / res_));
  const int sc = opts_.coarse_step_cells;
  const int nt = static_cast<int>(std::ceil(opts_.window_theta / opts_.coarse_step_theta));
  std::vector<int> cx(pts.size()), cy(pts.size());
  // Cell-offset scoring of one heading: the points' cells at the guess translation, shifted by
  // whole cells.
  auto cellsAt = [&](double theta) {
    const double c = std::cos(theta), s = std::sin(theta);
    for (size_t k = 0; k < pts.size(); ++k) {
      const double wx = guess.x + c * pts[k].first - s * pts[k].second;
      const double wy = guess.y + s * pts[k].first + c * pts[k].second;
      cx[k] = static_cast<int>(std::floor((wx - origin_x_) / res_));
      cy[k] = static_cast<int>(std::floor((wy - origin_y_) / res_));
    }
  };
  auto offsetScore = [&](const std::vector<float>& table, int ox, int oy) {
    double sum = 0.0;
    for (size_t k = 0; k < pts.size(); ++k) {
      const int x = cx[k] + ox, y = cy[k] + oy;
      if (x >= 0 && y >= 0 && x < width_ && y < height_) sum += table[static_cast<size_t>(y) * width_ + x];
    }
    return sum * inv_n;
  };

  std::vector<Candidate> coarse;
  coarse.reserve(static_cast<size_t>(2 * nt + 1) * (2 * wc / sc + 1) * (2 * wc / sc + 1));
  for (int it = -nt; it <= nt; ++it) {
    cellsAt(guess.theta + it * opts_.coarse_step_theta);
    for (int oy = -wc; oy <= wc; oy += sc) {
      for (int ox = -wc; ox <= wc; ox += sc) coarse.push_back({offsetScore(coarse_, ox, oy), ox, oy, it});
    }
  }
  std::sort(coarse.begin(), coarse.end(), [](const Candidate& a, const Candidate& b) { return a.score > b.score; });
  // Distinct coarse candidates (non-maximum suppression in xy: a heading variant at the same
  // place is not an alternative explanation of the scan).
  std::vector<Candidate> picked;
  const double sep_cells = std::max(1.0, opts_.ambiguity_distance / res_);
  for (const Candidate& c : coarse) {
    if (static_cast<int>(picked.size()) >= opts_.candidates) break;
    bool near = false;
    for (const Candidate& p : picked) {
      const double dxy = std::hypot(c.ix - p.ix, c.iy - p.iy);
      if (dxy < sep_cells) {
        near = true;
        break;
      }
    }
    if (!near) picked.push_back(c);
  }
  // Fine pass around each: every cell within the coarse step (and the window), headings at a
  // quarter of the step.
  struct Fine {
    double score;
    Pose2D pose;
  };
  std::vector<Fine> fine;
  const double fine_dt = opts_.coarse_step_theta / 4.0;
  for (const Candidate& c : picked) {
    Fine best{-1.0, {}};
    for (int kt = -4; kt <= 4; ++kt) {
      const double theta = guess.theta + c.it * opts_.coarse_step_theta + kt * fine_dt;
      cellsAt(theta);
      for (int oy = std::max(-wc, c.iy - sc); oy <= std::min(wc, c.iy + sc); ++oy) {
        for (int ox = std::max(-wc, c.ix - sc); ox <= std::min(wc, c.ix + sc); ++ox) {
          const double s = offsetScore(fine_, ox, oy);
          if (s > best.score) best = {s, {guess.x + ox * res_, guess.y + oy * res_, wrapAngle(theta)}};
        }
      }
    }
    // Sub-cell polish on the interpolated fine score, within a cell and a fine step of the grid
    // pose: unbounded, a polish from a wrong candidate walked 0.6 m along a maze corridor, out
    // of the search window, into the next cell (a closure 0.6 m and 7 degrees off).
    double bs = 0.0;
    best.pose = polish(pts, best.pose, 0.5 * res_, 0.5 * fine_dt, &bs, res_, fine_dt);
    best.pose.theta = wrapAngle(best.pose.theta);
    best.score = bs;
    fine.push_back(best);
  }
  {
    // The guess itself, polished: the grid search samples whole cells from the guess and its
    // best cell can polish into a neighbouring, lower peak; where the guess is already right
    // (a closure that only confirms the front end) that would move the pose by a few cm.
    double bs = 0.0;
    Pose2D p = polish(pts, guess, 0.5 * res_, 0.5 * fine_dt, &bs, res_, fine_dt);
    p.theta = wrapAngle(p.theta);
    fine.push_back({bs, p});
  }
  std::sort(fine.begin(), fine.end(), [](const Fine& a, const Fine& b) { return a.score > b.score; });
  out.ok = true;
  out.pose = fine.front().pose;
  out.score = fine.front().score;
  for (size_t k = 1; k < fine.size(); ++k) {
    const double d = std::hypot(fine[k].pose.x - out.pose.x, fine[k].pose.y - out.pose.y);
    if (d > opts_.ambiguity_distance) {
      out.second_score = std::max(out.second_score, fine[k].score);
    }
  }
  return out;
}

}  // namespace mbot_localization

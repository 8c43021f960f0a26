#include "mbot_localization/particle.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <unordered_map>

namespace mbot_localization {

double normalizeLogWeights(ParticleSet* particles) {
  if (particles->empty()) return -std::numeric_limits<double>::infinity();
  double mx = -std::numeric_limits<double>::infinity();
  for (const Particle& p : *particles) {
    if (std::isfinite(p.log_w)) mx = std::max(mx, p.log_w);
  }
  if (!std::isfinite(mx)) {
    const double u = -std::log(static_cast<double>(particles->size()));
    for (Particle& p : *particles) p.log_w = u;
    return -std::numeric_limits<double>::infinity();
  }
  double sum = 0.0;
  for (const Particle& p : *particles) {
    if (std::isfinite(p.log_w)) sum += std::exp(p.log_w - mx);
  }
  const double log_s = std::log(sum);
  for (Particle& p : *particles) {
    // (log_w - max) first: exact even when the values are huge (1e300) and log(sum) vanishes.
    p.log_w = std::isfinite(p.log_w) ? (p.log_w - mx) - log_s : -std::numeric_limits<double>::infinity();
  }
  return mx + log_s;
}

double effectiveSampleSize(const ParticleSet& particles) {
  double s2 = 0.0;
  for (const Particle& p : particles) {
    const double w = std::exp(p.log_w);
    s2 += w * w;
  }
  return s2 > 0.0 ? 1.0 / s2 : 0.0;
}

bool ClusterOptions::valid(std::string* why) const {
  if (!(cell_size > 0.0)) {
    *why = "cluster cell_size must be > 0 m";
    return false;
  }
  return true;
}

double PoseEstimate::stdX() const { return std::sqrt(std::max(0.0, covariance[0])); }
double PoseEstimate::stdY() const { return std::sqrt(std::max(0.0, covariance[4])); }
double PoseEstimate::stdTheta() const { return std::sqrt(std::max(0.0, covariance[8])); }

CovarianceEllipse covarianceEllipse(const std::array<double, 9>& c, double k) {
  auto finite = [](double v) { return std::isfinite(v) ? v : 0.0; };
  const double a = std::max(0.0, finite(c[0])), d = std::max(0.0, finite(c[4])), b = finite(0.5 * (c[1] + c[3]));
  const double mean = 0.5 * (a + d), half = std::hypot(0.5 * (a - d), b);
  CovarianceEllipse e;
  e.semi_major = k * std::sqrt(std::max(0.0, mean + half));
  e.semi_minor = k * std::sqrt(std::max(0.0, mean - half));
  e.angle = 0.5 * std::atan2(2.0 * b, a - d);
  return e;
}

PoseEstimate estimatePose(const ParticleSet& particles, const ClusterOptions& opts) {
  PoseEstimate est;
  if (particles.empty()) return est;
  double mx = -std::numeric_limits<double>::infinity();
  for (const Particle& p : particles) {
    if (std::isfinite(p.log_w)) mx = std::max(mx, p.log_w);
  }
  std::vector<double> w(particles.size(), 0.0);
  double total = 0.0;
  for (size_t i = 0; i < particles.size(); ++i) {
    w[i] = std::isfinite(mx) ? (std::isfinite(particles[i].log_w) ? std::exp(particles[i].log_w - mx) : 0.0) : 1.0;
    total += w[i];
  }
  // Bin the particles (xy cells of cell_size). Dense lookup table over the bins' bounding box
  // when it is small (the usual case), a hash map otherwise.
  const double inv = 1.0 / opts.cell_size;
  std::vector<std::pair<int, int>> pb(particles.size());
  int x0 = std::numeric_limits<int>::max(), y0 = x0, x1 = std::numeric_limits<int>::min(), y1 = x1;
  for (size_t i = 0; i < particles.size(); ++i) {
    const double fx = std::floor(particles[i].x * inv), fy = std::floor(particles[i].y * inv);
    const int bx = static_cast<int>(std::max(-1e9, std::min(1e9, fx)));
    const int by = static_cast<int>(std::max(-1e9, std::min(1e9, fy)));
    pb[i] = {bx, by};
    x0 = std::min(x0, bx);
    x1 = std::max(x1, bx);
    y0 = std::min(y0, by);
    y1 = std::max(y1, by);
  }
  const int64_t span_x = static_cast<int64_t>(x1) - x0 + 3, span_y = static_cast<int64_t>(y1) - y0 + 3;
  const bool dense = span_x * span_y <= static_cast<int64_t>(4 * particles.size() + 4096);
  std::vector<int> dense_bins;
  std::unordered_map<int64_t, int> hash_bins;
  if (dense) dense_bins.assign(static_cast<size_t>(span_x * span_y), -1);
  auto key = [](int64_t bx, int64_t by) { return (bx << 32) ^ (by & 0xffffffffLL); };
  // Returns the bin index of (bx, by), -1 when empty; `create` adds it.
  std::vector<std::pair<int, int>> bins;
  auto find = [&](int bx, int by, bool create) -> int {
    if (dense) {
      int& slot = dense_bins[static_cast<size_t>(by - y0 + 1) * span_x + (bx - x0 + 1)];
      if (slot < 0 && create) {
        slot = static_cast<int>(bins.size());
        bins.emplace_back(bx, by);
      }
      return slot;
    }
    auto it = hash_bins.find(key(bx, by));
    if (it != hash_bins.end()) return it->second;
    if (!create) return -1;
    hash_bins.emplace(key(bx, by), static_cast<int>(bins.size()));
    bins.emplace_back(bx, by);
    return static_cast<int>(bins.size()) - 1;
  };
  std::vector<int> particle_bin(particles.size());
  for (size_t i = 0; i < particles.size(); ++i) particle_bin[i] = find(pb[i].first, pb[i].second, true);
  // Connected components of occupied bins (8-neighbourhood).
  std::vector<int> comp(bins.size(), -1);
  int ncomp = 0;
  std::vector<int> stack;
  for (size_t b = 0; b < bins.size(); ++b) {
    if (comp[b] >= 0) continue;
    comp[b] = ncomp;
    stack.assign(1, static_cast<int>(b));
    while (!stack.empty()) {
      const int c = stack.back();
      stack.pop_back();
      for (int dx = -1; dx <= 1; ++dx) {
        for (int dy = -1; dy <= 1; ++dy) {
          const int nb = find(bins[c].first + dx, bins[c].second + dy, false);
          if (nb >= 0 && comp[nb] < 0) {
            comp[nb] = ncomp;
            stack.push_back(nb);
          }
        }
      }
    }
    ++ncomp;
  }
  std::vector<double> cw(ncomp, 0.0);
  for (size_t i = 0; i < particles.size(); ++i) cw[comp[particle_bin[i]]] += w[i];
  const int best = static_cast<int>(std::max_element(cw.begin(), cw.end()) - cw.begin());
  double sw = 0.0, sx = 0.0, sy = 0.0, sc = 0.0, ss = 0.0;
  size_t n = 0;
  for (size_t i = 0; i < particles.size(); ++i) {
    if (comp[particle_bin[i]] != best) continue;
    ++n;
    sw += w[i];
    sx += w[i] * particles[i].x;
    sy += w[i] * particles[i].y;
    sc += w[i] * std::cos(particles[i].theta);
    ss += w[i] * std::sin(particles[i].theta);
  }
  if (!(sw > 0.0)) return est;
  est.pose = {sx / sw, sy / sw, std::atan2(ss, sc)};
  double cxx = 0, cxy = 0, cyy = 0, cxt = 0, cyt = 0, ctt = 0;
  for (size_t i = 0; i < particles.size(); ++i) {
    if (comp[particle_bin[i]] != best) continue;
    const double dx = particles[i].x - est.pose.x, dy = particles[i].y - est.pose.y;
    const double dt = mbot_common::wrapAngle(particles[i].theta - est.pose.theta);
    cxx += w[i] * dx * dx;
    cxy += w[i] * dx * dy;
    cyy += w[i] * dy * dy;
    cxt += w[i] * dx * dt;
    cyt += w[i] * dy * dt;
    ctt += w[i] * dt * dt;
  }
  est.covariance = {cxx / sw, cxy / sw, cxt / sw, cxy / sw, cyy / sw, cyt / sw, cxt / sw, cyt / sw, ctt / sw};
  est.cluster_weight = total > 0.0 ? sw / total : 0.0;
  est.cluster_size = n;
  est.clusters = static_cast<size_t>(ncomp);
  return est;
}

}  // namespace mbot_localization

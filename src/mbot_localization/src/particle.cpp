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
  // Bin the particles; key = (bx, by) packed.
  auto key = [](int64_t bx, int64_t by) { return (bx << 32) ^ (by & 0xffffffffLL); };
  std::unordered_map<int64_t, int> bin_of;  // bin -> bin index
  std::vector<std::pair<int, int>> bins;    // bin coordinates
  std::vector<int> particle_bin(particles.size());
  const double inv = 1.0 / opts.cell_size;
  for (size_t i = 0; i < particles.size(); ++i) {
    const int bx = static_cast<int>(std::floor(particles[i].x * inv));
    const int by = static_cast<int>(std::floor(particles[i].y * inv));
    auto it = bin_of.find(key(bx, by));
    if (it == bin_of.end()) {
      it = bin_of.emplace(key(bx, by), static_cast<int>(bins.size())).first;
      bins.emplace_back(bx, by);
    }
    particle_bin[i] = it->second;
  }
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
          auto it = bin_of.find(key(bins[c].first + dx, bins[c].second + dy));
          if (it != bin_of.end() && comp[it->second] < 0) {
            comp[it->second] = ncomp;
            stack.push_back(it->second);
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
    const double dt = mbot_mapping::wrapAngle(particles[i].theta - est.pose.theta);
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

#include "mbot_localization/resampler.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <unordered_set>

namespace mbot_localization {

ParticleSet LowVarianceResampler::resample(const ParticleSet& in, std::mt19937& rng, size_t count) const {
  ParticleSet out;
  if (in.empty()) return out;
  const size_t m = count == 0 ? in.size() : count;
  double mx = -std::numeric_limits<double>::infinity();
  for (const Particle& p : in) {
    if (std::isfinite(p.log_w)) mx = std::max(mx, p.log_w);
  }
  std::vector<double> cdf(in.size());
  double acc = 0.0;
  for (size_t i = 0; i < in.size(); ++i) {
    acc += std::isfinite(mx) ? (std::isfinite(in[i].log_w) ? std::exp(in[i].log_w - mx) : 0.0) : 1.0;
    cdf[i] = acc;
  }
  const double step = acc / static_cast<double>(m);
  std::uniform_real_distribution<double> u(0.0, step);
  double r = u(rng);
  const double lw = -std::log(static_cast<double>(m));
  out.reserve(m);
  size_t i = 0;
  for (size_t k = 0; k < m; ++k) {
    const double target = r + static_cast<double>(k) * step;
    while (i + 1 < in.size() && cdf[i] < target) ++i;
    Particle p = in[i];
    p.log_w = lw;
    out.push_back(p);
  }
  return out;
}

double kldBound(size_t k, double epsilon, double z) {
  if (k <= 1) return 1.0;
  const double km1 = static_cast<double>(k - 1);
  const double a = 2.0 / (9.0 * km1);
  const double b = 1.0 - a + std::sqrt(a) * z;
  return km1 / (2.0 * epsilon) * b * b * b;
}

ParticleSet kldResample(const ParticleSet& in, std::mt19937& rng, const KldOptions& opts, size_t* bins) {
  const size_t lo = std::max<size_t>(1, std::min(opts.min_particles, opts.max_particles));
  ParticleSet pool = LowVarianceResampler().resample(in, rng, std::max(lo, opts.max_particles));
  if (pool.empty()) return pool;
  // A random order makes every prefix of the systematic sample a fair draw from the weights.
  std::shuffle(pool.begin(), pool.end(), rng);
  std::unordered_set<uint64_t> occupied;
  occupied.reserve(pool.size());
  auto key = [&](const Particle& p) {
    const auto ix = static_cast<int64_t>(std::floor(p.x / opts.bin_xy));
    const auto iy = static_cast<int64_t>(std::floor(p.y / opts.bin_xy));
    const auto it = static_cast<int64_t>(std::floor((p.theta + M_PI) / opts.bin_theta));
    return (static_cast<uint64_t>(ix & 0x1fffff) << 42) | (static_cast<uint64_t>(iy & 0x1fffff) << 21) |
           static_cast<uint64_t>(it & 0x1fffff);
  };
  size_t n = 0;
  double bound = 1.0;
  while (n < pool.size()) {
    if (occupied.insert(key(pool[n])).second) bound = kldBound(occupied.size(), opts.epsilon, opts.z);
    ++n;
    if (n >= lo && static_cast<double>(n) >= bound) break;
  }
  pool.resize(n);
  const double lw = -std::log(static_cast<double>(n));
  for (Particle& p : pool) p.log_w = lw;
  if (bins) *bins = occupied.size();
  return pool;
}

}  // namespace mbot_localization

#include "mbot_localization/resampler.h"

#include <algorithm>
#include <cmath>
#include <limits>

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

}  // namespace mbot_localization

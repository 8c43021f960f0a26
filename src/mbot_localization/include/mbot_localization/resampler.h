// Low-variance (systematic) resampling. Core library: no ROS headers.
#pragma once

#include <random>

#include "mbot_localization/particle.h"

namespace mbot_localization {

class LowVarianceResampler {
 public:
  /// Draws `count` particles (0: the input size) with probability proportional to exp(log_w)
  /// using one random offset and equally spaced pointers; the result has uniform log-weights
  /// -log(count). The input need not be normalised. Empty input gives an empty set.
  ParticleSet resample(const ParticleSet& in, std::mt19937& rng, size_t count = 0) const;
};

/// KLD-sampling bound (Fox 2003): the number of particles for which, with probability 1 - delta,
/// the Kullback-Leibler divergence between the sample-based estimate and the true posterior,
/// discretised into `k` occupied bins, stays below `epsilon`; `z` is the upper 1 - delta quantile
/// of the standard normal. n = (k - 1) / (2 epsilon) * (1 - 2 / (9 (k - 1)) + sqrt(2 / (9 (k - 1))) z)^3;
/// 1 for k <= 1.
double kldBound(size_t k, double epsilon, double z);

struct KldOptions {
  double epsilon = 0.05;     ///< KL divergence bound, > 0
  double z = 2.326;          ///< upper quantile of N(0, 1) (0.99: 2.326), > 0
  double bin_xy = 0.1;       ///< bin size in x and y [m], > 0
  double bin_theta = 0.1745; ///< heading bin [rad], > 0
  size_t min_particles = 100;
  size_t max_particles = 5000;
};

/// KLD-adaptive resampling: draws particles (low variance over max_particles, in random order)
/// until their count reaches the KLD bound for the number of (x, y, theta) bins they occupy, and
/// at least min_particles; at most max_particles. Uniform log-weights -log(count).
ParticleSet kldResample(const ParticleSet& in, std::mt19937& rng, const KldOptions& opts, size_t* bins = nullptr);

}  // namespace mbot_localization

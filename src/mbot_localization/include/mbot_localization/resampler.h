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

}  // namespace mbot_localization

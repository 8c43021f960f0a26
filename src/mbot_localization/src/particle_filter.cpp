#include "mbot_localization/particle_filter.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numeric>
#include <stdexcept>

namespace mbot_localization {

using mbot_common::Pose2D;
using mbot_common::wrapAngle;

namespace {
// A turn counts as travel for global_confirm_travel at this many metres per radian.
constexpr double kTurnToTravel = 0.5;
// Sensor updates before the fit statistics judge a localized filter.
constexpr size_t kFitWarmup = 100;
// [s of scan time] between the scan-match searches of a lost filter (at least).
constexpr double kRecoverySearchInterval = 2.0;
}  // namespace

bool ParticleFilterOptions::valid(std::string* why) const {
  auto bad = [&](const std::string& m) {
    *why = m;
    return false;
  };
  if (num_particles < 1 || num_particles > 1000000) return bad("num_particles must be in [1, 1000000]");
  if (global_particles < num_particles || global_particles > 1000000)
    return bad("global_particles must be in [num_particles, 1000000]");
  if (!(resample_ess_fraction > 0.0 && resample_ess_fraction <= 1.0)) return bad("resample_ess_fraction must be in (0, 1]");
  if (!(alpha_slow >= 0.0 && alpha_slow < 1.0)) return bad("alpha_slow must be in [0, 1)");
  if (!(alpha_fast >= 0.0 && alpha_fast <= 1.0)) return bad("alpha_fast must be in [0, 1]");
  if (alpha_slow > 0.0 && !(alpha_slow < alpha_fast)) return bad("alpha_slow must be < alpha_fast");
  if (!(max_injection >= 0.0 && max_injection <= 1.0)) return bad("max_injection must be in [0, 1]");
  if (refine_keep < 0) return bad("refine_keep must be >= 0");
  if (refine_spawn < 0) return bad("refine_spawn must be >= 0");
  if (!(refine_xy >= 0.0)) return bad("refine_xy must be >= 0 m");
  if (!(refine_heading >= 0.0)) return bad("refine_heading must be >= 0 rad");
  if (!(global_seed_std_xy > 0.0)) return bad("global_seed_std_xy must be > 0 m");
  if (!(global_likelihood_scale > 0.0 && global_likelihood_scale <= 1.0)) return bad("global_likelihood_scale must be in (0, 1]");
  if (!(global_seed_std_theta > 0.0)) return bad("global_seed_std_theta must be > 0 rad");
  if (!global_matcher.valid(why)) return false;
  if (!(localized_std_xy > 0.0)) return bad("localized_std_xy must be > 0 m");
  if (!(localized_std_theta > 0.0)) return bad("localized_std_theta must be > 0 rad");
  if (!(localized_cluster_weight > 0.0 && localized_cluster_weight <= 1.0))
    return bad("localized_cluster_weight must be in (0, 1]");
  if (!(lost_fast_slow_ratio >= 0.0 && lost_fast_slow_ratio <= 1.0)) return bad("lost_fast_slow_ratio must be in [0, 1]");
  if (!(lost_fit_drop >= 0.0 && lost_fit_drop <= 1.0)) return bad("lost_fit_drop must be in [0, 1]");
  if (!(lost_mean_fit_drop >= 0.0 && lost_mean_fit_drop <= 1.0)) return bad("lost_mean_fit_drop must be in [0, 1]");
  if (!(lost_fit_sigmas >= 0.0)) return bad("lost_fit_sigmas must be >= 0");
  if (!(lost_hold_time >= 0.0)) return bad("lost_hold_time must be >= 0 s");
  if (!(lost_long_sigmas >= 0.0)) return bad("lost_long_sigmas must be >= 0");
  if (!(lost_long_time > 0.0)) return bad("lost_long_time must be > 0 s");
  if (!(global_confirm_travel >= 0.0)) return bad("global_confirm_travel must be >= 0 m");
  if (!(recovery_radius >= 0.0)) return bad("recovery_radius must be >= 0 m (0: the whole map)");
  if (!(recovery_growth >= 0.0)) return bad("recovery_growth must be >= 0 m/s");
  if (!(recovery_delay >= 0.0)) return bad("recovery_delay must be >= 0 s");
  if (!(kld_epsilon > 0.0)) return bad("kld_epsilon must be > 0");
  if (!(kld_z > 0.0)) return bad("kld_z must be > 0");
  if (!(kld_bin_xy > 0.0)) return bad("kld_bin_xy must be > 0 m");
  if (!(kld_bin_theta > 0.0)) return bad("kld_bin_theta must be > 0 rad");
  if (min_particles < 1 || min_particles > max_particles) return bad("min_particles must be in [1, max_particles]");
  if (max_particles > 1000000) return bad("max_particles must be in [min_particles, 1000000]");
  return action.valid(why) && sensor.valid(why, true) && cluster.valid(why);
}

const char* statusName(LocalizationStatus s) {
  switch (s) {
    case LocalizationStatus::kUninitialized:
      return "uninitialized";
    case LocalizationStatus::kGlobal:
      return "global";
    case LocalizationStatus::kLocalized:
      return "localized";
    case LocalizationStatus::kLost:
      return "lost";
  }
  return "?";
}

namespace {
const ParticleFilterOptions& checked(const ParticleFilterOptions& o) {
  std::string why;
  if (!o.valid(&why)) throw std::invalid_argument(why);
  return o;
}
}  // namespace

ParticleFilter::ParticleFilter(const ParticleFilterOptions& opts)
    : opts_(checked(opts)),
      requested_sensor_(opts.sensor),
      action_(opts.action),
      sensor_(opts.sensor),  // unset values: a nominal laser's until the first scan
      rng_(opts.seed != 0 ? opts.seed : std::random_device()()) {}

void ParticleFilter::setMap(const mbot_mapping::OccupancyGrid& grid) {
  free_ = FreeSpaceSampler(grid);
  matcher_ready_ = false;
  have_map_ = true;
  if (requested_sensor_.hasUnset()) {
    pending_map_ = grid;  // the sensor model is built at the next scan
    sensor_pending_ = true;
    sensor_summary_.clear();
  } else {
    sensor_.setMap(grid);
    sensor_summary_ = resolveSensorModelDefaults(requested_sensor_, nullptr, grid.resolution(), SensorDefaultsRule(), &opts_.sensor);
  }
}

void ParticleFilter::resolveSensor(const mbot_common::LaserScanData& scan) {
  sensor_summary_ = resolveSensorModelDefaults(requested_sensor_, &scan, pending_map_.resolution(), SensorDefaultsRule(), &opts_.sensor);
  sensor_summary_ += "; laser: " + describeLaser(scan);
  sensor_ = SensorModel(opts_.sensor);
  sensor_.setMap(pending_map_);
  pending_map_ = mbot_mapping::OccupancyGrid();
  sensor_pending_ = false;
}

void ParticleFilter::reset() {
  particles_.clear();
  action_.reset();
  estimate_ = PoseEstimate();
  status_ = LocalizationStatus::kUninitialized;
  global_ = false;
  w_slow_ = w_fast_ = 0.0;
  fit_slow_ = fit_fast_ = fit_var_ = 0.0;
  fit_count_ = 0;
  low_since_ = dim_since_ = -1.0;
  confirm_travel_ = 0.0;
  travel_odom_valid_ = false;
  known_start_ = false;
  lost_since_ = -1.0;
  recovery_seeds_.clear();
}

void ParticleFilter::initialize(const Pose2D& pose, double std_xy, double std_theta) {
  reset();
  std::normal_distribution<double> n01(0.0, 1.0);
  particles_.resize(static_cast<size_t>(opts_.num_particles));
  const double lw = -std::log(static_cast<double>(particles_.size()));
  for (Particle& p : particles_) {
    p.x = pose.x + std_xy * n01(rng_);
    p.y = pose.y + std_xy * n01(rng_);
    p.theta = wrapAngle(pose.theta + std_theta * n01(rng_));
    p.log_w = lw;
  }
  force_update_ = true;
  estimate_ = estimatePose(particles_, opts_.cluster);
  status_ = LocalizationStatus::kLost;
  known_start_ = true;
}

bool globalLocalizationSupported(const ParticleFilterOptions& o, std::string* why) {
  if (o.sensor.type != SensorModelType::kBeam) return true;
  *why =
      "the beam model does not do global localization (from a global start it can settle at a wrong pose and call it "
      "localized): use sensor_model likelihood for a global start, or give an initial pose";
  return false;
}

bool ParticleFilter::initializeGlobal() {
  std::string why;
  if (!globalLocalizationSupported(opts_, &why)) throw std::invalid_argument(why);
  if (!hasMap() || free_.empty()) return false;
  reset();
  particles_.resize(static_cast<size_t>(opts_.global_particles));
  const double lw = -std::log(static_cast<double>(particles_.size()));
  for (Particle& p : particles_) {
    const Pose2D s = free_.sample(rng_);
    p = {s.x, s.y, s.theta, lw};
  }
  global_ = true;
  force_update_ = true;
  seed_pending_ = opts_.global_seed;
  seeds_.clear();
  estimate_ = estimatePose(particles_, opts_.cluster);
  status_ = LocalizationStatus::kGlobal;
  return true;
}

void ParticleFilter::ensureMatcher() {
  if (matcher_ready_) return;
  matcher_ = GlobalMatcher(opts_.global_matcher);
  matcher_.setMap(map());
  matcher_ready_ = true;
}

Particle ParticleFilter::aroundCandidate(const Pose2D& c, double log_w, std::normal_distribution<double>& n01) {
  const double x = c.x + opts_.global_seed_std_xy * n01(rng_);
  const double y = c.y + opts_.global_seed_std_xy * n01(rng_);
  return {x, y, wrapAngle(c.theta + opts_.global_seed_std_theta * n01(rng_)), log_w};
}

void ParticleFilter::seedGlobal() {
  seed_pending_ = false;
  const auto t0 = std::chrono::steady_clock::now();
  ensureMatcher();
  seeds_ = matcher_.search(beams_);
  seed_seconds_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (seeds_.empty()) return;  // nothing matched: keep the uniform cloud
  const size_t n = particles_.size(), uniform = n / 10, per = (n - uniform) / seeds_.size();
  std::normal_distribution<double> n01(0.0, 1.0);
  const double lw = -std::log(static_cast<double>(n));
  size_t i = 0;
  for (const GlobalCandidate& c : seeds_) {
    for (size_t k = 0; k < per; ++k, ++i) {
      particles_[i] = aroundCandidate(c.pose, lw, n01);
    }
  }
  for (; i < n; ++i) {
    const Pose2D s = free_.sample(rng_);
    particles_[i] = {s.x, s.y, s.theta, lw};
  }
}

void ParticleFilter::refineGlobal() {
  const size_t keep = std::min<size_t>(static_cast<size_t>(opts_.refine_keep), particles_.size());
  const size_t spawn = keep * static_cast<size_t>(opts_.refine_spawn);
  if (keep == 0 || spawn == 0 || spawn + keep > particles_.size()) return;
  std::vector<size_t> order(particles_.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](size_t a, size_t b) { return particles_[a].log_w > particles_[b].log_w; });
  std::uniform_real_distribution<double> uxy(-opts_.refine_xy, opts_.refine_xy);
  std::uniform_real_distribution<double> uth(-opts_.refine_heading, opts_.refine_heading);
  // The spawned particles replace the `spawn` lowest-weighted ones and are scored at once.
  ParticleSet spawned;
  spawned.reserve(spawn);
  for (size_t k = 0; k < keep; ++k) {
    const Particle& best = particles_[order[k]];
    for (int j = 0; j < opts_.refine_spawn; ++j) {
      spawned.push_back({best.x + uxy(rng_), best.y + uxy(rng_), wrapAngle(best.theta + uth(rng_)), 0.0});
    }
  }
  const double log_n = std::log(static_cast<double>(particles_.size()));
  // Weights of the spawned particles relative to the normalised set: uniform prior 1/N times
  // the likelihood, expressed with the same normaliser as the rest (log_sum of the last weigh).
  sensor_.weigh(beams_, &spawned);
  for (size_t k = 0; k < spawn; ++k) {
    Particle p = spawned[k];
    p.log_w = opts_.global_likelihood_scale * p.log_w - log_n - last_log_sum_;
    particles_[order[particles_.size() - 1 - k]] = p;
  }
  normalizeLogWeights(&particles_);
}

UpdateResult ParticleFilter::update(const mbot_common::LaserScanData& scan, const Pose2D& odom_at_start,
                                    const Pose2D& odom_at_end, const Pose2D& base_to_laser) {
  UpdateResult res;
  if (!hasMap()) throw std::logic_error("ParticleFilter::update: no map");
  if (particles_.empty()) throw std::logic_error("ParticleFilter::update: not initialized");
  if (sensor_pending_) resolveSensor(scan);
  const bool moved = action_.update(odom_at_start);
  if (!moved && !force_update_) return res;
  beams_ = prepareScan(scan, odom_at_start, odom_at_end, base_to_laser, opts_.sensor);
  res.beams = beams_.size();
  if (moved) action_.apply(&particles_, rng_);
  odom_ref_ = odom_at_start;
  if (seed_pending_ && global_ && !beams_.empty()) seedGlobal();
  if (beams_.empty()) {  // motion only: keep the weights
    estimate_ = estimatePose(particles_, opts_.cluster);
    force_update_ = false;
    return res;
  }
  force_update_ = false;
  res.updated = true;
  prior_log_w_.resize(particles_.size());
  for (size_t i = 0; i < particles_.size(); ++i) prior_log_w_[i] = particles_[i].log_w;
  res.mean_likelihood = sensor_.weigh(beams_, &particles_);
  if (global_ && opts_.global_likelihood_scale < 1.0) {
    // Global phase: each scan counts as fewer independent beams, so look-alike places (a long
    // corridor's stretches) stay in the cloud until the data really tells them apart, instead of
    // the first scan's small differences deciding.
    for (size_t i = 0; i < particles_.size(); ++i) {
      particles_[i].log_w = prior_log_w_[i] + opts_.global_likelihood_scale * (particles_[i].log_w - prior_log_w_[i]);
    }
  }
  last_log_sum_ = normalizeLogWeights(&particles_);
  res.fit = fit(res.beams);
  if (global_) refineGlobal();
  // Augmented MCL.
  if (!global_ && opts_.alpha_slow > 0.0) {
    if (w_slow_ <= 0.0) {
      w_slow_ = w_fast_ = res.mean_likelihood;
    } else {
      w_slow_ += opts_.alpha_slow * (res.mean_likelihood - w_slow_);
      w_fast_ += opts_.alpha_fast * (res.mean_likelihood - w_fast_);
    }
  }
  // Fit averages: fast (alpha_fast) and long-run mean and variance (running, then alpha_slow).
  // The updates that count as low stay out of the long-run statistics: a kidnapped filter's poor
  // fits must not lower the reference it is judged against. The margins scale with the fit's
  // own spread, so a cluttered building (people, glass, a map with holes) is judged against
  // its usual dips, a clean simulator against its small ones.
  bool fit_drop = false, fit_low = false, fit_dim = false;
  if (!global_ && opts_.alpha_slow > 0.0) {
    if (fit_count_ == 0) {
      fit_slow_ = fit_fast_ = res.fit;
      fit_var_ = 0.0;
      fit_count_ = 1;
    } else {
      fit_fast_ += opts_.alpha_fast * (res.fit - fit_fast_);
      const double sd = std::sqrt(std::max(0.0, fit_var_));
      // Judged only once the statistics rest on kFitWarmup updates: right after a global start
      // converged, a spread estimated from a handful of fits is too small.
      if (fit_count_ >= kFitWarmup) {
        fit_drop = res.fit < fit_slow_ - std::max(opts_.lost_fit_drop, 2.0 * opts_.lost_fit_sigmas * sd);
        fit_low = fit_fast_ < fit_slow_ - std::max(opts_.lost_mean_fit_drop, opts_.lost_fit_sigmas * sd);
        fit_dim = fit_fast_ < fit_slow_ - std::max(opts_.lost_mean_fit_drop, opts_.lost_long_sigmas * sd);
      }
      if (!fit_drop && !fit_low) {
        ++fit_count_;
        const double a = std::max(opts_.alpha_slow, 1.0 / static_cast<double>(fit_count_)), d = res.fit - fit_slow_;
        fit_slow_ += a * d;
        fit_var_ = (1.0 - a) * (fit_var_ + a * d * d);
      }
    }
  }
  if (!fit_low) {
    low_since_ = -1.0;
  } else if (low_since_ < 0.0) {
    low_since_ = scan.stamp;
  }
  if (!fit_dim) {
    dim_since_ = -1.0;
  } else if (dim_since_ < 0.0) {
    dim_since_ = scan.stamp;
  }
  // Lost after lost_hold_time clearly low, or after lost_long_time moderately low (a track that
  // slipped off by a metre: Intel, a 40 s stretch at a third of the usual fit).
  const bool low_held = (fit_low && scan.stamp - low_since_ >= opts_.lost_hold_time) ||
                        (fit_dim && scan.stamp - dim_since_ >= opts_.lost_long_time);
  // Travel while not localized, for the convergence test.
  if (status_ != LocalizationStatus::kLocalized && travel_odom_valid_) {
    const double dx = odom_at_start.x - travel_odom_.x, dy = odom_at_start.y - travel_odom_.y;
    confirm_travel_ += std::hypot(dx, dy) + std::abs(wrapAngle(odom_at_start.theta - travel_odom_.theta)) * kTurnToTravel;
  }
  travel_odom_ = odom_at_start;
  travel_odom_valid_ = true;
  res.ess = effectiveSampleSize(particles_);
  estimate_ = estimatePose(particles_, opts_.cluster);
  updateStatus(fit_drop, fit_low, low_held, scan.stamp);
  const bool kld = opts_.kld_sampling && !global_;
  const size_t count = particles_.size();
  const bool shrink = !global_ && (kld ? (count < static_cast<size_t>(opts_.min_particles) || count > static_cast<size_t>(opts_.max_particles))
                                       : count != static_cast<size_t>(opts_.num_particles));
  if (shrink || res.ess < opts_.resample_ess_fraction * static_cast<double>(count)) {
    auto injectFraction = [&]() {
      // Random particles only while lost: a tracking filter that injects them in a large
      // building sooner or later lets one win in a look-alike corridor.
      // And only after recovery_delay: a track that degrades for a moment (a crowd, a map
      // with holes) mends itself, and random particles then only compete with it.
      if (global_ || status_ == LocalizationStatus::kLocalized || !(opts_.alpha_slow > 0.0) || !(w_slow_ > 0.0) ||
          free_.empty() || (lost_since_ >= 0.0 && scan.stamp - lost_since_ < opts_.recovery_delay))
        return 0.0;
      return std::min(opts_.max_injection, std::max(0.0, 1.0 - w_fast_ / w_slow_));
    };
    size_t n = 0, inject = 0;
    if (kld) {
      KldOptions ko;
      ko.epsilon = opts_.kld_epsilon;
      ko.z = opts_.kld_z;
      ko.bin_xy = opts_.kld_bin_xy;
      ko.bin_theta = opts_.kld_bin_theta;
      ko.min_particles = static_cast<size_t>(opts_.min_particles);
      ko.max_particles = static_cast<size_t>(opts_.max_particles);
      particles_ = kldResample(particles_, rng_, ko, &res.kld_bins);
      n = particles_.size();
      inject = static_cast<size_t>(std::floor(injectFraction() * static_cast<double>(n)));
      particles_.resize(n - inject);  // random order: the dropped ones are a fair sample
    } else {
      n = global_ ? static_cast<size_t>(opts_.global_particles) : static_cast<size_t>(opts_.num_particles);
      inject = static_cast<size_t>(std::floor(injectFraction() * static_cast<double>(n)));
      particles_ = resampler_.resample(particles_, rng_, n - inject);
    }
    const double lw = -std::log(static_cast<double>(n));
    for (Particle& q : particles_) q.log_w = lw;
    // Recovery searches outwards: around the last localized estimate first, over a disc that
    // grows with the time spent lost (a nudged robot is found at once, a carried one later).
    // Half the injected particles go around the best poses of a scan match over that disc
    // (global_seed; repeated every few seconds, at most a tenth of the time), half uniformly
    // over it.
    // The disc follows the lost estimate by odometry (the robot kept driving).
    const Pose2D centre = lost_since_ >= 0.0 ? mbot_common::compose(lost_at_, mbot_common::between(lost_odom_, odom_at_start)) : Pose2D();
    const double radius = lost_since_ >= 0.0 && opts_.recovery_radius > 0.0
                              ? opts_.recovery_radius + opts_.recovery_growth * (scan.stamp - lost_since_ - opts_.recovery_delay)
                              : 0.0;
    if (inject > 0 && opts_.global_seed && !beams_.empty() && scan.stamp >= next_recovery_search_) {
      const auto t0 = std::chrono::steady_clock::now();
      ensureMatcher();
      recovery_seeds_ = matcher_.search(beams_, centre.x, centre.y, radius > 0.0 ? radius : -1.0);
      const double took = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      next_recovery_search_ = scan.stamp + std::max(kRecoverySearchInterval, 10.0 * took);
    }
    std::normal_distribution<double> n01(0.0, 1.0);
    for (size_t k = 0; k < inject; ++k) {
      if (!recovery_seeds_.empty() && k % 2 == 0) {
        particles_.push_back(aroundCandidate(recovery_seeds_[(k / 2) % recovery_seeds_.size()].pose, lw, n01));
        continue;
      }
      const Pose2D s = radius > 0.0 ? free_.sampleNear(centre.x, centre.y, radius, rng_) : free_.sample(rng_);
      particles_.push_back({s.x, s.y, s.theta, lw});
    }
    res.resampled = true;
    res.injected = inject;
  }
  return res;
}

double ParticleFilter::fit(size_t beams) const {
  // Posterior-weighted mean of each particle's per-beam log-likelihood, l_i = log w_i(after) +
  // log_sum - log w_i(before), scaled to [0, 1] by the model's per-beam range.
  double lo = 0.0, hi = 0.0;
  sensor_.perBeamLogRange(&lo, &hi);
  if (beams == 0 || !(hi > lo)) return 1.0;
  double sum = 0.0, wsum = 0.0;
  for (size_t i = 0; i < particles_.size(); ++i) {
    const double w = std::exp(particles_[i].log_w);
    const double l = particles_[i].log_w + last_log_sum_ - prior_log_w_[i];
    if (!(w > 0.0) || !std::isfinite(l)) continue;
    sum += w * l;
    wsum += w;
  }
  if (!(wsum > 0.0)) return 0.0;
  const double per_beam = sum / wsum / (static_cast<double>(beams) * opts_.sensor.log_likelihood_scale);
  return std::min(1.0, std::max(0.0, (per_beam - lo) / (hi - lo)));
}

void ParticleFilter::updateStatus(bool fit_drop, bool fit_low, bool low_held, double stamp) {
  // Localized stays localized until the fit says otherwise: one update far below the long-run
  // mean (a kidnapping shows at the first scan after it) or the fast average below it for
  // lost_hold_time (a wrong pose that fits almost as well). A cloud that spreads along a
  // corridor is uncertain, not lost: the covariance says so.
  if (status_ == LocalizationStatus::kLocalized && !global_) {
    if (fit_drop || low_held) {
      status_ = LocalizationStatus::kLost;
      lost_since_ = stamp;
      lost_at_ = estimate_.pose;
      lost_odom_ = odom_ref_;
      confirm_travel_ = 0.0;  // back to localized only after global_confirm_travel again
      recovery_seeds_.clear();
      next_recovery_search_ = -1e300;
    }
    return;
  }
  const bool tight = estimate_.stdX() < opts_.localized_std_xy && estimate_.stdY() < opts_.localized_std_xy &&
                     estimate_.stdTheta() < opts_.localized_std_theta &&
                     estimate_.cluster_weight > opts_.localized_cluster_weight;
  const bool plausible = w_slow_ <= 0.0 || (w_fast_ / w_slow_ >= opts_.lost_fast_slow_ratio && !fit_drop && !fit_low);
  // From a global start or when lost the cloud must also stay tight while the robot travels
  // global_confirm_travel: one scan can make a wrong pose the only survivor. (A known start
  // is trusted at once.)
  if (!tight) confirm_travel_ = 0.0;
  const bool confirmed = known_start_ || confirm_travel_ >= opts_.global_confirm_travel;
  if (tight && plausible && confirmed) {
    status_ = LocalizationStatus::kLocalized;
    low_since_ = dim_since_ = -1.0;
    known_start_ = false;
    lost_since_ = -1.0;
    if (global_) {
      global_ = false;  // converged: continue as a tracking filter with num_particles
      w_slow_ = w_fast_ = 0.0;
    }
  } else {
    status_ = global_ ? LocalizationStatus::kGlobal : LocalizationStatus::kLost;
  }
}

Pose2D ParticleFilter::refineEstimate(int max_iterations, double step_xy, double step_theta, double min_step_xy) {
  if (beams_.empty() || particles_.empty()) return estimate_.pose;
  Pose2D best = estimate_.pose;
  double best_l = sensor_.logLikelihood(beams_, best);
  double sxy = step_xy, sth = step_theta;
  for (int it = 0; it < max_iterations && sxy >= min_step_xy; ++it) {
    const Pose2D cand[6] = {{best.x + sxy, best.y, best.theta}, {best.x - sxy, best.y, best.theta},
                            {best.x, best.y + sxy, best.theta}, {best.x, best.y - sxy, best.theta},
                            {best.x, best.y, wrapAngle(best.theta + sth)}, {best.x, best.y, wrapAngle(best.theta - sth)}};
    int arg = -1;
    for (int k = 0; k < 6; ++k) {
      const double l = sensor_.logLikelihood(beams_, cand[k]);
      if (l > best_l) {
        best_l = l;
        arg = k;
      }
    }
    if (arg >= 0) {
      best = cand[arg];
    } else {
      sxy *= 0.5;
      sth *= 0.5;
    }
  }
  moveRigidly(best);
  return best;
}

void ParticleFilter::moveRigidly(const Pose2D& target) {
  // Rigid correction of the whole cloud: p' = target * est^-1 * p.
  const Pose2D& e = estimate_.pose;
  const double dth = wrapAngle(target.theta - e.theta), c = std::cos(dth), s = std::sin(dth);
  for (Particle& p : particles_) {
    const double dx = p.x - e.x, dy = p.y - e.y;
    p.x = target.x + c * dx - s * dy;
    p.y = target.y + s * dx + c * dy;
    p.theta = wrapAngle(p.theta + dth);
  }
  estimate_.pose = target;
}

Pose2D ParticleFilter::mapToOdom() const {
  const Pose2D& e = estimate_.pose;
  const Pose2D& o = odom_ref_;
  const double dth = wrapAngle(e.theta - o.theta);
  const double c = std::cos(dth), s = std::sin(dth);
  return {e.x - (c * o.x - s * o.y), e.y - (s * o.x + c * o.y), dth};
}

}  // namespace mbot_localization

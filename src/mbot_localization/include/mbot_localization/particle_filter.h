// Monte Carlo localization: action model, sensor model, low-variance resampling, global
// localization (uniform over free cells + the BotLab refinement) and augmented-MCL recovery.
// Core library: no ROS headers.
#pragma once

#include <random>
#include <string>
#include <vector>

#include "mbot_common/laser_scan.h"
#include "mbot_common/pose2d.h"
#include "mbot_localization/action_model.h"
#include "mbot_localization/free_space_sampler.h"
#include "mbot_localization/global_matcher.h"
#include "mbot_localization/particle.h"
#include "mbot_localization/resampler.h"
#include "mbot_localization/sensor_model.h"

namespace mbot_localization {

struct ParticleFilterOptions {
  int num_particles = 1000;          ///< [1, 1000000]
  int global_particles = 5000;       ///< particle count during global localization, >= num_particles
  double resample_ess_fraction = 0.5;  ///< resample when ESS < this * N, (0, 1]
  // Recovery (augmented MCL, Probabilistic Robotics 8.3.5); alpha_slow = 0 disables.
  double alpha_slow = 0.001;  ///< [0, 1), < alpha_fast
  double alpha_fast = 0.1;    ///< [0, 1]
  double max_injection = 0.1;  ///< largest fraction of particles injected per resampling, [0, 1]
  // The report's global-localization refinement: keep the best, spawn around them, drop the worst.
  int refine_keep = 10;       ///< best particles kept, >= 0 (0 disables the refinement)
  int refine_spawn = 25;      ///< new particles around each kept one, >= 0
  double refine_xy = 0.05;    ///< spawn offset half-width in x and y [m], >= 0
  double refine_heading = 3.14159265358979;  ///< spawn heading half-width [rad], >= 0
  /// A global start is seeded around the best poses of a branch-and-bound scan match over the
  /// whole map (GlobalMatcher) at its first scan: global_particles split over the candidates
  /// (Gaussian, global_seed_std_xy / _theta), a tenth of them uniform over the free cells.
  /// false: all uniform (the report's start).
  bool global_seed = true;
  double global_seed_std_xy = 0.1;      ///< [m], > 0
  double global_seed_std_theta = 0.05;  ///< [rad], > 0
  GlobalMatcherOptions global_matcher;
  /// While global, every scan's log-likelihood is multiplied by this (on top of
  /// log_likelihood_scale), (0, 1]: look-alike places survive until the data tells them apart.
  double global_likelihood_scale = 0.1;
  // Localized / lost status from the filter's own statistics.
  double localized_std_xy = 0.10;     ///< estimate position std below this [m], > 0
  double localized_std_theta = 0.15;  ///< heading std below this [rad], > 0
  double localized_cluster_weight = 0.6;  ///< dominant cluster weight fraction above this, (0, 1]
  double lost_fast_slow_ratio = 0.5;  ///< lost when w_fast / w_slow is below this, [0, 1]
  /// Lost at once when the fit of an update falls more than this below its long-run mean (fit:
  /// the posterior-weighted mean per-beam log-likelihood, scaled to [0, 1] by the model's
  /// per-beam range; see UpdateResult::fit); [0, 1], 1 disables. Needs alpha_slow > 0.
  double lost_fit_drop = 0.1;
  /// ... or when the fit's fast average (alpha_fast) is more than this below it; [0, 1], 1 disables.
  double lost_mean_fit_drop = 0.03;
  /// Both margins grow with the fit's long-run std: at least this many std for the fast average,
  /// twice as many for one update; >= 0 (0: the fixed margins only).
  double lost_fit_sigmas = 4.0;
  /// The fast average must stay below its margin this long before a localized filter reports
  /// lost [s of scan time], >= 0.
  double lost_hold_time = 1.0;
  /// ... or when it stays more than lost_long_sigmas long-run std below the mean (>= 0) for
  /// lost_long_time [s of scan time] (> 0).
  double lost_long_sigmas = 2.0;
  double lost_long_time = 10.0;
  /// A global start reports localized only once the cloud stayed tight while the robot moved
  /// this far [m; a turn counts 0.5 m per radian], >= 0.
  double global_confirm_travel = 1.0;
  /// Recovery injects around the estimate at the moment the filter got lost, in a disc of this
  /// radius [m] that grows by recovery_growth [m/s] while lost; 0: over the whole map at once.
  double recovery_radius = 1.0;
  double recovery_growth = 0.5;
  /// ... starting this long after the filter got lost [s of scan time], >= 0.
  double recovery_delay = 3.0;
  unsigned seed = 1;                  ///< random seed (0: from std::random_device)
  /// KLD-adaptive particle count while tracking (Fox 2003): each resampling draws until the KLD
  /// bound for the occupied bins is met, within [min_particles, max_particles]; num_particles is
  /// the count at a known-pose start. Global localization keeps global_particles.
  bool kld_sampling = false;
  double kld_epsilon = 0.05;    ///< > 0
  double kld_z = 2.326;         ///< upper quantile of N(0, 1) (1 - delta = 0.99), > 0
  double kld_bin_xy = 0.1;      ///< [m], > 0
  double kld_bin_theta = 0.1745;  ///< [rad], > 0
  int min_particles = 100;      ///< [1, max_particles]
  int max_particles = 5000;     ///< [min_particles, 1000000]
  ActionModelOptions action;
  SensorModelOptions sensor;
  ClusterOptions cluster;
  bool valid(std::string* why) const;
};

/// False (with the reason) for the beam model: from a global start its sharp, unforgiving score
/// can settle at a wrong pose and report it as localized, so it tracks from a known pose only.
bool globalLocalizationSupported(const ParticleFilterOptions& o, std::string* why);

enum class LocalizationStatus { kUninitialized, kGlobal, kLocalized, kLost };
const char* statusName(LocalizationStatus s);

/// What one update did.
struct UpdateResult {
  bool updated = false;    ///< the sensor model ran (enough motion, or the first scan after init)
  bool resampled = false;
  size_t beams = 0;        ///< beams used
  size_t injected = 0;     ///< particles replaced by random free-space samples
  double ess = 0.0;        ///< effective sample size before resampling
  double mean_likelihood = 0.0;  ///< per-beam average likelihood (augmented MCL input)
  size_t kld_bins = 0;     ///< KLD sampling: bins occupied by the resampled set (0: not used)
  /// Posterior-weighted mean per-beam log-likelihood scaled to [0, 1] by the sensor model's
  /// per-beam range (1: every beam scored as well as the model allows).
  double fit = 0.0;
};

class ParticleFilter {
 public:
  /// Throws std::invalid_argument when the options are invalid.
  explicit ParticleFilter(const ParticleFilterOptions& opts = ParticleFilterOptions());
  const ParticleFilterOptions& options() const { return opts_; }

  /// Sets the map (rebuilds the distance field and the free-cell list). When sensor options are
  /// left at 0 (SensorModelOptions::hasUnset), the sensor model is built at the next update,
  /// from that scan and this map's resolution (resolveSensorModelDefaults, about 90 beams).
  void setMap(const mbot_mapping::OccupancyGrid& grid);
  /// What the sensor model uses, with the values derived from the laser ("" before the first
  /// update with a map when some are derived).
  const std::string& sensorSummary() const { return sensor_summary_; }
  /// SLAM: replaces the map for tracking only (no free-cell list; the distance field only when
  /// `rebuild_field`).
  void updateTrackingMap(const mbot_mapping::OccupancyGrid& grid, bool rebuild_field) {
    sensor_.setMap(grid, rebuild_field);
    have_map_ = true;
    matcher_ready_ = false;  // a global search scores the map the filter scores
  }
  /// Scan-to-map refinement: hill-climbs the sensor model's log-likelihood (all usable beams of
  /// the last update, likelihood field or beam model as configured) from the estimate, then
  /// moves every particle rigidly by the correction. Returns the refined pose.
  mbot_common::Pose2D refineEstimate(int max_iterations, double step_xy, double step_theta, double min_step_xy);
  /// Moves the estimate to `target` and every particle rigidly with it (p' = target * est^-1 * p):
  /// SLAM applies a pose-graph correction this way.
  void moveRigidly(const mbot_common::Pose2D& target);
  /// Beams of the last sensor update (robot frame).
  const std::vector<PreparedBeam>& lastBeams() const { return beams_; }
  bool hasMap() const { return have_map_; }
  const SensorModel& sensorModel() const { return sensor_; }
  /// The map given to setMap (or the tracking map).
  const mbot_mapping::OccupancyGrid& map() const { return sensor_pending_ ? pending_map_ : sensor_.map(); }
  size_t freeCells() const { return free_.freeCells(); }
  /// The candidates the last global start was seeded around (best first; empty when none).
  const std::vector<GlobalCandidate>& globalSeeds() const { return seeds_; }
  /// Tiles the last global search scored and its time [s] (with the map's score pyramid when it
  /// was built for it).
  size_t globalSearchNodes() const { return matcher_.lastNodes(); }
  double globalSearchSeconds() const { return seed_seconds_; }

  /// Gaussian cloud around `pose` (std in x, y [m] and theta [rad]).
  void initialize(const mbot_common::Pose2D& pose, double std_xy, double std_theta);
  /// Global localization: global_particles uniform over the free cells. False when the map has
  /// no free cell (or there is no map). Throws std::invalid_argument with the beam model
  /// (globalLocalizationSupported).
  bool initializeGlobal();
  bool initialized() const { return !particles_.empty(); }
  /// Clears the particles and the stored odometry (a time jump, a new map).
  void reset();

  /// One filter step with the odometry poses at the scan's first and last beam. The sensor
  /// model runs when the robot moved at least min_trans / min_rot since the last update, or on
  /// the first scan after an initialisation. Requires a map and initialized().
  UpdateResult update(const mbot_common::LaserScanData& scan, const mbot_common::Pose2D& odom_at_start,
                      const mbot_common::Pose2D& odom_at_end, const mbot_common::Pose2D& base_to_laser);

  const ParticleSet& particles() const { return particles_; }
  ParticleSet& mutableParticles() { return particles_; }
  /// Estimate of the robot pose at the reference time of the last update (the scan's first beam).
  const PoseEstimate& estimate() const { return estimate_; }
  /// Odometry pose at the reference time of the last update (map->odom = estimate * odom^-1).
  const mbot_common::Pose2D& odomAtEstimate() const { return odom_ref_; }
  /// map -> odom from the last estimate: estimate * odom_at_estimate^-1.
  mbot_common::Pose2D mapToOdom() const;
  /// The robot pose for an odometry pose, through mapToOdom().
  mbot_common::Pose2D poseFromOdom(const mbot_common::Pose2D& odom) const { return mbot_common::compose(mapToOdom(), odom); }
  LocalizationStatus status() const { return status_; }
  double wSlow() const { return w_slow_; }
  double wFast() const { return w_fast_; }
  /// Long-run mean of UpdateResult::fit (running mean over the first 1 / alpha_slow updates,
  /// then an exponential average with alpha_slow; updates flagged by lost_fit_drop or
  /// lost_mean_fit_drop are left out); 0 before the first update and during global localization.
  double fitSlow() const { return fit_slow_; }
  /// Fast average of UpdateResult::fit (alpha_fast).
  double fitFast() const { return fit_fast_; }

 private:
  void refineGlobal();
  /// Builds the sensor model from the requested options, the scan and the map (see setMap).
  void resolveSensor(const mbot_common::LaserScanData& scan);
  /// fit_drop: this update's fit fell far below the long-run mean; fit_low: the fast average is
  /// below its margin; low_held: ... for lost_hold_time.
  void updateStatus(bool fit_drop, bool fit_low, bool low_held, double stamp);
  double fit(size_t beams) const;

  ParticleFilterOptions opts_;
  SensorModelOptions requested_sensor_;  ///< as given (0 = from the laser)
  bool have_map_ = false;
  bool sensor_pending_ = false;          ///< the sensor model waits for the first scan
  mbot_mapping::OccupancyGrid pending_map_;
  std::string sensor_summary_;
  ActionModel action_;
  SensorModel sensor_;
  FreeSpaceSampler free_;
  LowVarianceResampler resampler_;
  std::mt19937 rng_;
  ParticleSet particles_;
  PoseEstimate estimate_;
  mbot_common::Pose2D odom_ref_;
  bool force_update_ = false;
  bool global_ = false;
  LocalizationStatus status_ = LocalizationStatus::kUninitialized;
  double w_slow_ = 0.0, w_fast_ = 0.0;
  double fit_slow_ = 0.0, fit_fast_ = 0.0, fit_var_ = 0.0;
  size_t fit_count_ = 0;
  double low_since_ = -1.0;      ///< scan stamp since which the fast fit is low (-1: it is not)
  double dim_since_ = -1.0;      ///< ... below the lost_long_sigmas margin
  double confirm_travel_ = 0.0;  ///< travel while not localized and tight (global_confirm_travel)
  mbot_common::Pose2D travel_odom_;  ///< odometry at the last update, for that travel
  bool travel_odom_valid_ = false;
  bool known_start_ = false;
  double lost_since_ = -1.0;     ///< scan stamp when a localized filter got lost (-1: it did not)
  mbot_common::Pose2D lost_at_;  ///< the estimate then
  mbot_common::Pose2D lost_odom_;  ///< odometry then     ///< initialize() was called and the filter has not been localized since
  std::vector<double> prior_log_w_;
  double last_log_sum_ = 0.0;
  std::vector<PreparedBeam> beams_;
  /// Replaces the global cloud by one around the global matcher's candidates (see global_seed).
  void seedGlobal();
  /// A particle around a scan-match candidate (global_seed_std_xy / _theta).
  Particle aroundCandidate(const mbot_common::Pose2D& c, double log_w, std::normal_distribution<double>& n01);
  /// Builds the matcher's score pyramid for the current map when it has none yet.
  void ensureMatcher();
  std::vector<GlobalCandidate> recovery_seeds_;  ///< a lost filter's last search around where it got lost
  double next_recovery_search_ = -1e300;          ///< scan stamp of its next search
  GlobalMatcher matcher_;
  bool matcher_ready_ = false;   ///< matcher_ has the current map (map())
  bool seed_pending_ = false;    ///< a global start waits for its first scan
  std::vector<GlobalCandidate> seeds_;
  double seed_seconds_ = 0.0;
};

}  // namespace mbot_localization

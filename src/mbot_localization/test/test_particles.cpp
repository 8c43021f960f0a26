// Particles: log-weight normalisation with extreme values, ESS, pose estimate of the dominant
// cluster, low-variance resampling (keeps N, unbiased), free-space sampling, and the particle
// filter (tracking, global localization, kidnapped-robot recovery) in a synthetic room.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "mbot_localization/free_space_sampler.h"
#include "mbot_localization/particle.h"
#include "mbot_localization/particle_filter.h"
#include "mbot_localization/resampler.h"
#include "test_world.h"

using namespace mbot_localization;
using mbot_common::Pose2D;
using mbot_mapping::OccupancyGrid;

namespace {
double weightSum(const ParticleSet& ps) {
  double s = 0.0;
  for (const Particle& p : ps) s += std::exp(p.log_w);
  return s;
}
}  // namespace

TEST(LogWeights, NormaliseExtremeValues) {
  ParticleSet ps = {{0, 0, 0, -1e6}, {0, 0, 0, -1e6 + std::log(3.0)}, {0, 0, 0, -2e6}};
  const double log_sum = normalizeLogWeights(&ps);
  EXPECT_NEAR(weightSum(ps), 1.0, 1e-12);
  EXPECT_NEAR(std::exp(ps[0].log_w), 0.25, 1e-9);
  EXPECT_NEAR(std::exp(ps[1].log_w), 0.75, 1e-9);
  EXPECT_EQ(std::exp(ps[2].log_w), 0.0);
  EXPECT_NEAR(log_sum, -1e6 + std::log(4.0), 1e-6);
  for (const Particle& p : ps) EXPECT_FALSE(std::isnan(p.log_w));
  // Huge positive values do not overflow.
  ps = {{0, 0, 0, 1e300}, {0, 0, 0, 1e300}};
  normalizeLogWeights(&ps);
  EXPECT_NEAR(std::exp(ps[0].log_w), 0.5, 1e-12);
}

TEST(LogWeights, NonFiniteValues) {
  const double inf = std::numeric_limits<double>::infinity();
  ParticleSet ps = {{0, 0, 0, std::nan("")}, {0, 0, 0, -inf}, {0, 0, 0, -5.0}, {0, 0, 0, -5.0}};
  normalizeLogWeights(&ps);
  EXPECT_EQ(std::exp(ps[0].log_w), 0.0);
  EXPECT_EQ(std::exp(ps[1].log_w), 0.0);
  EXPECT_NEAR(std::exp(ps[2].log_w), 0.5, 1e-12);
  // Nothing finite: uniform.
  ps = {{0, 0, 0, -inf}, {0, 0, 0, std::nan("")}};
  normalizeLogWeights(&ps);
  EXPECT_NEAR(std::exp(ps[0].log_w), 0.5, 1e-12);
  EXPECT_NEAR(std::exp(ps[1].log_w), 0.5, 1e-12);
  ParticleSet empty;
  EXPECT_EQ(normalizeLogWeights(&empty), -inf);
}

TEST(LogWeights, EffectiveSampleSize) {
  ParticleSet ps(100, Particle{0, 0, 0, 0.0});
  normalizeLogWeights(&ps);
  EXPECT_NEAR(effectiveSampleSize(ps), 100.0, 1e-9);
  ps[3].log_w = 1000.0;
  normalizeLogWeights(&ps);
  EXPECT_NEAR(effectiveSampleSize(ps), 1.0, 1e-9);
}

TEST(PoseEstimate, DominantClusterNotOverallMean) {
  ParticleSet ps;
  std::mt19937 rng(1);
  std::normal_distribution<double> n(0.0, 0.03);
  for (int i = 0; i < 700; ++i) ps.push_back({1.0 + n(rng), 2.0 + n(rng), 0.5 + n(rng), 0.0});
  for (int i = 0; i < 300; ++i) ps.push_back({-3.0 + n(rng), 0.0 + n(rng), -2.0 + n(rng), 0.0});
  normalizeLogWeights(&ps);
  const PoseEstimate e = estimatePose(ps);
  EXPECT_EQ(e.clusters, 2u);
  EXPECT_EQ(e.cluster_size, 700u);
  EXPECT_NEAR(e.cluster_weight, 0.7, 1e-9);
  EXPECT_NEAR(e.pose.x, 1.0, 0.01);
  EXPECT_NEAR(e.pose.y, 2.0, 0.01);
  EXPECT_NEAR(e.pose.theta, 0.5, 0.01);
  EXPECT_NEAR(e.stdX(), 0.03, 0.005);
  EXPECT_NEAR(e.stdTheta(), 0.03, 0.005);
  // Weights decide, not counts: make the small cluster 10x heavier.
  for (size_t i = 700; i < ps.size(); ++i) ps[i].log_w += std::log(10.0);
  const PoseEstimate e2 = estimatePose(ps);
  EXPECT_EQ(e2.cluster_size, 300u);
  EXPECT_NEAR(e2.pose.x, -3.0, 0.01);
  EXPECT_NEAR(e2.pose.theta, -2.0, 0.01);
}

TEST(PoseEstimate, HeadingMeanAcrossPi) {
  ParticleSet ps = {{0, 0, M_PI - 0.1, 0.0}, {0, 0, -M_PI + 0.1, 0.0}};
  const PoseEstimate e = estimatePose(ps);
  EXPECT_NEAR(std::fabs(e.pose.theta), M_PI, 1e-9);
  EXPECT_NEAR(e.stdTheta(), 0.1, 1e-9);
}

TEST(LowVarianceResampler, KeepsCountAndIsUnbiased) {
  std::mt19937 rng(11);
  const int n = 50;
  ParticleSet ps(n);
  std::uniform_real_distribution<double> u(-8.0, 0.0);
  for (int i = 0; i < n; ++i) ps[i] = {static_cast<double>(i), 0, 0, u(rng)};
  normalizeLogWeights(&ps);
  LowVarianceResampler r;
  const int runs = 4000;
  std::vector<double> copies(n, 0.0);
  for (int k = 0; k < runs; ++k) {
    const ParticleSet out = r.resample(ps, rng);
    ASSERT_EQ(out.size(), static_cast<size_t>(n));
    for (const Particle& p : out) {
      copies[static_cast<int>(p.x)] += 1.0;
      ASSERT_NEAR(p.log_w, -std::log(double(n)), 1e-12);
    }
  }
  for (int i = 0; i < n; ++i) {
    // Systematic resampling: each count is floor or ceil of N w_i, so its mean over the runs is
    // N w_i with a standard error below 0.5 / sqrt(runs) = 0.008.
    EXPECT_NEAR(copies[i] / runs, n * std::exp(ps[i].log_w), 0.04) << i;
  }
  // Other output sizes, unnormalised input.
  ParticleSet un = {{0, 0, 0, 100.0}, {1, 0, 0, 100.0 + std::log(3.0)}};
  const ParticleSet out = r.resample(un, rng, 1000);
  ASSERT_EQ(out.size(), 1000u);
  int ones = 0;
  for (const Particle& p : out) ones += p.x == 1.0;
  EXPECT_NEAR(ones, 750, 1);
  EXPECT_TRUE(r.resample(ParticleSet(), rng).empty());
}

TEST(FreeSpaceSampler, OnlyKnownFreeCells) {
  // Left block free (40 x 20 cells), a right block free (10 x 20), the rest unknown or occupied.
  OccupancyGrid g(100, 40, 0.05, -1.0, -1.0);
  for (int cy = 0; cy < 40; ++cy) {
    for (int cx = 0; cx < 100; ++cx) {
      if (cy >= 10 && cy < 30 && cx < 40) g.set(cx, cy, -30);
      if (cy >= 10 && cy < 30 && cx >= 60 && cx < 70) g.set(cx, cy, -1);
      if (cx == 50) g.set(cx, cy, 100);
    }
  }
  FreeSpaceSampler s(g);
  EXPECT_EQ(s.freeCells(), 1000u);
  std::mt19937 rng(2);
  int left = 0;
  const int n = 50000;
  for (int i = 0; i < n; ++i) {
    const Pose2D p = s.sample(rng);
    int cx, cy;
    ASSERT_TRUE(g.worldToCell(p.x, p.y, &cx, &cy));
    ASSERT_EQ(g.cellClass(cx, cy), mbot_mapping::CellClass::kFree) << p.x << "," << p.y;
    ASSERT_GE(p.theta, -M_PI);
    ASSERT_LE(p.theta, M_PI);
    left += cx < 40;
  }
  EXPECT_NEAR(static_cast<double>(left) / n, 0.8, 0.01);  // uniform over free cells
  EXPECT_TRUE(FreeSpaceSampler(OccupancyGrid(5, 5, 0.1, 0, 0)).empty());
}

namespace {
// Drives a loop in the synthetic room; odometry drifts (scaled translation and a yaw bias).
struct Drive {
  std::vector<Pose2D> truth, odom;
};
Drive loopDrive() {
  Drive d;
  Pose2D t{1.5, 1.5, 0.0}, o{0.0, 0.0, 0.0};
  for (int k = 0; k < 160; ++k) {
    const double v = 0.02, w = (k % 40 < 30) ? 0.0 : M_PI / 20;  // straight, then turn 90 deg
    const Pose2D step{v, 0.0, w};
    t = mbot_common::compose(t, step);
    o = mbot_common::compose(o, Pose2D{v * 1.04, 0.0, w * 1.03 + 0.002});
    d.truth.push_back(t);
    d.odom.push_back(o);
  }
  return d;
}
}  // namespace

TEST(ParticleFilter, TracksFromKnownStart) {
  const OccupancyGrid g = test_world::room();
  ParticleFilterOptions o;
  o.num_particles = 300;
  ParticleFilter pf(o);
  pf.setMap(g);
  const Drive d = loopDrive();
  pf.initialize(Pose2D{1.5, 1.5, 0.0}, 0.05, 0.05);
  double worst = 0.0;
  bool localized = false, lost_after = false;
  for (size_t k = 0; k < d.truth.size(); ++k) {
    pf.update(test_world::scanFrom(g, d.truth[k]), d.odom[k], d.odom[k], Pose2D());
    localized = localized || pf.status() == LocalizationStatus::kLocalized;
    lost_after = lost_after || (localized && pf.status() == LocalizationStatus::kLost);
    const Pose2D e = pf.poseFromOdom(d.odom[k]);
    worst = std::max(worst, std::hypot(e.x - d.truth[k].x, e.y - d.truth[k].y));
  }
  EXPECT_LT(worst, 0.08);
  const Pose2D e = pf.poseFromOdom(d.odom.back());
  EXPECT_NEAR(e.x, d.truth.back().x, 0.04);
  EXPECT_NEAR(e.y, d.truth.back().y, 0.04);
  EXPECT_NEAR(mbot_common::wrapAngle(e.theta - d.truth.back().theta), 0.0, 0.05);
  EXPECT_EQ(pf.status(), LocalizationStatus::kLocalized);
  EXPECT_FALSE(lost_after);  // no flicker to lost while tracking
  EXPECT_GT(pf.fitSlow(), 0.8);
  EXPECT_LE(pf.fitSlow(), 1.0);
}

TEST(ParticleFilter, GlobalLocalizationConverges) {
  const OccupancyGrid g = test_world::room();
  ParticleFilterOptions o;
  o.num_particles = 500;
  o.global_particles = 5000;
  ParticleFilter pf(o);
  pf.setMap(g);
  ASSERT_TRUE(pf.initializeGlobal());
  EXPECT_EQ(pf.particles().size(), 5000u);
  EXPECT_EQ(pf.status(), LocalizationStatus::kGlobal);
  const Drive d = loopDrive();
  for (size_t k = 0; k < d.truth.size(); ++k) pf.update(test_world::scanFrom(g, d.truth[k]), d.odom[k], d.odom[k], Pose2D());
  const Pose2D e = pf.poseFromOdom(d.odom.back());
  EXPECT_NEAR(e.x, d.truth.back().x, 0.05);
  EXPECT_NEAR(e.y, d.truth.back().y, 0.05);
  EXPECT_EQ(pf.status(), LocalizationStatus::kLocalized);
  EXPECT_EQ(pf.particles().size(), 500u);  // back to the tracking count
}

TEST(ParticleFilter, KidnappedRobotRecovers) {
  const OccupancyGrid g = test_world::room();
  ParticleFilterOptions o;
  o.num_particles = 1000;
  ParticleFilter pf(o);
  pf.setMap(g);
  const Drive d = loopDrive();
  // One lap tracked from the true start, then the robot is carried 1 m to the left (odometry
  // does not see it) and drives the same loop there: augmented MCL must inject and recover.
  pf.initialize(d.truth.front(), 0.03, 0.03);
  double stamp = 0.0;  // 10 Hz scans: the recovery waits recovery_delay of scan time
  auto scanAt = [&](const Pose2D& p) {
    mbot_common::LaserScanData sc = test_world::scanFrom(g, p);
    sc.stamp = (stamp += 0.1);
    return sc;
  };
  for (size_t k = 0; k < d.truth.size(); ++k) pf.update(scanAt(d.truth[k]), d.odom[k], d.odom[k], Pose2D());
  ASSERT_EQ(pf.status(), LocalizationStatus::kLocalized);
  const double fit_tracking = pf.fitSlow();
  size_t injected = 0;
  bool lost_seen = false;
  int updates_to_lost = -1, updates = 0;
  LocalizationStatus prev_status = pf.status();
  std::vector<LocalizationStatus> changes;
  const Pose2D carry{-1.0, -0.1, 0.0};
  Pose2D odom_end = d.odom.back();
  Pose2D truth_end;
  for (int lap = 0; lap < 3; ++lap) {
    for (size_t k = 0; k < d.truth.size(); ++k) {
      const Pose2D t{d.truth[k].x + carry.x, d.truth[k].y + carry.y, d.truth[k].theta};
      // Odometry keeps integrating from where it was (the loop's increments again).
      const Pose2D prev = k == 0 ? Pose2D() : d.odom[k - 1];
      const Pose2D cur = d.odom[k];
      const double c = std::cos(prev.theta), s = std::sin(prev.theta);
      const Pose2D step{c * (cur.x - prev.x) + s * (cur.y - prev.y), -s * (cur.x - prev.x) + c * (cur.y - prev.y),
                        mbot_common::wrapAngle(cur.theta - prev.theta)};
      odom_end = mbot_common::compose(odom_end, step);
      const UpdateResult r = pf.update(scanAt(t), odom_end, odom_end, Pose2D());
      injected += r.injected;
      if (r.updated) {
        ++updates;
        if (updates == 1) {
          EXPECT_LT(r.fit, fit_tracking - o.lost_fit_drop);  // the jump shows in the fit at once
        }
      }
      lost_seen = lost_seen || pf.status() == LocalizationStatus::kLost;
      if (lost_seen && updates_to_lost < 0) updates_to_lost = updates;
      if (pf.status() != prev_status) changes.push_back(pf.status());
      prev_status = pf.status();
      truth_end = t;
    }
  }
  EXPECT_TRUE(lost_seen);
  EXPECT_EQ(updates_to_lost, 1);  // lost at the first sensor update after the kidnapping
  // lost, then localized again (at most one relapse while the cloud settles)
  ASSERT_GE(changes.size(), 2u);
  EXPECT_EQ(changes.front(), LocalizationStatus::kLost);
  EXPECT_EQ(changes.back(), LocalizationStatus::kLocalized);
  EXPECT_LE(changes.size(), 4u);
  EXPECT_GT(injected, 0u);
  const Pose2D e = pf.poseFromOdom(odom_end);
  EXPECT_NEAR(e.x, truth_end.x, 0.05);
  EXPECT_NEAR(e.y, truth_end.y, 0.05);
  EXPECT_EQ(pf.status(), LocalizationStatus::kLocalized);
}

TEST(Kld, BoundAgainstHandComputedValues) {
  // (k - 1) / (2 eps) * (1 - 2 / (9 (k - 1)) + sqrt(2 / (9 (k - 1))) z)^3, computed by hand.
  EXPECT_DOUBLE_EQ(kldBound(0, 0.05, 2.326), 1.0);
  EXPECT_DOUBLE_EQ(kldBound(1, 0.05, 2.326), 1.0);
  EXPECT_NEAR(kldBound(2, 0.05, 2.326), 65.8404, 1e-3);
  EXPECT_NEAR(kldBound(10, 0.05, 2.326), 216.9395, 1e-3);
  EXPECT_NEAR(kldBound(100, 0.05, 2.326), 1346.4903, 1e-3);
  EXPECT_NEAR(kldBound(1000, 0.05, 2.326), 11059.0485, 1e-3);
  EXPECT_NEAR(kldBound(10, 0.1, 1.645), 84.5166, 1e-3);
}

TEST(Kld, ResampleStopsAtTheBound) {
  std::mt19937 rng(3);
  KldOptions ko;
  ko.min_particles = 10;
  ko.max_particles = 20000;
  // All weight in one bin: the bound is 1, the count min_particles.
  ParticleSet one(500, Particle{1.05, 1.05, 0.05, 0.0});
  size_t bins = 0;
  EXPECT_EQ(kldResample(one, rng, ko, &bins).size(), 10u);
  EXPECT_EQ(bins, 1u);
  // Uniform over 20 x 20 xy bins (one heading bin): k -> 400, n close to kldBound(400).
  ParticleSet grid;
  for (int i = 0; i < 20; ++i)
    for (int j = 0; j < 20; ++j)
      for (int r = 0; r < 5; ++r) grid.push_back({0.1 * i + 0.05, 0.1 * j + 0.05, 0.05, 0.0});
  const ParticleSet out = kldResample(grid, rng, ko, &bins);
  EXPECT_GE(static_cast<double>(out.size()), kldBound(bins, ko.epsilon, ko.z));
  EXPECT_LT(static_cast<double>(out.size()), kldBound(bins, ko.epsilon, ko.z) + 1.0);
  EXPECT_GT(bins, 390u);
  EXPECT_NEAR(out.front().log_w, -std::log(static_cast<double>(out.size())), 1e-12);
  // Capped at max_particles.
  ko.max_particles = 300;
  EXPECT_EQ(kldResample(grid, rng, ko).size(), 300u);
}

TEST(ParticleFilter, KldConvergedFilterShrinks) {
  const OccupancyGrid g = test_world::room();
  ParticleFilterOptions o;
  o.num_particles = 2000;
  o.kld_sampling = true;
  o.min_particles = 50;
  o.max_particles = 5000;
  ParticleFilter pf(o);
  pf.setMap(g);
  const Drive d = loopDrive();
  pf.initialize(Pose2D{1.5, 1.5, 0.0}, 0.05, 0.05);
  double worst = 0.0;
  size_t resamplings = 0;
  for (size_t k = 0; k < d.truth.size(); ++k) {
    resamplings += pf.update(test_world::scanFrom(g, d.truth[k]), d.odom[k], d.odom[k], Pose2D()).resampled;
    const Pose2D e = pf.poseFromOdom(d.odom[k]);
    worst = std::max(worst, std::hypot(e.x - d.truth[k].x, e.y - d.truth[k].y));
  }
  EXPECT_GT(resamplings, 5u);
  // A tight cloud occupies a few bins: the bound for k = 10 bins is 217.
  EXPECT_LT(pf.particles().size(), 300u);
  EXPECT_GE(pf.particles().size(), 50u);
  EXPECT_LT(worst, 0.08);
  EXPECT_EQ(pf.status(), LocalizationStatus::kLocalized);
}

TEST(ParticleFilter, KldSpreadFilterGrows) {
  const OccupancyGrid g = test_world::room();
  ParticleFilterOptions o;
  o.num_particles = 200;
  o.kld_sampling = true;
  o.min_particles = 50;
  o.max_particles = 3000;
  // A weak (tempered) sensor model keeps the posterior as spread as the prior; resample always.
  o.sensor.log_likelihood_scale = 0.002;
  o.resample_ess_fraction = 1.0;
  ParticleFilter pf(o);
  pf.setMap(g);
  const Drive d = loopDrive();
  // A cloud spread over the room (1 m std, any heading) occupies thousands of bins: the first
  // resampling grows it to max_particles.
  pf.initialize(Pose2D{1.5, 1.5, 0.0}, 1.0, M_PI);
  // The first resampling can occupy at most 200 bins (200 distinct particles): the bound for them;
  // the motion noise spreads the copies, and the next resamplings reach max_particles.
  UpdateResult r;
  size_t k = 0;
  for (; k < d.truth.size() && !r.resampled; ++k) r = pf.update(test_world::scanFrom(g, d.truth[k]), d.odom[k], d.odom[k], Pose2D());
  ASSERT_TRUE(r.resampled);
  EXPECT_GT(r.kld_bins, 150u);
  EXPECT_GT(pf.particles().size(), 1500u);
  for (int more = 0; k < d.truth.size() && more < 5; ++k) more += pf.update(test_world::scanFrom(g, d.truth[k]), d.odom[k], d.odom[k], Pose2D()).resampled;
  EXPECT_EQ(pf.particles().size(), 3000u);
}

TEST(ParticleFilter, InvalidOptionsAndMissingMap) {
  ParticleFilterOptions o;
  o.num_particles = 0;
  EXPECT_THROW(ParticleFilter pf(o), std::invalid_argument);
  o = ParticleFilterOptions();
  o.resample_ess_fraction = 1.5;
  EXPECT_THROW(ParticleFilter pf(o), std::invalid_argument);
  o = ParticleFilterOptions();
  o.alpha_slow = 0.5;
  o.alpha_fast = 0.1;
  EXPECT_THROW(ParticleFilter pf(o), std::invalid_argument);
  o = ParticleFilterOptions();
  o.lost_fit_drop = 1.5;
  EXPECT_THROW(ParticleFilter pf(o), std::invalid_argument);
  o = ParticleFilterOptions();
  o.lost_mean_fit_drop = -0.1;
  EXPECT_THROW(ParticleFilter pf(o), std::invalid_argument);
  o = ParticleFilterOptions();
  o.min_particles = 6000;  // > max_particles
  EXPECT_THROW(ParticleFilter pf(o), std::invalid_argument);
  o = ParticleFilterOptions();
  o.kld_epsilon = 0.0;
  EXPECT_THROW(ParticleFilter pf(o), std::invalid_argument);
  ParticleFilter pf{ParticleFilterOptions()};
  EXPECT_FALSE(pf.initializeGlobal());  // no map
  pf.initialize(Pose2D(), 0.1, 0.1);
  EXPECT_THROW(pf.update(mbot_common::LaserScanData(), Pose2D(), Pose2D(), Pose2D()), std::logic_error);
}

TEST(CovarianceEllipse, AxesAndAngleFromTheCovariance) {
  // Axis-aligned: std 0.2 along x, 0.1 along y.
  CovarianceEllipse e = covarianceEllipse({0.04, 0.0, 0.0, 0.0, 0.01, 0.0, 0.0, 0.0, 0.5}, 1.0);
  EXPECT_NEAR(e.semi_major, 0.2, 1e-12);
  EXPECT_NEAR(e.semi_minor, 0.1, 1e-12);
  EXPECT_NEAR(e.angle, 0.0, 1e-12);
  // The same ellipse turned by 30 degrees: R diag(0.04, 0.01) R^T.
  const double t = M_PI / 6, c = std::cos(t), s = std::sin(t);
  const double xx = 0.04 * c * c + 0.01 * s * s, yy = 0.04 * s * s + 0.01 * c * c, xy = (0.04 - 0.01) * c * s;
  e = covarianceEllipse({xx, xy, 0.0, xy, yy, 0.0, 0.0, 0.0, 0.0});
  EXPECT_NEAR(e.semi_major, kEllipse95 * 0.2, 1e-12);
  EXPECT_NEAR(e.semi_minor, kEllipse95 * 0.1, 1e-12);
  EXPECT_NEAR(e.angle, t, 1e-12);
  // 95 %: of 20000 samples of that Gaussian, 95 % +- 0.5 % fall inside.
  std::mt19937 rng(3);
  std::normal_distribution<double> n01;
  int inside = 0;
  for (int i = 0; i < 20000; ++i) {
    const double u = 0.2 * n01(rng), v = 0.1 * n01(rng);  // in the ellipse's axes
    if ((u / e.semi_major) * (u / e.semi_major) + (v / e.semi_minor) * (v / e.semi_minor) <= 1.0) ++inside;
  }
  EXPECT_NEAR(inside / 20000.0, 0.95, 0.005);
  // Degenerate input: no NaN, no negative axis.
  e = covarianceEllipse({std::numeric_limits<double>::quiet_NaN(), 0.0, 0.0, 0.0, -1.0, 0.0, 0.0, 0.0, 0.0});
  EXPECT_EQ(e.semi_major, 0.0);
  EXPECT_EQ(e.semi_minor, 0.0);
  EXPECT_TRUE(std::isfinite(e.angle));
}

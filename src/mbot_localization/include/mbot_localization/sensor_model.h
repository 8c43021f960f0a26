// Laser sensor models for MCL: the BotLab report's beam model (ray cast per beam) and a
// likelihood field (distance field, Gaussian hit + random + max-range terms). Beams are
// selected per REP 117. Core library: no ROS headers.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "mbot_common/laser_scan.h"
#include "mbot_common/pose2d.h"
#include "mbot_localization/distance_field.h"
#include "mbot_localization/particle.h"
#include "mbot_mapping/occupancy_grid.h"

namespace mbot_localization {

enum class SensorModelType { kBeam, kLikelihoodField };
bool parseSensorModelType(const std::string& s, SensorModelType* t);
const char* sensorModelTypeName(SensorModelType t);

struct SensorModelOptions {
  SensorModelType type = SensorModelType::kLikelihoodField;
  /// Use every n-th beam, >= 1; 0: from the laser (resolveSensorModelDefaults).
  int beam_stride = 0;
  /// Usable range [m], > 0; longer or +Inf beams are max-range readings; 0: from the laser.
  double max_range = 0.0;
  bool use_max_range = true;   ///< score max-range readings (else drop them)
  // Likelihood field.
  double sigma_hit = 0.0;      ///< std of the hit Gaussian [m], > 0; 0: from the map resolution
  double z_hit = 0.9;          ///< weight of the hit term, [0, 1]
  double z_rand = 0.1;         ///< weight of the uniform random term, [0, 1], z_hit + z_rand > 0
  double z_max = 0.05;         ///< weight of the max-range term, [0, 1]
  double field_max_distance = 1.0;  ///< distance field cap [m], > 0
  // Beam model (report): per-beam log score log(NormalPdf(z)) for a ray ending on the first
  // obstacle (|error| <= beam_on_tolerance), before it, or after it.
  double beam_on_tolerance = 0.05;  ///< [m], > 0
  double beam_z_on = 2.0;      ///< >= 0
  double beam_z_before = 8.0;  ///< >= beam_z_on
  double beam_z_after = 12.0;  ///< >= beam_z_on
  /// Every particle's log-likelihood is multiplied by this (tempering of correlated beams), (0, 1].
  double log_likelihood_scale = 1.0;
  /// `allow_unset`: beam_stride, max_range and sigma_hit may be 0 (still to be derived).
  bool valid(std::string* why, bool allow_unset = false) const;
  /// beam_stride, max_range or sigma_hit is 0.
  bool hasUnset() const { return beam_stride == 0 || max_range == 0.0 || sigma_hit == 0.0; }
};

/// How resolveSensorModelDefaults derives the options left at 0.
struct SensorDefaultsRule {
  double range_cap = 15.0;      ///< max_range = min(range_max, this) [m]
  double sigma_per_cell = 0.6;  ///< sigma_hit = max(this x map resolution, sigma_floor)
  double sigma_floor = 0.02;    ///< [m] about an indoor lidar's range noise (fine maps)
  /// > 0: beam_stride = max(1, round(stride_step / angle_increment)) [rad] (SLAM: 1 degree);
  /// 0: beam_stride = max(1, round(beams / target_beams)) (MCL: about target_beams beams).
  double stride_step = 0.0;
  int target_beams = 90;
};

/// Copies `requested` to `out` and fills what is 0 there: max_range from the laser's range_max
/// (capped; the cap when range_max is unusable or there is no scan), sigma_hit from
/// `map_resolution` [m] (not below the floor), beam_stride from the scan's angular step or beam count (1 without a
/// scan). Returns what was chosen, e.g. "max_range 12 m (derived), sigma_hit 0.03 m (set), ...".
std::string resolveSensorModelDefaults(const SensorModelOptions& requested, const mbot_common::LaserScanData* scan,
                                       double map_resolution, const SensorDefaultsRule& rule, SensorModelOptions* out);
/// The laser's description for those summaries: "360 beams, 1 deg steps, range 0.15 .. 12 m".
std::string describeLaser(const mbot_common::LaserScanData& scan);

/// One usable beam in the robot (base) frame at the scan's reference time.
struct PreparedBeam {
  float ox, oy;    ///< sensor origin [m]
  float ex, ey;    ///< end point (for max-range readings: at max_range) [m]
  float range;     ///< [m]
  bool max_range;  ///< no return within max_range (+Inf or beyond max_range)
};

/// What happened to the beams of a scan.
struct BeamCounts {
  size_t total = 0, used = 0, nan = 0, neg_inf = 0, out_of_range = 0, max_range = 0, strided_out = 0;
};

/// Selects beams per REP 117 (NaN and -Inf dropped; +Inf = no return = max-range reading; a finite
/// range outside [range_min, range_max] dropped; a valid range beyond max_range = max-range
/// reading), keeps every `beam_stride`-th beam and expresses each in the base frame at the scan's
/// reference time: `base_at_start` / `base_at_end` are the odometry poses at the first and last
/// beam (per-beam de-skew; the reference is base_at_start), `base_to_laser` the mounting pose.
std::vector<PreparedBeam> prepareScan(const mbot_common::LaserScanData& scan, const mbot_common::Pose2D& base_at_start,
                                      const mbot_common::Pose2D& base_at_end, const mbot_common::Pose2D& base_to_laser,
                                      const SensorModelOptions& opts, BeamCounts* counts = nullptr);

class SensorModel {
 public:
  /// Throws std::invalid_argument when the options are invalid. Values left at 0 take those of
  /// a nominal laser (15 m, sigma_hit 0.03 m, every beam); ParticleFilter derives them from the
  /// real one instead.
  explicit SensorModel(const SensorModelOptions& opts = SensorModelOptions());
  const SensorModelOptions& options() const { return opts_; }
  /// Sets the map (copied) and rebuilds the distance field when the likelihood field is used
  /// (`rebuild_field` false keeps the previous field: SLAM refreshes it only every few scans).
  void setMap(const mbot_mapping::OccupancyGrid& grid, bool rebuild_field = true);
  bool hasMap() const { return have_map_; }
  const mbot_mapping::OccupancyGrid& map() const { return grid_; }
  /// Log-likelihood of the beams seen from one robot pose (already multiplied by
  /// log_likelihood_scale). Requires a map.
  double logLikelihood(const std::vector<PreparedBeam>& beams, const mbot_common::Pose2D& pose) const;
  /// Adds logLikelihood to every particle's log_w. Returns the mean per-beam likelihood over the
  /// particles (geometric mean per beam, averaged over particles) for augmented MCL.
  double weigh(const std::vector<PreparedBeam>& beams, ParticleSet* particles) const;
  /// Beam model: distance [m] along the ray from (x, y) with heading (c, s) to the first occupied
  /// cell, or `limit` when there is none within it.
  double castRay(double x, double y, double c, double s, double limit) const;
  /// Smallest and largest finite per-beam log-likelihood the model can give (before
  /// log_likelihood_scale): likelihood field from the far-from-obstacle value to a hit on an
  /// obstacle, beam model from max(z_before, z_after) to z_on. Scales the filter's fit measure.
  void perBeamLogRange(double* lo, double* hi) const;

 private:
  /// A beam for ray casting: origin and unit direction in the robot frame.
  struct RayBeam {
    float ox, oy, ux, uy, range;
    bool max_range;
  };
  void prepareRays(const std::vector<PreparedBeam>& beams) const;
  /// Beam-model log-likelihood (unscaled) of `count` (1..kGroup) poses, cast together.
  static constexpr int kGroup = 8;
  void beamLogGroup(const mbot_common::Pose2D* poses, int count, double* out) const;
  double beamScore(const RayBeam& b, float hit, float inv, float tol, float max_cells) const;
  /// Cast in cell units from (gx0, gy0) along (c, s), sphere tracing by the cell clearance and an
  /// exact cell walk near obstacles: the distance [cells] at which the ray enters the first
  /// occupied cell, or a negative value when there is none within `limit` [cells] (or the ray
  /// leaves the map first).
  float castCells(float gx0, float gy0, float c, float s, float limit) const;
  void ensureRayTable() const;
  double fieldLog(const std::vector<PreparedBeam>& beams, const mbot_common::Pose2D& pose) const;

  SensorModelOptions opts_;
  bool have_map_ = false;
  mbot_mapping::OccupancyGrid grid_;
  ObstacleDistanceField field_;
  std::vector<float> hit_log_;  ///< likelihood-field log p per distance step (lookup table)
  double hit_step_ = 0.0;
  std::vector<float> cell_log_;  ///< likelihood-field log p of a beam ending in each cell
  float outside_log_ = 0.0f;     ///< ... ending outside the map
  double field_origin_x_ = 0.0, field_origin_y_ = 0.0;  ///< grid origin the field was built for
  void buildCellLog();
  double log_max_ = 0.0;        ///< log p of a max-range reading (likelihood field)
  double beam_on_ = 0.0, beam_before_ = 0.0, beam_after_ = 0.0;
  // Beam model ray casting (built lazily on the first cast after a map change): per cell its
  // clearance in cells (distance from the cell square to the nearest occupied cell square), -1
  // when the cell is occupied, -3 on the border outside the map; and the beams of the current
  // weigh() as rays.
  mutable std::vector<float> ray_step_;
  mutable bool ray_table_ok_ = false;
  mutable std::vector<RayBeam> rays_;
};

}  // namespace mbot_localization

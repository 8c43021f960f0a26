// SLAM as in the BotLab report: localize with the particle filter against the map being built
// and insert each scan at the estimated pose; optionally refine each estimate by scan-to-map
// matching before inserting. Modes: mapping only (poses given), localization only (map given),
// full SLAM. Core library: no ROS headers.
#pragma once

#include <string>

#include "mbot_localization/particle_filter.h"
#include "mbot_mapping/mapper.h"

namespace mbot_localization {

enum class SlamMode { kMappingOnly, kLocalizationOnly, kFull };
bool parseSlamMode(const std::string& s, SlamMode* m);
const char* slamModeName(SlamMode m);

struct SlamOptions {
  SlamMode mode = SlamMode::kFull;
  ParticleFilterOptions filter;
  mbot_mapping::MapperOptions mapper;
  bool refine = true;             ///< scan-to-map refinement of each estimate (false: the report's design)
  int refine_iterations = 40;     ///< hill-climbing steps, >= 1
  double refine_step_xy = 0.02;   ///< initial step [m], > 0
  double refine_step_theta = 0.01;  ///< initial step [rad], > 0
  double refine_min_step_xy = 0.001;  ///< stop below this step [m], > 0
  int field_update_interval = 1;  ///< rebuild the likelihood field every n map updates, >= 1
  bool valid(std::string* why) const;
};

/// SLAM's defaults: the filter with 100 particles, the likelihood field on every beam (a
/// strided scan let the young map slip along corridors in the maze bag), no random injection
/// (there is no map to inject into yet); the mapper's defaults otherwise.
SlamOptions defaultSlamOptions();

/// What one scan did.
struct SlamStep {
  bool localized_update = false;  ///< the filter's sensor model ran
  bool inserted = false;          ///< the scan went into the map
  Pose2D pose;                    ///< robot pose at the scan's first beam (map frame)
};

class Slam {
 public:
  /// Throws std::invalid_argument when the options are invalid.
  explicit Slam(const SlamOptions& opts);
  const SlamOptions& options() const { return opts_; }
  /// Localization-only mode: the fixed map; the filter starts at `start`.
  void setMap(const mbot_mapping::OccupancyGrid& grid);
  /// One scan. Full / localization: `odom_*` drive the filter. Mapping only: `given_start` /
  /// `given_end` (robot poses in the map frame at the first and last beam) must be non-null.
  SlamStep addScan(const mbot_mapping::LaserScanData& scan, const Pose2D& odom_start, const Pose2D& odom_end,
                   const Pose2D& base_to_laser, const Pose2D* given_start = nullptr, const Pose2D* given_end = nullptr);
  const mbot_mapping::OccupancyGrid& grid() const { return mapper_.grid(); }
  const mbot_mapping::OccupancyGrid& localizationMap() const { return fixed_map_; }
  const ParticleFilter& filter() const { return filter_; }
  /// map -> odom after the last scan (identity in mapping-only mode).
  Pose2D mapToOdom() const;
  size_t scans() const { return scans_; }
  size_t inserted() const { return inserted_; }
  /// Clears map and filter (e.g. time jump).
  void reset();

 private:
  SlamOptions opts_;
  mbot_mapping::Mapper mapper_;
  ParticleFilter filter_;
  mbot_mapping::OccupancyGrid fixed_map_;
  bool have_fixed_map_ = false;
  bool started_ = false;
  size_t scans_ = 0, inserted_ = 0, map_updates_ = 0;
  Pose2D last_map_to_odom_;
};

}  // namespace mbot_localization

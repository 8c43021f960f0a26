#include "mbot_localization/slam.h"

#include <cmath>
#include <stdexcept>

namespace mbot_localization {

using mbot_mapping::compose;

bool parseSlamMode(const std::string& s, SlamMode* m) {
  if (s == "mapping" || s == "mapping_only") {
    *m = SlamMode::kMappingOnly;
  } else if (s == "localization" || s == "localization_only") {
    *m = SlamMode::kLocalizationOnly;
  } else if (s == "full" || s == "slam") {
    *m = SlamMode::kFull;
  } else {
    return false;
  }
  return true;
}

const char* slamModeName(SlamMode m) {
  return m == SlamMode::kMappingOnly ? "mapping_only" : (m == SlamMode::kLocalizationOnly ? "localization_only" : "full");
}

SlamOptions defaultSlamOptions() {
  SlamOptions o;
  o.filter.num_particles = 100;
  o.filter.global_particles = 100;
  o.filter.alpha_slow = 0.0;
  o.filter.sensor.type = SensorModelType::kLikelihoodField;
  o.filter.sensor.beam_stride = 1;
  return o;
}

bool SlamOptions::valid(std::string* why) const {
  if (refine_iterations < 1) {
    *why = "refine_iterations must be >= 1";
    return false;
  }
  if (!(refine_step_xy > 0.0) || !(refine_step_theta > 0.0) || !(refine_min_step_xy > 0.0)) {
    *why = "refine_step_xy, refine_step_theta and refine_min_step_xy must be > 0";
    return false;
  }
  if (field_update_interval < 1) {
    *why = "field_update_interval must be >= 1";
    return false;
  }
  return filter.valid(why) && mapper.valid(why);
}

namespace {
const SlamOptions& checked(const SlamOptions& o) {
  std::string why;
  if (!o.valid(&why)) throw std::invalid_argument(why);
  return o;
}
// The relative motion a -> b applied to p.
Pose2D carry(const Pose2D& p, const Pose2D& a, const Pose2D& b) {
  const double c = std::cos(a.theta), s = std::sin(a.theta);
  const double dx = b.x - a.x, dy = b.y - a.y;
  return compose(p, Pose2D{c * dx + s * dy, -s * dx + c * dy, mbot_mapping::wrapAngle(b.theta - a.theta)});
}
}  // namespace

Slam::Slam(const SlamOptions& opts) : opts_(checked(opts)), mapper_(opts.mapper), filter_(opts.filter) {}

void Slam::setMap(const mbot_mapping::OccupancyGrid& grid) {
  fixed_map_ = grid;
  have_fixed_map_ = true;
  filter_.setMap(grid);
}

void Slam::reset() {
  mapper_ = mbot_mapping::Mapper(opts_.mapper);
  filter_.reset();
  if (have_fixed_map_) filter_.setMap(fixed_map_);
  started_ = false;
  scans_ = inserted_ = map_updates_ = 0;
  last_map_to_odom_ = Pose2D();
}

Pose2D Slam::mapToOdom() const { return last_map_to_odom_; }

SlamStep Slam::addScan(const mbot_mapping::LaserScanData& scan, const Pose2D& odom_start, const Pose2D& odom_end,
                       const Pose2D& base_to_laser, const Pose2D* given_start, const Pose2D* given_end) {
  SlamStep step;
  ++scans_;
  if (opts_.mode == SlamMode::kMappingOnly) {
    if (!given_start || !given_end) throw std::invalid_argument("mapping-only SLAM needs the given poses");
    mapper_.addScan(scan, *given_start, *given_end, base_to_laser);
    ++inserted_;
    step.inserted = true;
    step.pose = *given_start;
    return step;
  }
  if (opts_.mode == SlamMode::kLocalizationOnly && !have_fixed_map_) throw std::logic_error("localization-only SLAM needs a map");
  if (!started_) {
    // The map frame starts at the first odometry pose (full SLAM) or at the given start.
    const Pose2D start = given_start ? *given_start : odom_start;
    filter_.initialize(start, 0.0, 0.0);
    started_ = true;
    if (opts_.mode == SlamMode::kFull) {
      mapper_.addScan(scan, start, carry(start, odom_start, odom_end), base_to_laser);
      ++inserted_;
      filter_.updateTrackingMap(mapper_.grid(), true);
      step.inserted = true;
      filter_.update(scan, odom_start, odom_end, base_to_laser);  // consumes the init
      step.pose = start;
      last_map_to_odom_ = filter_.mapToOdom();
      return step;
    }
  }
  const UpdateResult r = filter_.update(scan, odom_start, odom_end, base_to_laser);
  step.localized_update = r.updated;
  if (r.updated && opts_.refine) {
    filter_.refineEstimate(opts_.refine_iterations, opts_.refine_step_xy, opts_.refine_step_theta, opts_.refine_min_step_xy);
  }
  last_map_to_odom_ = filter_.mapToOdom();
  step.pose = filter_.poseFromOdom(odom_start);
  if (opts_.mode == SlamMode::kFull && r.updated) {
    mapper_.addScan(scan, step.pose, carry(step.pose, odom_start, odom_end), base_to_laser);
    ++inserted_;
    ++map_updates_;
    filter_.updateTrackingMap(mapper_.grid(), map_updates_ % static_cast<size_t>(opts_.field_update_interval) == 0);
    step.inserted = true;
  }
  return step;
}

}  // namespace mbot_localization

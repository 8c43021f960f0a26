#include "mbot_sim/lidar_model.h"

#include <cmath>
#include <limits>
#include <sstream>

namespace mbot_sim {
using mbot_common::Pose2D;

bool LidarOptions::valid(std::string* why) const {
  std::ostringstream msg;
  if (!(beams >= 4 && beams <= 100000)) {
    msg << "beams must be in [4, 100000], got " << beams;
  } else if (!(rate > 0.0 && rate <= 100.0)) {
    msg << "rate must be in (0, 100] Hz, got " << rate;
  } else if (!(range_min >= 0.0 && range_max > range_min && range_max <= 1000.0)) {
    msg << "need 0 <= range_min < range_max <= 1000 m, got " << range_min << ", " << range_max;
  } else if (!(range_noise >= 0.0 && range_noise <= 1.0)) {
    msg << "range_noise must be in [0, 1] m, got " << range_noise;
  } else if (!(dropout_probability >= 0.0 && dropout_probability <= 1.0)) {
    msg << "dropout_probability must be in [0, 1], got " << dropout_probability;
  } else if (!(std::isfinite(mount.x) && std::isfinite(mount.y) && std::isfinite(mount.theta))) {
    msg << "the mount pose must be finite";
  } else {
    return true;
  }
  if (why) *why = msg.str();
  return false;
}

double LidarOptions::angleIncrement() const { return 2.0 * M_PI / beams; }
double LidarOptions::timeIncrement() const { return 1.0 / (rate * beams); }

LidarModel::LidarModel(const LidarOptions& opts, unsigned noise_seed, unsigned dropout_seed)
    : opts_(opts), noise_rng_(noise_seed), dropout_rng_(dropout_seed) {}

double LidarModel::trueRange(const GridWorld& world, const Pose2D& robot, int k,
                             const std::vector<OrientedRect>* obstacles) const {
  const Pose2D laser = mbot_common::compose(robot, opts_.mount);
  const double angle = laser.theta + beamAngle(k);
  const double dx = std::cos(angle), dy = std::sin(angle);
  double r = world.castRayDir(laser.x, laser.y, dx, dy, opts_.range_max);
  if (obstacles != nullptr && !obstacles->empty()) {
    for (const OrientedRect& o : *obstacles) {
      const double d = rayRectDistance(o, laser.x, laser.y, dx, dy);
      if (d < r && d <= opts_.range_max) r = d;
    }
  }
  return r;
}

float LidarModel::measure(const GridWorld& world, const Pose2D& robot, int k, const std::vector<OrientedRect>* obstacles) {
  constexpr float kInf = std::numeric_limits<float>::infinity();
  // Both draws happen for every beam so each stream stays aligned with the beam index.
  const double u = uniform_(dropout_rng_);
  const double n = normal_(noise_rng_);
  const double r = trueRange(world, robot, k, obstacles);
  if (u < opts_.dropout_probability || !std::isfinite(r)) return kInf;
  const double m = r + opts_.range_noise * n;
  if (m > opts_.range_max) return kInf;
  if (m < opts_.range_min) return -kInf;
  return static_cast<float>(m);
}

LidarScan LidarModel::makeScan(double stamp) const {
  LidarScan s;
  s.stamp = stamp;
  s.time_increment = opts_.timeIncrement();
  s.scan_time = 1.0 / opts_.rate;
  s.angle_min = -M_PI;
  s.angle_increment = opts_.angleIncrement();
  s.range_min = opts_.range_min;
  s.range_max = opts_.range_max;
  s.ranges.reserve(opts_.beams);
  s.beam_poses.reserve(opts_.beams);
  return s;
}

}  // namespace mbot_sim

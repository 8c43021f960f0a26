// Time per filter update against particle count for both sensor models, ours and MRPT's
// CMonteCarloLocalization2D side by side on the same map, scans, odometry and particle count
// (bags/maze_turns.bag and its world map by default). Prints a table. Not a test.
// Usage: bench_mcl BAG MAP [particle-updates budget per configuration, default 600000]
#include <mrpt/bayes/CParticleFilter.h>
#include <mrpt/maps/COccupancyGridMap2D.h>
#include <mrpt/obs/CActionCollection.h>
#include <mrpt/obs/CActionRobotMovement2D.h>
#include <mrpt/obs/CObservation2DRangeScan.h>
#include <mrpt/obs/CSensoryFrame.h>
#include <mrpt/poses/CPose2D.h>
#include <mrpt/slam/CMonteCarloLocalization2D.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "mbot_common/pose2d.h"
#include "mbot_common/ros/bag_reader.h"
#include "mbot_localization/particle_filter.h"
#include "mbot_mapping/map_io.h"

using namespace mbot_localization;
using mbot_common::Pose2D;
using Clock = std::chrono::steady_clock;

namespace {

struct Result {
  double ms_per_update = 0.0;
  double rms = 0.0;
  size_t updates = 0, scans = 0;
};

struct Step {
  const mbot_common::LaserScanData* scan;
  Pose2D o0, o1, truth;
};

mrpt::maps::COccupancyGridMap2D::Ptr toMrpt(const mbot_mapping::OccupancyGrid& g) {
  auto m = std::make_shared<mrpt::maps::COccupancyGridMap2D>();
  const double r = g.resolution();
  m->setSize(static_cast<float>(g.originX()), static_cast<float>(g.originX() + g.width() * r),
             static_cast<float>(g.originY()), static_cast<float>(g.originY() + g.height() * r), static_cast<float>(r), 0.5f);
  for (int cy = 0; cy < g.height(); ++cy) {
    for (int cx = 0; cx < g.width(); ++cx) {
      const auto c = g.cellClass(cx, cy);
      // MRPT cells hold the probability of being free.
      const float v = c == mbot_mapping::CellClass::kOccupied ? 0.0f : (c == mbot_mapping::CellClass::kFree ? 1.0f : 0.5f);
      m->setCell(m->x2idx(g.cellCentreX(cx)), m->y2idx(g.cellCentreY(cy)), v);
    }
  }
  return m;
}

void toMrptScan(const mbot_common::LaserScanData& s, const Pose2D& b2l, double max_range,
                mrpt::obs::CObservation2DRangeScan* obs) {
  const size_t n = s.ranges.size();
  obs->resizeScan(n);
  obs->aperture = static_cast<float>(s.angle_increment * static_cast<double>(n - 1));
  obs->rightToLeft = true;
  obs->maxRange = static_cast<float>(max_range);
  const double centre = s.angle_min + 0.5 * s.angle_increment * static_cast<double>(n - 1);
  obs->sensorPose = mrpt::poses::CPose3D(b2l.x, b2l.y, 0.0, b2l.theta + centre, 0.0, 0.0);
  for (size_t i = 0; i < n; ++i) {
    const float r = s.ranges[i];
    const bool ok = std::isfinite(r) && r >= s.range_min && r <= std::min<double>(s.range_max, max_range);
    obs->setScanRange(i, ok ? r : static_cast<float>(max_range));
    obs->setScanRangeValidity(i, ok);
  }
}

double err(const Pose2D& a, const Pose2D& b) { return std::hypot(a.x - b.x, a.y - b.y); }

Result runOurs(const std::vector<Step>& steps, size_t max_updates, const mbot_mapping::OccupancyGrid& map,
               const Pose2D& b2l, SensorModelType type, int n) {
  ParticleFilterOptions o;
  o.num_particles = n;
  o.global_particles = n;
  o.sensor.type = type;
  o.sensor.beam_stride = type == SensorModelType::kBeam ? 10 : 4;
  ParticleFilter pf(o);
  pf.setMap(map);
  pf.initialize(steps.front().truth, 0.02, 0.02);
  Result r;
  double t = 0.0, s2 = 0.0;
  for (const Step& s : steps) {
    const auto a = Clock::now();
    const UpdateResult u = pf.update(*s.scan, s.o0, s.o1, b2l);
    const double dt = std::chrono::duration<double>(Clock::now() - a).count();
    if (u.updated) {
      t += dt;
      ++r.updates;
    }
    const double e = err(pf.poseFromOdom(s.o0), s.truth);
    s2 += e * e;
    ++r.scans;
    if (r.updates >= max_updates) break;
  }
  r.ms_per_update = r.updates ? 1000.0 * t / r.updates : 0.0;
  r.rms = std::sqrt(s2 / std::max<size_t>(r.scans, 1));
  return r;
}

Result runMrpt(const std::vector<Step>& steps, size_t max_updates, const mrpt::maps::COccupancyGridMap2D::Ptr& grid,
               const Pose2D& b2l, SensorModelType type, int n) {
  auto& lo = grid->likelihoodOptions;
  if (type == SensorModelType::kBeam) {
    lo.likelihoodMethod = mrpt::maps::COccupancyGridMap2D::lmRayTracing;
    lo.rayTracing_decimation = 10;
    lo.rayTracing_stdHit = 0.1f;
    lo.rayTracing_useDistanceFilter = false;
  } else {
    lo.likelihoodMethod = mrpt::maps::COccupancyGridMap2D::lmLikelihoodField_Thrun;
    lo.LF_decimation = 4;
    lo.LF_stdHit = 0.05f;
    lo.LF_zHit = 0.9f;
    lo.LF_zRandom = 0.1f;
    lo.LF_maxRange = 5.5f;
    lo.LF_maxCorrsDistance = 1.0f;
  }
  mrpt::slam::CMonteCarloLocalization2D mcl(n);
  mcl.options.metricMap = grid;
  const Pose2D& s0 = steps.front().truth;
  mcl.resetDeterministic(mrpt::math::TPose2D(s0.x, s0.y, s0.theta), n);
  mrpt::bayes::CParticleFilter pf;
  pf.m_options.PF_algorithm = mrpt::bayes::CParticleFilter::pfStandardProposal;
  pf.m_options.resamplingMethod = mrpt::bayes::CParticleFilter::prSystematic;
  pf.m_options.adaptiveSampleSize = false;
  pf.m_options.BETA = 0.5;
  mrpt::obs::CActionRobotMovement2D::TMotionModelOptions mm;
  mm.modelSelection = mrpt::obs::CActionRobotMovement2D::mmThrun;
  mm.thrunModel.alfa1_rot_rot = 0.002f;
  mm.thrunModel.alfa3_trans_trans = 0.025f;
  mm.thrunModel.alfa2_rot_trans = 0.0f;
  mm.thrunModel.alfa4_trans_rot = 0.0f;
  mm.thrunModel.additional_std_XY = 0.001f;
  mm.thrunModel.additional_std_phi = 0.002f;
  Result r;
  double t = 0.0, s2 = 0.0;
  Pose2D last = steps.front().o0;
  bool first = true;
  // estimate * odom^-1 at the last update
  Pose2D map_to_odom = mbot_common::compose(s0, mbot_common::inverse(steps.front().o0));
  for (const Step& s : steps) {
    const double d = std::hypot(s.o0.x - last.x, s.o0.y - last.y);
    const double rot = std::fabs(mbot_common::wrapAngle(s.o0.theta - last.theta));
    if (first || d >= 0.0025 || rot >= 0.02) {
      mrpt::obs::CActionCollection acts;
      mrpt::obs::CActionRobotMovement2D act;
      act.computeFromOdometry(mrpt::poses::CPose2D(s.o0.x, s.o0.y, s.o0.theta) - mrpt::poses::CPose2D(last.x, last.y, last.theta), mm);
      acts.insert(act);
      mrpt::obs::CSensoryFrame sf;
      auto obs = std::make_shared<mrpt::obs::CObservation2DRangeScan>();
      toMrptScan(*s.scan, b2l, 5.5, obs.get());
      sf.insert(obs);
      const auto a = Clock::now();
      pf.executeOn(mcl, &acts, &sf);
      t += std::chrono::duration<double>(Clock::now() - a).count();
      ++r.updates;
      mrpt::poses::CPose2D mean;
      mcl.getMean(mean);
      map_to_odom = mbot_common::compose(Pose2D{mean.x(), mean.y(), mean.phi()}, mbot_common::inverse(s.o0));
      last = s.o0;
      first = false;
    }
    const Pose2D est = mbot_common::compose(map_to_odom, s.o0);
    const double e = err(est, s.truth);
    s2 += e * e;
    ++r.scans;
    if (r.updates >= max_updates) break;
  }
  r.ms_per_update = r.updates ? 1000.0 * t / r.updates : 0.0;
  r.rms = std::sqrt(s2 / std::max<size_t>(r.scans, 1));
  return r;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: bench_mcl BAG MAP [particle-updates budget, default 600000]\n");
    return 1;
  }
  try {
    const double budget = argc > 3 ? std::stod(argv[3]) : 600000.0;
    mbot_common::BagReadOptions bo;
    bo.bag = argv[1];
    bo.gt_topic = "/ground_truth/odom";
    const mbot_common::BagData data = mbot_common::readBag(bo);
    const mbot_mapping::OccupancyGrid map = mbot_mapping::loadAnyMap(argv[2]);
    const auto grid = toMrpt(map);
    std::vector<Step> steps;
    for (const auto& s : data.scans) {
      Step st{&s, {}, {}, {}};
      if (data.odom.at(s.stamp, &st.o0, 0.05) && data.odom.at(s.endTime(), &st.o1, 0.05) && data.truth.at(s.stamp, &st.truth, 0.05))
        steps.push_back(st);
    }
    std::printf("bench_mcl: %s (%zu scans, %zu beams), map %s %d x %d at %.3f m; likelihood field every 4th beam, beam model every 10th\n",
                argv[1], steps.size(), data.scans.front().ranges.size(), argv[2], map.width(), map.height(), map.resolution());
    std::printf("%-10s %9s %8s %12s %12s %8s %11s %11s\n", "model", "particles", "updates", "ours ms/upd", "MRPT ms/upd",
                "speedup", "ours RMS m", "MRPT RMS m");
    for (SensorModelType type : {SensorModelType::kLikelihoodField, SensorModelType::kBeam}) {
      for (int n : {100, 300, 1000, 3000, 6000, 10000}) {
        const size_t max_updates = std::max<size_t>(30, static_cast<size_t>(budget / n / (type == SensorModelType::kBeam ? 4 : 1)));
        const Result ours = runOurs(steps, max_updates, map, data.base_to_laser, type, n);
        const Result mrpt = runMrpt(steps, max_updates, grid, data.base_to_laser, type, n);
        std::printf("%-10s %9d %8zu %12.3f %12.3f %7.1fx %11.4f %11.4f\n", sensorModelTypeName(type), n, ours.updates,
                    ours.ms_per_update, mrpt.ms_per_update, ours.ms_per_update > 0 ? mrpt.ms_per_update / ours.ms_per_update : 0.0,
                    ours.rms, mrpt.rms);
        std::fflush(stdout);
      }
    }
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_mcl: error: %s\n", e.what());
    return 1;
  }
}

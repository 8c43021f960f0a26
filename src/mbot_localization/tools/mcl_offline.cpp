// mcl_offline --bag B.bag --map M.yaml --particles N (--init X Y THETA | --global) --out-poses P.txt
//             [--model beam|likelihood] [--params F.yaml] [--scan-topic /scan] [--odom-topic /odom]
//             [--seed S] [--kidnap T X Y A] [--status-log F.txt] [--start S] [--duration D]
//             [--reference R.txt] [--wrong-error 0.5]
// Runs the particle filter over a bag as fast as the CPU allows (no roscore) and writes the
// pose "stamp x y theta" at every scan (map frame, at the scan's first beam).
// --kidnap T X Y A composes every odometry pose later than T seconds after the first scan with the
// offset (X, Y, A) in the odom frame (the odometry jumps, the robot does not: a kidnapping).
// --start / --duration run the filter on the scans from S seconds after the first scan, for D
// seconds (0: to the end). --reference judges the run against a pose file in the same map frame
// (ground truth, or the trajectory slam_offline optimised on the same bag): time to the first
// localized pose, localized poses farther than --wrong-error from it, error percentiles from
// the first localized pose on, status changes.
// --status-log writes "stamp status mean_likelihood w_slow w_fast particles fit fit_slow fit_fast" per sensor update.
#include <chrono>
#include <cmath>
#include <cstdio>

#include "../src/filter_params.h"
#include "../src/mcl_node_options.h"
#include "mbot_common/pose2d.h"
#include "mbot_common/tool_args.h"
#include "mbot_localization/particle_filter.h"
#include "mbot_localization/trajectory_eval.h"
#include "mbot_mapping/map_io.h"
#include "offline_run.h"

using namespace mbot_localization;
using mbot_common::Pose2D;

namespace {
const char* const kUsage =
    "usage: mcl_offline --bag B.bag --map M.yaml --particles N (--init X Y THETA | --global)\n"
    "       --out-poses P.txt [--model beam|likelihood] [--params F.yaml] [--scan-topic /scan]\n"
    "       [--odom-topic /odom] [--seed S] [--init-std-xy 0.05] [--init-std-theta 0.05]\n"
    "       [--kidnap T X Y A] [--status-log F.txt] [--start S] [--duration D]\n"
    "       [--reference R.txt] [--wrong-error 0.5]\n";
}  // namespace

int main(int argc, char** argv) {
  try {
    mbot_common::ToolArgs a(argc, argv);
    int exit_code = 0;
    if (usageRequested(argc, a, kUsage, &exit_code)) return exit_code;
    const OfflineRunArgs run = takeOfflineRunArgs(a);
    const mbot_common::BagReadOptions& bo = run.bag;
    const std::string& out = run.out_poses;
    const std::string map_path = a.take("--map");
    const std::string model = a.take("--model");
    const double seed = a.number("--seed", -1);
    const std::vector<double> init = a.numbers("--init", 3);
    const bool global = a.flag("--global");
    const std::vector<double> kidnap = a.numbers("--kidnap", 4);
    const std::string status_log = a.take("--status-log");
    const double start = a.number("--start", 0.0);
    const double duration = a.number("--duration", 0.0);
    const std::string reference = a.take("--reference");
    const double wrong_error = a.number("--wrong-error", 0.5);
    const MclNodeOptions node_defaults;  // the initial cloud's std defaults are mcl_node's
    const double std_xy = a.number("--init-std-xy", node_defaults.initial_std_xy);
    const double std_th = a.number("--init-std-theta", node_defaults.initial_std_theta);
    a.done();
    if (bo.bag.empty() || map_path.empty() || out.empty()) throw std::invalid_argument("--bag, --map and --out-poses are required");
    if (global == !init.empty()) throw std::invalid_argument("give exactly one of --init X Y THETA and --global");
    if (!(start >= 0.0) || !(duration >= 0.0)) throw std::invalid_argument("--start and --duration must be >= 0 s");
    if (!(wrong_error > 0.0)) throw std::invalid_argument("--wrong-error must be > 0 m");
    const std::vector<StampedPose> ref = reference.empty() ? std::vector<StampedPose>() : readPoseFile(reference);
    if (!reference.empty() && ref.empty()) throw std::runtime_error("'" + reference + "' has no poses");

    ParticleFilterOptions po;
    readParamsFile(run.params, &po, readFilterOptions<mbot_common::YamlParams&>);
    applyParticleCount(run.particles, &po);
    std::string why;
    if (seed >= 0) po.seed = static_cast<unsigned>(seed);
    if (!model.empty() && !parseSensorModelType(model, &po.sensor.type)) throw std::invalid_argument("--model must be beam or likelihood");
    if (!po.valid(&why)) throw std::invalid_argument(why);
    if (global && !globalLocalizationSupported(po, &why)) throw std::invalid_argument("--global: " + why);

    const auto t0 = std::chrono::steady_clock::now();
    const mbot_common::BagData data = readBagWithProgress(bo);
    const mbot_mapping::OccupancyGrid map = mbot_mapping::loadAnyMap(map_path);
    ParticleFilter pf(po);
    pf.setMap(map);
    const auto t1 = std::chrono::steady_clock::now();
    std::vector<StampedPose> poses;
    size_t updates = 0, resamples = 0, injected = 0, no_odom = 0, localized_at = 0;
    double first_localized = -1.0;
    bool started = false;
    double filter_s = 0.0;
    FILE* slog = status_log.empty() ? nullptr : std::fopen(status_log.c_str(), "w");
    if (!status_log.empty() && !slog) throw std::runtime_error("cannot write " + status_log);
    const Pose2D jump = kidnap.empty() ? Pose2D() : Pose2D{kidnap[1], kidnap[2], kidnap[3]};
    const double t_first = data.scans.empty() ? 0.0 : data.scans.front().stamp;
    std::vector<std::pair<double, LocalizationStatus>> changes;
    std::vector<bool> localized_flags;
    double t_start = -1.0;
    for (size_t i = 0; i < data.scans.size(); ++i) {
      const auto& s = data.scans[i];
      if (s.stamp - t_first < start) continue;
      if (t_start < 0.0) t_start = s.stamp;
      if (duration > 0.0 && s.stamp - t_start > duration) break;
      Pose2D o0, o1;
      if (!data.odom.at(s.stamp, &o0, 0.05) || !data.odom.at(s.endTime(), &o1, 0.05)) {
        ++no_odom;
        continue;
      }
      if (!kidnap.empty()) {
        if (s.stamp - t_first > kidnap[0]) o0 = mbot_common::compose(jump, o0);
        if (s.endTime() - t_first > kidnap[0]) o1 = mbot_common::compose(jump, o1);
      }
      if (!started) {
        if (global) {
          if (!pf.initializeGlobal()) throw std::runtime_error("the map has no free cell for global localization");
        } else {
          pf.initialize({init[0], init[1], init[2]}, std_xy, std_th);
        }
        started = true;
      }
      const auto u0 = std::chrono::steady_clock::now();
      const UpdateResult r = pf.update(s, o0, o1, data.base_to_laser);
      filter_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - u0).count();
      updates += r.updated;
      resamples += r.resampled;
      injected += r.injected;
      if (slog && r.updated)
        std::fprintf(slog, "%.6f %s %.6g %.6g %.6g %zu %.4f %.4f %.4f\n", s.stamp, statusName(pf.status()), r.mean_likelihood,
                     pf.wSlow(), pf.wFast(), pf.particles().size(), r.fit, pf.fitSlow(), pf.fitFast());
      if (changes.empty() || changes.back().second != pf.status()) changes.push_back({s.stamp - t_first, pf.status()});
      if (pf.status() == LocalizationStatus::kLocalized && first_localized < 0) {
        first_localized = s.stamp - t_start;
        localized_at = i;
      }
      poses.push_back({s.stamp, pf.poseFromOdom(o0)});
      localized_flags.push_back(pf.status() == LocalizationStatus::kLocalized);
      if (i % 20 == 0 || i + 1 == data.scans.size()) {
        std::fprintf(stderr, "\rscan %zu / %zu  status %-13s particles %zu", i + 1, data.scans.size(), statusName(pf.status()),
                     pf.particles().size());
      }
    }
    std::fprintf(stderr, "\n");
    if (slog) std::fclose(slog);
    const double run_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count();
    if (poses.empty()) throw std::runtime_error("no scan with odometry in the chosen time span");
    writePoseFile(out, poses);
    const double read_s = std::chrono::duration<double>(t1 - t0).count();
    const double span = poses.back().t - poses.front().t;
    std::printf(
        "mcl_offline: %s on %s -> %s\n  model %s, %d particles (%s), odometry from %s, laser %s\n"
        "  scans %zu, poses %zu, sensor updates %zu, resamplings %zu, injected %zu, scans without odometry %zu\n"
        "  first localized after %.2f s (scan %zu) from the start at %.2f s; final status %s\n"
        "  time: read %.2f s, filter %.2f s (%.2f ms per update), %.1fx real time\n",
        bo.bag.c_str(), map_path.c_str(), out.c_str(), sensorModelTypeName(po.sensor.type), po.num_particles,
        global ? "global start" : "known start", data.odom_source.c_str(), data.laser_from_tf ? "from tf" : "at base_link (no tf)",
        data.scans.size(), poses.size(), updates, resamples, injected, no_odom, first_localized, localized_at,
        t_start - t_first, statusName(pf.status()), read_s, run_s, updates ? 1000.0 * filter_s / updates : 0.0, run_s > 0 ? span / run_s : 0.0);
    std::printf("  sensor: %s\n", pf.sensorSummary().c_str());
    std::printf("  status changes (s after the first scan):");
    for (const auto& c : changes) std::printf(" %.2f %s", c.first, statusName(c.second));
    std::printf("\n");
    if (!pf.globalSeeds().empty()) {
      std::printf("  global start seeded around %zu scan-match candidates (best score %.3f; %zu tiles scored, %.2f s)\n",
                  pf.globalSeeds().size(), pf.globalSeeds().front().score, pf.globalSearchNodes(), pf.globalSearchSeconds());
      std::printf("  candidates (x y theta score):");
      for (const GlobalCandidate& c : pf.globalSeeds()) std::printf("  %.2f %.2f %.2f %.3f", c.pose.x, c.pose.y, c.pose.theta, c.score);
      std::printf("\n");
    }
    if (!ref.empty()) {
      const LocalizationEval e = evaluateLocalization(poses, localized_flags, ref, wrong_error);
      std::printf(
          "  reference %s: %zu poses; localized after %.2f s, within %.2f m after %.2f s; localized farther than that: %zu "
          "poses; error from the first localized pose: median %.4f m, p95 %.4f m, p99 %.4f m, max %.4f m; status "
          "changes after it: %zu\n",
          reference.c_str(), e.evaluated, e.localized_after, wrong_error, e.converged_after, e.wrong_localized, e.median,
          e.p95, e.p99, e.max, e.status_changes);
      std::printf(
          "{\"localized_after\": %.3f, \"converged_after\": %.3f, \"wrong_localized\": %zu, \"median\": %.5f, "
          "\"p95\": %.5f, \"p99\": %.5f, \"max\": %.5f, \"status_changes\": %zu, \"evaluated\": %zu}\n",
          e.localized_after, e.converged_after, e.wrong_localized, e.median, e.p95, e.p99, e.max, e.status_changes,
          e.evaluated);
    }
    if (!kidnap.empty()) std::printf("  kidnapped at %.2f s by (%.3f, %.3f, %.3f)\n", kidnap[0], jump.x, jump.y, jump.theta);
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "mcl_offline: error: %s\n", e.what());
    return 1;
  }
}

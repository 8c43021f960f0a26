// slam_offline --bag B.bag --out-poses P.txt [--out-map M.yaml] [--params F.yaml] [--scan-topic /scan]
//              [--odom-topic /odom] [--mode full|mapping_only|localization_only] [--map M.yaml]
//              [--pose-topic /ground_truth/odom] [--no-refine] [--report-design]
// SLAM over a bag as fast as the CPU allows (no roscore); writes "stamp x y theta" for every
// scan and optionally the map (map_server YAML+PGM or BotLab .map by extension).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "../src/slam_params.h"
#include "mbot_common/pose2d.h"
#include "mbot_common/tool_args.h"
#include "mbot_localization/slam.h"
#include "mbot_localization/trajectory_eval.h"
#include "mbot_mapping/map_io.h"
#include "offline_run.h"

using namespace mbot_localization;
using mbot_common::Pose2D;

namespace {
const char* const kUsage =
    "usage: slam_offline --bag B.bag --out-poses P.txt [--out-map M.yaml] [--params F.yaml]\n"
    "       [--scan-topic /scan] [--odom-topic /odom] [--mode full|mapping_only|localization_only]\n"
    "       [--map M.yaml (localization_only)] [--pose-topic /ground_truth/odom (mapping_only)]\n"
    "       [--no-refine] [--report-design] [--particles N]\n";
}  // namespace

int main(int argc, char** argv) {
  try {
    mbot_common::ToolArgs a(argc, argv);
    int exit_code = 0;
    if (usageRequested(argc, a, kUsage, &exit_code)) return exit_code;
    const OfflineRunArgs run = takeOfflineRunArgs(a);
    mbot_common::BagReadOptions bo = run.bag;
    const std::string& out = run.out_poses;
    const std::string out_map = a.take("--out-map");
    const std::string mode = a.take("--mode"), map_path = a.take("--map");
    const std::string pose_topic = a.take("--pose-topic");
    const bool no_refine = a.flag("--no-refine");
    const bool report_design = a.flag("--report-design");
    a.done();
    if (bo.bag.empty() || out.empty()) throw std::invalid_argument("--bag and --out-poses are required");
    SlamOptions so = defaultSlamOptions();
    readParamsFile(run.params, &so, readSlamOptions<mbot_common::YamlParams&>);
    if (!mode.empty() && !parseSlamMode(mode, &so.mode)) throw std::invalid_argument("--mode must be full, mapping_only or localization_only");
    if (no_refine) so.refine = false;
    if (report_design) {  // one growing map, no refinement, no graph: the BotLab report's SLAM
      so.graph = false;
      so.refine = false;
    }
    applyParticleCount(run.particles, &so.filter);
    std::string why;
    if (!so.valid(&why)) throw std::invalid_argument(why);
    if (so.mode == SlamMode::kMappingOnly) bo.gt_topic = pose_topic.empty() ? "/ground_truth/odom" : pose_topic;
    if (so.mode == SlamMode::kLocalizationOnly && map_path.empty()) throw std::invalid_argument("localization_only needs --map");

    const auto t0 = std::chrono::steady_clock::now();
    const mbot_common::BagData data = readBagWithProgress(bo);
    Slam slam(so);
    if (so.mode == SlamMode::kLocalizationOnly) slam.setMap(mbot_mapping::loadAnyMap(map_path));
    const auto t1 = std::chrono::steady_clock::now();
    std::vector<double> stamps;
    std::vector<float> scores;  // front-end match scores
    std::vector<float> scan_ms;  // time per scan
    size_t no_pose = 0;
    for (size_t i = 0; i < data.scans.size(); ++i) {
      const auto& s = data.scans[i];
      Pose2D o0, o1, g0, g1;
      if (!data.odom.at(s.stamp, &o0, 0.05) || !data.odom.at(s.endTime(), &o1, 0.05)) {
        ++no_pose;
        continue;
      }
      const bool given = so.mode == SlamMode::kMappingOnly;
      if (given && (!data.truth.at(s.stamp, &g0, 0.05) || !data.truth.at(s.endTime(), &g1, 0.05))) {
        ++no_pose;
        continue;
      }
      const auto ts = std::chrono::steady_clock::now();
      const SlamStep st = slam.addScan(s, o0, o1, data.base_to_laser, given ? &g0 : nullptr, given ? &g1 : nullptr);
      scan_ms.push_back(static_cast<float>(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - ts).count()));
      if (st.match_score >= 0.0) scores.push_back(static_cast<float>(st.match_score));
      stamps.push_back(s.stamp);
      if (i % 50 == 0 || i + 1 == data.scans.size()) {
        const double el = std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count();
        std::fprintf(stderr, "\rscan %zu / %zu  inserted %zu  loops %zu  %.1f s", i + 1, data.scans.size(), slam.inserted(),
                     slam.loopClosures(), el);
      }
    }
    std::fprintf(stderr, "\n");
    const auto& g = slam.grid();  // graph mode: builds the map from the optimised nodes
    const double run_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count();
    const double read_s = std::chrono::duration<double>(t1 - t0).count();
    // The final trajectory: in graph mode every pose through the optimised graph.
    const std::vector<Pose2D> traj = slam.trajectory();
    std::vector<StampedPose> poses;
    for (size_t i = 0; i < traj.size() && i < stamps.size(); ++i) poses.push_back({stamps[i], traj[i]});
    writePoseFile(out, poses);
    if (!out_map.empty()) {
      mbot_mapping::saveAnyMap(so.mode == SlamMode::kLocalizationOnly ? slam.localizationMap() : slam.grid(), out_map);
    }
    const double span = data.scans.back().stamp - data.scans.front().stamp;
    std::printf("slam_offline: sensor: %s\n", slam.sensorSummary().c_str());
    const SlamHealth h = slam.health();
    // Quantile f of a sorted sample.
    auto quantile = [](const std::vector<float>& v, double f) {
      return v.empty() ? 0.0 : static_cast<double>(v[static_cast<size_t>(f * (v.size() - 1))]);
    };
    std::sort(scores.begin(), scores.end());
    std::sort(scan_ms.begin(), scan_ms.end());
    std::printf("  health: %zu of %zu scored scans below weak_match_score %.2f (%.1f%%), match score median %.2f, 5th percentile %.2f; "
                "%zu scans followed odometry in a flat direction; graph normalised chi^2 %.2f\n",
                h.weak_scans, h.scored_scans, slam.options().weak_match_score, 100.0 * h.weakShare(), quantile(scores, 0.5),
                quantile(scores, 0.05), h.degenerate_scans, h.normalized_chi2);
    std::printf("  time per scan: median %.2f ms, 99th percentile %.2f ms, max %.2f ms\n", quantile(scan_ms, 0.5),
                quantile(scan_ms, 0.99), quantile(scan_ms, 1.0));
    for (const std::string& d : h.doubts(slam.options().filter.sensor.max_range)) {
      std::printf("slam_offline: WARNING: the estimate is doubtful: %s\n", d.c_str());
    }
    std::printf(
        "slam_offline: %s -> %s%s%s\n  mode %s, model %s, %d particles, refine %s, odometry from %s, laser %s\n"
        "  scans %zu, poses %zu, inserted %zu, skipped (no pose) %zu; map %d x %d at %.3f m\n"
        "  graph %s: %zu nodes, loop closures %zu accepted of %zu tried (%zu undone as inconsistent)\n"
        "  time: read %.2f s, SLAM %.2f s (%.2f ms per scan), %.1fx real time over %.1f s of data\n",
        bo.bag.c_str(), out.c_str(), out_map.empty() ? "" : ", ", out_map.c_str(), slamModeName(so.mode),
        sensorModelTypeName(so.filter.sensor.type), so.filter.num_particles, so.refine ? "on" : "off",
        data.odom_source.c_str(), data.laser_from_tf ? "from tf" : "at base_link (no tf)", data.scans.size(),
        poses.size(), slam.inserted(), no_pose, g.width(), g.height(), g.resolution(), so.graph ? "on" : "off",
        slam.poseGraph().size(), slam.loopClosures(), slam.loopAttempts(), slam.loopsRejected(), read_s, run_s,
        poses.empty() ? 0.0 : 1000.0 * run_s / poses.size(), run_s > 0 ? span / run_s : 0.0, span);
    return poses.empty() ? 2 : 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "slam_offline: error: %s\n", e.what());
    return 1;
  }
}

// eval_trajectory --poses P.txt --bag B.bag [--gt-topic /ground_truth/odom] [--skip-before T]
//                 [--plot F.png]
// RMS and maximum position error and RMS heading error of a pose file against the ground truth
// in a bag (interpolated at each pose's stamp).
#include <cmath>
#include <cstdio>

#include "mbot_common/tool_args.h"
#include "mbot_localization/trajectory_eval.h"
#include "offline_run.h"
#include "plot.h"

using namespace mbot_localization;

int main(int argc, char** argv) {
  try {
    mbot_common::ToolArgs a(argc, argv);
    int exit_code = 0;
    if (usageRequested(argc, a,
                       "usage: eval_trajectory --poses P.txt --bag B.bag [--gt-topic /ground_truth/odom]\n"
                       "       [--skip-before SECONDS_FROM_START] [--plot F.png]\n",
                       &exit_code)) {
      return exit_code;
    }
    const std::string poses_path = a.take("--poses");
    mbot_common::BagReadOptions bo;
    bo.bag = a.take("--bag");
    bo.gt_topic = a.take("--gt-topic", "/ground_truth/odom");
    const double skip = a.number("--skip-before", 0.0);
    const std::string plot = a.take("--plot");
    a.done();
    if (poses_path.empty() || bo.bag.empty()) throw std::invalid_argument("--poses and --bag are required");
    const std::vector<StampedPose> est = readPoseFile(poses_path);
    if (est.empty()) throw std::runtime_error("'" + poses_path + "' has no poses");
    std::fprintf(stderr, "reading ground truth from %s\n", bo.bag.c_str());
    const mbot_common::BagData data = readBagWithProgress(bo);
    const TrajectoryError e = evaluateTrajectory(est, data.truth, 0.05, est.front().t + skip);
    if (e.evaluated == 0) throw std::runtime_error("no pose overlaps the ground truth in time");
    std::printf("poses %zu, evaluated %zu, skipped %zu\n", est.size(), e.evaluated, e.skipped);
    std::printf("position RMS %.4f m, max %.4f m, mean %.4f m; heading RMS %.3f deg\n", e.rms_position, e.max_position,
                e.mean_position, e.rms_heading * 180.0 / M_PI);
    std::printf("{\"evaluated\": %zu, \"rms_position\": %.6f, \"max_position\": %.6f, \"rms_heading\": %.6f}\n", e.evaluated,
                e.rms_position, e.max_position, e.rms_heading);
    if (!plot.empty()) {
      PlotSeries es, gs, err;
      es.label = "estimate";
      gs.label = "ground truth";
      err.label = "position error [m]";
      for (size_t i = 0; i < e.evaluated; ++i) {
        es.x.push_back(e.estimate[i].x);
        es.y.push_back(e.estimate[i].y);
        gs.x.push_back(e.truth[i].x);
        gs.y.push_back(e.truth[i].y);
        err.x.push_back(e.t[i] - e.t.front());
        err.y.push_back(e.position_error[i]);
      }
      char title[256];
      std::snprintf(title, sizeof(title), "%s: RMS %.4f m, max %.4f m, heading RMS %.2f deg", poses_path.c_str(),
                    e.rms_position, e.max_position, e.rms_heading * 180.0 / M_PI);
      plotTrajectoryAndError(plot, title, es, gs, err, "error [m]");
      std::printf("plot: %s\n", plot.c_str());
    }
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "eval_trajectory: error: %s\n", e.what());
    return 1;
  }
}

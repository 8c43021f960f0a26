// eval_relations --poses P.txt --relations R.relations [--stamp-tolerance 0.001] [--plot F.png]
// The metric of Kümmerle et al. (2009) over ground-truth relations.
#include <cmath>
#include <cstdio>
#include <iostream>

#include "mbot_common/tool_args.h"
#include "mbot_localization/trajectory_eval.h"
#include "plot.h"

using namespace mbot_localization;

int main(int argc, char** argv) {
  try {
    mbot_common::ToolArgs a(argc, argv);
    if (argc < 2 || a.flag("--help")) {
      std::cout << "usage: eval_relations --poses P.txt --relations R.relations [--stamp-tolerance 0.001] [--plot F.png]\n";
      return argc < 2 ? 1 : 0;
    }
    const std::string poses_path = a.take("--poses"), rel_path = a.take("--relations"), plot = a.take("--plot");
    const double tol = a.number("--stamp-tolerance", 1e-3);
    a.done();
    if (poses_path.empty() || rel_path.empty()) throw std::invalid_argument("--poses and --relations are required");
    const auto est = readPoseFile(poses_path);
    const auto rel = readRelations(rel_path);
    std::fprintf(stderr, "%zu poses, %zu relations\n", est.size(), rel.size());
    const RelationError r = evaluateRelations(est, rel, tol);
    std::printf("translational: %.4f +- %.4f m, rotational: %.3f +- %.3f deg, relations: %zu/%zu\n", r.trans_mean,
                r.trans_std, r.rot_mean * 180.0 / M_PI, r.rot_std * 180.0 / M_PI, r.used, r.total);
    if (!plot.empty()) {
      PlotSeries es, none, err;
      es.label = "estimate";
      none.label = "";
      err.label = "relation translational error [m]";
      for (const auto& p : est) {
        es.x.push_back(p.p.x);
        es.y.push_back(p.p.y);
      }
      for (size_t i = 0; i < r.used; ++i) {
        err.x.push_back(r.t[i] - (est.empty() ? 0.0 : est.front().t));
        err.y.push_back(r.trans_error[i]);
      }
      char title[256];
      std::snprintf(title, sizeof(title), "%s: translational %.4f +- %.4f m over %zu/%zu relations", poses_path.c_str(),
                    r.trans_mean, r.trans_std, r.used, r.total);
      plotTrajectoryAndError(plot, title, es, none, err, "error [m]");
      std::printf("plot: %s\n", plot.c_str());
    }
    return r.used > 0 ? 0 : 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "eval_relations: error: %s\n", e.what());
    return 1;
  }
}

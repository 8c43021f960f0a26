#include "mbot_localization/trajectory_eval.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace mbot_localization {

using mbot_common::Pose2D;
using mbot_common::wrapAngle;

namespace {
template <typename F>
void readLines(const std::string& path, F on_line) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read '" + path + "'");
  std::string line;
  size_t n = 0;
  while (std::getline(in, line)) {
    ++n;
    const size_t p = line.find_first_not_of(" \t\r");
    if (p == std::string::npos || line[p] == '#') continue;
    std::istringstream ss(line);
    if (!on_line(ss)) throw std::runtime_error(path + ":" + std::to_string(n) + ": malformed line '" + line + "'");
  }
}
}  // namespace

std::vector<StampedPose> readPoseFile(const std::string& path) {
  std::vector<StampedPose> out;
  readLines(path, [&](std::istringstream& ss) {
    StampedPose p;
    if (!(ss >> p.t >> p.p.x >> p.p.y >> p.p.theta)) return false;
    if (!std::isfinite(p.t) || !std::isfinite(p.p.x) || !std::isfinite(p.p.y) || !std::isfinite(p.p.theta)) return false;
    out.push_back(p);
    return true;
  });
  return out;
}

void writePoseFile(const std::string& path, const std::vector<StampedPose>& poses) {
  FILE* f = std::fopen(path.c_str(), "w");
  if (!f) throw std::runtime_error("cannot write '" + path + "'");
  for (const StampedPose& p : poses) std::fprintf(f, "%.9f %.6f %.6f %.6f\n", p.t, p.p.x, p.p.y, p.p.theta);
  if (std::fclose(f) != 0) throw std::runtime_error("cannot write '" + path + "'");
}

LocalizationEval evaluateLocalization(const std::vector<StampedPose>& estimate, const std::vector<bool>& localized,
                                      const std::vector<StampedPose>& reference, double wrong_error, double tolerance) {
  if (localized.size() != estimate.size()) throw std::invalid_argument("evaluateLocalization: one status per pose");
  mbot_common::PoseHistory ref;
  for (const StampedPose& r : reference) ref.add(r.t, r.p);
  LocalizationEval e;
  std::vector<double> errs;
  bool seen = false, prev = false;
  for (size_t i = 0; i < estimate.size(); ++i) {
    Pose2D g;
    if (!ref.at(estimate[i].t, &g, tolerance)) continue;
    ++e.evaluated;
    const double d = std::hypot(estimate[i].p.x - g.x, estimate[i].p.y - g.y);
    const double since = estimate[i].t - estimate.front().t;
    if (localized[i]) {
      if (!seen) e.localized_after = since;
      if (d > wrong_error) ++e.wrong_localized;
      if (d <= wrong_error && e.converged_after < 0.0) e.converged_after = since;
    }
    if (seen && localized[i] != prev) ++e.status_changes;
    if (localized[i]) seen = true;
    prev = localized[i];
    if (seen) errs.push_back(d);
  }
  if (!errs.empty()) {
    std::sort(errs.begin(), errs.end());
    auto q = [&](double f) { return errs[std::min(errs.size() - 1, static_cast<size_t>(f * (errs.size() - 1) + 0.5))]; };
    e.median = q(0.5);
    e.p95 = q(0.95);
    e.p99 = q(0.99);
    e.max = errs.back();
  }
  return e;
}

TrajectoryError evaluateTrajectory(const std::vector<StampedPose>& estimate, const mbot_common::PoseHistory& truth,
                                   double tolerance, double skip_before) {
  TrajectoryError e;
  double s2 = 0.0, h2 = 0.0, s1 = 0.0;
  for (const StampedPose& p : estimate) {
    if (p.t < skip_before) continue;
    Pose2D g;
    if (!truth.at(p.t, &g, tolerance)) {
      ++e.skipped;
      continue;
    }
    const double d = std::hypot(p.p.x - g.x, p.p.y - g.y);
    const double h = std::fabs(wrapAngle(p.p.theta - g.theta));
    s2 += d * d;
    s1 += d;
    h2 += h * h;
    e.max_position = std::max(e.max_position, d);
    e.t.push_back(p.t);
    e.position_error.push_back(d);
    e.heading_error.push_back(h);
    e.estimate.push_back(p.p);
    e.truth.push_back(g);
  }
  e.evaluated = e.t.size();
  if (e.evaluated > 0) {
    e.rms_position = std::sqrt(s2 / e.evaluated);
    e.mean_position = s1 / e.evaluated;
    e.rms_heading = std::sqrt(h2 / e.evaluated);
  }
  return e;
}

std::vector<Relation> readRelations(const std::string& path) {
  std::vector<Relation> out;
  readLines(path, [&](std::istringstream& ss) {
    Relation r;
    double z, roll, pitch;
    if (!(ss >> r.t1 >> r.t2 >> r.d.x >> r.d.y >> z >> roll >> pitch >> r.d.theta)) return false;
    out.push_back(r);
    return true;
  });
  return out;
}

RelationError evaluateRelations(const std::vector<StampedPose>& estimate, const std::vector<Relation>& relations,
                                double stamp_tolerance) {
  RelationError r;
  r.total = relations.size();
  std::vector<StampedPose> est = estimate;
  std::sort(est.begin(), est.end(), [](const StampedPose& a, const StampedPose& b) { return a.t < b.t; });
  auto find = [&](double t, Pose2D* p) {
    auto it = std::lower_bound(est.begin(), est.end(), t, [](const StampedPose& a, double v) { return a.t < v; });
    double best = stamp_tolerance;
    bool ok = false;
    for (auto j : {it, it == est.begin() ? it : it - 1}) {
      if (j == est.end()) continue;
      if (std::fabs(j->t - t) <= best) {
        best = std::fabs(j->t - t);
        *p = j->p;
        ok = true;
      }
    }
    return ok;
  };
  double st = 0, st2 = 0, sr = 0, sr2 = 0;
  for (const Relation& rel : relations) {
    Pose2D a, b;
    if (!find(rel.t1, &a) || !find(rel.t2, &b)) continue;
    const Pose2D d = between(a, b);
    const Pose2D e = between(d, rel.d);
    const double te = std::hypot(e.x, e.y), re = std::fabs(wrapAngle(e.theta));
    st += te;
    st2 += te * te;
    sr += re;
    sr2 += re * re;
    r.t.push_back(rel.t2);
    r.trans_error.push_back(te);
    r.rot_error.push_back(re);
  }
  r.used = r.t.size();
  if (r.used > 0) {
    const double n = static_cast<double>(r.used);
    r.trans_mean = st / n;
    r.trans_std = std::sqrt(std::max(0.0, st2 / n - r.trans_mean * r.trans_mean));
    r.rot_mean = sr / n;
    r.rot_std = std::sqrt(std::max(0.0, sr2 / n - r.rot_mean * r.rot_mean));
  }
  return r;
}

}  // namespace mbot_localization

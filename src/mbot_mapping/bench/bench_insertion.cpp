// Benchmark (not a test): scan insertion rate for 360-beam scans at 0.05 m with a 12 m range,
// ours against MRPT's COccupancyGridMap2D::insertObservation on the same scans in the same run,
// and the cost of per-beam de-skew. Prints a table.
// Usage: bench_insertion [scans per configuration, default 2000]
#include <mrpt/maps/COccupancyGridMap2D.h>
#include <mrpt/obs/CObservation2DRangeScan.h>
#include <mrpt/poses/CPose3D.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <random>
#include <vector>

#include "mbot_mapping/mapper.h"
#include "mbot_mapping/scan_inserter.h"
#include "mrpt_grid.h"

using namespace mbot_mapping;
using mbot_common::interpolate;
using mbot_common::LaserScanData;
using mbot_common::Pose2D;

namespace {

// A 20 x 20 m hall with round pillars: exact ranges by ray-circle / ray-box intersection.
struct Hall {
  std::vector<std::array<double, 3>> pillars;  // x, y, r
  double range(double x, double y, double a, double max_range) const {
    const double c = std::cos(a), s = std::sin(a);
    double best = max_range + 1.0;
    const double L = 10.0;
    if (c > 1e-12) best = std::min(best, (L - x) / c);
    if (c < -1e-12) best = std::min(best, (-L - x) / c);
    if (s > 1e-12) best = std::min(best, (L - y) / s);
    if (s < -1e-12) best = std::min(best, (-L - y) / s);
    for (const auto& p : pillars) {
      const double dx = x - p[0], dy = y - p[1];
      const double b = dx * c + dy * s, q = dx * dx + dy * dy - p[2] * p[2];
      const double disc = b * b - q;
      if (disc < 0) continue;
      const double t = -b - std::sqrt(disc);
      if (t > 0) best = std::min(best, t);
    }
    return best;
  }
};

struct Sample {
  LaserScanData scan;
  Pose2D start, end;
};

// Runs f once untimed (warms the caches after the previous configuration), then times it.
double timeIt(const std::function<void()>& f) {
  f();
  const auto t0 = std::chrono::steady_clock::now();
  f();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

int main(int argc, char** argv) {
  const int n_scans = argc > 1 ? std::max(10, std::atoi(argv[1])) : 2000;
  const int beams = 360;
  const double max_range = 12.0;
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Hall hall;
  for (int i = 0; i < 25; ++i) hall.pillars.push_back({8.0 * u(rng), 8.0 * u(rng), 0.2 + 0.3 * std::abs(u(rng))});
  std::vector<Sample> samples;
  for (int k = 0; k < 200; ++k) {
    Sample s;
    s.start = {6.0 * u(rng), 6.0 * u(rng), M_PI * u(rng)};
    s.end = {s.start.x + 0.05 * u(rng), s.start.y + 0.05 * u(rng), s.start.theta + 0.4 * u(rng)};  // 8 Hz scan while turning
    s.scan.stamp = k * 0.125;
    s.scan.angle_min = -M_PI;
    s.scan.angle_increment = 2 * M_PI / beams;
    s.scan.time_increment = 0.125 / beams;
    s.scan.scan_time = 0.125;
    s.scan.range_min = 0.15;
    s.scan.range_max = max_range;
    for (int i = 0; i < beams; ++i) {
      const Pose2D p = interpolate(s.start, s.end, i / (beams - 1.0));
      const double r = hall.range(p.x, p.y, p.theta + s.scan.angle_min + i * s.scan.angle_increment, max_range);
      s.scan.ranges.push_back(r <= max_range ? static_cast<float>(r + 0.01 * u(rng)) : INFINITY);
    }
    samples.push_back(std::move(s));
  }
  double mean_range = 0;
  size_t finite = 0;
  for (const auto& s : samples)
    for (float r : s.scan.ranges)
      if (std::isfinite(r)) mean_range += r, ++finite;
  mean_range /= std::max<size_t>(finite, 1);

  ScanInserterOptions io;
  io.max_range = max_range;
  ScanInserter ins(io);
  auto freshGrid = [] { return OccupancyGrid(440, 440, 0.05, -11.0, -11.0); };
  const Pose2D laser{};

  struct Row {
    const char* name;
    double seconds;
  };
  std::vector<Row> rows;
  // Each configuration runs `reps` times, interleaved with the others; the table keeps the
  // fastest run of each (the machine is shared, the minimum is the least disturbed).
  const int reps = 5;
  std::vector<Row> best;
  for (int rep = 0; rep < reps; ++rep) {
  rows.clear();
  {
    OccupancyGrid g = freshGrid();
    rows.push_back({"ours, one pose per scan", timeIt([&] {
                      for (int i = 0; i < n_scans; ++i) {
                        const auto& s = samples[i % samples.size()];
                        ins.insert(s.scan, s.start, &g);
                      }
                    })});
  }
  {
    OccupancyGrid g = freshGrid();
    rows.push_back({"ours, de-skewed (insertDeskewed)", timeIt([&] {
                      for (int i = 0; i < n_scans; ++i) {
                        const auto& s = samples[i % samples.size()];
                        ins.insertDeskewed(s.scan, s.start, s.end, laser, &g);
                      }
                    })});
  }
  {
    OccupancyGrid g = freshGrid();
    rows.push_back({"ours, de-skewed (pose vector)", timeIt([&] {
                      for (int i = 0; i < n_scans; ++i) {
                        const auto& s = samples[i % samples.size()];
                        ins.insert(s.scan, deskewBeamPoses(s.scan, s.start, s.end, laser), &g);
                      }
                    })});
  }
  {
    mrpt::maps::COccupancyGridMap2D m;
    configureMrptGrid(freshGrid(), io, &m, 1.0 / 16.0);
    std::vector<mrpt::obs::CObservation2DRangeScan> obs(samples.size());
    for (size_t k = 0; k < samples.size(); ++k) toMrptScan(samples[k].scan, laser, &obs[k]);
    rows.push_back({"MRPT insertObservation", timeIt([&] {
                      for (int i = 0; i < n_scans; ++i) {
                        const auto& s = samples[i % samples.size()];
                        m.insertObservation(obs[i % samples.size()],
                                            mrpt::poses::CPose3D(s.start.x, s.start.y, 0, s.start.theta, 0, 0));
                      }
                    })});
  }
  if (best.empty()) {
    best = rows;
  } else {
    for (size_t k = 0; k < rows.size(); ++k) best[k].seconds = std::min(best[k].seconds, rows[k].seconds);
  }
  }
  rows = best;
  std::printf("Scan insertion: %d beams, 0.05 m cells, range limit %.0f m (mean finite range %.2f m), %d scans each, best of %d\n",
              beams, max_range, mean_range, n_scans, reps);
  std::printf("| %-34s | %10s | %12s | %10s |\n", "method", "us/scan", "scans/s", "vs MRPT");
  std::printf("|%s|%s|%s|%s|\n", std::string(36, '-').c_str(), std::string(12, '-').c_str(),
              std::string(14, '-').c_str(), std::string(12, '-').c_str());
  const double mrpt_s = rows.back().seconds;
  for (const auto& r : rows) {
    std::printf("| %-34s | %10.1f | %12.0f | %9.2fx |\n", r.name, 1e6 * r.seconds / n_scans, n_scans / r.seconds,
                mrpt_s / r.seconds);
  }
  std::printf("De-skew cost: %+.1f %% (insertDeskewed vs one pose per scan), %+.1f %% (pose vector)\n",
              100.0 * (rows[1].seconds / rows[0].seconds - 1.0), 100.0 * (rows[2].seconds / rows[0].seconds - 1.0));
  return 0;
}

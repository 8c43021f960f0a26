// Scan insertion (hit/miss odds, max range, REP 117 Inf/NaN, changing beam counts, growth)
// and per-beam de-skew.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "mbot_mapping/scan_inserter.h"
#include "miss_runs.h"

using namespace mbot_mapping;
using mbot_common::LaserScanData;
using mbot_common::Pose2D;

namespace {

constexpr float kInf = std::numeric_limits<float>::infinity();
constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();

LaserScanData oneBeam(float r, double angle = 0.0) {
  LaserScanData s;
  s.angle_min = angle;
  s.angle_increment = 0.0;
  s.range_min = 0.15;
  s.range_max = 12.0;
  s.ranges = {r};
  return s;
}

OccupancyGrid fixedGrid() { return OccupancyGrid(400, 400, 0.05, -10.0, -10.0); }

int8_t atWorld(const OccupancyGrid& g, double x, double y) {
  int cx, cy;
  g.worldToCell(x, y, &cx, &cy);
  return g.at(cx, cy);
}

}  // namespace

TEST(ScanInserter, HitMarksEndAndClearsAlongTheBeam) {
  ScanInserterOptions o;
  o.hit_odds = 5;
  o.miss_odds = 2;
  ScanInserter ins(o);
  OccupancyGrid g = fixedGrid();
  const Pose2D p{0.025, 0.025, 0.0};  // centre of cell (200, 200)
  const InsertStats st = ins.insert(oneBeam(2.0f), p, &g);
  EXPECT_EQ(st.hits, 1u);
  // Ends at x = 2.025: cell 240. Cells 200..239 are cleared once, cell 240 gets +5.
  for (int cx = 200; cx < 240; ++cx) EXPECT_EQ(g.at(cx, 200), -2) << cx;
  EXPECT_EQ(g.at(240, 200), 5);
  EXPECT_EQ(g.at(241, 200), 0);
  EXPECT_EQ(g.at(199, 200), 0);
  EXPECT_EQ(g.count(CellClass::kOccupied), 1u);
  EXPECT_EQ(g.count(CellClass::kFree), 40u);
}

TEST(ScanInserter, RepeatedScansSaturate) {
  ScanInserter ins;
  OccupancyGrid g = fixedGrid();
  for (int i = 0; i < 100; ++i) ins.insert(oneBeam(1.0f), Pose2D{0.025, 0.025, 0.0}, &g);
  EXPECT_EQ(atWorld(g, 1.03, 0.03), 127);
  EXPECT_EQ(atWorld(g, 0.5, 0.03), -100);  // miss_odds 1 x 100
  for (int i = 0; i < 100; ++i) ins.insert(oneBeam(1.0f), Pose2D{0.025, 0.025, 0.0}, &g);
  EXPECT_EQ(atWorld(g, 1.03, 0.03), 127);
  EXPECT_EQ(atWorld(g, 0.5, 0.03), -127);
}

TEST(ScanInserter, BeyondMaxRangeClearsUpToItWithoutHit) {
  ScanInserter ins;  // max_range 5.5
  OccupancyGrid g = fixedGrid();
  const InsertStats st = ins.insert(oneBeam(8.0f), Pose2D{0.025, 0.025, 0.0}, &g);
  EXPECT_EQ(st.hits, 0u);
  EXPECT_EQ(st.cleared_long, 1u);
  EXPECT_EQ(g.count(CellClass::kOccupied), 0u);
  EXPECT_LT(atWorld(g, 5.4, 0.03), 0);
  EXPECT_EQ(atWorld(g, 5.6, 0.03), 0);
  EXPECT_EQ(atWorld(g, 8.03, 0.03), 0);
}

TEST(ScanInserter, InfClearsWhenConfiguredAndNaNIsDropped) {
  OccupancyGrid g = fixedGrid();
  ScanInserterOptions co;
  co.inf_clears = true;
  ScanInserter clears(co);
  InsertStats st = clears.insert(oneBeam(kInf), Pose2D{0.025, 0.025, 0.0}, &g);
  EXPECT_EQ(st.cleared_inf, 1u);
  EXPECT_EQ(st.hits, 0u);
  EXPECT_LT(atWorld(g, 5.4, 0.03), 0);
  EXPECT_EQ(atWorld(g, 5.6, 0.03), 0);
  EXPECT_EQ(g.count(CellClass::kOccupied), 0u);

  ScanInserter keeps;  // default: +Inf does not clear
  EXPECT_FALSE(keeps.options().inf_clears);
  OccupancyGrid g2 = fixedGrid();
  st = keeps.insert(oneBeam(kInf), Pose2D{0.025, 0.025, 0.0}, &g2);
  EXPECT_EQ(st.dropped_invalid, 1u);
  EXPECT_EQ(g2.count(CellClass::kUnknown), g2.cells().size());

  st = clears.insert(oneBeam(kNaN), Pose2D{0.025, 0.025, 0.0}, &g2);
  EXPECT_EQ(st.dropped_nan, 1u);
  st = clears.insert(oneBeam(-kInf), Pose2D{0.025, 0.025, 0.0}, &g2);  // too close (REP 117)
  EXPECT_EQ(st.dropped_invalid, 1u);
  st = clears.insert(oneBeam(0.05f), Pose2D{0.025, 0.025, 0.0}, &g2);  // below range_min
  EXPECT_EQ(st.dropped_invalid, 1u);
  st = clears.insert(oneBeam(13.0f), Pose2D{0.025, 0.025, 0.0}, &g2);  // above range_max
  EXPECT_EQ(st.dropped_invalid, 1u);
  EXPECT_EQ(g2.count(CellClass::kUnknown), g2.cells().size());
  // A NaN pose drops the beam instead of writing garbage.
  st = clears.insert(oneBeam(1.0f), Pose2D{kNaN, 0.0, 0.0}, &g2);
  EXPECT_EQ(st.dropped_invalid, 1u);
  EXPECT_EQ(g2.count(CellClass::kUnknown), g2.cells().size());
}

TEST(ScanInserter, ChangingBeamCountsAndMixedBeams) {
  ScanInserter ins;
  OccupancyGrid g = fixedGrid();
  for (int n : {360, 721, 17, 1, 0, 360}) {
    LaserScanData s;
    s.angle_min = -M_PI;
    s.angle_increment = n > 0 ? 2.0 * M_PI / n : 0.0;
    s.range_min = 0.15;
    s.range_max = 12.0;
    s.ranges.assign(static_cast<size_t>(n), 2.0f);
    for (int i = 0; i < n; i += 7) s.ranges[static_cast<size_t>(i)] = kNaN;
    const InsertStats st = ins.insert(s, Pose2D{0.0, 0.0, 0.0}, &g);
    EXPECT_EQ(st.beams, static_cast<size_t>(n));
    EXPECT_EQ(st.dropped_nan, static_cast<size_t>((n + 6) / 7));
    EXPECT_EQ(st.hits + st.dropped_nan, static_cast<size_t>(n));
  }
  // A ring of radius 2 m: occupied cells lie at 2 m (within a cell), free inside.
  size_t ring = 0;
  for (int cy = 0; cy < g.height(); ++cy) {
    for (int cx = 0; cx < g.width(); ++cx) {
      if (g.cellClass(cx, cy) != CellClass::kOccupied) continue;
      const double r = std::hypot(g.cellCentreX(cx), g.cellCentreY(cy));
      EXPECT_NEAR(r, 2.0, 0.08);
      ++ring;
    }
  }
  EXPECT_GT(ring, 150u);
  EXPECT_LT(atWorld(g, 1.0, 0.5), 0);
  std::vector<Pose2D> wrong(3);
  LaserScanData s = oneBeam(1.0f);
  EXPECT_THROW(ins.insert(s, wrong, &g), std::invalid_argument);
}

TEST(ScanInserter, GrowingGridFollowsTheScan) {
  OccupancyGridOptions go;
  go.width = 20;
  go.height = 20;
  go.origin_x = -0.5;
  go.origin_y = -0.5;
  OccupancyGrid g(go);
  ScanInserter ins;
  const InsertStats st = ins.insert(oneBeam(4.0f, M_PI / 2), Pose2D{0.0, 0.0, 0.0}, &g);
  EXPECT_EQ(st.hits, 1u);
  EXPECT_EQ(st.clipped, 0u);
  EXPECT_GT(atWorld(g, 0.01, 4.01), 0);
  // A fixed grid clips instead: cells up to the edge are cleared, the hit outside is lost.
  OccupancyGrid f(20, 20, 0.05, -0.5, -0.5);
  const InsertStats sf = ins.insert(oneBeam(4.0f, M_PI / 2), Pose2D{0.0, 0.0, 0.0}, &f);
  EXPECT_EQ(sf.hits, 0u);
  EXPECT_EQ(sf.clipped, 1u);
  EXPECT_EQ(f.count(CellClass::kOccupied), 0u);
  EXPECT_EQ(f.count(CellClass::kFree), 10u);  // cells y = 0 .. 0.45 in column x = 0
}

TEST(ScanInserter, InvalidOptions) {
  ScanInserterOptions o;
  o.hit_odds = 0;
  EXPECT_THROW(ScanInserter{o}, std::invalid_argument);
  o = ScanInserterOptions();
  o.max_range = -1.0;
  std::string why;
  EXPECT_FALSE(o.valid(&why));
  EXPECT_NE(why.find("max_range"), std::string::npos);
  o = ScanInserterOptions();
  o.miss_odds = 200;
  EXPECT_THROW(ScanInserter{o}, std::invalid_argument);
}

TEST(Deskew, InterpolatesEachBeamAtItsOwnTime) {
  LaserScanData s;
  s.stamp = 10.0;
  s.time_increment = 0.025;
  s.ranges.assign(5, 1.0f);  // beams at 10.0, 10.025, ..., 10.1
  const Pose2D a{0.0, 0.0, 0.0}, b{0.4, -0.2, M_PI / 2};
  const auto p = deskewBeamPoses(s, a, b, Pose2D{});
  ASSERT_EQ(p.size(), 5u);
  for (int i = 0; i < 5; ++i) {
    const double f = i / 4.0;
    EXPECT_NEAR(p[i].x, 0.4 * f, 1e-12);
    EXPECT_NEAR(p[i].y, -0.2 * f, 1e-12);
    EXPECT_NEAR(p[i].theta, M_PI / 2 * f, 1e-12);
  }
  // The mounting offset is applied after the interpolation.
  const auto q = deskewBeamPoses(s, a, b, Pose2D{0.1, 0.0, 0.0});
  EXPECT_NEAR(q[4].x, 0.4, 1e-12);
  EXPECT_NEAR(q[4].y, -0.2 + 0.1, 1e-12);
  EXPECT_NEAR(q[0].x, 0.1, 1e-12);
  // Heading interpolates along the shorter arc across +-pi.
  const auto w = deskewBeamPoses(s, Pose2D{0, 0, 3.0}, Pose2D{0, 0, -3.0}, Pose2D{});
  EXPECT_NEAR(std::abs(w[2].theta), M_PI, 1e-9);
  EXPECT_NEAR(w[1].theta, 3.0 + (2 * M_PI - 6.0) / 4.0, 1e-9);
  // No timing: every beam gets the start pose.
  s.time_increment = 0.0;
  const auto z = deskewBeamPoses(s, a, b, Pose2D{});
  EXPECT_NEAR(z[4].theta, 0.0, 1e-12);
}

// A robot spinning at 2 rad/s scans a wall at x = 2 with a 0.5 s revolution. With per-beam
// poses every hit lands in the wall's cell column; with the start pose for every beam the wall
// is smeared over many columns.
TEST(Deskew, SpinningRobotWallStaysStraight) {
  const int n = 360;
  LaserScanData s;
  s.stamp = 0.0;
  s.angle_min = -M_PI;
  s.angle_increment = 2 * M_PI / n;
  s.time_increment = 0.5 / n;
  s.range_min = 0.15;
  s.range_max = 12.0;
  const double w = 2.0;
  std::vector<Pose2D> truth(n);
  s.ranges.resize(n);
  for (int i = 0; i < n; ++i) {
    const double t = s.beamTime(i);
    truth[i] = Pose2D{0.0, 0.0, w * t};
    const double a = truth[i].theta + s.angle_min + i * s.angle_increment;
    const double c = std::cos(a);
    s.ranges[i] = c > 0.35 ? static_cast<float>(2.0 / c) : kInf;  // only the wall within ~70 deg
  }
  ScanInserterOptions o;
  o.inf_clears = false;
  ScanInserter ins(o);
  const Pose2D start = truth.front(), end = truth.back();
  OccupancyGrid a(200, 200, 0.05, -5.0, -5.0), b(200, 200, 0.05, -5.0, -5.0);
  ins.insert(s, deskewBeamPoses(s, start, end, Pose2D{}), &a);
  ins.insert(s, start, &b);
  auto wallFraction = [](const OccupancyGrid& g) {
    size_t in = 0, all = 0;
    for (int cy = 0; cy < g.height(); ++cy) {
      for (int cx = 0; cx < g.width(); ++cx) {
        if (g.cellClass(cx, cy) != CellClass::kOccupied) continue;
        ++all;
        in += std::abs(g.cellCentreX(cx) - 2.0) < 0.05;
      }
    }
    return all ? static_cast<double>(in) / all : 0.0;
  };
  EXPECT_GT(wallFraction(a), 0.99);
  EXPECT_LT(wallFraction(b), 0.5);
}

namespace {
LaserScanData randomScan(unsigned seed, size_t n) {
  LaserScanData s;
  s.stamp = 5.0;
  s.angle_min = -M_PI;
  s.angle_increment = 2 * M_PI / n;
  s.time_increment = 0.125 / n;
  s.range_min = 0.15;
  s.range_max = 12.0;
  unsigned x = seed;
  for (size_t i = 0; i < n; ++i) {
    x = x * 1664525u + 1013904223u;
    s.ranges.push_back(0.2f + 7.0f * static_cast<float>(x >> 8) / 16777216.0f);
  }
  return s;
}
}  // namespace

// The fast path (one sine/cosine per scan, raw-memory Bresenham) gives exactly the grid of the
// general path (a pose per beam from deskewBeamPoses, traversal object, bounds-checked adds).
TEST(ScanInserter, DeskewedFastPathEqualsPerBeamPoses) {
  ScanInserter ins;
  for (unsigned seed : {1u, 2u, 3u}) {
    const LaserScanData s = randomScan(seed, 360);
    const Pose2D a{0.3, -0.2, 2.9}, b{0.45, -0.1, -2.8}, laser{0.05, -0.02, 0.1};
    OccupancyGrid g1(400, 400, 0.05, -10, -10), g2(400, 400, 0.05, -10, -10);
    const InsertStats s1 = ins.insertDeskewed(s, a, b, laser, &g1);
    const InsertStats s2 = ins.insert(s, deskewBeamPoses(s, a, b, laser), &g2);
    EXPECT_EQ(s1.hits, s2.hits);
    EXPECT_EQ(g1.cells(), g2.cells());
    EXPECT_GT(g1.count(CellClass::kOccupied), 200u);
  }
}

TEST(ScanInserter, RawBresenhamEqualsTraversalObject) {
  ScanInserter ins;
  const LaserScanData s = randomScan(7, 200);
  const Pose2D p{0.013, 0.027, 0.4};
  OccupancyGrid fast(400, 400, 0.05, -10, -10);
  ins.insert(s, p, &fast);
  // Reference: the same rays through BresenhamTraversal and OccupancyGrid::add.
  OccupancyGrid ref(400, 400, 0.05, -10, -10);
  BresenhamTraversal bres;
  std::vector<Cell> ray;
  for (size_t i = 0; i < s.ranges.size(); ++i) {
    const double ang = p.theta + s.angle_min + i * s.angle_increment;
    const double r = std::min<double>(s.ranges[i], 5.5);
    bres.traverse(ref.toGridX(p.x), ref.toGridY(p.y), ref.toGridX(p.x + r * std::cos(ang)),
                  ref.toGridY(p.y + r * std::sin(ang)), &ray);
    for (size_t k = 0; k + 1 < ray.size(); ++k) ref.add(ray[k].x, ray[k].y, -1);
    ref.add(ray.back().x, ray.back().y, s.ranges[i] > 5.5 ? -1 : 3);
  }
  size_t differ = 0;
  for (size_t k = 0; k < ref.cells().size(); ++k) differ += ref.cells()[k] != fast.cells()[k];
  // Beam angles from a cos/sin table vs cos(theta + a) may put an end point on the other side
  // of a cell boundary in rare cases; allow at most 2 of the ~8000 touched cells.
  EXPECT_LE(differ, 2u);
  EXPECT_GT(fast.count(CellClass::kOccupied), 100u);
}

// The raw-memory fast path visits exactly Bresenham's cells: single beams on a grid whose
// resolution is a power of two (so grid coordinates are computed identically), each checked
// against BresenhamTraversal cell by cell.
TEST(ScanInserter, FastPathVisitsExactlyBresenhamCells) {
  ScanInserterOptions o;
  o.max_range = 100.0;
  ScanInserter ins(o);
  BresenhamTraversal bres;
  std::vector<Cell> ray;
  unsigned x = 12345;
  auto uni = [&x]() {
    x = x * 1664525u + 1013904223u;
    return static_cast<double>(x >> 8) / 16777216.0;
  };
  for (int t = 0; t < 3000; ++t) {
    OccupancyGrid g(256, 256, 0.0625, -8.0, -8.0);
    const Pose2D p{-3.0 + 6.0 * uni(), -3.0 + 6.0 * uni(), 0.0};
    const double a = 2.0 * M_PI * uni();
    // Mostly long rays, some short, some exactly along an axis or a diagonal.
    double r = t % 10 == 0 ? 0.2 + 0.3 * uni() : 0.5 + 4.0 * uni();
    double ang = a;
    if (t % 17 == 0) ang = (t % 4) * M_PI / 2;
    if (t % 19 == 0) ang = M_PI / 4 + (t % 4) * M_PI / 2;
    LaserScanData s = oneBeam(static_cast<float>(r), ang);
    s.range_max = 100.0;
    r = s.ranges[0];
    ins.insert(s, p, &g);
    bres.traverse(g.toGridX(p.x), g.toGridY(p.y), g.toGridX(p.x + r * std::cos(ang)), g.toGridY(p.y + r * std::sin(ang)),
                  &ray);
    OccupancyGrid ref(256, 256, 0.0625, -8.0, -8.0);
    for (size_t k = 0; k + 1 < ray.size(); ++k) ref.add(ray[k].x, ray[k].y, -1);
    ref.add(ray.back().x, ray.back().y, 3);
    ASSERT_EQ(g.cells(), ref.cells()) << "ray " << t << " from (" << p.x << ", " << p.y << ") angle " << ang << " range " << r;
  }
}

namespace {
// Reference insertion: each beam through BresenhamTraversal and OccupancyGrid::add (bounds
// checked, saturating), beam after beam, misses then the end cell; the same end points as the
// inserter when the pose heading is 0 and the resolution a power of two.
void referenceInsert(const LaserScanData& s, const Pose2D& p, const ScanInserterOptions& o, OccupancyGrid* g) {
  BresenhamTraversal bres;
  std::vector<Cell> ray;
  const double clear_range = std::min(o.max_range, s.range_max);
  for (size_t i = 0; i < s.ranges.size(); ++i) {
    const float r = s.ranges[i];
    if (std::isnan(r) || r == -kInf || (r == kInf && !o.inf_clears)) continue;
    if (std::isfinite(r) && (r < s.range_min || r > s.range_max)) continue;
    const bool hit = std::isfinite(r) && r <= o.max_range;
    const double len = std::isinf(r) ? clear_range : (hit ? static_cast<double>(r) : o.max_range);
    const double a = s.angle_min + static_cast<double>(i) * s.angle_increment;
    bres.traverse(g->toGridX(p.x), g->toGridY(p.y), g->toGridX(p.x + len * std::cos(a)),
                  g->toGridY(p.y + len * std::sin(a)), &ray);
    for (size_t k = 0; k + 1 < ray.size(); ++k) g->add(ray[k].x, ray[k].y, -o.miss_odds);
    g->add(ray.back().x, ray.back().y, hit ? o.hit_odds : -o.miss_odds);
  }
}

OccupancyGrid randomGrid(int w, int h, double res, double ox, double oy, unsigned seed) {
  OccupancyGrid g(w, h, res, ox, oy);
  unsigned x = seed;
  for (auto& c : g.mutableCells()) {
    x = x * 1664525u + 1013904223u;
    const unsigned k = (x >> 16) % 8;
    // Many cells at or next to saturation (and the BotLab -128), the rest anywhere.
    c = static_cast<int8_t>(k == 0 ? 127 : k == 1 ? -127 : k == 2 ? -128 : k == 3 ? 125 : k == 4 ? -126
                                                                                            : static_cast<int>(x >> 24) - 128);
  }
  return g;
}
}  // namespace

// The fast path (two cells per loop iteration, branch-free odd tail, end-cell tables, rays
// clipped to a fixed grid on every side) equals the reference cell for cell, saturation
// included: whole 360-beam scans with hits, long beams and +Inf clearing into a pre-filled
// grid, from poses inside and outside the grid.
TEST(ScanInserter, FastPathEqualsReferenceWithSaturationAndClipping) {
  for (int hit : {3, 120}) {
    ScanInserterOptions o;
    o.max_range = 4.0;
    o.inf_clears = true;
    o.hit_odds = hit;
    o.miss_odds = hit == 3 ? 1 : 127;
    ScanInserter ins(o);
    unsigned x = 99;
    auto uni = [&x]() {
      x = x * 1664525u + 1013904223u;
      return static_cast<double>(x >> 8) / 16777216.0;
    };
    for (int t = 0; t < 40; ++t) {
      OccupancyGrid fast = randomGrid(97, 64, 0.0625, -3.0, -2.0, 5 + t);
      OccupancyGrid ref = fast;
      const LaserScanData s = [&] {
        LaserScanData d = randomScan(100 + t, 360);
        for (size_t i = 0; i < d.ranges.size(); i += 23) d.ranges[i] = kInf;
        return d;
      }();
      // Poses inside the 6.06 x 4 m grid, and outside it (t % 4 == 3).
      const Pose2D p{t % 4 == 3 ? -4.0 : -3.0 + 6.0 * uni(), t % 4 == 3 ? 2.5 : -2.0 + 4.0 * uni(), 0.0};
      for (int rep = 0; rep < 3; ++rep) {
        ins.insert(s, p, &fast);
        referenceInsert(s, p, o, &ref);
      }
      ASSERT_EQ(fast.cells(), ref.cells()) << "hit " << hit << " scan " << t;
    }
  }
}

// Long lines (up to ~16000 cells, the fast path's limit) crossing a fixed grid from outside:
// the 32.32 slope rounding keeps every cell inside the grid exactly Bresenham's.
TEST(ScanInserter, FastPathExactOnLongClippedLines) {
  ScanInserterOptions o;
  o.max_range = 999.0;
  ScanInserter ins(o);
  unsigned x = 4242;
  auto uni = [&x]() {
    x = x * 1664525u + 1013904223u;
    return static_cast<double>(x >> 8) / 16777216.0;
  };
  size_t touched = 0;
  for (int t = 0; t < 300; ++t) {
    OccupancyGrid g(512, 512, 0.0625, -16.0, -16.0);
    // Start 400-500 m away, aim at a random point of the grid, end beyond it.
    const double far = 400.0 + 100.0 * uni(), dir = 2.0 * M_PI * uni();
    const Pose2D p{far * std::cos(dir), far * std::sin(dir), 0.0};
    const double tx = -15.0 + 30.0 * uni(), ty = -15.0 + 30.0 * uni();
    const double ang = std::atan2(ty - p.y, tx - p.x);
    LaserScanData s = oneBeam(static_cast<float>(far + 400.0 * uni()), ang);
    s.range_max = 1000.0;
    OccupancyGrid ref = g;
    ins.insert(s, p, &g);
    referenceInsert(s, p, o, &ref);
    ASSERT_EQ(g.cells(), ref.cells()) << "ray " << t;
    touched += g.count(CellClass::kFree);
  }
  EXPECT_GT(touched, 300u * 400u);  // the lines really crossed the grid
}

// The inner loops on their own: the assembly four-cell loops (x86-64) and the portable C++
// loops give exactly the naive per-cell result, for every remainder of the count, both minor
// directions of y-major lines and both directions of x-major lines, with saturation.
TEST(MissRuns, AssemblyAndPortableLoopsEqualNaive) {
  constexpr int w = 300, h = 300;
  int8_t lut[256];
  for (int v = -128; v <= 127; ++v) lut[static_cast<uint8_t>(static_cast<int8_t>(v))] = static_cast<int8_t>(std::max(-127, v - 2));
  unsigned x = 777;
  auto next = [&x]() {
    x = x * 1664525u + 1013904223u;
    return x >> 8;
  };
  std::vector<int8_t> base(static_cast<size_t>(w) * h);
  for (auto& c : base) c = static_cast<int8_t>(static_cast<int>(next() % 256) - 128);
  for (int t = 0; t < 2000; ++t) {
    const long M = 1 + static_cast<long>(next() % 140), m = static_cast<long>(next() % static_cast<unsigned>(M));
    const long count = static_cast<long>(next() % static_cast<unsigned>(M + 1));  // 0..M cells
    const uint64_t slope = (static_cast<uint64_t>(m) << 32) / static_cast<uint64_t>(M) + 1;
    const long x0 = 150, y0 = 150;
    const bool y_major = t % 2 == 0;
    const long sx = (t / 2) % 2 ? 1 : -1, sy = (t / 4) % 2 ? 1 : -1;
    // Naive: cell k at major k, minor j(k) = (2^31 + k slope) >> 32.
    std::vector<int8_t> naive = base;
    std::vector<long> idx;
    for (long k = 0; k < count; ++k) {
      const long j = static_cast<long>(((1ull << 31) + static_cast<uint64_t>(k) * slope) >> 32);
      const long cx = y_major ? x0 + sx * j : x0 + sx * k, cy = y_major ? y0 + sy * k : y0 + sy * j;
      ASSERT_TRUE(cx >= 0 && cx < w && cy >= 0 && cy < h);
      idx.push_back(cy * w + cx);
      naive[idx.back()] = lut[static_cast<uint8_t>(naive[idx.back()])];
    }
    for (bool portable : {false, true}) {
      std::vector<int8_t> g = base;
      int8_t scratch = 0;
      const uint64_t a = 1ull << 31;
      if (y_major) {
        const long first = y0 * w + x0;
        const uint64_t major_hi = static_cast<uint64_t>(sy * w) << 32;
        const uint64_t z = sx > 0 ? (static_cast<uint64_t>(first) << 32) + a : (static_cast<uint64_t>(first + 1) << 32) + ~a;
        const uint64_t step = sx > 0 ? major_hi + slope : major_hi - slope;
        detail::missYMajor(g.data(), z, step, count, lut, &scratch, portable);
      } else {
        detail::missXMajor(static_cast<int>(sx), g.data(), y0 * w + x0, a, slope, sy * w, count, lut, &scratch, portable);
      }
      ASSERT_EQ(g, naive) << "run " << t << (portable ? " portable" : " assembly") << " count " << count;
    }
  }
  // Both kinds of loop ran: the assembly one where it exists.
#if defined(__x86_64__) && defined(__GNUC__) && !defined(MBOT_MAPPING_NO_ASM)
  EXPECT_TRUE(detail::haveAsmMissLoops());
#else
  EXPECT_FALSE(detail::haveAsmMissLoops());
#endif
}

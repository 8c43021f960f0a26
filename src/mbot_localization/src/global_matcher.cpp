#include "mbot_localization/global_matcher.h"

#include <algorithm>
#include <cmath>
#include <queue>
#include <stdexcept>

#include "mbot_localization/distance_field.h"

namespace mbot_localization {

using mbot_common::Pose2D;

bool GlobalMatcherOptions::valid(std::string* why) const {
  auto bad = [&](const char* m) {
    *why = m;
    return false;
  };
  if (!(sigma > 0.0)) return bad("global sigma must be > 0 m");
  if (!(heading_step > 0.0 && heading_step <= 0.5)) return bad("global heading_step must be in (0, 0.5] rad");
  if (levels < 0 || levels > 12) return bad("global levels must be in [0, 12]");
  if (candidates < 1) return bad("global candidates must be >= 1");
  if (!(min_separation >= 0.0) || !(min_separation_theta >= 0.0)) return bad("global min_separation must be >= 0");
  if (!(min_score_ratio > 0.0 && min_score_ratio <= 1.0)) return bad("global min_score_ratio must be in (0, 1]");
  return true;
}

GlobalMatcher::GlobalMatcher(const GlobalMatcherOptions& opts) : opts_(opts) {
  std::string why;
  if (!opts_.valid(&why)) throw std::invalid_argument(why);
}

void GlobalMatcher::setMap(const mbot_mapping::OccupancyGrid& grid) {
  res_ = grid.resolution();
  const int pad = 1 << opts_.levels;
  // The padded grid: a window that starts left of or below the map is still inside the array.
  width_ = grid.width() + 2 * pad;
  height_ = grid.height() + 2 * pad;
  ox_ = grid.originX() - pad * res_;
  oy_ = grid.originY() - pad * res_;
  const ObstacleDistanceField field(grid, 4.0 * opts_.sigma);
  const size_t n = static_cast<size_t>(width_) * height_;
  levels_.assign(static_cast<size_t>(opts_.levels) + 1, std::vector<float>());
  std::vector<float>& s = levels_[0];
  s.assign(n, 0.0f);
  free_.assign(n, 0);
  const double inv2s2 = 1.0 / (2.0 * opts_.sigma * opts_.sigma);
  const auto& cells = grid.cells();
  for (int y = 0; y < grid.height(); ++y) {
    for (int x = 0; x < grid.width(); ++x) {
      const double d = field.at(x, y);
      const size_t i = static_cast<size_t>(y + pad) * width_ + (x + pad);
      s[i] = d >= field.maxDistance() ? 0.0f : static_cast<float>(std::exp(-d * d * inv2s2));
      free_[i] = cells[static_cast<size_t>(y) * grid.width() + x] < 0;
    }
  }
  // Level k from level k-1: the max of four windows of half the edge.
  for (int k = 1; k <= opts_.levels; ++k) {
    const std::vector<float>& a = levels_[k - 1];
    std::vector<float>& b = levels_[k];
    b.assign(n, 0.0f);
    const int h = 1 << (k - 1);
    for (int y = 0; y < height_; ++y) {
      for (int x = 0; x < width_; ++x) {
        const size_t i = static_cast<size_t>(y) * width_ + x;
        float m = a[i];
        if (x + h < width_) m = std::max(m, a[i + h]);
        if (y + h < height_) {
          m = std::max(m, a[i + static_cast<size_t>(h) * width_]);
          if (x + h < width_) m = std::max(m, a[i + static_cast<size_t>(h) * width_ + h]);
        }
        b[i] = m;
      }
    }
  }
}

std::vector<GlobalCandidate> GlobalMatcher::search(const std::vector<PreparedBeam>& beams, double cx_w, double cy_w,
                                                   double radius) const {
  nodes_ = 0;
  std::vector<GlobalCandidate> out;
  if (!hasMap()) return out;
  std::vector<std::pair<float, float>> pts;  // endpoints in the robot frame
  for (const PreparedBeam& b : beams) {
    if (!b.max_range) pts.push_back({b.ex, b.ey});
  }
  if (pts.empty()) return out;
  const int headings = std::max(1, static_cast<int>(std::lround(2.0 * M_PI / opts_.heading_step)));
  const double step = 2.0 * M_PI / headings;
  // Per heading the endpoints' cell offsets from the robot's cell.
  std::vector<std::vector<std::pair<int, int>>> offsets(static_cast<size_t>(headings));
  for (int j = 0; j < headings; ++j) {
    const double th = -M_PI + j * step, c = std::cos(th), sn = std::sin(th);
    auto& o = offsets[static_cast<size_t>(j)];
    o.reserve(pts.size());
    for (const auto& p : pts) {
      o.push_back({static_cast<int>(std::floor((c * p.first - sn * p.second) / res_ + 0.5)),
                   static_cast<int>(std::floor((sn * p.first + c * p.second) / res_ + 0.5))});
    }
  }
  const double inv_n = 1.0 / static_cast<double>(pts.size());
  auto bound = [&](int k, int x, int y, int j) {
    ++nodes_;
    const std::vector<float>& g = levels_[static_cast<size_t>(k)];
    double sum = 0.0;
    for (const auto& o : offsets[static_cast<size_t>(j)]) {
      const int cx = x + o.first, cy = y + o.second;
      if (cx >= 0 && cy >= 0 && cx < width_ && cy < height_) sum += g[static_cast<size_t>(cy) * width_ + cx];
    }
    return sum * inv_n;
  };
  struct Node {
    double bound;
    int k, x, y, j;
    bool operator<(const Node& o) const { return bound < o.bound; }
  };
  // The search window in cells: the whole padded grid, or the disc's bounding box (tiles
  // outside it are never pushed, leaves outside the disc are skipped).
  const bool windowed = radius >= 0.0;
  const double gx = (cx_w - ox_) / res_ - 0.5, gy = (cy_w - oy_) / res_ - 0.5, gr = radius / res_;
  int x_lo = 0, y_lo = 0, x_hi = width_ - 1, y_hi = height_ - 1;
  if (windowed) {
    x_lo = std::max(0, static_cast<int>(std::floor(gx - gr)));
    y_lo = std::max(0, static_cast<int>(std::floor(gy - gr)));
    x_hi = std::min(width_ - 1, static_cast<int>(std::ceil(gx + gr)));
    y_hi = std::min(height_ - 1, static_cast<int>(std::ceil(gy + gr)));
    if (x_lo > x_hi || y_lo > y_hi) return out;
  }
  auto overlaps = [&](int k, int x, int y) {
    const int e = (1 << k) - 1;
    return x + e >= x_lo && x <= x_hi && y + e >= y_lo && y <= y_hi;
  };
  std::priority_queue<Node> queue;
  const int top = opts_.levels, edge = 1 << top;
  // Root tiles on the level's lattice so that the window's tiles split like the whole map's.
  const int x_first = (x_lo / edge) * edge, y_first = (y_lo / edge) * edge;
  for (int j = 0; j < headings; ++j) {
    for (int y = y_first; y <= y_hi; y += edge) {
      for (int x = x_first; x <= x_hi; x += edge) queue.push({bound(top, x, y, j), top, x, y, j});
    }
  }
  const size_t want = static_cast<size_t>(opts_.candidates);
  auto threshold = [&]() {
    if (out.empty()) return 0.0;
    double t = opts_.min_score_ratio * out.front().score;
    if (out.size() >= want) t = std::max(t, out.back().score);
    return t;
  };
  auto distinct = [&](const Pose2D& a, const Pose2D& b) {
    return std::hypot(a.x - b.x, a.y - b.y) >= opts_.min_separation ||
           std::abs(mbot_common::wrapAngle(a.theta - b.theta)) >= opts_.min_separation_theta;
  };
  while (!queue.empty()) {
    const Node n = queue.top();
    queue.pop();
    if (n.bound <= threshold()) break;  // nothing left can enter the list
    if (n.k == 0) {
      if (!free_[static_cast<size_t>(n.y) * width_ + n.x]) continue;
      if (windowed && std::hypot(n.x - gx, n.y - gy) > gr) continue;
      GlobalCandidate c{{ox_ + (n.x + 0.5) * res_, oy_ + (n.y + 0.5) * res_, mbot_common::wrapAngle(-M_PI + n.j * step)}, n.bound};
      // Best-first: every candidate found later scores at most as well, so a near one is a
      // duplicate of the one already kept.
      bool dup = false;
      for (const GlobalCandidate& o : out) dup = dup || !distinct(o.pose, c.pose);
      if (dup) continue;
      out.push_back(c);
      if (out.size() >= want) break;
      continue;
    }
    const int h = 1 << (n.k - 1);
    for (int dy = 0; dy < 2; ++dy) {
      for (int dx = 0; dx < 2; ++dx) {
        const int x = n.x + dx * h, y = n.y + dy * h;
        if (x >= width_ || y >= height_ || !overlaps(n.k - 1, x, y)) continue;
        const double b = bound(n.k - 1, x, y, n.j);
        if (b > threshold()) queue.push({b, n.k - 1, x, y, n.j});
      }
    }
  }
  const double cut = out.empty() ? 0.0 : opts_.min_score_ratio * out.front().score;
  out.erase(std::remove_if(out.begin(), out.end(), [&](const GlobalCandidate& c) { return c.score < cut; }), out.end());
  return out;
}

}  // namespace mbot_localization

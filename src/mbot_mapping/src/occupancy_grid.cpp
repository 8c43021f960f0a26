#include "mbot_mapping/occupancy_grid.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace mbot_mapping {

bool OccupancyGridOptions::valid(std::string* why) const {
  std::ostringstream m;
  if (!(resolution > 0.0 && resolution <= 10.0)) {
    m << "resolution must be in (0, 10] m, got " << resolution;
  } else if (width < 1 || height < 1) {
    m << "width and height must be >= 1 cell, got " << width << " x " << height;
  } else if (!std::isfinite(origin_x) || !std::isfinite(origin_y)) {
    m << "origin_x and origin_y must be finite, got " << origin_x << ", " << origin_y;
  } else if (grow_margin < 0) {
    m << "grow_margin must be >= 0 cells, got " << grow_margin;
  } else if (max_cells < 1 || static_cast<double>(width) * height > max_cells) {
    m << "max_cells must be >= width*height = " << static_cast<double>(width) * height << ", got "
      << max_cells;
  } else {
    return true;
  }
  if (why) *why = m.str();
  return false;
}

OccupancyGrid::OccupancyGrid(const OccupancyGridOptions& opts) : opts_(opts) {
  std::string why;
  if (!opts_.valid(&why)) throw std::invalid_argument("OccupancyGrid: " + why);
  width_ = opts_.width;
  height_ = opts_.height;
  origin_x_ = opts_.origin_x;
  origin_y_ = opts_.origin_y;
  cells_.assign(static_cast<size_t>(width_) * height_, 0);
}

OccupancyGrid::OccupancyGrid(int width, int height, double resolution, double origin_x, double origin_y)
    : OccupancyGrid([&] {
        OccupancyGridOptions o;
        o.width = width;
        o.height = height;
        o.resolution = resolution;
        o.origin_x = origin_x;
        o.origin_y = origin_y;
        o.grow = false;
        o.max_cells = std::max(1, width) * std::max(1, height);
        return o;
      }()) {}

bool OccupancyGrid::set(int cx, int cy, int8_t value) {
  if (!inside(cx, cy)) return false;
  cells_[index(cx, cy)] = value;
  return true;
}

bool OccupancyGrid::worldToCell(double x, double y, int* cx, int* cy) const {
  const double gx = std::floor(toGridX(x)), gy = std::floor(toGridY(y));
  // Clamp before the cast so far-away points cannot overflow int.
  *cx = static_cast<int>(std::max(-1e9, std::min(1e9, gx)));
  *cy = static_cast<int>(std::max(-1e9, std::min(1e9, gy)));
  return inside(*cx, *cy);
}

bool OccupancyGrid::ensureCovers(double x0, double y0, double x1, double y1) {
  if (!(std::isfinite(x0) && std::isfinite(y0) && std::isfinite(x1) && std::isfinite(y1))) return false;
  int c0, r0, c1, r1;
  const bool a = worldToCell(std::min(x0, x1), std::min(y0, y1), &c0, &r0);
  const bool b = worldToCell(std::max(x0, x1), std::max(y0, y1), &c1, &r1);
  if (a && b) return true;
  if (!opts_.grow) return false;
  const int m = opts_.grow_margin;
  const int add_left = c0 < 0 ? -c0 + m : 0;
  const int add_bottom = r0 < 0 ? -r0 + m : 0;
  const int add_right = c1 >= width_ ? c1 - width_ + 1 + m : 0;
  const int add_top = r1 >= height_ ? r1 - height_ + 1 + m : 0;
  const double new_w = static_cast<double>(width_) + add_left + add_right;
  const double new_h = static_cast<double>(height_) + add_bottom + add_top;
  if (new_w * new_h > opts_.max_cells) return false;
  const int nw = static_cast<int>(new_w), nh = static_cast<int>(new_h);
  std::vector<int8_t> next(static_cast<size_t>(nw) * nh, 0);
  for (int y = 0; y < height_; ++y) {
    std::copy(cells_.begin() + static_cast<long>(y) * width_, cells_.begin() + static_cast<long>(y + 1) * width_,
              next.begin() + static_cast<long>(y + add_bottom) * nw + add_left);
  }
  cells_.swap(next);
  width_ = nw;
  height_ = nh;
  origin_x_ -= add_left * opts_.resolution;
  origin_y_ -= add_bottom * opts_.resolution;
  return true;
}

size_t OccupancyGrid::count(CellClass c) const {
  return static_cast<size_t>(std::count_if(cells_.begin(), cells_.end(), [c](int8_t v) { return classify(v) == c; }));
}

void OccupancyGrid::clear() { std::fill(cells_.begin(), cells_.end(), 0); }

int8_t toOccupancyValue(int8_t log_odds, const OccupancyValueOptions& opts) {
  if (log_odds == 0) return -1;
  if (!opts.probability) return log_odds > 0 ? 100 : 0;
  const double p = 1.0 / (1.0 + std::exp(-static_cast<double>(log_odds) * opts.log_odds_scale));
  return static_cast<int8_t>(std::lround(100.0 * p));
}

std::vector<int8_t> toOccupancyValues(const OccupancyGrid& grid, const OccupancyValueOptions& opts) {
  // A table for all 256 values keeps the probability scale cheap.
  int8_t table[256];
  for (int v = -128; v <= 127; ++v) table[v + 128] = toOccupancyValue(static_cast<int8_t>(v), opts);
  std::vector<int8_t> out(grid.cells().size());
  const auto& c = grid.cells();
  for (size_t i = 0; i < c.size(); ++i) out[i] = table[c[i] + 128];
  return out;
}

int8_t occupancyValueToLogOdds(int8_t value, double log_odds_scale) {
  if (value < 0) return 0;
  if (value >= 100) return OccupancyGrid::kMaxLogOdds;
  if (value == 0) return OccupancyGrid::kMinLogOdds;
  const double p = value / 100.0;
  const double l = std::log(p / (1.0 - p)) / log_odds_scale;
  const long r = std::lround(std::max(-127.0, std::min(127.0, l)));
  return static_cast<int8_t>(r);
}

OccupancyGrid fromOccupancyValues(const std::vector<int8_t>& data, int width, int height, double resolution,
                                  double origin_x, double origin_y, double log_odds_scale) {
  if (width < 1 || height < 1 || data.size() != static_cast<size_t>(width) * height) {
    std::ostringstream m;
    m << "occupancy data has " << data.size() << " values, expected width*height = " << width << "*" << height;
    throw std::invalid_argument(m.str());
  }
  if (!(log_odds_scale > 0.0)) throw std::invalid_argument("log_odds_scale must be > 0");
  OccupancyGrid g(width, height, resolution, origin_x, origin_y);
  int8_t table[256];
  for (int v = -128; v <= 127; ++v) table[v + 128] = occupancyValueToLogOdds(static_cast<int8_t>(v), log_odds_scale);
  auto& cells = g.mutableCells();
  for (size_t i = 0; i < data.size(); ++i) {
    if (data[i] > 100) {
      std::ostringstream m;
      m << "occupancy value " << static_cast<int>(data[i]) << " at index " << i << " is above 100";
      throw std::invalid_argument(m.str());
    }
    cells[i] = table[data[i] + 128];
  }
  return g;
}

}  // namespace mbot_mapping

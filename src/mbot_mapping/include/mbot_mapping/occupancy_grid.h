// Occupancy grid with int8 log-odds cells. Core library: no ROS headers.
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace mbot_mapping {

/// Cell class derived from the log-odds: occupied > 0, free < 0, unknown == 0.
enum class CellClass : int8_t { kUnknown = 0, kFree = 1, kOccupied = 2 };

inline CellClass classify(int8_t log_odds) {
  return log_odds > 0 ? CellClass::kOccupied : (log_odds < 0 ? CellClass::kFree : CellClass::kUnknown);
}

/// Options of an OccupancyGrid.
struct OccupancyGridOptions {
  double resolution = 0.05;  ///< cell edge [m], (0, 10]
  int width = 200;           ///< initial number of columns (x), >= 1
  int height = 200;          ///< initial number of rows (y), >= 1
  double origin_x = -5.0;    ///< world x of the lower-left corner of cell (0, 0) [m]
  double origin_y = -5.0;    ///< world y of the lower-left corner of cell (0, 0) [m]
  bool grow = true;          ///< grow the grid when a scan reaches beyond its edge
  int grow_margin = 40;      ///< cells added beyond the needed extent when growing, >= 0
  int max_cells = 25000000;  ///< growth never makes width*height exceed this, >= width*height
  /// True when every value is in range; otherwise false with the option and range in `why`.
  bool valid(std::string* why) const;
};

/// A 2D grid of int8 log-odds. Cell (cx, cy) covers [origin_x + cx*res, origin_x + (cx+1)*res)
/// x [origin_y + cy*res, ...); row 0 is the lowest y. Updates saturate at [-127, 127]; a loaded
/// cell may hold -128 (BotLab files), which still counts as free.
class OccupancyGrid {
 public:
  static constexpr int kMaxLogOdds = 127;
  static constexpr int kMinLogOdds = -127;

  OccupancyGrid() : OccupancyGrid(OccupancyGridOptions()) {}
  /// Throws std::invalid_argument when the options are invalid.
  explicit OccupancyGrid(const OccupancyGridOptions& opts);
  /// A fixed-size grid, all unknown.
  OccupancyGrid(int width, int height, double resolution, double origin_x, double origin_y);

  int width() const { return width_; }
  int height() const { return height_; }
  double resolution() const { return opts_.resolution; }
  double originX() const { return origin_x_; }
  double originY() const { return origin_y_; }
  bool growing() const { return opts_.grow; }
  const OccupancyGridOptions& options() const { return opts_; }

  bool inside(int cx, int cy) const { return cx >= 0 && cy >= 0 && cx < width_ && cy < height_; }
  /// Log-odds of a cell; 0 (unknown) outside the grid.
  int8_t at(int cx, int cy) const { return inside(cx, cy) ? cells_[index(cx, cy)] : 0; }
  /// Sets a cell (any int8 value, -128 included); false outside the grid.
  bool set(int cx, int cy, int8_t value);
  /// Adds `delta` with saturation at [-127, 127]; false (nothing changed) outside the grid.
  bool add(int cx, int cy, int delta) {
    if (!inside(cx, cy)) return false;
    int8_t& c = cells_[index(cx, cy)];
    int v = static_cast<int>(c) + delta;
    c = static_cast<int8_t>(v > kMaxLogOdds ? kMaxLogOdds : (v < kMinLogOdds ? kMinLogOdds : v));
    return true;
  }
  CellClass cellClass(int cx, int cy) const { return classify(at(cx, cy)); }

  /// Cell containing (x, y) [m] (floor); true when it is inside the grid. The indices are
  /// written even when outside.
  bool worldToCell(double x, double y, int* cx, int* cy) const;
  /// Continuous grid coordinates (cells, cell (i, j) spans [i, i+1) x [j, j+1)).
  double toGridX(double x) const { return (x - origin_x_) / opts_.resolution; }
  double toGridY(double y) const { return (y - origin_y_) / opts_.resolution; }
  /// World coordinates of a cell's centre [m].
  double cellCentreX(int cx) const { return origin_x_ + (cx + 0.5) * opts_.resolution; }
  double cellCentreY(int cy) const { return origin_y_ + (cy + 0.5) * opts_.resolution; }

  /// Makes the grid cover the world box [x0, x1] x [y0, y1] when growing is enabled (adds
  /// grow_margin cells beyond it, keeps every existing cell at its world position). Returns
  /// true when the box is now covered; false when growing is disabled or would exceed
  /// max_cells (the grid is then unchanged).
  bool ensureCovers(double x0, double y0, double x1, double y1);

  /// Raw cells, row-major from the lowest row.
  const std::vector<int8_t>& cells() const { return cells_; }
  std::vector<int8_t>& mutableCells() { return cells_; }
  /// Number of cells in each class.
  size_t count(CellClass c) const;
  /// Sets every cell to unknown.
  void clear();

 private:
  size_t index(int cx, int cy) const { return static_cast<size_t>(cy) * width_ + cx; }

  OccupancyGridOptions opts_;
  int width_ = 0;
  int height_ = 0;
  double origin_x_ = 0.0;
  double origin_y_ = 0.0;
  std::vector<int8_t> cells_;
};

/// How log-odds become nav_msgs/OccupancyGrid values.
struct OccupancyValueOptions {
  /// false: trinary (occupied 100, free 0, unknown -1). true: probability scale, round(100 * p)
  /// with p = 1 / (1 + exp(-log_odds * log_odds_scale)) for every known cell (0 stays -1).
  bool probability = false;
  double log_odds_scale = 0.1;  ///< natural log-odds per int8 unit for the probability scale, > 0
};

/// The nav_msgs/OccupancyGrid value of one cell (-1, or 0..100).
int8_t toOccupancyValue(int8_t log_odds, const OccupancyValueOptions& opts = OccupancyValueOptions());
/// All cells, row-major from the lowest row (the nav_msgs/OccupancyGrid data layout).
std::vector<int8_t> toOccupancyValues(const OccupancyGrid& grid,
                                      const OccupancyValueOptions& opts = OccupancyValueOptions());
/// Inverse of the probability scale: -1 (or any negative) -> 0 (unknown); v in [0, 100] ->
/// round(logit(v / 100) / log_odds_scale) clamped to [-127, 127] (0 -> -127, 100 -> 127, 50 -> 0).
int8_t occupancyValueToLogOdds(int8_t value, double log_odds_scale = 0.1);
/// A fixed-size grid from nav_msgs/OccupancyGrid-style values (row-major from the lowest row)
/// through occupancyValueToLogOdds. Throws std::invalid_argument when the data size differs from
/// width*height or a value exceeds 100.
OccupancyGrid fromOccupancyValues(const std::vector<int8_t>& data, int width, int height, double resolution,
                                  double origin_x, double origin_y, double log_odds_scale = 0.1);

}  // namespace mbot_mapping

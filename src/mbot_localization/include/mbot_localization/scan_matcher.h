// Correlative scan matching of a scan's end points against an occupancy grid (Olson, "Real-time
// correlative scan matching", ICRA 2009, in a coarse-to-fine form): every rotation in a window is
// tried, and for each every cell offset in a translation window; the score of a pose is the mean
// over the points of exp(-d^2 / (2 sigma^2)), d the distance from the point's cell to the nearest
// occupied cell. A coarse pass with a wide sigma finds candidate poses, a fine pass with a narrow
// sigma ranks them. Used by SLAM for loop closures. Core library: no ROS headers.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "mbot_common/pose2d.h"
#include "mbot_localization/particle.h"
#include "mbot_mapping/occupancy_grid.h"

namespace mbot_localization {

struct ScanMatcherOptions {
  double window_xy = 0.5;       ///< search half-width in x and y [m], >= 0
  double window_theta = 0.35;   ///< search half-width in heading [rad], >= 0
  double coarse_sigma = 0.15;   ///< score width of the coarse pass [m], > 0
  double fine_sigma = 0.05;     ///< score width of the fine pass and the final score [m], > 0
  int coarse_step_cells = 2;    ///< translation step of the coarse pass [cells], >= 1
  double coarse_step_theta = 0.02;  ///< heading step of the coarse pass [rad], > 0
  int candidates = 6;           ///< coarse candidates refined by the fine pass, >= 1
  int max_points = 200;         ///< scan points used (evenly subsampled), >= 10
  /// A second candidate farther than this [m] from the best ...
  double ambiguity_distance = 0.3;
  /// ... with a fine score above this fraction of the best makes the match ambiguous, (0, 1].
  double ambiguity_ratio = 0.95;
  bool valid(std::string* why) const;
};

struct ScanMatch {
  bool ok = false;            ///< a pose was found (false: no points or no map)
  mbot_common::Pose2D pose;                ///< best robot pose
  double score = 0.0;         ///< fine score of the best pose, [0, 1]
  double second_score = 0.0;  ///< best fine score of a distinct candidate (ambiguity)
  int points = 0;
};

class ScanMatcher {
 public:
  explicit ScanMatcher(const ScanMatcherOptions& opts = ScanMatcherOptions());
  const ScanMatcherOptions& options() const { return opts_; }
  /// The grid to match against (cells with log-odds > 0 are obstacles).
  void setGrid(const mbot_mapping::OccupancyGrid& grid);
  bool hasGrid() const { return width_ > 0; }
  /// Matches points given in the robot frame around `guess` (the robot pose in the grid frame)
  /// within +- window_xy [m] (negative: the options' window_xy) and +- window_theta (the final
  /// sub-cell polish moves it by at most one more cell and a fine heading step). The guess
  /// itself, polished, is one of the candidates: the result never scores below it.
  ScanMatch match(const std::vector<std::pair<float, float>>& points, const mbot_common::Pose2D& guess, double window_xy = -1.0) const;
  /// Fine score of one pose (bilinear interpolation between cell centres).
  double score(const std::vector<std::pair<float, float>>& points, const mbot_common::Pose2D& pose) const;
  /// Hill-climbs the fine score from `start` (steps halve from step_xy [m] / step_theta [rad]
  /// down to 2% of a cell): sub-cell precision, which a per-cell likelihood field lacks. With
  /// max_shift_xy / max_shift_theta > 0 it never leaves that box around `start` (40 steps of
  /// half a cell otherwise walk up to 20 cells, along a corridor into the next maze cell).
  mbot_common::Pose2D polish(const std::vector<std::pair<float, float>>& points, const mbot_common::Pose2D& start, double step_xy,
                double step_theta, double* final_score = nullptr, double max_shift_xy = 0.0,
                double max_shift_theta = 0.0) const;
  /// Covariance of a matched pose from the shape of the score around it (Olson 2009): the
  /// scan's likelihood L(p) = prod_i (0.9 s_i(p) + 0.1)^w, s_i the interpolated fine score of
  /// point i and w = min(1, independent_points / points) (neighbouring beams are not independent
  /// evidence), is evaluated on the (2 half + 1)^3 poses around `pose` spaced step_xy [m] and
  /// step_theta [rad]; the result is that distribution's covariance (x, y, theta in the grid's
  /// frame, row-major). Along a featureless corridor the score is flat and the variance in that
  /// direction is the window's ((2 half + 1) step)^2 / 12; across it, small.
  std::array<double, 9> covariance(const std::vector<std::pair<float, float>>& points, const mbot_common::Pose2D& pose,
                                   double step_xy, double step_theta, int half, double independent_points) const;

 private:
  struct Candidate {
    double score;
    int ix, iy, it;
  };
  double scoreAt(const std::vector<float>& table, const std::vector<std::pair<float, float>>& pts, double x, double y,
                 double theta) const;
  /// Bilinear interpolation of `table` between cell centres at world point (wx, wy); false
  /// (value untouched) outside the grid's inner cells.
  bool interpolate(const std::vector<float>& table, double wx, double wy, double* value) const;
  /// The points evenly subsampled to at most max_points.
  std::vector<std::pair<float, float>> subsample(const std::vector<std::pair<float, float>>& points) const;
  ScanMatcherOptions opts_;
  int width_ = 0, height_ = 0;
  double res_ = 0.05, origin_x_ = 0.0, origin_y_ = 0.0;
  std::vector<float> coarse_, fine_;  ///< per-cell scores
};

}  // namespace mbot_localization

// PNG plots for the evaluation tools (OpenCV): trajectory against reference (left) and an
// error over time (right).
#pragma once

#include <string>
#include <vector>

namespace mbot_localization {

struct PlotSeries {
  std::vector<double> x, y;
  std::string label;
};

/// Writes the PNG; throws std::runtime_error when it cannot be written.
void plotTrajectoryAndError(const std::string& path, const std::string& title, const PlotSeries& estimate,
                            const PlotSeries& reference, const PlotSeries& error, const std::string& error_unit);

}  // namespace mbot_localization

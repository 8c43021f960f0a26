// Geometry of an axis-aligned 2D grid: size, resolution, origin, world <-> cell conversion.
// Core library: no ROS.
#pragma once

#include <cmath>
#include <cstddef>
#include <string>

namespace mbot_common {

/// Cell (cx, cy) covers [origin_x + cx * resolution, origin_x + (cx + 1) * resolution) in x (and
/// likewise in y); cells are stored row-major, row 0 at origin_y (the nav_msgs/OccupancyGrid
/// layout). The origin is the corner of cell (0, 0); grids are never rotated.
struct GridGeometry {
  int width = 0;
  int height = 0;
  double resolution = 0.05;  ///< [m]
  double origin_x = 0.0;     ///< [m]
  double origin_y = 0.0;     ///< [m]

  bool inside(int cx, int cy) const { return cx >= 0 && cy >= 0 && cx < width && cy < height; }
  /// Cell containing (x, y) (floor); true when inside. Indices are written even when outside
  /// (clamped to +-1e9); NaN is never inside (indices -1).
  bool worldToCell(double x, double y, int* cx, int* cy) const {
    const double gx = std::floor((x - origin_x) / resolution);
    const double gy = std::floor((y - origin_y) / resolution);
    if (!std::isfinite(gx) || !std::isfinite(gy)) {
      *cx = *cy = -1;
      return false;
    }
    constexpr double kBig = 1e9;
    *cx = static_cast<int>(gx < -kBig ? -kBig : (gx > kBig ? kBig : gx));
    *cy = static_cast<int>(gy < -kBig ? -kBig : (gy > kBig ? kBig : gy));
    return inside(*cx, *cy);
  }
  double cellCentreX(int cx) const { return origin_x + (cx + 0.5) * resolution; }
  double cellCentreY(int cy) const { return origin_y + (cy + 0.5) * resolution; }
  size_t index(int cx, int cy) const { return static_cast<size_t>(cy) * width + cx; }
  size_t size() const { return static_cast<size_t>(width) * height; }
  double widthMeters() const { return width * resolution; }
  double heightMeters() const { return height * resolution; }
  bool operator==(const GridGeometry& o) const {
    return width == o.width && height == o.height && resolution == o.resolution && origin_x == o.origin_x &&
           origin_y == o.origin_y;
  }
  bool operator!=(const GridGeometry& o) const { return !(*this == o); }
  /// False (with the reason) when the size is negative, the resolution not finite and > 0, or
  /// the origin not finite.
  bool valid(std::string* why = nullptr) const;
};

/// The shortest decimal that reads back as `f` (0.05f -> 0.05, not 0.0500000007): message
/// resolutions are float32, files and options double.
double floatToShortestDouble(float f);

}  // namespace mbot_common

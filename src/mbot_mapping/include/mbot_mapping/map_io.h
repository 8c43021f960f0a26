// Map files: map_server PGM+YAML and the BotLab `.map` text grid. Core library: no ROS.
// Every loader throws MapFileError with the file, the line or key, and what was expected.
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "mbot_common/grid_geometry.h"
#include "mbot_mapping/occupancy_grid.h"

namespace mbot_mapping {

class MapFileError : public std::runtime_error {
 public:
  explicit MapFileError(const std::string& what) : std::runtime_error(what) {}
};

/// The content of a nav_msgs/OccupancyGrid without ROS: values -1 (unknown) or 0..100,
/// row-major from the lowest row (y), origin = pose of the lower-left corner of cell (0, 0).
struct OccupancyMap {
  int width = 0;
  int height = 0;
  double resolution = 0.05;  ///< [m]
  double origin_x = 0.0;     ///< [m]
  double origin_y = 0.0;     ///< [m]
  double origin_yaw = 0.0;   ///< [rad]: a map_server file's yaw; a grid or a grid message has none
  std::vector<int8_t> data;
  /// The grid geometry (origin_yaw is not part of it: check it before using the geometry).
  mbot_common::GridGeometry geometry() const {
    mbot_common::GridGeometry g;
    g.width = width;
    g.height = height;
    g.resolution = resolution;
    g.origin_x = origin_x;
    g.origin_y = origin_y;
    return g;
  }
};

enum class MapMode { kTrinary, kScale, kRaw };
bool parseMapMode(const std::string& s, MapMode* mode);
const char* mapModeName(MapMode m);

/// The keys of a map_server YAML file.
struct MapServerMeta {
  std::string image;           ///< as written in the YAML
  std::string image_path;      ///< resolved (relative to the YAML's directory)
  double resolution = 0.05;    ///< [m/pixel]
  double origin[3] = {0, 0, 0};  ///< x [m], y [m], yaw [rad]
  bool negate = false;
  double occupied_thresh = 0.65;
  double free_thresh = 0.196;
  MapMode mode = MapMode::kTrinary;
};

/// Loads a map_server map with map_server's rules: p = (maxval - pixel) / maxval (pixel / maxval
/// with negate); p > occupied_thresh -> 100, p < free_thresh -> 0, otherwise -1 (trinary) or
/// 1 + 98 (p - free) / (occ - free) (scale); raw: the pixel value itself (8-bit images only,
/// 0..100 or 255 = unknown). The image's first row is the highest y. PGM images only (P5 8/16
/// bit or P2). Throws MapFileError.
OccupancyMap loadMapServer(const std::string& yaml_path, MapServerMeta* meta = nullptr);

struct MapServerSaveOptions {
  MapMode mode = MapMode::kTrinary;
  double occupied_thresh = 0.65;  ///< values >= 100 * this are written occupied (trinary)
  double free_thresh = 0.196;     ///< values <= 100 * this are written free (trinary)
  bool valid(std::string* why) const;
};

/// Writes `yaml_path` and an 8-bit P5 image next to it (same stem, ".pgm"; the YAML names it
/// relative to itself). Trinary: occupied pixel 0, free 254, unknown 205 (or the midpoint of
/// the thresholds when 205 would not read back as unknown); scale: pixel = 255 (100 - v) / 100
/// (a grey PGM cannot hold unknown in scale mode: unknown is written as 205 and reads back as 1);
/// raw: pixel = v, unknown 255. The thresholds written are the ones used. Throws MapFileError
/// when a file cannot be written or the options are invalid.
void saveMapServer(const OccupancyMap& map, const std::string& yaml_path,
                   const MapServerSaveOptions& opts = MapServerSaveOptions());

/// BotLab `.map`: first line "origin_x origin_y width height meters_per_cell", then `height`
/// rows (the first at the lowest y) of `width` integers in [-128, 127]. Values are kept exactly.
OccupancyGrid loadBotlabMap(const std::string& path);
void saveBotlabMap(const OccupancyGrid& grid, const std::string& path);

/// Grid <-> occupancy values (see toOccupancyValues / fromOccupancyValues). A grid is never
/// rotated: fromOccupancyMap throws std::invalid_argument for a non-zero (or NaN) origin_yaw.
OccupancyMap toOccupancyMap(const OccupancyGrid& grid, const OccupancyValueOptions& opts = OccupancyValueOptions());
OccupancyGrid fromOccupancyMap(const OccupancyMap& map, double log_odds_scale = 0.1);

/// By extension: ".yaml"/".yml" (map_server) or ".map" (BotLab). Map files may have a rotated
/// origin (map_server's yaw), grids may not: with `origin_yaw` the file's yaw is returned there
/// (the caller keeps it, e.g. to write it back); without, a rotated file is a MapFileError
/// naming the file. Throws MapFileError (also for an unknown extension). saveAnyMap writes
/// `origin_yaw` into a map_server file; a .map file has none (non-zero: MapFileError).
OccupancyGrid loadAnyMap(const std::string& path, double* origin_yaw = nullptr);
void saveAnyMap(const OccupancyGrid& grid, const std::string& path, double origin_yaw = 0.0,
                const MapServerSaveOptions& opts = MapServerSaveOptions());

}  // namespace mbot_mapping

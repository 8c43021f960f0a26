// Test grids from text: '#' occupied (100), '.' free (0), '?' unknown (-1); the first string is
// row 0 (lowest y). Resolution 0.05 m, origin (0, 0).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "mbot_common/grid_geometry.h"

namespace mbot_explore_test {

struct TextGrid {
  mbot_common::GridGeometry geometry;
  std::vector<int8_t> values;
  int8_t& at(int x, int y) { return values[geometry.index(x, y)]; }
};

inline TextGrid fromText(const std::vector<std::string>& rows, double resolution = 0.05) {
  TextGrid g;
  g.geometry.width = static_cast<int>(rows.at(0).size());
  g.geometry.height = static_cast<int>(rows.size());
  g.geometry.resolution = resolution;
  g.values.resize(g.geometry.size());
  for (int y = 0; y < g.geometry.height; ++y)
    for (int x = 0; x < g.geometry.width; ++x) {
      const char c = rows[y].at(x);
      g.at(x, y) = c == '#' ? 100 : (c == '?' ? -1 : 0);
    }
  return g;
}

/// A width x height grid filled with `v`.
inline TextGrid filled(int width, int height, int8_t v, double resolution = 0.05) {
  TextGrid g;
  g.geometry.width = width;
  g.geometry.height = height;
  g.geometry.resolution = resolution;
  g.values.assign(g.geometry.size(), v);
  return g;
}

}  // namespace mbot_explore_test

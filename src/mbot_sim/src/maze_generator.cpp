#include "mbot_sim/maze_generator.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <random>
#include <sstream>

namespace mbot_sim {
namespace {

// Uniform-ish integer in [0, n) from the raw generator output (fully specified by the standard,
// so every platform builds the same maze; the modulo bias is irrelevant here).
uint32_t below(std::mt19937* rng, size_t n) { return static_cast<uint32_t>((*rng)() % static_cast<uint32_t>(n)); }

template <typename T>
void shuffle(std::vector<T>* v, std::mt19937* rng) {  // Fisher-Yates
  for (size_t i = v->size(); i > 1; --i) std::swap((*v)[i - 1], (*v)[below(rng, i)]);
}

constexpr int kDx[4] = {1, 0, -1, 0};
constexpr int kDy[4] = {0, 1, 0, -1};

// Removes (or sets) the wall on side `dir` of (cx, cy); the neighbour must exist.
void setWall(Maze* m, int cx, int cy, int dir, bool present) {
  const uint8_t v = present ? 1 : 0;
  switch (dir) {
    case 0: m->east[m->index(cx, cy)] = v; break;
    case 1: m->north[m->index(cx, cy)] = v; break;
    case 2: m->east[m->index(cx - 1, cy)] = v; break;
    default: m->north[m->index(cx, cy - 1)] = v; break;
  }
}

// True when the open (non-closed) cells are 4-connected on the grid, ignoring walls.
bool openCellsConnected(const Maze& m) {
  const int n = m.nx * m.ny;
  std::vector<uint8_t> seen(static_cast<size_t>(n), 0);
  std::deque<int> q{m.index(m.start_cx, m.start_cy)};
  seen[q.front()] = 1;
  int count = 1;
  while (!q.empty()) {
    const int i = q.front();
    q.pop_front();
    const int cx = i % m.nx, cy = i / m.nx;
    for (int d = 0; d < 4; ++d) {
      const int nx = cx + kDx[d], ny = cy + kDy[d];
      if (!m.inside(nx, ny)) continue;
      const int j = m.index(nx, ny);
      if (seen[j] || m.closed[j]) continue;
      seen[j] = 1;
      ++count;
      q.push_back(j);
    }
  }
  int open = 0;
  for (uint8_t c : m.closed) open += c ? 0 : 1;
  return count == open;
}

// Grid cell indices [lo, hi] whose centres lie in [a, b] along one axis (centre of cell i is
// c0 + i * res); at least the cell containing the middle, so a thin wall never vanishes.
std::pair<int, int> cellSpan(double a, double b, double c0, double res, int n) {
  int lo = static_cast<int>(std::ceil((a - c0) / res - 1e-9));
  int hi = static_cast<int>(std::floor((b - c0) / res + 1e-9));
  if (lo > hi) lo = hi = static_cast<int>(std::lround((0.5 * (a + b) - c0) / res));
  return {std::max(lo, 0), std::min(hi, n - 1)};
}

}  // namespace

bool MazeOptions::valid(std::string* why) const {
  mbot_common::ParamCheck c(why);
  c.atLeast("maze_seed", maze_seed, 0.0)
      .range("maze_cells", maze_cells, 2.0, 20.0)
      .require(maze_cells_y == 0 || (maze_cells_y >= 2 && maze_cells_y <= 20),
               "maze_cells_y must be 0 (= maze_cells) or in [2, 20], got " + std::to_string(maze_cells_y))
      .range("maze_cell_size", maze_cell_size, 0.3, 2.0, "m")
      .range("maze_wall_thickness", maze_wall_thickness, 0.005, 0.3, "m");
  if (!c.ok()) return false;
  const int nx = cellsX(), ny = cellsY();
  c.require(maze_cell_size - maze_wall_thickness >= 0.2 - 1e-12,
            "maze_cell_size - maze_wall_thickness (the corridor width) must be >= 0.2 m, got " +
                mbot_common::ParamRecorder::number(maze_cell_size - maze_wall_thickness) + " m")
      .range("maze_loops", maze_loops, 0.0, 1.0)
      .range("maze_rooms", maze_rooms, 0.0, static_cast<double>((nx - 1) * (ny - 1)))
      .require(maze_start == "corner" || maze_start == "middle",
               "maze_start must be 'corner' or 'middle', got '" + maze_start + "'")
      .range("maze_closed_rooms", maze_closed_rooms, 0.0, static_cast<double>(nx * ny - 1));
  return c.ok();
}

bool Maze::wall(int cx, int cy, int dir) const {
  switch (dir) {
    case 0: return cx + 1 >= nx || east[index(cx, cy)] != 0;
    case 1: return cy + 1 >= ny || north[index(cx, cy)] != 0;
    case 2: return cx <= 0 || east[index(cx - 1, cy)] != 0;
    default: return cy <= 0 || north[index(cx, cy - 1)] != 0;
  }
}

int Maze::innerWalls() const {
  int n = 0;
  for (int cy = 0; cy < ny; ++cy) {
    for (int cx = 0; cx < nx; ++cx) {
      if (cx + 1 < nx && east[index(cx, cy)]) ++n;
      if (cy + 1 < ny && north[index(cx, cy)]) ++n;
    }
  }
  return n;
}

std::vector<uint8_t> Maze::reachableFrom(int cx, int cy) const {
  std::vector<uint8_t> seen(static_cast<size_t>(nx) * ny, 0);
  if (!inside(cx, cy)) return seen;
  std::deque<std::pair<int, int>> q{{cx, cy}};
  seen[index(cx, cy)] = 1;
  while (!q.empty()) {
    const auto [x, y] = q.front();
    q.pop_front();
    for (int d = 0; d < 4; ++d) {
      if (wall(x, y, d)) continue;
      const int x2 = x + kDx[d], y2 = y + kDy[d];
      if (seen[index(x2, y2)]) continue;
      seen[index(x2, y2)] = 1;
      q.emplace_back(x2, y2);
    }
  }
  return seen;
}

Maze generateMaze(const MazeOptions& o) {
  std::string why;
  if (!o.valid(&why)) throw WorldError("world 'maze_gen': " + why);
  Maze m;
  m.nx = o.cellsX();
  m.ny = o.cellsY();
  if (o.maze_start == "middle") {
    m.start_cx = (m.nx - 1) / 2;
    m.start_cy = (m.ny - 1) / 2;
  }
  const size_t n = static_cast<size_t>(m.nx) * m.ny;
  m.east.assign(n, 1);
  m.north.assign(n, 1);
  m.closed.assign(n, 0);
  std::mt19937 rng(static_cast<uint32_t>(o.maze_seed));
  const int start = m.index(m.start_cx, m.start_cy);

  // 1. Closed cells, chosen so that the other open cells stay connected (a non-start leaf of a
  // spanning tree of the open cells always qualifies, so this never fails).
  for (int k = 0; k < o.maze_closed_rooms; ++k) {
    std::vector<int> cand;
    for (int i = 0; i < static_cast<int>(n); ++i) {
      if (i != start && !m.closed[i]) cand.push_back(i);
    }
    shuffle(&cand, &rng);
    bool placed = false;
    for (int i : cand) {
      m.closed[i] = 1;
      if (openCellsConnected(m)) {
        placed = true;
        break;
      }
      m.closed[i] = 0;
    }
    if (!placed) throw WorldError("world 'maze_gen': cannot place maze_closed_rooms = " + std::to_string(o.maze_closed_rooms));
  }

  // 2. The perfect maze on the open cells: randomized depth-first search from the start.
  std::vector<uint8_t> seen(n, 0);
  std::vector<std::pair<int, int>> stack{{m.start_cx, m.start_cy}};
  seen[start] = 1;
  while (!stack.empty()) {
    const auto [cx, cy] = stack.back();
    int dirs[4];
    int nd = 0;
    for (int d = 0; d < 4; ++d) {
      const int x2 = cx + kDx[d], y2 = cy + kDy[d];
      if (m.inside(x2, y2) && !seen[m.index(x2, y2)] && !m.closed[m.index(x2, y2)]) dirs[nd++] = d;
    }
    if (nd == 0) {
      stack.pop_back();
      continue;
    }
    const int d = dirs[below(&rng, static_cast<size_t>(nd))];
    setWall(&m, cx, cy, d, false);
    const int x2 = cx + kDx[d], y2 = cy + kDy[d];
    seen[m.index(x2, y2)] = 1;
    stack.emplace_back(x2, y2);
  }

  // 3. Loops: a fraction of the inner walls still standing between two open cells (not those
  // of a boxed start) is removed.
  struct Slot {
    int cx, cy, dir;
  };
  auto boxedStartSide = [&](int cx, int cy, int d) {
    return o.maze_boxed_start && ((cx == m.start_cx && cy == m.start_cy) ||
                                  (cx + kDx[d] == m.start_cx && cy + kDy[d] == m.start_cy));
  };
  std::vector<Slot> standing;
  for (int cy = 0; cy < m.ny; ++cy) {
    for (int cx = 0; cx < m.nx; ++cx) {
      for (int d = 0; d < 2; ++d) {
        const int x2 = cx + kDx[d], y2 = cy + kDy[d];
        if (!m.inside(x2, y2) || !m.wall(cx, cy, d)) continue;
        if (m.closed[m.index(cx, cy)] || m.closed[m.index(x2, y2)] || boxedStartSide(cx, cy, d)) continue;
        standing.push_back({cx, cy, d});
      }
    }
  }
  shuffle(&standing, &rng);
  m.loops_removed = static_cast<int>(std::lround(o.maze_loops * static_cast<double>(standing.size())));
  for (int i = 0; i < m.loops_removed; ++i) setWall(&m, standing[i].cx, standing[i].cy, standing[i].dir, false);

  // 4. Rooms: open 2 x 2 blocks of open cells (not containing a boxed start), not overlapping
  // while possible.
  std::vector<std::pair<int, int>> blocks;
  for (int cy = 0; cy + 1 < m.ny; ++cy) {
    for (int cx = 0; cx + 1 < m.nx; ++cx) {
      bool ok = true;
      for (int k = 0; k < 4 && ok; ++k) {
        const int x = cx + (k & 1), y = cy + (k >> 1);
        ok = !m.closed[m.index(x, y)] && !(o.maze_boxed_start && x == m.start_cx && y == m.start_cy);
      }
      if (ok) blocks.emplace_back(cx, cy);
    }
  }
  if (static_cast<int>(blocks.size()) < o.maze_rooms) {
    std::ostringstream msg;
    msg << "world 'maze_gen': maze_rooms = " << o.maze_rooms << " but only " << blocks.size()
        << " 2 x 2 blocks of open cells exist (fewer rooms, more cells or fewer maze_closed_rooms)";
    throw WorldError(msg.str());
  }
  shuffle(&blocks, &rng);
  std::vector<uint8_t> in_room(n, 0), used(blocks.size(), 0);
  for (int pass = 0; pass < 2 && static_cast<int>(m.rooms.size()) < o.maze_rooms; ++pass) {
    for (size_t b = 0; b < blocks.size() && static_cast<int>(m.rooms.size()) < o.maze_rooms; ++b) {
      if (used[b]) continue;
      const auto [cx, cy] = blocks[b];
      const int cells[4] = {m.index(cx, cy), m.index(cx + 1, cy), m.index(cx, cy + 1), m.index(cx + 1, cy + 1)};
      if (pass == 0 && std::any_of(cells, cells + 4, [&](int i) { return in_room[i] != 0; })) continue;
      used[b] = 1;
      for (int i : cells) in_room[i] = 1;
      m.rooms.push_back(blocks[b]);
      setWall(&m, cx, cy, 0, false);
      setWall(&m, cx, cy + 1, 0, false);
      setWall(&m, cx, cy, 1, false);
      setWall(&m, cx + 1, cy, 1, false);
    }
  }

  // 5. The boxed-in start.
  if (o.maze_boxed_start) {
    for (int d = 0; d < 4; ++d) {
      if (m.inside(m.start_cx + kDx[d], m.start_cy + kDy[d])) setWall(&m, m.start_cx, m.start_cy, d, true);
    }
  }
  return m;
}

GridWorld rasterizeMaze(const Maze& m, const MazeOptions& o, double res) {
  if (!(res >= 0.005 && res <= 0.1)) {
    std::ostringstream msg;
    msg << "world 'maze_gen': resolution must be in [0.005, 0.1] m, got " << res;
    throw WorldError(msg.str());
  }
  const double s = o.maze_cell_size, h = 0.5 * o.maze_wall_thickness, margin = 0.1;
  // Wall centre lines: x = (i - start_cx - 0.5) s for i in [0, nx], likewise y.
  const double x0 = (-m.start_cx - 0.5) * s, y0 = (-m.start_cy - 0.5) * s;
  const double x1 = x0 + m.nx * s, y1 = y0 + m.ny * s;
  const double xmin = x0 - h - margin, ymin = y0 - h - margin, xmax = x1 + h + margin, ymax = y1 + h + margin;
  const double cells = std::ceil((xmax - xmin) / res + 2) * std::ceil((ymax - ymin) / res + 2);
  if (cells > 25e6) {
    std::ostringstream msg;
    msg << "world 'maze_gen': " << (xmax - xmin) << " x " << (ymax - ymin) << " m at resolution " << res
        << " m is more than 25 million cells (use a coarser resolution or fewer / smaller cells)";
    throw WorldError(msg.str());
  }
  // Cell centres on multiples of the resolution (as boundedGrid in world.cpp).
  const double cx0 = std::floor(xmin / res) * res, cy0 = std::floor(ymin / res) * res;
  const int w = static_cast<int>(std::ceil((xmax - cx0) / res)) + 2;
  const int hgt = static_cast<int>(std::ceil((ymax - cy0) / res)) + 2;
  GridWorld g(w, hgt, res, cx0 - 0.5 * res, cy0 - 0.5 * res);
  // The grid columns (rows) of each wall centre line, computed once, so that crossing walls
  // share their cells and every corner is closed.
  std::vector<std::pair<int, int>> cols(static_cast<size_t>(m.nx) + 1), rows(static_cast<size_t>(m.ny) + 1);
  for (int i = 0; i <= m.nx; ++i) cols[i] = cellSpan(x0 + i * s - h, x0 + i * s + h, cx0, res, w);
  for (int j = 0; j <= m.ny; ++j) rows[j] = cellSpan(y0 + j * s - h, y0 + j * s + h, cy0, res, hgt);
  auto fill = [&](int ix0, int ix1, int iy0, int iy1) {
    for (int iy = iy0; iy <= iy1; ++iy) {
      for (int ix = ix0; ix <= ix1; ++ix) g.setOccupied(ix, iy, true);
    }
  };
  // A wall on the line between cells reaches the far faces of the two crossing lines (the
  // thickness extension at both ends); west and south sides only on the border (the neighbour
  // draws the others).
  for (int cy = 0; cy < m.ny; ++cy) {
    for (int cx = 0; cx < m.nx; ++cx) {
      if (m.wall(cx, cy, 0)) fill(cols[cx + 1].first, cols[cx + 1].second, rows[cy].first, rows[cy + 1].second);
      if (m.wall(cx, cy, 1)) fill(cols[cx].first, cols[cx + 1].second, rows[cy + 1].first, rows[cy + 1].second);
      if (cx == 0) fill(cols[0].first, cols[0].second, rows[cy].first, rows[cy + 1].second);
      if (cy == 0) fill(cols[cx].first, cols[cx + 1].second, rows[0].first, rows[0].second);
    }
  }
  g.setName("maze_gen");
  return g;
}

GridWorld makeMazeWorld(const MazeOptions& o, double resolution) {
  return rasterizeMaze(generateMaze(o), o, resolution);
}

}  // namespace mbot_sim

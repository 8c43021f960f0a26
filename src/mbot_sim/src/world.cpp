#include "mbot_sim/world.h"

#include "mbot_sim/maze_generator.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <limits>
#include <sstream>

#include "yaml_file.h"

namespace mbot_sim {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Squared distance transform of one line (Felzenszwalb & Huttenlocher 2012):
// d[q] = min_p (q - p)^2 + f[p], in O(n) with the lower envelope of parabolas.
void distanceTransform1d(const std::vector<double>& f, int n, std::vector<double>* d,
                         std::vector<int>* v, std::vector<double>* z) {
  int k = 0;
  (*v)[0] = 0;
  (*z)[0] = -kInf;
  (*z)[1] = kInf;
  for (int q = 1; q < n; ++q) {
    double s;
    while (true) {
      const int p = (*v)[k];
      s = ((f[q] + static_cast<double>(q) * q) - (f[p] + static_cast<double>(p) * p)) / (2.0 * (q - p));
      if (s <= (*z)[k]) {
        --k;  // z[0] is -inf, so k never goes below 0
      } else {
        break;
      }
    }
    ++k;
    (*v)[k] = q;
    (*z)[k] = s;
    (*z)[k + 1] = kInf;
  }
  k = 0;
  for (int q = 0; q < n; ++q) {
    while ((*z)[k + 1] < q) ++k;
    const int p = (*v)[k];
    (*d)[q] = static_cast<double>(q - p) * (q - p) + f[p];
  }
}

std::string dirName(const std::string& path) {
  const size_t slash = path.find_last_of('/');
  return slash == std::string::npos ? std::string(".") : path.substr(0, slash);
}

// Reads the next header token of a PNM file, skipping whitespace and comments.
bool nextPnmToken(std::istream& in, std::string* tok) {
  tok->clear();
  int c;
  while ((c = in.get()) != EOF) {
    if (c == '#') {
      while ((c = in.get()) != EOF && c != '\n') {
      }
    } else if (!std::isspace(c)) {
      break;
    }
  }
  if (c == EOF) return false;
  tok->push_back(static_cast<char>(c));
  while ((c = in.peek()) != EOF && !std::isspace(c) && c != '#') tok->push_back(static_cast<char>(in.get()));
  return true;
}

bool parsePositiveInt(const std::string& s, long* out) {
  if (s.empty() || s.size() > 9) return false;
  for (char ch : s) if (!std::isdigit(static_cast<unsigned char>(ch))) return false;
  *out = std::stol(s);
  return *out > 0;
}

struct PgmImage {
  int width = 0;
  int height = 0;
  int maxval = 255;
  std::vector<int> pixels;  // row-major, row 0 at the top
};

PgmImage readPgm(const std::string& path, const std::string& yaml_path) {
  const std::string ctx = "map file '" + yaml_path + "': image '" + path + "': ";
  std::ifstream in(path, std::ios::binary);
  if (!in) throw WorldError(ctx + "cannot open the file");
  std::string magic, ws, hs, ms;
  if (!nextPnmToken(in, &magic) || (magic != "P5" && magic != "P2")) {
    throw WorldError(ctx + "not a PGM image (expected magic P5 or P2)");
  }
  long w = 0, h = 0, m = 0;
  if (!nextPnmToken(in, &ws) || !nextPnmToken(in, &hs) || !nextPnmToken(in, &ms) ||
      !parsePositiveInt(ws, &w) || !parsePositiveInt(hs, &h) || !parsePositiveInt(ms, &m) ||
      m > 65535 || w * h > 400000000L) {
    throw WorldError(ctx + "bad PGM header (width, height, maxval)");
  }
  PgmImage img;
  img.width = static_cast<int>(w);
  img.height = static_cast<int>(h);
  img.maxval = static_cast<int>(m);
  const size_t n = static_cast<size_t>(w) * static_cast<size_t>(h);
  img.pixels.resize(n);
  if (magic == "P5") {
    in.get();  // the single whitespace after maxval
    const size_t bpp = m < 256 ? 1 : 2;
    std::vector<unsigned char> buf(n * bpp);
    in.read(reinterpret_cast<char*>(buf.data()), static_cast<std::streamsize>(buf.size()));
    if (static_cast<size_t>(in.gcount()) != buf.size()) {
      std::ostringstream msg;
      msg << ctx << "truncated pixel data (" << in.gcount() << " of " << buf.size() << " bytes)";
      throw WorldError(msg.str());
    }
    for (size_t i = 0; i < n; ++i) {
      img.pixels[i] = bpp == 1 ? buf[i] : (buf[2 * i] << 8) | buf[2 * i + 1];
    }
  } else {
    std::string tok;
    for (size_t i = 0; i < n; ++i) {
      long v = -1;
      if (!nextPnmToken(in, &tok) || !(parsePositiveInt(tok, &v) || tok == "0")) {
        throw WorldError(ctx + "truncated or bad ASCII pixel data");
      }
      if (tok == "0") v = 0;
      img.pixels[i] = static_cast<int>(v);
    }
  }
  for (int v : img.pixels) {
    if (v > img.maxval) throw WorldError(ctx + "pixel value above maxval");
  }
  return img;
}

template <typename T>
T yamlValue(const YAML::Node& root, const std::string& key, const std::string& file) {
  const YAML::Node node = root[key];
  if (!node) throw WorldError("map file '" + file + "': missing key '" + key + "'");
  try {
    return node.as<T>();
  } catch (const YAML::Exception&) {
    throw WorldError("map file '" + file + "': key '" + key + "' has the wrong type");
  }
}

// Grid covering [xmin, xmax] x [ymin, ymax] whose cell centres lie on multiples of `res`, so
// walls centred on lines at multiples of the resolution rasterise symmetrically.
GridWorld boundedGrid(double xmin, double ymin, double xmax, double ymax, double res) {
  const double ox = std::floor(xmin / res) * res - 0.5 * res;
  const double oy = std::floor(ymin / res) * res - 0.5 * res;
  const int w = static_cast<int>(std::ceil((xmax - ox) / res)) + 1;
  const int h = static_cast<int>(std::ceil((ymax - oy) / res)) + 1;
  return GridWorld(w, h, res, ox, oy);
}

// Regular polygon with `n` corners of circumradius `r` around (cx, cy), first corner at `phase`.
std::vector<std::pair<double, double>> regularPolygon(double cx, double cy, double r, int n,
                                                      double phase) {
  std::vector<std::pair<double, double>> p;
  for (int i = 0; i < n; ++i) {
    const double a = phase + 2.0 * M_PI * i / n;
    p.emplace_back(cx + r * std::cos(a), cy + r * std::sin(a));
  }
  return p;
}

GridWorld makeEmpty(double res) {
  GridWorld g = boundedGrid(-1.7, -1.7, 2.7, 2.7, res);
  const double lo = -1.5, hi = 2.5, t = 0.05;
  g.addWall(lo, lo, hi, lo, t);
  g.addWall(hi, lo, hi, hi, t);
  g.addWall(hi, hi, lo, hi, t);
  g.addWall(lo, hi, lo, lo, t);
  return g;
}

GridWorld makeCorridorLoop(double res) {
  // A 68 m loop of 2 m corridors around a 26 m x 4 m block (outer walls x in [-1, 29], y in
  // [-1, 7]; centre lines y = 0 and 6, x = 0 and 28), plain walls but for five door niches
  // (1 m wide, 0.3 m deep) in the outer walls: long stretches where only the corridor's walls
  // are in range, the classic case for scan matching to slide along.
  GridWorld g = boundedGrid(-1.6, -1.6, 29.6, 7.6, res);
  const double t = 0.1;
  auto wallWithNiches = [&](double y, double dir, const std::vector<double>& niches) {
    // Along y from x = -1 to 29; a niche at x = c is recessed by 0.3 m in direction dir.
    double x = -1.0;
    for (double c : niches) {
      g.addWall(x, y, c - 0.5, y, t);
      g.addWall(c - 0.5, y, c - 0.5, y + dir * 0.3, t);
      g.addWall(c - 0.5, y + dir * 0.3, c + 0.5, y + dir * 0.3, t);
      g.addWall(c + 0.5, y + dir * 0.3, c + 0.5, y, t);
      x = c + 0.5;
    }
    g.addWall(x, y, 29.0, y, t);
  };
  wallWithNiches(-1.0, -1.0, {7.0, 15.0, 22.0});
  wallWithNiches(7.0, 1.0, {5.0, 18.0});
  g.addWall(-1.0, -1.0, -1.0, 7.0, t);
  g.addWall(29.0, -1.0, 29.0, 7.0, t);
  g.fillConvexPolygon({{1.0, 1.0}, {27.0, 1.0}, {27.0, 5.0}, {1.0, 5.0}});  // the block
  return g;
}

// Frees every cell whose centre lies strictly inside [x0, x1] x [y0, y1]: an opening cut
// through walls already drawn.
void clearBox(GridWorld& g, double x0, double y0, double x1, double y1) {
  const double res = g.resolution();
  const int cx0 = std::max(0, static_cast<int>(std::floor((x0 - g.originX()) / res)));
  const int cy0 = std::max(0, static_cast<int>(std::floor((y0 - g.originY()) / res)));
  const int cx1 = std::min(g.width() - 1, static_cast<int>(std::floor((x1 - g.originX()) / res)));
  const int cy1 = std::min(g.height() - 1, static_cast<int>(std::floor((y1 - g.originY()) / res)));
  for (int cy = cy0; cy <= cy1; ++cy) {
    for (int cx = cx0; cx <= cx1; ++cx) {
      const auto [px, py] = g.cellCentre(cx, cy);
      if (px > x0 && px < x1 && py > y0 && py < y1) g.setOccupied(cx, cy, false);
    }
  }
}

GridWorld makeLargeFloor(double res) {
  // A 50 m x 50 m office floor: outer walls (0.2 m) on x, y = -10 and 40, inner walls 0.1 m, all
  // given by their centre lines. The big loop is the 2 m corridor ring between the rectangles
  // [-5, 29] x [-1, 23] and [-3, 27] x [1, 21] (centre lines y = 0 and 22, x = -4 and 28: 108 m);
  // south of it a band of rooms 9 m deep, west of it one 5 m deep, east of it a lab, two offices
  // and an 11 m x 11 m hall; inside it rows of offices north and south of an open-plan office
  // [-3, 27] x [7, 15] with columns and desks. North, a 9 m spur corridor (x = 6) leads to a
  // 50 m corridor (y = 33) with rooms on both sides. Rooms differ in size and their doors
  // (0.9-1.2 m) are placed irregularly and the loop's corners differ (doors straight ahead at
  // the south-east and north-east, a column at the south-west), so no two places look alike;
  // the south corridor has a 9 m stretch with no door on either side (x in [14, 22.5]).
  // Start (0, 0): on the south corridor's centre line, 4 m east of the south-west corner.
  struct Segment { double x1, y1, x2, y2; };
  struct Door { double x, y, width; bool in_wall_along_x; };  // centre of the opening
  struct Box { double x0, y0, x1, y1; };
  static const Segment kWalls[] = {
      // the ring around the central block, and the bands beyond it
      {-10, -1, 40, -1}, {-10, 23, 40, 23}, {-5, -10, -5, 23}, {29, -1, 29, 23},
      {-3, 1, 27, 1}, {27, 1, 27, 21}, {27, 21, -3, 21}, {-3, 21, -3, 1},
      // the central block: the open-plan office between a south and a north row of rooms
      {-3, 7, 27, 7}, {-3, 15, 27, 15},
      {3, 1, 3, 7}, {8, 1, 8, 7}, {16, 1, 16, 7}, {21, 1, 21, 7},
      {4, 15, 4, 21}, {10, 15, 10, 21}, {19, 15, 19, 21},
      // south band (rooms S1..S8 from the west), west band (W1..W4 from the south)
      {1, -10, 1, -1}, {5, -10, 5, -1}, {12, -10, 12, -1}, {20, -10, 20, -1}, {24, -10, 24, -1},
      {33, -10, 33, -1},
      {-10, 5, -5, 5}, {-10, 9, -5, 9}, {-10, 16, -5, 16},
      // east band: lab (y < 7), two offices, hall (y > 12)
      {29, 7, 40, 7}, {29, 12, 40, 12}, {35, 7, 35, 12},
      // north: the spur (x = 6), rooms either side of it, the north corridor (y = 33), its rooms
      {5, 23, 5, 32}, {7, 23, 7, 32}, {-2, 23, -2, 32}, {-2, 27.5, 5, 27.5}, {7, 27.5, 14, 27.5},
      {14, 23, 14, 32}, {22, 23, 22, 32}, {31, 23, 31, 32},
      {-10, 32, 40, 32}, {-10, 34, 40, 34},
      {-3, 34, -3, 40}, {4, 34, 4, 40}, {12, 34, 12, 40}, {18, 34, 18, 40}, {27, 34, 27, 40},
      {33, 34, 33, 40},
  };
  static const Door kDoors[] = {
      // south corridor, south side (S2..S7), and the suites S1-S2, S8-lab
      {-1.5, -1, 0.9, true}, {3.5, -1, 0.9, true}, {10.5, -1, 1.0, true}, {13, -1, 1.2, true},
      {23, -1, 0.9, true}, {28, -1, 1.0, true}, {-5, -6, 0.9, false}, {36.5, -1, 1.0, true},
      // south corridor, north side; open-plan office (west, east, from two rooms)
      {1, 1, 0.9, true}, {6.5, 1, 1.0, true}, {9, 1, 1.0, true}, {24.5, 1, 1.0, true},
      {-3, 11, 1.2, false}, {27, 11, 1.2, false}, {18.5, 7, 1.0, true}, {14.5, 15, 1.0, true},
      // north corridor, south side, and north side (the spur's opening is 1.8 m)
      {2, 21, 0.9, true}, {8, 21, 1.0, true}, {17, 21, 1.0, true}, {25, 21, 0.9, true},
      {1.5, 23, 0.9, true}, {6, 23, 1.8, true}, {17.5, 23, 1.0, true}, {28, 23, 1.0, true},
      // west corridor (W1..W4); east corridor (lab, office, the hall's two doors), office suite
      {-5, 2.5, 0.9, false}, {-5, 7.5, 0.9, false}, {-5, 12.5, 1.0, false}, {-5, 21, 0.9, false},
      {29, 4, 1.2, false}, {29, 9.5, 0.9, false}, {29, 14, 1.2, false}, {29, 20.5, 1.0, false},
      {35, 10.5, 0.9, false},
      // the spur's side doors; the north corridor's south and north sides
      {7, 25, 0.9, false}, {7, 30, 0.9, false},
      {-6, 32, 1.0, true}, {0, 32, 0.9, true}, {6, 32, 1.8, true}, {20, 32, 1.0, true},
      {35, 32, 1.0, true},
      {-6.5, 34, 0.9, true}, {0.5, 34, 0.9, true}, {8, 34, 1.0, true}, {15, 34, 0.9, true},
      {22.5, 34, 1.2, true}, {30, 34, 0.9, true}, {36.5, 34, 1.0, true},
  };
  static const Box kClutter[] = {
      // against corridor walls (>= 0.55 m from the centre lines)
      {4.3, 0.55, 4.9, 0.95}, {28.55, 16.5, 28.95, 17.7}, {20.0, 21.05, 21.2, 21.45},
      {-4.95, 15.0, -4.55, 16.2}, {-4.95, -0.95, -4.55, -0.55},
      // open-plan office: four columns, five desks
      {0.3, 10.8, 0.7, 11.2}, {6.8, 10.8, 7.2, 11.2}, {13.3, 10.8, 13.7, 11.2}, {19.8, 10.8, 20.2, 11.2},
      {1.8, 8.2, 3.4, 9.0}, {9.0, 12.8, 11.5, 13.6}, {15.5, 8.4, 18.5, 9.2}, {22.5, 12.4, 24.1, 13.2},
      {4.0, 12.6, 4.8, 14.2},
      // meeting room S5 (table, column), hall (three columns, a stage), lab benches
      {14.5, -6.5, 17.5, -4.5}, {15.8, -9.0, 16.2, -8.6},
      {32.75, 15.25, 33.25, 15.75}, {36.25, 15.25, 36.75, 15.75}, {32.75, 19.25, 33.25, 19.75},
      {38.3, 16.5, 39.3, 19.5}, {31, 2.2, 37, 3.0}, {31, 5.0, 37, 5.6},
      // shelves in W3 and the library, a desk in S2, boxes in the store S7
      {-9.9, 9.6, -9.4, 11.8}, {-9, 26, -3, 26.4}, {-9, 28.5, -3, 28.9}, {-3.5, -7.0, -1.5, -6.2},
      {26, -8, 27, -7}, {29.2, -6, 30.4, -5}, {31, -3.5, 32, -2.5},
  };
  GridWorld g = boundedGrid(-10.3, -10.3, 40.3, 40.3, res);
  const double outer = 0.2, inner = 0.1;
  g.addWall(-10, -10, 40, -10, outer);
  g.addWall(40, -10, 40, 40, outer);
  g.addWall(40, 40, -10, 40, outer);
  g.addWall(-10, 40, -10, -10, outer);
  for (const auto& w : kWalls) g.addWall(w.x1, w.y1, w.x2, w.y2, inner);
  for (const auto& d : kDoors) {
    const double along = 0.5 * d.width, across = 0.15;  // beyond the 0.1 m wall
    if (d.in_wall_along_x) {
      clearBox(g, d.x - along, d.y - across, d.x + along, d.y + across);
    } else {
      clearBox(g, d.x - across, d.y - along, d.x + across, d.y + along);
    }
  }
  for (const auto& b : kClutter) g.fillConvexPolygon({{b.x0, b.y0}, {b.x1, b.y0}, {b.x1, b.y1}, {b.x0, b.y1}});
  return g;
}

GridWorld makeConvex(double res) {
  GridWorld g = boundedGrid(-2.3, -2.3, 3.3, 3.3, res);
  // Octagonal room around (0.5, 0.5), flat sides 2.5 m from the centre.
  const double r = 2.5 / std::cos(M_PI / 8.0);
  const auto room = regularPolygon(0.5, 0.5, r, 8, M_PI / 8.0);
  for (size_t i = 0; i < room.size(); ++i) {
    const auto& a = room[i];
    const auto& b = room[(i + 1) % room.size()];
    g.addWall(a.first, a.second, b.first, b.second, 0.05);
  }
  g.fillConvexPolygon({{2.0, -0.2}, {2.6, 0.5}, {2.0, 1.2}});                   // triangle
  g.fillConvexPolygon({{-0.2, -1.3}, {1.2, -1.3}, {1.2, -0.9}, {-0.2, -0.9}});  // rectangle
  g.fillConvexPolygon(regularPolygon(2.0, 2.1, 0.4, 5, 0.3));                   // pentagon
  g.fillConvexPolygon(regularPolygon(-1.0, 1.7, 0.35, 6, 0.0));                 // hexagon
  g.fillConvexPolygon(regularPolygon(-1.0, -0.7, 0.35, 4, 0.0));                // diamond
  return g;
}

GridWorld makeMaze(double res) {
  // 5 x 5 cells of 0.6 m; cell (c, r) has its centre at (0.6 c, 0.6 (r - 2)).
  constexpr int kN = 5;
  const double pitch = 0.6, x0 = -0.3, y0 = -1.5, t = 0.05;
  GridWorld g = boundedGrid(x0 - 0.2, y0 - 0.2, x0 + kN * pitch + 0.2, y0 + kN * pitch + 0.2, res);
  // east[c][r]: wall between (c, r) and (c + 1, r); north[c][r]: between (c, r) and (c, r + 1).
  bool east[kN][kN], north[kN][kN], seen[kN][kN];
  for (int c = 0; c < kN; ++c) {
    for (int r = 0; r < kN; ++r) east[c][r] = north[c][r] = true, seen[c][r] = false;
  }
  // Depth-first spanning tree with a fixed generator (raw mt19937 output is fully specified,
  // so every platform builds the same maze).
  std::vector<std::pair<int, int>> stack{{0, 2}};
  seen[0][2] = true;
  uint32_t state = 20240611u;
  auto next = [&state]() {
    state = state * 1664525u + 1013904223u;  // Numerical Recipes LCG: deterministic everywhere
    return state >> 8;
  };
  while (!stack.empty()) {
    const auto [c, r] = stack.back();
    std::vector<int> dirs;
    if (c + 1 < kN && !seen[c + 1][r]) dirs.push_back(0);
    if (c > 0 && !seen[c - 1][r]) dirs.push_back(1);
    if (r + 1 < kN && !seen[c][r + 1]) dirs.push_back(2);
    if (r > 0 && !seen[c][r - 1]) dirs.push_back(3);
    if (dirs.empty()) {
      stack.pop_back();
      continue;
    }
    const int d = dirs[next() % dirs.size()];
    int nc = c, nr = r;
    if (d == 0) east[c][r] = false, nc = c + 1;
    if (d == 1) east[c - 1][r] = false, nc = c - 1;
    if (d == 2) north[c][r] = false, nr = r + 1;
    if (d == 3) north[c][r - 1] = false, nr = r - 1;
    seen[nc][nr] = true;
    stack.emplace_back(nc, nr);
  }
  // A few loops, as in the BotLab mazes.
  east[1][1] = false;
  north[2][2] = false;
  east[3][3] = false;
  const double x1 = x0 + kN * pitch, y1 = y0 + kN * pitch;
  g.addWall(x0, y0, x1, y0, t);
  g.addWall(x1, y0, x1, y1, t);
  g.addWall(x1, y1, x0, y1, t);
  g.addWall(x0, y1, x0, y0, t);
  for (int c = 0; c < kN; ++c) {
    for (int r = 0; r < kN; ++r) {
      const double xl = x0 + c * pitch, yl = y0 + r * pitch;
      if (c + 1 < kN && east[c][r]) g.addWall(xl + pitch, yl, xl + pitch, yl + pitch, t);
      if (r + 1 < kN && north[c][r]) g.addWall(xl, yl + pitch, xl + pitch, yl + pitch, t);
    }
  }
  return g;
}

}  // namespace

GridWorld::GridWorld(int width, int height, double resolution, double origin_x, double origin_y)
    : geo_{width, height, resolution, origin_x, origin_y} {
  if (width <= 0 || height <= 0 || !(resolution > 0.0) || !std::isfinite(origin_x) ||
      !std::isfinite(origin_y)) {
    throw WorldError("grid world: width, height and resolution must be > 0");
  }
  cells_.assign(geo_.size(), 0);
}

void GridWorld::setOccupied(int cx, int cy, bool occ) {
  if (!inside(cx, cy)) return;
  cells_[static_cast<size_t>(cy) * geo_.width + cx] = occ ? 1 : 0;
  dist_valid_ = false;
}

bool GridWorld::worldToCell(double x, double y, int* cx, int* cy) const { return geo_.worldToCell(x, y, cx, cy); }

std::pair<double, double> GridWorld::cellCentre(int cx, int cy) const {
  return {geo_.cellCentreX(cx), geo_.cellCentreY(cy)};
}

size_t GridWorld::occupiedCount() const {
  return static_cast<size_t>(std::count(cells_.begin(), cells_.end(), 1));
}

double GridWorld::castRay(double x, double y, double angle, double max_range) const {
  return castRayDir(x, y, std::cos(angle), std::sin(angle), max_range);
}

double GridWorld::castRayDir(double x, double y, double dx, double dy, double max_range) const {
  if (geo_.width == 0) return kInf;
  // Ray in grid units: p(t) = g + d t, t in cells (the direction is a unit vector).
  double gx = (x - geo_.origin_x) / geo_.resolution;
  double gy = (y - geo_.origin_y) / geo_.resolution;
  const double t_max_cells = max_range / geo_.resolution;
  // Clip to the grid's box (slab method) when starting outside.
  double t0 = 0.0, t1 = kInf;
  const double lo[2] = {0.0, 0.0}, hi[2] = {static_cast<double>(geo_.width), static_cast<double>(geo_.height)};
  const double p[2] = {gx, gy}, d[2] = {dx, dy};
  for (int a = 0; a < 2; ++a) {
    if (d[a] == 0.0) {
      if (p[a] < lo[a] || p[a] >= hi[a]) return kInf;
    } else {
      double ta = (lo[a] - p[a]) / d[a], tb = (hi[a] - p[a]) / d[a];
      if (ta > tb) std::swap(ta, tb);
      t0 = std::max(t0, ta);
      t1 = std::min(t1, tb);
    }
  }
  if (t0 > t1 || t0 > t_max_cells) return kInf;
  const double sx = gx + dx * t0, sy = gy + dy * t0;
  int ix = std::min(std::max(static_cast<int>(std::floor(sx)), 0), geo_.width - 1);
  int iy = std::min(std::max(static_cast<int>(std::floor(sy)), 0), geo_.height - 1);
  const int step_x = dx > 0.0 ? 1 : -1;
  const int step_y = dy > 0.0 ? 1 : -1;
  const double delta_x = dx != 0.0 ? 1.0 / std::abs(dx) : kInf;
  const double delta_y = dy != 0.0 ? 1.0 / std::abs(dy) : kInf;
  double next_x = dx != 0.0 ? ((ix + (dx > 0.0 ? 1 : 0)) - gx) / dx : kInf;
  double next_y = dy != 0.0 ? ((iy + (dy > 0.0 ? 1 : 0)) - gy) / dy : kInf;
  double t = t0;
  const uint8_t* cells = cells_.data();
  while (true) {
    if (cells[static_cast<size_t>(iy) * geo_.width + ix]) {
      return t > t_max_cells ? kInf : t * geo_.resolution;
    }
    if (next_x < next_y) {
      t = next_x;
      next_x += delta_x;
      ix += step_x;
      if (ix < 0 || ix >= geo_.width) return kInf;
    } else {
      t = next_y;
      next_y += delta_y;
      iy += step_y;
      if (iy < 0 || iy >= geo_.height) return kInf;
    }
    if (t > t_max_cells) return kInf;
  }
}

void GridWorld::updateDistanceField() const {
  const double big = 1e12;  // "no occupied cell": finite so the envelope arithmetic stays exact
  const size_t n = static_cast<size_t>(geo_.width) * geo_.height;
  dist2_.assign(n, big);
  for (size_t i = 0; i < n; ++i) if (cells_[i]) dist2_[i] = 0.0;
  const int m = std::max(geo_.width, geo_.height);
  std::vector<double> f(m), d(m), z(m + 1);
  std::vector<int> v(m);
  for (int x = 0; x < geo_.width; ++x) {  // columns
    for (int y = 0; y < geo_.height; ++y) f[y] = dist2_[static_cast<size_t>(y) * geo_.width + x];
    distanceTransform1d(f, geo_.height, &d, &v, &z);
    for (int y = 0; y < geo_.height; ++y) dist2_[static_cast<size_t>(y) * geo_.width + x] = d[y];
  }
  for (int y = 0; y < geo_.height; ++y) {  // rows
    for (int x = 0; x < geo_.width; ++x) f[x] = dist2_[static_cast<size_t>(y) * geo_.width + x];
    distanceTransform1d(f, geo_.width, &d, &v, &z);
    for (int x = 0; x < geo_.width; ++x) dist2_[static_cast<size_t>(y) * geo_.width + x] = d[x];
  }
  dist_valid_ = true;
}

double GridWorld::clearance(double x, double y) const {
  int cx, cy;
  if (!worldToCell(x, y, &cx, &cy)) return kInf;
  if (!dist_valid_) updateDistanceField();
  const double d2 = dist2_[static_cast<size_t>(cy) * geo_.width + cx];
  if (d2 >= 1e11) return kInf;
  return std::sqrt(d2) * geo_.resolution;
}

void GridWorld::fillConvexPolygon(const std::vector<std::pair<double, double>>& poly) {
  if (poly.size() < 3 || geo_.width == 0) return;
  double xmin = kInf, ymin = kInf, xmax = -kInf, ymax = -kInf, area2 = 0.0;
  for (size_t i = 0; i < poly.size(); ++i) {
    const auto& a = poly[i];
    const auto& b = poly[(i + 1) % poly.size()];
    xmin = std::min(xmin, a.first), xmax = std::max(xmax, a.first);
    ymin = std::min(ymin, a.second), ymax = std::max(ymax, a.second);
    area2 += a.first * b.second - b.first * a.second;
  }
  const double sign = area2 >= 0.0 ? 1.0 : -1.0;
  const int cx0 = std::max(0, static_cast<int>(std::floor((xmin - geo_.origin_x) / geo_.resolution)));
  const int cy0 = std::max(0, static_cast<int>(std::floor((ymin - geo_.origin_y) / geo_.resolution)));
  const int cx1 = std::min(geo_.width - 1, static_cast<int>(std::floor((xmax - geo_.origin_x) / geo_.resolution)));
  const int cy1 = std::min(geo_.height - 1, static_cast<int>(std::floor((ymax - geo_.origin_y) / geo_.resolution)));
  for (int cy = cy0; cy <= cy1; ++cy) {
    for (int cx = cx0; cx <= cx1; ++cx) {
      const auto [px, py] = cellCentre(cx, cy);
      bool in = true;
      for (size_t i = 0; i < poly.size() && in; ++i) {
        const auto& a = poly[i];
        const auto& b = poly[(i + 1) % poly.size()];
        const double cross = (b.first - a.first) * (py - a.second) - (b.second - a.second) * (px - a.first);
        in = sign * cross >= -1e-12;
      }
      if (in) setOccupied(cx, cy, true);
    }
  }
}

void GridWorld::addWall(double x1, double y1, double x2, double y2, double thickness) {
  const double len = std::hypot(x2 - x1, y2 - y1);
  if (!(len > 0.0)) return;
  const double ux = (x2 - x1) / len, uy = (y2 - y1) / len;  // along
  const double h = 0.5 * thickness;
  const double nx = -uy * h, ny = ux * h;  // half-thickness normal
  const double ax = x1 - ux * h, ay = y1 - uy * h, bx = x2 + ux * h, by = y2 + uy * h;
  fillConvexPolygon({{ax + nx, ay + ny}, {ax - nx, ay - ny}, {bx - nx, by - ny}, {bx + nx, by + ny}});
}

GridWorld loadMapYaml(const std::string& yaml_path, bool unknown_is_wall) {
  const YAML::Node root = loadYamlMapping<WorldError>(yaml_path, "map file");
  const std::string image = yamlValue<std::string>(root, "image", yaml_path);
  const double res = yamlValue<double>(root, "resolution", yaml_path);
  if (!(res > 0.0) || !std::isfinite(res)) {
    throw WorldError("map file '" + yaml_path + "': key 'resolution' must be > 0");
  }
  const std::vector<double> origin = yamlValue<std::vector<double>>(root, "origin", yaml_path);
  if (origin.size() != 3 || !std::isfinite(origin[0]) || !std::isfinite(origin[1])) {
    throw WorldError("map file '" + yaml_path + "': key 'origin' must be [x, y, yaw]");
  }
  if (std::abs(origin[2]) > 1e-9) {
    throw WorldError("map file '" + yaml_path + "': key 'origin': a non-zero yaw is not supported");
  }
  bool negate = false;
  if (root["negate"]) {
    try {
      negate = root["negate"].as<int>() != 0;
    } catch (const YAML::Exception&) {
      negate = yamlValue<bool>(root, "negate", yaml_path);
    }
  }
  const double occ_th = root["occupied_thresh"] ? yamlValue<double>(root, "occupied_thresh", yaml_path) : 0.65;
  const double free_th = root["free_thresh"] ? yamlValue<double>(root, "free_thresh", yaml_path) : 0.196;
  if (!(occ_th > 0.0 && occ_th <= 1.0)) {
    throw WorldError("map file '" + yaml_path + "': key 'occupied_thresh' must be in (0, 1]");
  }
  if (!(free_th >= 0.0 && free_th <= occ_th)) {
    throw WorldError("map file '" + yaml_path + "': key 'free_thresh' must be in [0, occupied_thresh]");
  }
  if (root["mode"]) {
    const std::string mode = yamlValue<std::string>(root, "mode", yaml_path);
    if (mode != "trinary" && mode != "scale") {
      throw WorldError("map file '" + yaml_path + "': key 'mode': only trinary and scale are supported");
    }
  }
  const std::string image_path = (!image.empty() && image[0] == '/') ? image : dirName(yaml_path) + "/" + image;
  const PgmImage img = readPgm(image_path, yaml_path);
  GridWorld g(img.width, img.height, res, origin[0], origin[1]);
  for (int row = 0; row < img.height; ++row) {
    for (int col = 0; col < img.width; ++col) {
      const double v = static_cast<double>(img.pixels[static_cast<size_t>(row) * img.width + col]) / img.maxval;
      const double p = negate ? v : 1.0 - v;
      // map_server: occupied when p > occupied_thresh, free when p < free_thresh, else unknown.
      if (p > occ_th || (unknown_is_wall && !(p < free_th))) g.setOccupied(col, img.height - 1 - row, true);
    }
  }
  g.setName(yaml_path);
  return g;
}

void saveMapYaml(const std::string& yaml_path, const mbot_common::GridGeometry& geo, const std::vector<int8_t>& cells) {
  if (geo.width <= 0 || geo.height <= 0 || !(geo.resolution > 0.0) || cells.size() != geo.size()) {
    throw WorldError("map file '" + yaml_path + "': cannot save: the cells do not match the grid's size");
  }
  const size_t dot = yaml_path.find_last_of('.');
  const size_t slash = yaml_path.find_last_of('/');
  const std::string stem =
      (dot != std::string::npos && (slash == std::string::npos || dot > slash)) ? yaml_path.substr(0, dot) : yaml_path;
  const std::string pgm_path = stem + ".pgm";
  const std::string pgm_name = slash == std::string::npos ? pgm_path : pgm_path.substr(slash + 1);
  std::ofstream pgm(pgm_path, std::ios::binary);
  if (!pgm) throw WorldError("map file '" + yaml_path + "': cannot write '" + pgm_path + "'");
  pgm << "P5\n" << geo.width << " " << geo.height << "\n255\n";
  std::vector<unsigned char> row(static_cast<size_t>(geo.width));
  for (int y = geo.height - 1; y >= 0; --y) {
    for (int x = 0; x < geo.width; ++x) {
      const int8_t v = cells[geo.index(x, y)];
      row[x] = v == 100 ? 0 : (v == 0 ? 254 : 205);
    }
    pgm.write(reinterpret_cast<const char*>(row.data()), static_cast<std::streamsize>(row.size()));
  }
  std::ofstream yaml(yaml_path);
  yaml.precision(17);
  yaml << "image: " << pgm_name << "\nmode: trinary\nresolution: " << geo.resolution << "\norigin: [" << geo.origin_x
       << ", " << geo.origin_y << ", 0.0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n";
  if (!pgm || !yaml) throw WorldError("map file '" + yaml_path + "': write failed");
}

std::vector<std::string> builtinWorldNames() { return {"empty", "convex", "maze", "maze_gen", "corridor_loop", "large_floor"}; }

GridWorld makeBuiltinWorld(const std::string& name, double resolution) {
  return makeBuiltinWorld(name, resolution, MazeOptions());
}

GridWorld makeBuiltinWorld(const std::string& name, double resolution, const MazeOptions& maze) {
  if (!(resolution >= 0.005 && resolution <= 0.1)) {
    std::ostringstream msg;
    msg << "built-in world '" << name << "': resolution must be in [0.005, 0.1] m, got " << resolution;
    throw WorldError(msg.str());
  }
  GridWorld g;
  if (name == "empty") {
    g = makeEmpty(resolution);
  } else if (name == "convex") {
    g = makeConvex(resolution);
  } else if (name == "maze") {
    g = makeMaze(resolution);
  } else if (name == "maze_gen") {
    g = makeMazeWorld(maze, resolution);
  } else if (name == "corridor_loop") {
    g = makeCorridorLoop(resolution);
  } else if (name == "large_floor") {
    g = makeLargeFloor(resolution);
  } else {
    throw WorldError("unknown built-in world '" + name + "' (expected empty, convex, maze, maze_gen, corridor_loop or large_floor)");
  }
  g.setName(name);
  return g;
}

GridWorld makeWorld(const std::string& spec, double resolution) {
  return makeWorld(spec, resolution, MazeOptions(), true);
}

GridWorld makeWorld(const std::string& spec, double resolution, const MazeOptions& maze, bool unknown_is_wall) {
  for (const auto& n : builtinWorldNames()) {
    if (spec == n) return makeBuiltinWorld(spec, resolution, maze);
  }
  return loadMapYaml(spec, unknown_is_wall);
}

}  // namespace mbot_sim

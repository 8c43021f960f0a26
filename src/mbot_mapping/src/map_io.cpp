#include "mbot_mapping/map_io.h"

#include <yaml-cpp/yaml.h>

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iterator>
#include <limits>
#include <sstream>

namespace mbot_mapping {

namespace {

std::string dirName(const std::string& path) {
  const auto p = path.find_last_of('/');
  return p == std::string::npos ? std::string(".") : (p == 0 ? std::string("/") : path.substr(0, p));
}

std::string baseName(const std::string& path) {
  const auto p = path.find_last_of('/');
  return p == std::string::npos ? path : path.substr(p + 1);
}

std::string stem(const std::string& path) {
  const std::string b = baseName(path);
  const auto d = b.find_last_of('.');
  return d == std::string::npos || d == 0 ? b : b.substr(0, d);
}

std::string extensionOf(const std::string& path) {
  const std::string b = baseName(path);
  const auto d = b.find_last_of('.');
  if (d == std::string::npos) return "";
  std::string e = b.substr(d);
  for (auto& ch : e) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  return e;
}

// Shortest decimal text that reads back as exactly the same double.
std::string exact(double v) {
  for (int prec = 6; prec <= 17; ++prec) {
    std::ostringstream s;
    s.precision(prec);
    s << v;
    if (std::strtod(s.str().c_str(), nullptr) == v) return s.str();
  }
  std::ostringstream s;
  s.precision(17);
  s << v;
  return s.str();
}

[[noreturn]] void fail(const std::string& file, const std::string& where, const std::string& what) {
  throw MapFileError(file + (where.empty() ? "" : ":" + where) + ": " + what);
}

// ---- YAML helpers --------------------------------------------------------------------------

std::string lineOf(const YAML::Node& n) {
  const auto m = n.Mark();
  return m.line >= 0 ? std::to_string(m.line + 1) : std::string();
}

double yamlNumber(const std::string& file, const YAML::Node& n, const std::string& key) {
  try {
    const double v = n.as<double>();
    if (!std::isfinite(v)) throw YAML::Exception(n.Mark(), "not finite");
    return v;
  } catch (const YAML::Exception&) {
    fail(file, lineOf(n), "key '" + key + "': expected a finite number, got '" +
                              (n.IsScalar() ? n.Scalar() : std::string("a non-scalar value")) + "'");
  }
}

// ---- PGM -----------------------------------------------------------------------------------

struct Pgm {
  int width = 0, height = 0, maxval = 0;
  std::vector<int> pixels;  // row-major, first row = top of the image
};

Pgm readPgm(const std::string& path, const std::string& yaml_path) {
  std::ifstream in(path, std::ios::binary);
  const std::string who = path + " (image of " + yaml_path + ")";
  if (!in) fail(who, "", std::string("cannot open the image: ") + std::strerror(errno));
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  size_t pos = 0;
  auto skipSpaceAndComments = [&]() {
    while (pos < bytes.size()) {
      if (std::isspace(static_cast<unsigned char>(bytes[pos]))) {
        ++pos;
      } else if (bytes[pos] == '#') {
        while (pos < bytes.size() && bytes[pos] != '\n') ++pos;
      } else {
        break;
      }
    }
  };
  auto readInt = [&](const char* what) {
    skipSpaceAndComments();
    const size_t start = pos;
    while (pos < bytes.size() && std::isdigit(static_cast<unsigned char>(bytes[pos]))) ++pos;
    if (pos == start || pos - start > 9) {
      fail(who, "header", std::string("expected the ") + what + " as a positive integer");
    }
    return std::atoi(bytes.substr(start, pos - start).c_str());
  };
  if (bytes.size() < 2 || bytes[0] != 'P' || (bytes[1] != '5' && bytes[1] != '2')) {
    fail(who, "header", "not a PGM image: expected magic 'P5' or 'P2' (only PGM images are supported)");
  }
  const bool binary = bytes[1] == '5';
  pos = 2;
  Pgm p;
  p.width = readInt("width");
  p.height = readInt("height");
  p.maxval = readInt("maxval");
  if (p.width < 1 || p.height < 1) fail(who, "header", "width and height must be >= 1");
  if (p.maxval < 1 || p.maxval > 65535) fail(who, "header", "maxval must be in [1, 65535], got " + std::to_string(p.maxval));
  if (static_cast<double>(p.width) * p.height > 4e8) fail(who, "header", "image is too large");
  const size_t n = static_cast<size_t>(p.width) * p.height;
  p.pixels.resize(n);
  if (binary) {
    if (pos >= bytes.size() || !std::isspace(static_cast<unsigned char>(bytes[pos]))) {
      fail(who, "header", "expected one whitespace byte after maxval");
    }
    ++pos;
    const size_t bpp = p.maxval > 255 ? 2 : 1;
    const size_t have = bytes.size() - pos;
    if (have != n * bpp) {
      fail(who, "pixel data", "expected " + std::to_string(n * bpp) + " bytes for " + std::to_string(p.width) + "x" +
                                  std::to_string(p.height) + " pixels, found " + std::to_string(have));
    }
    const auto* d = reinterpret_cast<const unsigned char*>(bytes.data() + pos);
    for (size_t i = 0; i < n; ++i) p.pixels[i] = bpp == 1 ? d[i] : (d[2 * i] << 8) | d[2 * i + 1];
  } else {
    for (size_t i = 0; i < n; ++i) {
      skipSpaceAndComments();
      const size_t start = pos;
      while (pos < bytes.size() && std::isdigit(static_cast<unsigned char>(bytes[pos]))) ++pos;
      if (pos == start) {
        fail(who, "pixel " + std::to_string(i), "expected " + std::to_string(n) + " pixel values, found " + std::to_string(i));
      }
      p.pixels[i] = std::atoi(bytes.substr(start, std::min<size_t>(pos - start, 9)).c_str());
    }
    skipSpaceAndComments();
    if (pos != bytes.size()) fail(who, "pixel data", "more than " + std::to_string(n) + " pixel values");
  }
  for (size_t i = 0; i < n; ++i) {
    if (p.pixels[i] > p.maxval) {
      fail(who, "pixel " + std::to_string(i), "value " + std::to_string(p.pixels[i]) + " exceeds maxval " + std::to_string(p.maxval));
    }
  }
  return p;
}

}  // namespace

bool parseMapMode(const std::string& s, MapMode* mode) {
  if (s == "trinary") {
    *mode = MapMode::kTrinary;
  } else if (s == "scale") {
    *mode = MapMode::kScale;
  } else if (s == "raw") {
    *mode = MapMode::kRaw;
  } else {
    return false;
  }
  return true;
}

const char* mapModeName(MapMode m) {
  return m == MapMode::kTrinary ? "trinary" : (m == MapMode::kScale ? "scale" : "raw");
}

OccupancyMap loadMapServer(const std::string& yaml_path, MapServerMeta* meta_out) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(yaml_path);
  } catch (const YAML::BadFile&) {
    fail(yaml_path, "", "cannot open the map YAML file");
  } catch (const YAML::Exception& e) {
    fail(yaml_path, std::to_string(e.mark.line + 1), "not valid YAML: " + e.msg);
  }
  if (!root.IsMap()) fail(yaml_path, "", "expected a YAML mapping with keys image, resolution, origin, ...");
  MapServerMeta m;
  for (const char* key : {"image", "resolution", "origin", "negate", "occupied_thresh", "free_thresh"}) {
    if (!root[key]) fail(yaml_path, "", std::string("missing required key '") + key + "'");
  }
  const YAML::Node img = root["image"];
  if (!img.IsScalar() || img.Scalar().empty()) fail(yaml_path, lineOf(img), "key 'image': expected a file name");
  m.image = img.Scalar();
  m.image_path = !m.image.empty() && m.image[0] == '/' ? m.image : dirName(yaml_path) + "/" + m.image;
  m.resolution = yamlNumber(yaml_path, root["resolution"], "resolution");
  if (!(m.resolution > 0.0)) {
    fail(yaml_path, lineOf(root["resolution"]), "key 'resolution': expected a positive number of metres per pixel, got " + exact(m.resolution));
  }
  const YAML::Node origin = root["origin"];
  if (!origin.IsSequence() || origin.size() != 3) {
    fail(yaml_path, lineOf(origin), "key 'origin': expected a list of 3 numbers [x, y, yaw]");
  }
  for (int i = 0; i < 3; ++i) m.origin[i] = yamlNumber(yaml_path, origin[i], "origin[" + std::to_string(i) + "]");
  const YAML::Node neg = root["negate"];
  try {
    m.negate = neg.as<int>() != 0;
    if (neg.as<int>() != 0 && neg.as<int>() != 1) throw YAML::Exception(neg.Mark(), "range");
  } catch (const YAML::Exception&) {
    try {
      m.negate = neg.as<bool>();
    } catch (const YAML::Exception&) {
      fail(yaml_path, lineOf(neg), "key 'negate': expected 0 or 1, got '" + (neg.IsScalar() ? neg.Scalar() : std::string("?")) + "'");
    }
  }
  m.occupied_thresh = yamlNumber(yaml_path, root["occupied_thresh"], "occupied_thresh");
  m.free_thresh = yamlNumber(yaml_path, root["free_thresh"], "free_thresh");
  if (!(m.occupied_thresh > 0.0 && m.occupied_thresh <= 1.0)) {
    fail(yaml_path, lineOf(root["occupied_thresh"]), "key 'occupied_thresh': expected a number in (0, 1], got " + exact(m.occupied_thresh));
  }
  if (!(m.free_thresh >= 0.0 && m.free_thresh < m.occupied_thresh)) {
    fail(yaml_path, lineOf(root["free_thresh"]),
         "key 'free_thresh': expected a number in [0, occupied_thresh = " + exact(m.occupied_thresh) + "), got " + exact(m.free_thresh));
  }
  if (root["mode"]) {
    const YAML::Node mode = root["mode"];
    if (!mode.IsScalar() || !parseMapMode(mode.Scalar(), &m.mode)) {
      fail(yaml_path, lineOf(mode), "key 'mode': expected trinary, scale or raw, got '" + (mode.IsScalar() ? mode.Scalar() : std::string("?")) + "'");
    }
  }

  const Pgm pgm = readPgm(m.image_path, yaml_path);
  if (m.mode == MapMode::kRaw && pgm.maxval > 255) {
    fail(m.image_path, "header", "mode raw needs an 8-bit image (maxval <= 255), got maxval " + std::to_string(pgm.maxval));
  }
  OccupancyMap out;
  out.width = pgm.width;
  out.height = pgm.height;
  out.resolution = m.resolution;
  out.origin_x = m.origin[0];
  out.origin_y = m.origin[1];
  out.origin_yaw = m.origin[2];
  out.data.resize(pgm.pixels.size());
  const double maxval = pgm.maxval;
  for (int r = 0; r < pgm.height; ++r) {
    for (int c = 0; c < pgm.width; ++c) {
      const int px = pgm.pixels[static_cast<size_t>(r) * pgm.width + c];
      const size_t dst = static_cast<size_t>(pgm.height - 1 - r) * pgm.width + c;
      int8_t v;
      if (m.mode == MapMode::kRaw) {
        const int raw = m.negate ? pgm.maxval - px : px;
        if (raw > 100 && raw != 255) {
          fail(m.image_path, "pixel " + std::to_string(r * pgm.width + c),
               "mode raw expects values 0..100 or 255 (unknown), got " + std::to_string(raw));
        }
        v = static_cast<int8_t>(raw == 255 ? -1 : raw);
      } else {
        const double p = m.negate ? px / maxval : (maxval - px) / maxval;
        if (p > m.occupied_thresh) {
          v = 100;
        } else if (p < m.free_thresh) {
          v = 0;
        } else if (m.mode == MapMode::kTrinary) {
          v = -1;
        } else {
          const double ratio = (p - m.free_thresh) / (m.occupied_thresh - m.free_thresh);
          v = static_cast<int8_t>(1 + std::lround(98.0 * ratio));
        }
      }
      out.data[dst] = v;
    }
  }
  if (meta_out) *meta_out = m;
  return out;
}

bool MapServerSaveOptions::valid(std::string* why) const {
  if (!(occupied_thresh > 0.0 && occupied_thresh <= 1.0)) {
    if (why) *why = "occupied_thresh must be in (0, 1], got " + exact(occupied_thresh);
    return false;
  }
  if (!(free_thresh >= 0.0 && free_thresh < occupied_thresh)) {
    if (why) *why = "free_thresh must be in [0, occupied_thresh), got " + exact(free_thresh);
    return false;
  }
  return true;
}

void saveMapServer(const OccupancyMap& map, const std::string& yaml_path, const MapServerSaveOptions& opts) {
  std::string why;
  if (!opts.valid(&why)) fail(yaml_path, "", why);
  if (map.width < 1 || map.height < 1 || map.data.size() != static_cast<size_t>(map.width) * map.height) {
    fail(yaml_path, "", "map has " + std::to_string(map.data.size()) + " cells, expected width*height = " +
                            std::to_string(map.width) + "*" + std::to_string(map.height));
  }
  const std::string image_name = stem(yaml_path) + ".pgm";
  const std::string image_path = dirName(yaml_path) + "/" + image_name;
  // The unknown pixel must read back as unknown: p = (255 - px) / 255 within [free, occ].
  int unknown_px = 205;
  {
    const double p = (255.0 - unknown_px) / 255.0;
    if (!(p >= opts.free_thresh && p <= opts.occupied_thresh)) {
      unknown_px = static_cast<int>(std::lround(255.0 * (1.0 - 0.5 * (opts.free_thresh + opts.occupied_thresh))));
    }
  }
  std::string pixels(map.data.size(), '\0');
  for (int r = 0; r < map.height; ++r) {
    for (int c = 0; c < map.width; ++c) {
      const int v = map.data[static_cast<size_t>(map.height - 1 - r) * map.width + c];
      int px;
      if (opts.mode == MapMode::kRaw) {
        px = v < 0 ? 255 : std::min(v, 100);
      } else if (v < 0) {
        px = unknown_px;
      } else if (opts.mode == MapMode::kTrinary) {
        px = v >= 100.0 * opts.occupied_thresh ? 0 : (v <= 100.0 * opts.free_thresh ? 254 : unknown_px);
      } else {
        px = static_cast<int>(std::lround(255.0 * (100 - std::min(v, 100)) / 100.0));
      }
      pixels[static_cast<size_t>(r) * map.width + c] = static_cast<char>(px);
    }
  }
  {
    std::ofstream out(image_path, std::ios::binary);
    if (!out) fail(image_path, "", std::string("cannot write the image: ") + std::strerror(errno));
    out << "P5\n# CREATOR: mbot_mapping " << exact(map.resolution) << " m/pix\n"
        << map.width << " " << map.height << "\n255\n";
    out.write(pixels.data(), static_cast<std::streamsize>(pixels.size()));
    if (!out) fail(image_path, "", "write failed");
  }
  std::ofstream y(yaml_path);
  if (!y) fail(yaml_path, "", std::string("cannot write the map YAML: ") + std::strerror(errno));
  y << "image: " << image_name << "\n"
    << "mode: " << mapModeName(opts.mode) << "\n"
    << "resolution: " << exact(map.resolution) << "\n"
    << "origin: [" << exact(map.origin_x) << ", " << exact(map.origin_y) << ", " << exact(map.origin_yaw) << "]\n"
    << "negate: 0\n"
    << "occupied_thresh: " << exact(opts.occupied_thresh) << "\n"
    << "free_thresh: " << exact(opts.free_thresh) << "\n";
  if (!y) fail(yaml_path, "", "write failed");
}

OccupancyGrid loadBotlabMap(const std::string& path) {
  std::ifstream in(path);
  if (!in) fail(path, "", std::string("cannot open the BotLab map: ") + std::strerror(errno));
  std::string line;
  int lineno = 0;
  auto nextLine = [&]() -> bool {
    while (std::getline(in, line)) {
      ++lineno;
      if (line.find_first_not_of(" \t\r") != std::string::npos) return true;
    }
    return false;
  };
  if (!nextLine()) fail(path, "1", "empty file: expected the header 'origin_x origin_y width height meters_per_cell'");
  std::vector<std::string> tok;
  {
    std::istringstream s(line);
    std::string t;
    while (s >> t) tok.push_back(t);
  }
  if (tok.size() != 5) {
    fail(path, std::to_string(lineno), "header: expected 5 values 'origin_x origin_y width height meters_per_cell', got " + std::to_string(tok.size()));
  }
  auto num = [&](const std::string& t, const char* name) {
    char* end = nullptr;
    errno = 0;
    const double v = std::strtod(t.c_str(), &end);
    if (end == t.c_str() || *end != '\0' || errno == ERANGE || !std::isfinite(v)) {
      fail(path, std::to_string(lineno), std::string("header: ") + name + ": expected a finite number, got '" + t + "'");
    }
    return v;
  };
  auto integer = [&](const std::string& t, const char* name) {
    char* end = nullptr;
    errno = 0;
    const long v = std::strtol(t.c_str(), &end, 10);
    if (end == t.c_str() || *end != '\0' || errno == ERANGE || v < 1 || v > 100000) {
      fail(path, std::to_string(lineno), std::string("header: ") + name + ": expected an integer in [1, 100000], got '" + t + "'");
    }
    return static_cast<int>(v);
  };
  const double ox = num(tok[0], "origin_x"), oy = num(tok[1], "origin_y");
  const int w = integer(tok[2], "width"), h = integer(tok[3], "height");
  const double res = num(tok[4], "meters_per_cell");
  if (!(res > 0.0)) fail(path, std::to_string(lineno), "header: meters_per_cell: expected a positive number, got '" + tok[4] + "'");
  if (static_cast<double>(w) * h > 4e8) fail(path, std::to_string(lineno), "header: width*height is too large");
  OccupancyGrid g(w, h, res, ox, oy);
  auto& cells = g.mutableCells();
  for (int r = 0; r < h; ++r) {
    if (!nextLine()) {
      fail(path, std::to_string(lineno + 1), "expected " + std::to_string(h) + " rows of cells, found " + std::to_string(r));
    }
    const char* p = line.c_str();
    int c = 0;
    while (true) {
      while (*p == ' ' || *p == '\t' || *p == '\r') ++p;
      if (*p == '\0') break;
      char* end = nullptr;
      errno = 0;
      const long v = std::strtol(p, &end, 10);
      if (end == p || (*end != '\0' && *end != ' ' && *end != '\t' && *end != '\r')) {
        std::string bad(p, std::strcspn(p, " \t\r"));
        fail(path, std::to_string(lineno), "row " + std::to_string(r) + ", column " + std::to_string(c) +
                                               ": expected an integer in [-128, 127], got '" + bad + "'");
      }
      if (errno == ERANGE || v < -128 || v > 127) {
        fail(path, std::to_string(lineno), "row " + std::to_string(r) + ", column " + std::to_string(c) +
                                               ": value " + std::string(p, static_cast<size_t>(end - p)) + " is outside [-128, 127]");
      }
      if (c >= w) fail(path, std::to_string(lineno), "row " + std::to_string(r) + ": more than width = " + std::to_string(w) + " values");
      cells[static_cast<size_t>(r) * w + c] = static_cast<int8_t>(v);
      ++c;
      p = end;
    }
    if (c != w) {
      fail(path, std::to_string(lineno), "row " + std::to_string(r) + ": expected width = " + std::to_string(w) + " values, got " + std::to_string(c));
    }
  }
  if (nextLine()) {
    fail(path, std::to_string(lineno), "unexpected data after the " + std::to_string(h) + " rows given by the header");
  }
  return g;
}

void saveBotlabMap(const OccupancyGrid& grid, const std::string& path) {
  std::ofstream out(path);
  if (!out) fail(path, "", std::string("cannot write the BotLab map: ") + std::strerror(errno));
  out << exact(grid.originX()) << " " << exact(grid.originY()) << " " << grid.width() << " " << grid.height() << " "
      << exact(grid.resolution()) << "\n";
  std::string row;
  for (int r = 0; r < grid.height(); ++r) {
    row.clear();
    for (int c = 0; c < grid.width(); ++c) {
      if (c) row += ' ';
      row += std::to_string(static_cast<int>(grid.at(c, r)));
    }
    row += '\n';
    out << row;
  }
  if (!out) fail(path, "", "write failed");
}

OccupancyMap toOccupancyMap(const OccupancyGrid& grid, const OccupancyValueOptions& opts) {
  OccupancyMap m;
  m.width = grid.width();
  m.height = grid.height();
  m.resolution = grid.resolution();
  m.origin_x = grid.originX();
  m.origin_y = grid.originY();
  m.data = toOccupancyValues(grid, opts);
  return m;
}

OccupancyGrid fromOccupancyMap(const OccupancyMap& map, double log_odds_scale) {
  if (!(map.origin_yaw == 0.0)) {
    throw std::invalid_argument("map origin is rotated (yaw " + exact(map.origin_yaw) +
                                " rad); a grid is axis-aligned");
  }
  return fromOccupancyValues(map.data, map.width, map.height, map.resolution, map.origin_x, map.origin_y, log_odds_scale);
}

OccupancyGrid loadAnyMap(const std::string& path, double* origin_yaw) {
  const std::string e = extensionOf(path);
  if (e == ".yaml" || e == ".yml") {
    OccupancyMap m = loadMapServer(path);
    if (origin_yaw) {
      *origin_yaw = m.origin_yaw;  // the caller keeps it (a file format matter, e.g. convert_map)
      m.origin_yaw = 0.0;
    } else if (!(m.origin_yaw == 0.0)) {
      fail(path, "origin", "the map is rotated (origin yaw " + exact(m.origin_yaw) +
                               " rad); only axis-aligned maps can be used as a grid");
    }
    return fromOccupancyMap(m);
  }
  if (e == ".map") {
    if (origin_yaw) *origin_yaw = 0.0;
    return loadBotlabMap(path);
  }
  fail(path, "", "unknown map file extension '" + e + "': expected .yaml/.yml (map_server) or .map (BotLab)");
}

void saveAnyMap(const OccupancyGrid& grid, const std::string& path, double origin_yaw, const MapServerSaveOptions& opts) {
  const std::string e = extensionOf(path);
  if (e == ".yaml" || e == ".yml") {
    OccupancyValueOptions vo;
    vo.probability = opts.mode != MapMode::kTrinary;
    OccupancyMap m = toOccupancyMap(grid, vo);
    m.origin_yaw = origin_yaw;
    saveMapServer(m, path, opts);
    return;
  }
  if (e == ".map") {
    if (!(origin_yaw == 0.0)) {
      fail(path, "", "a BotLab .map file has no origin yaw, got " + exact(origin_yaw) + " rad");
    }
    saveBotlabMap(grid, path);
    return;
  }
  fail(path, "", "unknown map file extension '" + e + "': expected .yaml/.yml (map_server) or .map (BotLab)");
}

}  // namespace mbot_mapping

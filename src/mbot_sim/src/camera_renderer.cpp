#include "mbot_sim/camera_renderer.h"

extern "C" {
#include <apriltag/apriltag.h>
#include <apriltag/tag36h11.h>
}

#include <algorithm>
#include <cmath>
#include <limits>
#include <mutex>
#include <sstream>
#include <stdexcept>

#include "mbot_common/params.h"
#include "yaml_file.h"

namespace mbot_sim {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kMaxRange = 100.0;  // [m] walls farther away are not drawn
constexpr double kNear = 1e-3;       // [m] nearest optical depth drawn

struct V3 {
  double x = 0, y = 0, z = 0;
};
inline V3 operator+(V3 a, V3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
inline V3 operator-(V3 a, V3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
inline V3 operator*(double k, V3 a) { return {k * a.x, k * a.y, k * a.z}; }
inline double dot(V3 a, V3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
inline V3 normalized(V3 a) {
  const double n = std::sqrt(dot(a, a));
  return n > 0 ? (1.0 / n) * a : a;
}

// The fixed light: from above, a little from +x and +y (unit vector toward the light).
const V3 kLight = normalized({0.45, 0.3, 0.85});

// Distance falloff of the brightness: mild (0.8 at 2.5 m).
inline double falloff(double dist) { return 1.0 / (1.0 + 0.1 * dist); }

// Shade of a surface with normal n: wrapped Lambert (the side away from the light is darker
// but not black; the room has ambient light).
inline double lambert(V3 n) { return 0.85 + 0.2 * dot(n, kLight); }

inline uint8_t clampByte(double v) { return static_cast<uint8_t>(v <= 0.0 ? 0 : (v >= 255.0 ? 255 : v + 0.5)); }

// splitmix64: seeds and per-frame streams (fully specified, the same on every platform).
inline uint64_t splitmix(uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

struct XorShift {
  uint64_t s;
  uint64_t next() {
    s ^= s << 13;
    s ^= s >> 7;
    s ^= s << 17;
    return s;
  }
  double uniform() { return ((next() >> 11) + 0.5) * (1.0 / 9007199254740992.0); }  // (0, 1)
  double gaussian() { return std::sqrt(-2.0 * std::log(uniform())) * std::cos(2.0 * M_PI * uniform()); }
};

// A planar rectangle to draw: centre, normal (toward the viewer), right and up axes, size, and
// either a 10 x 10 tag pattern (summed-area table) or a uniform colour.
struct Quad {
  V3 c, n, right, up;
  double width = 0, height = 0;
  int cells = 1;                     // pattern cells per side (10 for a tag, 1 for a patch)
  std::array<double, 121> sat{};     // (cells + 1)^2 summed-area table of "white"
  std::array<uint8_t, 100> pattern{};  // cells^2, row-major: 1 = white
  Rgb white, black;
  PixelLabel label = PixelLabel::kTag;
};

struct Cone {
  V3 apex;
  double height, radius, k;  // k = (radius / height)^2
  Rgb colour;
};

struct Mark {
  double x, y, c, s, half_len, half_wid;
  Rgb colour;
};

}  // namespace

std::array<uint8_t, 100> tag36h11Pattern(int id) {
  static std::mutex mutex;
  static apriltag_family_t* family = nullptr;
  std::lock_guard<std::mutex> lock(mutex);
  if (family == nullptr) family = tag36h11_create();  // kept for the process's lifetime
  if (id < 0 || id >= static_cast<int>(family->ncodes)) {
    throw std::invalid_argument("tag36h11 has no id " + std::to_string(id));
  }
  // As apriltag_to_image (Debian's libapriltag exports no image_u8 functions to free its
  // image): a white ring, a black ring of width_at_border cells, the code's bits inside.
  if (family->total_width != 10 || family->width_at_border != 8 || family->reversed_border) {
    throw std::logic_error("tag36h11: unexpected layout");
  }
  std::array<uint8_t, 100> p{};
  for (int r = 0; r < 10; ++r) {
    for (int c = 0; c < 10; ++c) p[r * 10 + c] = (r == 0 || c == 0 || r == 9 || c == 9) ? 1 : 0;
  }
  const uint64_t code = family->codes[id];
  for (uint32_t i = 0; i < family->nbits; ++i) {
    if (code & (uint64_t{1} << (family->nbits - i - 1))) p[(family->bit_y[i] + 1) * 10 + family->bit_x[i] + 1] = 1;
  }
  return p;
}

Transform3 transformFromXyzRpy(double x, double y, double z, double roll, double pitch, double yaw) {
  const double cr = std::cos(roll), sr = std::sin(roll), cp = std::cos(pitch), sp = std::sin(pitch);
  const double cy = std::cos(yaw), sy = std::sin(yaw);
  Transform3 t;
  t.rotation = {{cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr,  //
                 sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr,  //
                 -sp, cp * sr, cp * cr}};
  t.translation = {{x, y, z}};
  return t;
}

Transform3 compose(const Transform3& a, const Transform3& b) {
  Transform3 r;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      double s = 0.0;
      for (int k = 0; k < 3; ++k) s += a.rotation[i * 3 + k] * b.rotation[k * 3 + j];
      r.rotation[i * 3 + j] = s;
    }
    double s = a.translation[i];
    for (int k = 0; k < 3; ++k) s += a.rotation[i * 3 + k] * b.translation[k];
    r.translation[i] = s;
  }
  return r;
}

Transform3 CameraMount::baseToOptical() const {
  return compose(transformFromXyzRpy(x, y, z, 0.0, pitch, 0.0), transformFromXyzRpy(0, 0, 0, -M_PI / 2, 0.0, -M_PI / 2));
}

Transform3 cameraPoseInWorld(const mbot_common::Pose2D& robot, const Transform3& base_to_optical) {
  return compose(transformFromXyzRpy(robot.x, robot.y, 0.0, 0.0, 0.0, robot.theta), base_to_optical);
}

// ---------------------------------------------------------------------------------------------
// URDF: just enough XML to read the two fixed joints' origins.
namespace {

std::string attribute(const std::string& element, const std::string& name) {
  const std::string key = name + "=";
  size_t pos = 0;
  while ((pos = element.find(key, pos)) != std::string::npos) {
    if (pos > 0 && !std::isspace(static_cast<unsigned char>(element[pos - 1]))) {
      pos += key.size();
      continue;
    }
    const size_t q = pos + key.size();
    if (q >= element.size() || (element[q] != '"' && element[q] != '\'')) return "";
    const size_t end = element.find(element[q], q + 1);
    if (end == std::string::npos) return "";
    return element.substr(q + 1, end - q - 1);
  }
  return "";
}

// The first `<tag ...>` inside `text`, or "".
std::string childElement(const std::string& text, const std::string& tag) {
  size_t pos = 0;
  while ((pos = text.find("<" + tag, pos)) != std::string::npos) {
    const char after = pos + tag.size() + 1 < text.size() ? text[pos + tag.size() + 1] : '>';
    if (std::isspace(static_cast<unsigned char>(after)) || after == '/' || after == '>') {
      const size_t end = text.find('>', pos);
      return end == std::string::npos ? "" : text.substr(pos, end - pos + 1);
    }
    ++pos;
  }
  return "";
}

std::array<double, 3> triple(const std::string& value, const std::string& what) {
  std::array<double, 3> v{{0, 0, 0}};
  if (value.empty()) return v;
  std::istringstream in(value);
  for (double& d : v) {
    if (!(in >> d) || !std::isfinite(d)) throw CameraError("URDF: " + what + " must be three numbers, got '" + value + "'");
  }
  std::string rest;
  if (in >> rest) throw CameraError("URDF: " + what + " must be three numbers, got '" + value + "'");
  return v;
}

Transform3 jointOrigin(const std::string& urdf, const std::string& child, const std::string& parent) {
  size_t pos = 0;
  while ((pos = urdf.find("<joint", pos)) != std::string::npos) {
    const size_t end = urdf.find("</joint>", pos);
    const std::string joint = urdf.substr(pos, end == std::string::npos ? std::string::npos : end - pos);
    pos += 6;
    if (attribute(childElement(joint, "child"), "link") != child) continue;
    const std::string name = attribute(childElement(joint, "joint"), "name");
    const std::string got_parent = attribute(childElement(joint, "parent"), "link");
    if (got_parent != parent) {
      throw CameraError("URDF: joint '" + name + "' (child " + child + ") has parent '" + got_parent + "', expected '" +
                        parent + "'");
    }
    const std::string origin = childElement(joint, "origin");
    const auto xyz = triple(attribute(origin, "xyz"), "joint '" + name + "' origin xyz");
    const auto rpy = triple(attribute(origin, "rpy"), "joint '" + name + "' origin rpy");
    return transformFromXyzRpy(xyz[0], xyz[1], xyz[2], rpy[0], rpy[1], rpy[2]);
  }
  throw CameraError("URDF: no joint with child link '" + child + "'");
}

}  // namespace

Transform3 cameraFromUrdf(const std::string& urdf_xml) {
  // Drop comments first (a commented-out joint must not count).
  std::string text;
  size_t pos = 0;
  while (true) {
    const size_t c = urdf_xml.find("<!--", pos);
    text += urdf_xml.substr(pos, c == std::string::npos ? std::string::npos : c - pos);
    if (c == std::string::npos) break;
    const size_t e = urdf_xml.find("-->", c);
    if (e == std::string::npos) break;
    pos = e + 3;
  }
  const Transform3 link = jointOrigin(text, "camera_link", "base_link");
  return compose(link, jointOrigin(text, "camera_optical", "camera_link"));
}

// ---------------------------------------------------------------------------------------------
// camera_info YAML (yaml-cpp is used by world.cpp too).
}  // namespace mbot_sim

#include <yaml-cpp/yaml.h>

namespace mbot_sim {
namespace {

// A {rows, cols, data} matrix; rows < 0: any shape.
std::vector<double> matrixKey(const YAML::Node& root, const std::string& key, const std::string& file, int rows,
                              int cols) {
  const std::string ctx = "camera_info file '" + file + "': key '" + key + "': ";
  const YAML::Node m = root[key];
  if (!m) throw CameraError("camera_info file '" + file + "': missing key '" + key + "'");
  if (!m.IsMap() || !m["rows"] || !m["cols"] || !m["data"]) throw CameraError(ctx + "expected {rows, cols, data}");
  int r, c;
  std::vector<double> data;
  try {
    r = m["rows"].as<int>();
    c = m["cols"].as<int>();
    data = m["data"].as<std::vector<double>>();
  } catch (const YAML::Exception&) {
    throw CameraError(ctx + "rows and cols must be integers and data a list of numbers");
  }
  if (rows >= 0 && (r != rows || c != cols)) {
    throw CameraError(ctx + "must be " + std::to_string(rows) + " x " + std::to_string(cols));
  }
  if (r < 0 || c < 0 || static_cast<size_t>(r) * static_cast<size_t>(c) != data.size()) {
    throw CameraError(ctx + "data has " + std::to_string(data.size()) + " numbers, rows x cols is " +
                      std::to_string(r * c));
  }
  for (double d : data) {
    if (!std::isfinite(d)) throw CameraError(ctx + "data must be finite");
  }
  return data;
}

}  // namespace

CameraInfoFile loadCameraInfoYaml(const std::string& path) {
  const YAML::Node root = loadYamlMapping<CameraError>(path, "camera_info file");
  const std::string ctx = "camera_info file '" + path + "': ";
  CameraInfoFile f;
  auto integer = [&](const std::string& key) {
    if (!root[key]) throw CameraError(ctx + "missing key '" + key + "'");
    try {
      return root[key].as<int>();
    } catch (const YAML::Exception&) {
      throw CameraError(ctx + "key '" + key + "' must be an integer");
    }
  };
  auto text = [&](const std::string& key) {
    if (!root[key]) throw CameraError(ctx + "missing key '" + key + "'");
    if (!root[key].IsScalar()) throw CameraError(ctx + "key '" + key + "' must be a string");
    return root[key].as<std::string>();
  };
  f.intrinsics.width = integer("image_width");
  f.intrinsics.height = integer("image_height");
  if (f.intrinsics.width < 1 || f.intrinsics.width > 8192) throw CameraError(ctx + "key 'image_width' must be in [1, 8192]");
  if (f.intrinsics.height < 1 || f.intrinsics.height > 8192) throw CameraError(ctx + "key 'image_height' must be in [1, 8192]");
  f.camera_name = text("camera_name");
  const auto k = matrixKey(root, "camera_matrix", path, 3, 3);
  std::copy(k.begin(), k.end(), f.camera_matrix.begin());
  f.distortion_model = text("distortion_model");
  if (f.distortion_model != "plumb_bob" && f.distortion_model != "rational_polynomial" &&
      f.distortion_model != "equidistant") {
    throw CameraError(ctx + "key 'distortion_model' must be plumb_bob, rational_polynomial or equidistant");
  }
  f.distortion = matrixKey(root, "distortion_coefficients", path, -1, -1);
  for (double d : f.distortion) {
    if (d != 0.0) throw CameraError(ctx + "key 'distortion_coefficients': the simulated camera has no distortion, every coefficient must be 0");
  }
  const auto r = matrixKey(root, "rectification_matrix", path, 3, 3);
  std::copy(r.begin(), r.end(), f.rectification_matrix.begin());
  const auto p = matrixKey(root, "projection_matrix", path, 3, 4);
  std::copy(p.begin(), p.end(), f.projection_matrix.begin());
  const auto& K = f.camera_matrix;
  if (!(K[0] > 0.0) || !(K[4] > 0.0) || K[1] != 0.0 || K[3] != 0.0 || K[6] != 0.0 || K[7] != 0.0 || K[8] != 1.0) {
    throw CameraError(ctx + "key 'camera_matrix' must be [fx 0 cx; 0 fy cy; 0 0 1] with fx, fy > 0");
  }
  const auto& P = f.projection_matrix;
  if (P[0] != K[0] || P[5] != K[4] || P[2] != K[2] || P[6] != K[5]) {
    throw CameraError(ctx + "key 'projection_matrix' must have camera_matrix's fx, fy, cx, cy");
  }
  f.intrinsics.fx = K[0];
  f.intrinsics.fy = K[4];
  f.intrinsics.cx = K[2];
  f.intrinsics.cy = K[5];
  return f;
}

CameraInfoFile defaultCameraInfo() {
  CameraInfoFile f;
  const CameraIntrinsics& in = f.intrinsics;
  f.camera_name = "mbot_camera";
  f.distortion = {0.0, 0.0, 0.0, 0.0, 0.0};
  f.camera_matrix = {{in.fx, 0.0, in.cx, 0.0, in.fy, in.cy, 0.0, 0.0, 1.0}};
  f.rectification_matrix = {{1, 0, 0, 0, 1, 0, 0, 0, 1}};
  f.projection_matrix = {{in.fx, 0.0, in.cx, 0.0, 0.0, in.fy, in.cy, 0.0, 0.0, 0.0, 1.0, 0.0}};
  return f;
}

bool CameraRendererOptions::valid(std::string* why) const {
  mbot_common::ParamCheck c(why);
  c.require(intrinsics.width >= 1 && intrinsics.width <= 8192 && intrinsics.height >= 1 && intrinsics.height <= 8192,
            "camera image size must be in [1, 8192] px")
      .above("fx", intrinsics.fx, 0.0, "px")
      .above("fy", intrinsics.fy, 0.0, "px")
      .finite("cx", intrinsics.cx, "px")
      .finite("cy", intrinsics.cy, "px")
      .range("floor_texture", floor_texture, 0.0, 50.0, "grey levels")
      .range("camera_noise_sigma", noise_sigma, 0.0, 50.0, "grey levels")
      .range("camera_exposure_jitter", exposure_jitter, 0.0, 0.5)
      .range("camera_exposure_time", exposure_time, 0.0, 0.1, "s")
      .require(seed >= 0, "seed must be >= 0");
  return c.ok();
}

// ---------------------------------------------------------------------------------------------
struct CameraRenderer::Impl {
  std::vector<Quad> quads;
  std::vector<Quad> pallet_tags;   // per scene pallet: its tag's quad (pattern; placed per frame)
  std::vector<Quad> pallet_quads;  // this frame's pallet quads
  std::vector<Cone> cones;
  std::vector<Mark> marks;
  std::vector<float> floor_grain;  // 256 x 256 texels of 1 cm, periodic
  std::vector<int16_t> noise;      // Gaussian samples of std dev noise_sigma [1/16 grey level], 2 images long
  std::vector<float> depth;        // optical depth per pixel [m]; +Inf = nothing
  std::vector<uint8_t> labels;
  std::vector<double> col_a;       // (u - cx) / fx per column
  struct Column {
    double hx, hy, h;   // horizontal part of the ray per unit depth, its length
    float t_wall;       // optical depth of the wall, +Inf when none
    int v_lo, v_hi;     // the wall's rows
    uint8_t wall[3];    // its colour
  };
  std::vector<Column> columns;
  std::vector<uint8_t> wall_row;   // the columns' wall colours: a row that is wall everywhere
  std::vector<float> wall_depth;   // and its depths
  std::vector<float> cone_t;                  // a cone's centre samples over its box
  std::vector<std::array<float, 3>> cone_c;
  std::vector<float> row_tmp;
};

namespace {

// A tag's quad: the white border's square (10 cells), the pattern from libapriltag.
Quad tagQuad(const SceneTag& t) {
  Quad q;
  q.c = {t.x, t.y, t.z};
  q.n = {std::cos(t.yaw), std::sin(t.yaw), 0.0};
  q.right = {-std::sin(t.yaw), std::cos(t.yaw), 0.0};
  q.up = {0.0, 0.0, 1.0};
  q.width = q.height = t.size * 10.0 / 8.0;
  q.cells = 10;
  const auto pattern = tag36h11Pattern(t.id);
  q.pattern = pattern;
  for (int r = 0; r <= 10; ++r) {
    for (int c = 0; c <= 10; ++c) {
      q.sat[r * 11 + c] = (r == 0 || c == 0) ? 0.0
                                             : pattern[(r - 1) * 10 + (c - 1)] + q.sat[(r - 1) * 11 + c] +
                                                   q.sat[r * 11 + c - 1] - q.sat[(r - 1) * 11 + c - 1];
    }
  }
  q.white = {235, 235, 232};
  q.black = {22, 22, 24};
  q.label = PixelLabel::kTag;
  return q;
}

// A uniformly coloured rectangle: centre c, normal n (toward the viewer), `up` in its plane,
// its right = up x n; `width` along right, `height` along up.
Quad plainQuad(V3 c, V3 n, V3 up, double width, double height, Rgb colour, PixelLabel label) {
  Quad q;
  q.c = c;
  q.n = n;
  q.up = up;
  q.right = {up.y * n.z - up.z * n.y, up.z * n.x - up.x * n.z, up.x * n.y - up.y * n.x};
  q.width = width;
  q.height = height;
  q.cells = 1;
  q.sat[0] = q.sat[1] = q.sat[2] = 0.0;
  q.sat[3] = 1.0;  // the 2 x 2 table of one white cell
  q.pattern[0] = 1;
  q.white = q.black = colour;
  q.label = label;
  return q;
}

// The quads of every pallet at its state (`states` null or short: the resting pose): the four
// side faces, the top (the bottom when lifted), the pocket's openings 0.5 mm in front of the
// front and back faces, the tag 1.5 mm in front of the front face (faces first: what is in
// front of a face is blended with it at its edges).
void buildPalletQuads(const std::vector<PalletSpec>& specs, const std::vector<PalletState>* states,
                      const std::vector<Quad>& tags, const CameraRendererOptions& opts, std::vector<Quad>* out) {
  out->clear();
  for (size_t i = 0; i < specs.size(); ++i) {
    const PalletSpec& p = specs[i];
    PalletState st;
    st.pose = p.restingPose();
    if (states != nullptr && i < states->size()) st = (*states)[i];
    const double c = std::cos(st.pose.theta), s = std::sin(st.pose.theta);
    const V3 centre{st.pose.x, st.pose.y, st.lift + 0.5 * p.height};
    const V3 ax{c, s, 0.0}, ay{-s, c, 0.0}, z{0.0, 0.0, 1.0};
    const double hd = 0.5 * p.depth, hw = 0.5 * p.width;
    const Rgb wood = opts.pallet_colour;
    // Front (+x, the tag's), back, +y side, -y side.
    out->push_back(plainQuad(centre + hd * ax, ax, z, p.width, p.height, wood, PixelLabel::kPallet));
    out->push_back(plainQuad(centre - hd * ax, -1.0 * ax, z, p.width, p.height, wood, PixelLabel::kPallet));
    out->push_back(plainQuad(centre + hw * ay, ay, z, p.depth, p.height, wood, PixelLabel::kPallet));
    out->push_back(plainQuad(centre - hw * ay, -1.0 * ay, z, p.depth, p.height, wood, PixelLabel::kPallet));
    out->push_back(plainQuad(centre + (0.5 * p.height) * z, z, ax, p.width, p.depth, wood, PixelLabel::kPallet));
    if (st.lift > 0.0) {
      out->push_back(plainQuad(centre - (0.5 * p.height) * z, -1.0 * z, ax, p.width, p.depth, wood, PixelLabel::kPallet));
    }
    const V3 pocket{st.pose.x, st.pose.y, st.lift + 0.5 * p.pocket_height};
    for (double side : {1.0, -1.0}) {
      out->push_back(plainQuad(pocket + (side * (hd + 0.0005)) * ax, side * ax, z, p.pocket_width, p.pocket_height,
                               opts.pocket_colour, PixelLabel::kPallet));
    }
    if (p.tag_id >= 0) {
      Quad t = tags[i];
      t.c = V3{st.pose.x, st.pose.y, st.lift + p.tagCentreZ()} + (hd + 0.0015) * ax;
      t.n = ax;
      t.right = ay;
      t.up = z;
      out->push_back(t);
    }
  }
}

// Sum of the summed-area table's pattern over [0, s] x [0, r] (cells units), bilinear inside
// a cell, which is exact for a piecewise-constant pattern.
inline double satAt(const Quad& q, double s, double r) {
  const int n = q.cells;
  s = std::min(std::max(s, 0.0), static_cast<double>(n));
  r = std::min(std::max(r, 0.0), static_cast<double>(n));
  const int i = std::min(static_cast<int>(s), n - 1), j = std::min(static_cast<int>(r), n - 1);
  const double a = s - i, b = r - j;
  const int w = n + 1;
  const double s00 = q.sat[j * w + i], s10 = q.sat[j * w + i + 1], s01 = q.sat[(j + 1) * w + i],
               s11 = q.sat[(j + 1) * w + i + 1];
  return s00 * (1 - a) * (1 - b) + s10 * a * (1 - b) + s01 * (1 - a) * b + s11 * a * b;
}

}  // namespace

namespace {

// The last pass's loops are compiled for AVX2 too on x86-64 with GCC (chosen at load time;
// the same IEEE single-precision operations, no FMA: identical bytes either way).
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
#define MBOT_SIM_CLONES __attribute__((target_clones("avx2", "default")))
#else
#define MBOT_SIM_CLONES
#endif

// val truncated and clamped to [0, 255] (the same byte as clamping first, for any val > -2^31:
// (-1, 0] truncates to 0); integer min / max vectorise well.
inline uint8_t toByte(float val) {
  const int i = static_cast<int>(val);
  return static_cast<uint8_t>(std::min(std::max(i, 0), 255));
}

// px[j] = px[j] * scale + noise[j] / 16 (noise null: none), rounded and clamped.
MBOT_SIM_CLONES void gainNoiseInPlace(uint8_t* __restrict px, const int16_t* __restrict noise, size_t n, float scale) {
  const float noise_scale = 1.0f / 16.0f;
  if (noise != nullptr) {
    for (size_t j = 0; j < n; ++j) px[j] = toByte(static_cast<float>(px[j]) * scale + noise[j] * noise_scale + 0.5f);
  } else {
    for (size_t j = 0; j < n; ++j) px[j] = toByte(static_cast<float>(px[j]) * scale + 0.5f);
  }
}

// out[j] = acc[j] * scale + noise[j] / 16 (noise null: none), rounded and clamped.
MBOT_SIM_CLONES void gainNoise(const float* __restrict acc, const int16_t* __restrict noise, size_t n, float scale,
                               uint8_t* __restrict out) {
  const float noise_scale = 1.0f / 16.0f;
  if (noise != nullptr) {
    for (size_t j = 0; j < n; ++j) out[j] = toByte(acc[j] * scale + noise[j] * noise_scale + 0.5f);
  } else {
    for (size_t j = 0; j < n; ++j) out[j] = toByte(acc[j] * scale + 0.5f);
  }
}

}  // namespace

CameraRenderer::CameraRenderer(const CameraRendererOptions& opts, const GridWorld& world, const Scene& scene)
    : opts_(opts), world_(world), scene_(scene), impl_(std::make_unique<Impl>()) {
  std::string why;
  if (!opts_.valid(&why)) throw std::invalid_argument("camera: " + why);
  if (!(scene_.wall_height > 0.0)) throw std::invalid_argument("camera: wall_height must be > 0");
  Impl& m = *impl_;
  // Tags: the quad is the white border's square (10 cells), the pattern from libapriltag.
  for (const SceneTag& t : scene_.tags) m.quads.push_back(tagQuad(t));
  for (const WallPatch& p : scene_.wall_patches) {
    Quad q = plainQuad({p.x, p.y, p.z}, {std::cos(p.yaw), std::sin(p.yaw), 0.0}, {0.0, 0.0, 1.0}, p.width, p.height,
                       p.colour, PixelLabel::kWallPatch);
    m.quads.push_back(q);
  }
  // Pallets: their tags' patterns now, the quads at each frame's poses.
  for (const PalletSpec& p : scene_.pallets) {
    Quad q;
    if (p.tag_id >= 0) {
      SceneTag t;
      t.id = p.tag_id;
      t.size = p.tag_size;
      q = tagQuad(t);
    }
    m.pallet_tags.push_back(q);
  }
  for (const SceneCone& c : scene_.cones) {
    m.cones.push_back({{c.x, c.y, c.height}, c.height, c.radius, (c.radius / c.height) * (c.radius / c.height),
                       coneColourRgb(c.colour)});
  }
  for (const FloorMark& f : scene_.floor_marks) {
    m.marks.push_back({f.x, f.y, std::cos(f.yaw), std::sin(f.yaw), 0.5 * f.length, 0.5 * f.width, f.colour});
  }
  // The floor's grain: a few smooth periodic waves over 2.56 m (no visible pattern, no edges).
  m.floor_grain.resize(256 * 256);
  XorShift g{splitmix(0xF100Full)};
  std::array<double, 12> ph;
  for (double& p : ph) p = 2 * M_PI * g.uniform();
  for (int j = 0; j < 256; ++j) {
    for (int i = 0; i < 256; ++i) {
      const double x = 2 * M_PI * i / 256.0, y = 2 * M_PI * j / 256.0;
      const double v = 0.35 * std::sin(3 * x + ph[0]) * std::sin(2 * y + ph[1]) + 0.25 * std::sin(7 * x + 5 * y + ph[2]) +
                       0.2 * std::sin(11 * x - 9 * y + ph[3]) + 0.2 * std::sin(19 * y + ph[4]) * std::sin(17 * x + ph[5]);
      m.floor_grain[j * 256 + i] = static_cast<float>(opts_.floor_texture * v);
    }
  }
  // Pixel noise: a table of Gaussian samples (own Box-Muller on a fully specified generator).
  if (opts_.noise_sigma > 0.0) {
    m.noise.resize(static_cast<size_t>(opts_.intrinsics.width) * opts_.intrinsics.height * 3 * 2);
    XorShift n{splitmix(static_cast<uint64_t>(opts_.seed) * 2 + 1)};
    for (int16_t& v : m.noise) {
      v = static_cast<int16_t>(std::lround(std::min(std::max(16.0 * opts_.noise_sigma * n.gaussian(), -30000.0), 30000.0)));
    }
  }
  const CameraIntrinsics& in = opts_.intrinsics;
  m.col_a.resize(in.width);
  for (int u = 0; u < in.width; ++u) m.col_a[u] = (u - in.cx) / in.fx;
  m.depth.resize(static_cast<size_t>(in.width) * in.height);
  m.columns.resize(in.width);
  m.wall_row.resize(static_cast<size_t>(in.width) * 3);
  m.wall_depth.resize(in.width);
}

CameraRenderer::~CameraRenderer() = default;

void CameraRenderer::render(const Transform3& camera, double yaw_rate, std::vector<uint8_t>* rgb_out,
                            std::vector<uint8_t>* labels_out, const std::vector<PalletState>* pallets) {
  Impl& m = *impl_;
  const CameraIntrinsics& in = opts_.intrinsics;
  const int W = in.width, H = in.height;
  std::vector<uint8_t>& rgb = *rgb_out;
  rgb.resize(static_cast<size_t>(W) * H * 3);
  const bool want_labels = labels_out != nullptr;
  if (want_labels) labels_out->assign(static_cast<size_t>(W) * H, 0);
  uint8_t* lab = want_labels ? labels_out->data() : nullptr;
  float* depth = m.depth.data();
  const auto& R = camera.rotation;
  const V3 X{R[0], R[3], R[6]}, Y{R[1], R[4], R[7]}, Z{R[2], R[5], R[8]};
  const V3 o{camera.translation[0], camera.translation[1], camera.translation[2]};
  const double wh = scene_.wall_height;
  const double res = world_.resolution(), ox = world_.originX(), oy = world_.originY();
  auto rayDir = [&](double u, double v) {
    const double a = (u - in.cx) / in.fx, b = (v - in.cy) / in.fy;
    return V3{a * X.x + b * Y.x + Z.x, a * X.y + b * Y.y + Z.y, a * X.z + b * Y.z + Z.z};
  };
  const Rgb fc = opts_.floor_colour, wc = opts_.wall_colour, bc = opts_.background_colour;
  const double floor_light = lambert({0, 0, 1});

  // Colour of the floor at (x, y) seen from horizontal distance `dist`.
  auto floorColour = [&](double x, double y, double dist, uint8_t* px, uint8_t* label) {
    Rgb base = fc;
    double grain = 0.0;
    *label = static_cast<uint8_t>(PixelLabel::kFloor);
    bool marked = false;
    for (const Mark& mk : m.marks) {
      const double dx = x - mk.x, dy = y - mk.y;
      if (std::abs(dx * mk.c + dy * mk.s) <= mk.half_len && std::abs(-dx * mk.s + dy * mk.c) <= mk.half_wid) {
        base = mk.colour;
        marked = true;
        *label = static_cast<uint8_t>(PixelLabel::kFloorMark);
      }
    }
    if (!marked && opts_.floor_texture > 0.0) {
      const int i = static_cast<int>(std::floor(x * 100.0)) & 255, j = static_cast<int>(std::floor(y * 100.0)) & 255;
      grain = m.floor_grain[j * 256 + i];
    }
    const double k = floor_light * falloff(dist);
    px[0] = clampByte(base.r * k + grain);
    px[1] = clampByte(base.g * k + grain);
    px[2] = clampByte(base.b * k + grain);
  };
  // The normal of the grid face at the hit point (hx, hy) of a ray along (dx, dy).
  auto faceNormal = [&](double hx, double hy, double dx, double dy) {
    const double fx = (hx - ox) / res, fy = (hy - oy) / res;
    const double ex = std::abs(fx - std::round(fx)), ey = std::abs(fy - std::round(fy));
    return ex <= ey ? V3{dx > 0 ? -1.0 : 1.0, 0, 0} : V3{0, dy > 0 ? -1.0 : 1.0, 0};
  };
  auto wallColour = [&](V3 n, double dist, double shade_extra, uint8_t* px) {
    const double k = lambert(n) * falloff(dist) * shade_extra;
    px[0] = clampByte(wc.r * k);
    px[1] = clampByte(wc.g * k);
    px[2] = clampByte(wc.b * k);
  };
  auto background = [&](uint8_t* px) {
    px[0] = bc.r;
    px[1] = bc.g;
    px[2] = bc.b;
  };
  // General per-pixel trace of the base surfaces (floor, wall faces, wall tops, background)
  // along direction d; `first_dist` is the horizontal distance to the first wall along d's
  // horizontal direction when known (NaN: cast it).
  auto traceBase = [&](V3 d, double first_dist, uint8_t* px, uint8_t* label, float* dep) {
    const double h = std::hypot(d.x, d.y);
    if (h < 1e-12) {
      if (d.z < 0 && o.z > 0) {
        const double t = -o.z / d.z;
        *dep = static_cast<float>(t);
        floorColour(o.x + t * d.x, o.y + t * d.y, 0.0, px, label);
      } else {
        *dep = static_cast<float>(kInf);
        *label = static_cast<uint8_t>(PixelLabel::kBackground);
        background(px);
      }
      return;
    }
    const double angle = std::atan2(d.y, d.x), ux = d.x / h, uy = d.y / h;
    double travelled = 0.0;  // horizontal distance from the camera already checked
    for (int iter = 0; iter < 16; ++iter) {
      const double dist =
          (iter == 0 && !std::isnan(first_dist))
              ? first_dist
              : travelled + world_.castRay(o.x + travelled * ux, o.y + travelled * uy, angle, kMaxRange);
      const double t_wall = dist / h;
      const double zw = o.z + t_wall * d.z;
      if (std::isfinite(dist) && zw >= 0.0 && zw <= wh) {
        *dep = static_cast<float>(t_wall);
        *label = static_cast<uint8_t>(PixelLabel::kWall);
        const double hx = o.x + dist * ux, hy = o.y + dist * uy;
        wallColour(faceNormal(hx, hy, ux, uy), dist, 1.0, px);
        return;
      }
      if (d.z < 0.0 && (!std::isfinite(dist) || zw < 0.0)) {
        const double t = -o.z / d.z;
        *dep = static_cast<float>(t);
        floorColour(o.x + t * d.x, o.y + t * d.y, t * h, px, label);
        return;
      }
      if (d.z >= 0.0 || !std::isfinite(dist)) {
        *dep = static_cast<float>(kInf);
        *label = static_cast<uint8_t>(PixelLabel::kBackground);
        background(px);
        return;
      }
      // Above the wall's top at the face and descending (a camera above the walls): the top
      // surface if the ray meets z = wall height over an occupied cell, else go on from there.
      const double t_top = (wh - o.z) / d.z;
      const double dh_top = t_top * h;
      int cx, cy;
      if (world_.worldToCell(o.x + dh_top * ux, o.y + dh_top * uy, &cx, &cy) && world_.occupied(cx, cy)) {
        *dep = static_cast<float>(t_top);
        *label = static_cast<uint8_t>(PixelLabel::kWall);
        wallColour({0, 0, 1}, dh_top, 1.05, px);
        return;
      }
      travelled = std::max(dh_top, dist + 0.5 * res);
    }
    *dep = static_cast<float>(kInf);
    *label = static_cast<uint8_t>(PixelLabel::kBackground);
    background(px);
  };

  // --- base pass: floor, walls, background ---
  // Fast path: a level camera (optical y straight down) has vertical image columns: one 2D
  // ray per column gives the wall's distance, and the wall's rows follow from the pinhole model.
  // (A camera at or above the wall tops sees over walls: the general path.)
  const bool level = std::abs(Y.z + 1.0) < 1e-9 && o.z < wh;
  uint8_t dummy_label;
  if (level) {
    // Per column: the wall's distance, colour and rows; then the image row by row.
    for (int u = 0; u < W; ++u) {
      const double a = m.col_a[u];
      const double hxv = a * X.x + Z.x, hyv = a * X.y + Z.y;  // horizontal part of the ray per unit depth
      const double h = std::hypot(hxv, hyv);
      const double ux = hxv / h, uy = hyv / h;
      const double dist = world_.castRay(o.x, o.y, std::atan2(hyv, hxv), kMaxRange);
      Impl::Column& col = m.columns[u];
      col.hx = hxv;
      col.hy = hyv;
      col.h = h;
      if (std::isfinite(dist)) {
        const double t_wall = dist / h;
        col.t_wall = static_cast<float>(t_wall);
        // Rows with o.z - b t_wall in [0, wh], b = (v - cy) / fy.
        col.v_lo = static_cast<int>(std::max(-1.0, std::ceil(in.cy + in.fy * (o.z - wh) / t_wall)));
        col.v_hi = static_cast<int>(std::min(static_cast<double>(H), std::floor(in.cy + in.fy * o.z / t_wall)));
        wallColour(faceNormal(o.x + dist * ux, o.y + dist * uy, ux, uy), dist, 1.0, col.wall);
      } else {
        col.t_wall = static_cast<float>(kInf);
        col.v_lo = H + 1;  // no wall: background above the horizon, floor below
        col.v_hi = -2;
      }
    }
    // Rows that are wall in every column (between the lowest top and the highest bottom of
    // the walls; none when a column has no wall) are copies of one row.
    int all_lo = 0, all_hi = H - 1;
    for (int u = 0; u < W; ++u) {
      const Impl::Column& col = m.columns[u];
      all_lo = std::max(all_lo, col.v_lo);
      all_hi = std::min(all_hi, col.v_hi);
      std::copy(col.wall, col.wall + 3, &m.wall_row[static_cast<size_t>(u) * 3]);
      m.wall_depth[u] = col.t_wall;
    }
    for (int v = 0; v < H; ++v) {
      const double b = (v - in.cy) / in.fy;  // the ray rises by -b per unit depth
      const double t_floor = b > 0.0 ? o.z / b : kInf;
      if (v >= all_lo && v <= all_hi) {
        const size_t i = static_cast<size_t>(v) * W;
        std::copy(m.wall_row.begin(), m.wall_row.end(), &rgb[i * 3]);
        std::copy(m.wall_depth.begin(), m.wall_depth.end(), depth + i);
        if (lab) std::fill(lab + i, lab + i + W, static_cast<uint8_t>(PixelLabel::kWall));
        continue;
      }
      for (int u = 0; u < W; ++u) {
        const Impl::Column& col = m.columns[u];
        const size_t i = static_cast<size_t>(v) * W + u;
        uint8_t* px = &rgb[i * 3];
        uint8_t* label = lab ? lab + i : &dummy_label;
        if (v >= col.v_lo && v <= col.v_hi) {
          px[0] = col.wall[0];
          px[1] = col.wall[1];
          px[2] = col.wall[2];
          depth[i] = col.t_wall;
          *label = static_cast<uint8_t>(PixelLabel::kWall);
        } else if (b > 0.0 && (v > col.v_hi || !std::isfinite(col.t_wall))) {
          depth[i] = static_cast<float>(t_floor);
          floorColour(o.x + t_floor * col.hx, o.y + t_floor * col.hy, t_floor * col.h, px, label);
        } else {
          background(px);
          depth[i] = static_cast<float>(kInf);
          *label = static_cast<uint8_t>(PixelLabel::kBackground);
        }
      }
    }
  } else {
    for (int v = 0; v < H; ++v) {
      for (int u = 0; u < W; ++u) {
        const size_t i = static_cast<size_t>(v) * W + u;
        traceBase(rayDir(u, v), std::nan(""), &rgb[i * 3], lab ? lab + i : &dummy_label, &depth[i]);
      }
    }
  }

  // Projected bounding box of world points; false when nothing is in front of the camera.
  auto bbox = [&](const std::vector<V3>& pts, int* u0, int* u1, int* v0, int* v1) {
    double umin = kInf, umax = -kInf, vmin = kInf, vmax = -kInf;
    bool any_front = false, any_behind = false;
    for (const V3& p : pts) {
      const V3 q = p - o;
      const double zc = dot(q, Z);
      if (zc <= kNear) {
        any_behind = true;
        continue;
      }
      any_front = true;
      const double u = in.cx + in.fx * dot(q, X) / zc, v = in.cy + in.fy * dot(q, Y) / zc;
      umin = std::min(umin, u), umax = std::max(umax, u), vmin = std::min(vmin, v), vmax = std::max(vmax, v);
    }
    if (!any_front) return false;
    if (any_behind) {  // straddles the image plane: search the whole image
      umin = vmin = -kInf;
      umax = vmax = kInf;
    }
    *u0 = static_cast<int>(std::max(0.0, std::floor(umin) - 1));
    *u1 = static_cast<int>(std::min(W - 1.0, std::ceil(umax) + 1));
    *v0 = static_cast<int>(std::max(0.0, std::floor(vmin) - 1));
    *v1 = static_cast<int>(std::min(H - 1.0, std::ceil(vmax) + 1));
    return *u0 <= *u1 && *v0 <= *v1;
  };

  // --- planar quads (tags, wall patches): per pixel, the exact box filter of the pattern over
  // the pixel's footprint (summed-area table), blended with what is behind at the edges ---
  auto drawQuad = [&](const Quad& q) {
    const V3 oc = q.c - o;
    const double num = dot(oc, q.n);  // < 0 when the camera is in front of the face
    if (num >= 0.0) return;
    const double hw = 0.5 * q.width, hh = 0.5 * q.height;
    std::vector<V3> corners;
    for (double sx : {-1.0, 1.0}) {
      for (double sy : {-1.0, 1.0}) corners.push_back(q.c + (sx * hw) * q.right + (sy * hh) * q.up);
    }
    int u0, u1, v0, v1;
    if (!bbox(corners, &u0, &u1, &v0, &v1)) return;
    // With d(u, v) = a X + b Y + Z: d.n, d.right, d.up are linear in (a, b).
    const double nX = dot(X, q.n), nY = dot(Y, q.n), nZ = dot(Z, q.n);
    const double rX = dot(X, q.right), rY = dot(Y, q.right), rZ = dot(Z, q.right);
    const double pX = dot(X, q.up), pY = dot(Y, q.up), pZ = dot(Z, q.up);
    const double s0 = -dot(oc, q.right), r0 = -dot(oc, q.up);  // camera in quad coordinates
    const double cell_s = q.cells / q.width, cell_r = q.cells / q.height;
    const double shade = lambert(q.n) * falloff(std::sqrt(dot(oc, oc)));
    const double wr = q.white.r * shade, wg = q.white.g * shade, wb = q.white.b * shade;
    const double br = q.black.r * shade, bg = q.black.g * shade, bb = q.black.b * shade;
    // Per pixel, the hit's quad coordinates s, r are ratios of functions linear in (a, b) over
    // the common denominator dn = d.n. Their derivatives per pixel (quotient rule) are
    // f = t / dn times numerators linear in b alone (d/du) or in a alone (d/dv): ksu, kru per
    // row, ksv, krv per column. One division per pixel.
    const double inv_fx = 1.0 / in.fx, inv_fy = 1.0 / in.fy;
    const double ksv1 = (rY * nX - nY * rX) * inv_fy, ksv0 = (rY * nZ - nY * rZ) * inv_fy;
    const double krv1 = (pY * nX - nY * pX) * inv_fy, krv0 = (pY * nZ - nY * pZ) * inv_fy;
    const double n = q.cells;
    const int sat_w = q.cells + 1;
    // A footprint inside one cell is that cell's colour: the blend below with white 0 or 1 and
    // full cover gives exactly these bytes.
    const uint8_t white_px[3] = {clampByte(wr), clampByte(wg), clampByte(wb)};
    const uint8_t black_px[3] = {clampByte(br), clampByte(bg), clampByte(bb)};
    for (int v = v0; v <= v1; ++v) {
      const double b = (v - in.cy) / in.fy;
      const double bn = b * nY + nZ, bs = b * rY + rZ, bp = b * pY + pZ;
      const double ksu = std::abs((rX * bn - nX * bs) * inv_fx), kru = std::abs((pX * bn - nX * bp) * inv_fx);
      const size_t row_i = static_cast<size_t>(v) * W;
      for (int u = u0; u <= u1; ++u) {
        const double a = m.col_a[u];
        const double dn = a * nX + bn;
        if (dn >= 0.0) continue;  // parallel or from behind
        const double inv_dn = 1.0 / dn;
        const double t = num * inv_dn;
        const size_t i = row_i + u;
        if (t <= kNear || t >= depth[i]) continue;
        // Pattern coordinates: column from the left edge, row from the top edge (cells), and
        // the half extents of the pixel's footprint.
        const double s = s0 + t * (a * rX + bs), r = r0 + t * (a * pX + bp);
        const double f = std::abs(t * inv_dn);
        const double col = (s + hw) * cell_s, row = (hh - r) * cell_r;
        const double hc = 0.5 * f * (ksu + std::abs(a * ksv1 + ksv0)) * cell_s;
        const double hr = 0.5 * f * (kru + std::abs(a * krv1 + krv0)) * cell_r;
        const double c0 = col - hc, c1 = col + hc, w0 = row - hr, w1 = row + hr;
        uint8_t* px = &rgb[i * 3];
        if (c0 >= 0.0 && c1 <= n && w0 >= 0.0 && w1 <= n) {
          const int ci = static_cast<int>(c0), ri = static_cast<int>(w0);
          if (ci == static_cast<int>(c1) && ri == static_cast<int>(w1)) {  // inside one cell
            const uint8_t* cp = q.pattern[ri * q.cells + ci] ? white_px : black_px;
            px[0] = cp[0];
            px[1] = cp[1];
            px[2] = cp[2];
            depth[i] = static_cast<float>(t);
            if (lab) lab[i] = static_cast<uint8_t>(q.label);
            continue;
          }
        }
        // Straddling a cell edge or the quad's border: the box filter over the footprint.
        const double cc0 = std::max(c0, 0.0), cc1 = std::min(c1, n), rr0 = std::max(w0, 0.0), rr1 = std::min(w1, n);
        if (cc1 <= cc0 || rr1 <= rr0) continue;
        const double area = (c1 - c0) * (w1 - w0);
        const double covered = (cc1 - cc0) * (rr1 - rr0) / area;
        double white;
        const int ci = static_cast<int>(cc0), ri = static_cast<int>(rr0);
        if (covered == 1.0 && ci == static_cast<int>(cc1) && ri == static_cast<int>(rr1)) {
          white = q.sat[(ri + 1) * sat_w + ci + 1] - q.sat[ri * sat_w + ci + 1] - q.sat[(ri + 1) * sat_w + ci] +
                  q.sat[ri * sat_w + ci];
        } else {
          white = (satAt(q, cc1, rr1) - satAt(q, cc0, rr1) - satAt(q, cc1, rr0) + satAt(q, cc0, rr0)) / area;
        }
        const double black = covered - white, rest = 1.0 - covered;
        px[0] = clampByte(white * wr + black * br + rest * px[0]);
        px[1] = clampByte(white * wg + black * bg + rest * px[1]);
        px[2] = clampByte(white * wb + black * bb + rest * px[2]);
        if (col >= 0.0 && col <= n && row >= 0.0 && row <= n) {
          depth[i] = static_cast<float>(t);
          if (lab) lab[i] = static_cast<uint8_t>(q.label);
        }
      }
    }
  };
  for (const Quad& q : m.quads) drawQuad(q);

  // --- pallets: boxes of quads at their current pose and lift (faces, pocket openings, the
  // tag), drawn like the wall patches and tags ---
  if (!scene_.pallets.empty()) {
    buildPalletQuads(scene_.pallets, pallets, m.pallet_tags, opts_, &m.pallet_quads);
    for (const Quad& q : m.pallet_quads) drawQuad(q);
  }

  // --- cones: analytic ray/cone intersection, 2 x 2 samples per pixel ---
  for (const Cone& c : m.cones) {
    std::vector<V3> box;
    for (double sx : {-1.0, 1.0}) {
      for (double sy : {-1.0, 1.0}) {
        box.push_back({c.apex.x + sx * c.radius, c.apex.y + sy * c.radius, 0.0});
        box.push_back({c.apex.x + sx * c.radius, c.apex.y + sy * c.radius, c.height});
      }
    }
    int u0, u1, v0, v1;
    if (!bbox(box, &u0, &u1, &v0, &v1)) continue;
    if (u0 == 0 && u1 == W - 1 && v0 == 0 && v1 == H - 1 && level) {
      // The box straddles the image plane (a cone beside the camera): bound its columns by
      // its horizontal angular extent seen from the camera instead (the camera is level).
      const double fx_h = dot({c.apex.x - o.x, c.apex.y - o.y, 0.0}, Z), lat = dot({c.apex.x - o.x, c.apex.y - o.y, 0.0}, X);
      const double d = std::hypot(fx_h, lat);
      if (d > c.radius) {
        const double beta = std::atan2(lat, fx_h), alpha = std::asin(c.radius / d);
        const double lo = beta - alpha, hi = beta + alpha;
        if (hi <= -M_PI / 2 || lo >= M_PI / 2) continue;
        const double ulo = lo <= -M_PI / 2 + 1e-6 ? -kInf : in.cx + in.fx * std::tan(lo);
        const double uhi = hi >= M_PI / 2 - 1e-6 ? kInf : in.cx + in.fx * std::tan(hi);
        u0 = static_cast<int>(std::max(0.0, std::floor(ulo) - 1));
        u1 = static_cast<int>(std::min(W - 1.0, std::ceil(uhi) + 1));
        if (u0 > u1) continue;
      }
    }
    const V3 w = o - c.apex;
    const double dist = std::hypot(w.x, w.y);
    const double fall = falloff(dist);
    const double norm_z = c.radius / c.height;
    // The cone along the ray through (u, v): optical depth (+Inf: missed) and shaded colour.
    auto sample = [&](double u, double v, double* rgb_out) {
      const V3 d = rayDir(u, v);
      const double A = d.x * d.x + d.y * d.y - c.k * d.z * d.z;
      const double B = 2.0 * (w.x * d.x + w.y * d.y - c.k * w.z * d.z);
      const double C = w.x * w.x + w.y * w.y - c.k * w.z * w.z;
      double roots[2];
      int nr = 0;
      if (std::abs(A) < 1e-12) {
        if (std::abs(B) > 1e-12) roots[nr++] = -C / B;
      } else {
        const double disc = B * B - 4 * A * C;
        if (disc < 0.0) return kInf;
        const double sq = std::sqrt(disc);
        const double q1 = (-B - sq) / (2 * A), q2 = (-B + sq) / (2 * A);
        roots[nr++] = std::min(q1, q2);
        roots[nr++] = std::max(q1, q2);
      }
      for (int ri = 0; ri < nr; ++ri) {
        const double t = roots[ri];
        if (t <= kNear) continue;
        const V3 qh = w + t * d;  // relative to the apex
        if (qh.z <= 0.0 && qh.z >= -c.height) {
          const double rho = std::hypot(qh.x, qh.y);
          const V3 nrm = rho > 1e-12 ? normalized({qh.x / rho, qh.y / rho, norm_z}) : V3{0, 0, 1};
          const double k_shade = (0.8 + 0.3 * dot(nrm, kLight)) * fall;  // wrapped Lambert
          rgb_out[0] = c.colour.r * k_shade;
          rgb_out[1] = c.colour.g * k_shade;
          rgb_out[2] = c.colour.b * k_shade;
          return t;
        }
      }
      return kInf;
    };
    // Pass 1: the pixel centres; pass 2: a pixel whose 4-neighbourhood agrees (all hit or all
    // miss) takes its centre sample, an edge pixel 2 x 2 samples.
    const int bw = u1 - u0 + 1, bh = v1 - v0 + 1;
    std::vector<float>& centre_t = m.cone_t;
    std::vector<std::array<float, 3>>& centre_c = m.cone_c;
    centre_t.resize(static_cast<size_t>(bw) * bh);
    centre_c.resize(centre_t.size());
    for (int v = v0; v <= v1; ++v) {
      for (int u = u0; u <= u1; ++u) {
        double col[3] = {0, 0, 0};
        const size_t k = static_cast<size_t>(v - v0) * bw + (u - u0);
        centre_t[k] = static_cast<float>(sample(u, v, col));
        if (std::isfinite(centre_t[k])) centre_c[k] = {{static_cast<float>(col[0]), static_cast<float>(col[1]), static_cast<float>(col[2])}};
      }
    }
    auto hitAt = [&](int u, int v) {
      if (u < u0 || u > u1 || v < v0 || v > v1) return false;
      return std::isfinite(centre_t[static_cast<size_t>(v - v0) * bw + (u - u0)]);
    };
    for (int v = v0; v <= v1; ++v) {
      for (int u = u0; u <= u1; ++u) {
        const size_t i = static_cast<size_t>(v) * W + u;
        const size_t k = static_cast<size_t>(v - v0) * bw + (u - u0);
        const bool hit = std::isfinite(centre_t[k]);
        const int agree = (hitAt(u - 1, v) == hit) + (hitAt(u + 1, v) == hit) + (hitAt(u, v - 1) == hit) +
                          (hitAt(u, v + 1) == hit);
        uint8_t* px = &rgb[i * 3];
        if (agree == 4) {
          if (!hit || !(centre_t[k] < depth[i])) continue;
          for (int ch = 0; ch < 3; ++ch) px[ch] = clampByte(centre_c[k][ch]);
          depth[i] = centre_t[k];
          if (lab) lab[i] = static_cast<uint8_t>(PixelLabel::kCone);
          continue;
        }
        double acc[3] = {0, 0, 0};
        int hits = 0;
        double t_min = kInf;
        for (int s4 = 0; s4 < 4; ++s4) {
          double col[3] = {0, 0, 0};
          const double t = sample(u + ((s4 & 1) ? 0.25 : -0.25), v + ((s4 & 2) ? 0.25 : -0.25), col);
          if (!(t < depth[i])) continue;
          for (int ch = 0; ch < 3; ++ch) acc[ch] += col[ch];
          ++hits;
          t_min = std::min(t_min, t);
        }
        if (hits == 0) continue;
        const double rest = 4 - hits;
        for (int ch = 0; ch < 3; ++ch) px[ch] = clampByte((acc[ch] + rest * px[ch]) / 4.0);
        if (hits >= 2) {
          depth[i] = static_cast<float>(t_min);
          if (lab) lab[i] = static_cast<uint8_t>(PixelLabel::kCone);
        }
      }
    }
  }

  // --- motion blur, exposure and noise, fused into one pass per row (float, vectorisable) ---
  // Blur: a horizontal box over the image shift of a yaw rotation during the exposure, width
  // L = |yaw rate| * exposure_time * fx = 2 m + 1 + 2 f pixels centred on each pixel (f the
  // weight of the two end pixels), edges replicated. Exposure: a per-frame gain drawn around 1.
  // Noise: consecutive samples of a Gaussian table from a random start each frame (the table
  // is two images long, so a frame's samples never repeat).
  XorShift gen{splitmix(splitmix(static_cast<uint64_t>(opts_.seed)) ^ (frame_ * 0x9E3779B97F4A7C15ull))};
  gen.next();
  double gain = 1.0;
  if (opts_.exposure_jitter > 0.0) gain = std::min(1.5, std::max(0.5, 1.0 + opts_.exposure_jitter * gen.gaussian()));
  const bool noisy = opts_.noise_sigma > 0.0;
  const size_t row_len = static_cast<size_t>(W) * 3;
  const int16_t* noise = noisy ? m.noise.data() + gen.next() % (m.noise.size() - rgb.size()) : nullptr;
  const double blur_px = std::abs(yaw_rate) * opts_.exposure_time * in.fx;
  const bool blur = blur_px > 0.25;
  if (blur || noisy || gain != 1.0) {
    const int mm = blur ? std::max(0, static_cast<int>(std::floor((blur_px - 1.0) / 2.0 + 1e-9))) : 0;
    const float fw = blur ? static_cast<float>(std::max(0.0, (blur_px - (2 * mm + 1)) / 2.0)) : 0.0f;
    const float scale = static_cast<float>(gain / (blur ? (2 * mm + 1) + 2.0 * fw : 1.0));
    const int pad = mm + 1;
    m.row_tmp.resize((row_len + 6 * pad) * 2);
    float* ext = m.row_tmp.data();             // the row with pad replicated pixels each side
    float* acc = ext + row_len + 6 * pad;      // the blurred row
    if (!blur) {
      gainNoiseInPlace(rgb.data(), noise, rgb.size(), scale);
    } else {
      for (int v = 0; v < H; ++v) {
        uint8_t* row = &rgb[static_cast<size_t>(v) * row_len];
        for (int x = -pad; x < W + pad; ++x) {
          const int sx = std::min(std::max(x, 0), W - 1);
          for (int ch = 0; ch < 3; ++ch) ext[(x + pad) * 3 + ch] = row[sx * 3 + ch];
        }
        const float* e0 = ext + 3 * pad;  // e0[j] is row[j]
        for (size_t j = 0; j < row_len; ++j) acc[j] = fw * (e0[j - 3 * (mm + 1)] + e0[j + 3 * (mm + 1)]);
        for (int k = -mm; k <= mm; ++k) {
          const float* ek = e0 + 3 * k;
          for (size_t j = 0; j < row_len; ++j) acc[j] += ek[j];
        }
        gainNoise(acc, noisy ? noise + static_cast<size_t>(v) * row_len : nullptr, row_len, scale, row);
      }
    }
  }
  ++frame_;
}

}  // namespace mbot_sim

#include "mbot_sim/scene.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <set>
#include <sstream>

#include "yaml_file.h"

namespace mbot_sim {

const char* coneColourName(ConeColour c) {
  switch (c) {
    case ConeColour::kRed: return "red";
    case ConeColour::kOrange: return "orange";
    case ConeColour::kYellow: return "yellow";
    case ConeColour::kGreen: return "green";
    case ConeColour::kBlue: return "blue";
    case ConeColour::kViolet: return "violet";
  }
  return "?";
}

std::vector<ConeColour> allConeColours() {
  return {ConeColour::kRed, ConeColour::kOrange, ConeColour::kYellow,
          ConeColour::kGreen, ConeColour::kBlue, ConeColour::kViolet};
}

bool parseConeColour(const std::string& name, ConeColour* c) {
  for (ConeColour k : allConeColours()) {
    if (name == coneColourName(k)) {
      *c = k;
      return true;
    }
  }
  return false;
}

Rgb coneColourRgb(ConeColour c) {
  switch (c) {
    case ConeColour::kRed: return {200, 30, 30};
    case ConeColour::kOrange: return {240, 120, 20};
    case ConeColour::kYellow: return {230, 210, 30};
    case ConeColour::kGreen: return {40, 160, 60};
    case ConeColour::kBlue: return {30, 70, 200};
    case ConeColour::kViolet: return {130, 50, 170};
  }
  return {};
}

namespace {

// Reads the fields of one list entry; every error names the file, the key and the index.
class EntryReader {
 public:
  EntryReader(const YAML::Node& node, const std::string& what, const std::string& file, const std::string& key,
              size_t index)
      : node_(node), ctx_(what + " '" + file + "': key '" + key + "' entry " + std::to_string(index) + ": ") {
    if (!node_.IsMap()) fail("expected a mapping");
  }
  [[noreturn]] void fail(const std::string& what) const { throw WorldError(ctx_ + what); }

  double number(const std::string& field, bool required, double def) {
    used_.insert(field);
    const YAML::Node v = node_[field];
    if (!v) {
      if (required) fail("missing field '" + field + "'");
      return def;
    }
    double d;
    try {
      d = v.as<double>();
    } catch (const YAML::Exception&) {
      fail("field '" + field + "' must be a number");
    }
    if (!std::isfinite(d)) fail("field '" + field + "' must be finite");
    return d;
  }
  double positive(const std::string& field, bool required, double def) {
    const double d = number(field, required, def);
    if (!(d > 0.0)) fail("field '" + field + "' must be > 0");
    return d;
  }
  int integer(const std::string& field) {
    used_.insert(field);
    const YAML::Node v = node_[field];
    if (!v) fail("missing field '" + field + "'");
    try {
      return v.as<int>();
    } catch (const YAML::Exception&) {
      fail("field '" + field + "' must be an integer");
    }
  }
  std::string text(const std::string& field) {
    used_.insert(field);
    const YAML::Node v = node_[field];
    if (!v) fail("missing field '" + field + "'");
    if (!v.IsScalar()) fail("field '" + field + "' must be a string");
    return v.as<std::string>();
  }
  Rgb colour(const std::string& field) {
    used_.insert(field);
    const YAML::Node v = node_[field];
    if (!v) fail("missing field '" + field + "'");
    std::vector<int> c;
    try {
      c = v.as<std::vector<int>>();
    } catch (const YAML::Exception&) {
      fail("field '" + field + "' must be [r, g, b] with integers 0..255");
    }
    if (c.size() != 3) fail("field '" + field + "' must be [r, g, b] with integers 0..255");
    for (int k : c) {
      if (k < 0 || k > 255) fail("field '" + field + "' must be [r, g, b] with integers 0..255");
    }
    return {static_cast<uint8_t>(c[0]), static_cast<uint8_t>(c[1]), static_cast<uint8_t>(c[2])};
  }
  /// Throws on a field no reader asked for (a typo would otherwise be silently ignored).
  void done() const {
    for (const auto& kv : node_) {
      const std::string k = kv.first.as<std::string>();
      if (!used_.count(k)) fail("unknown field '" + k + "'");
    }
  }

 private:
  YAML::Node node_;
  std::string ctx_;
  std::set<std::string> used_;
};

YAML::Node listKey(const YAML::Node& root, const std::string& key, const std::string& what, const std::string& file) {
  const YAML::Node n = root[key];
  if (n && !n.IsSequence() && !n.IsNull()) {
    throw WorldError(what + " '" + file + "': key '" + key + "' must be a list");
  }
  return n;
}

double positiveKey(const YAML::Node& root, const std::string& key, const std::string& what, const std::string& file,
                   double def) {
  const YAML::Node n = root[key];
  if (!n) return def;
  double d;
  try {
    d = n.as<double>();
  } catch (const YAML::Exception&) {
    throw WorldError(what + " '" + file + "': key '" + key + "' must be a number");
  }
  if (!(d > 0.0) || !std::isfinite(d)) throw WorldError(what + " '" + file + "': key '" + key + "' must be > 0");
  return d;
}

}  // namespace

Scene loadSceneYaml(const std::string& yaml_path, const std::string& what) {
  const YAML::Node root = loadYamlMapping<WorldError>(yaml_path, what);
  Scene s;
  s.wall_height = positiveKey(root, "wall_height", what, yaml_path, s.wall_height);
  s.cone_height = positiveKey(root, "cone_height", what, yaml_path, s.cone_height);
  s.cone_radius = positiveKey(root, "cone_radius", what, yaml_path, s.cone_radius);
  const YAML::Node tags = listKey(root, "tags", what, yaml_path);
  for (size_t i = 0; tags && i < tags.size(); ++i) {
    EntryReader e(tags[i], what, yaml_path, "tags", i);
    SceneTag t;
    t.id = e.integer("id");
    if (t.id < 0 || t.id >= kTag36h11Codes) e.fail("field 'id' must be a tag36h11 id, 0..586");
    t.size = e.positive("size", true, 0.0);
    t.x = e.number("x", true, 0.0);
    t.y = e.number("y", true, 0.0);
    t.z = e.number("z", true, 0.0);
    t.yaw = e.number("yaw", true, 0.0);
    e.done();
    s.tags.push_back(t);
  }
  const YAML::Node cones = listKey(root, "cones", what, yaml_path);
  for (size_t i = 0; cones && i < cones.size(); ++i) {
    EntryReader e(cones[i], what, yaml_path, "cones", i);
    SceneCone c;
    const std::string name = e.text("colour");
    if (!parseConeColour(name, &c.colour)) {
      e.fail("field 'colour' is '" + name + "', expected red, orange, yellow, green, blue or violet");
    }
    c.x = e.number("x", true, 0.0);
    c.y = e.number("y", true, 0.0);
    c.height = e.positive("height", false, s.cone_height);
    c.radius = e.positive("radius", false, s.cone_radius);
    e.done();
    s.cones.push_back(c);
  }
  const YAML::Node patches = listKey(root, "wall_patches", what, yaml_path);
  for (size_t i = 0; patches && i < patches.size(); ++i) {
    EntryReader e(patches[i], what, yaml_path, "wall_patches", i);
    WallPatch p;
    p.x = e.number("x", true, 0.0);
    p.y = e.number("y", true, 0.0);
    p.z = e.number("z", true, 0.0);
    p.yaw = e.number("yaw", true, 0.0);
    p.width = e.positive("width", true, 0.0);
    p.height = e.positive("height", true, 0.0);
    p.colour = e.colour("colour");
    e.done();
    s.wall_patches.push_back(p);
  }
  const YAML::Node marks = listKey(root, "floor_marks", what, yaml_path);
  for (size_t i = 0; marks && i < marks.size(); ++i) {
    EntryReader e(marks[i], what, yaml_path, "floor_marks", i);
    FloorMark m;
    m.x = e.number("x", true, 0.0);
    m.y = e.number("y", true, 0.0);
    m.width = e.positive("width", true, 0.0);
    m.length = e.positive("length", true, 0.0);
    m.yaw = e.number("yaw", false, 0.0);
    m.colour = e.colour("colour");
    e.done();
    s.floor_marks.push_back(m);
  }
  const YAML::Node pallets = listKey(root, "pallets", what, yaml_path);
  for (size_t i = 0; pallets && i < pallets.size(); ++i) {
    EntryReader e(pallets[i], what, yaml_path, "pallets", i);
    PalletSpec p;
    p.tag_id = e.integer("tag_id");
    if (p.tag_id < -1 || p.tag_id >= kTag36h11Codes) e.fail("field 'tag_id' must be a tag36h11 id, 0..586, or -1 (no tag)");
    p.x = e.number("x", true, 0.0);
    p.y = e.number("y", true, 0.0);
    p.yaw = e.number("yaw", true, 0.0);
    p.width = e.positive("width", false, p.width);
    p.depth = e.positive("depth", false, p.depth);
    p.height = e.positive("height", false, p.height);
    p.pocket_width = e.positive("pocket_width", false, p.pocket_width);
    p.pocket_height = e.positive("pocket_height", false, p.pocket_height);
    p.tag_size = e.positive("tag_size", false, p.tag_size);
    p.load_duty = e.number("load_duty", false, p.load_duty);
    e.done();
    std::string why;
    if (!p.valid(&why)) e.fail(why);
    s.pallets.push_back(p);
  }
  return s;
}

void addSceneObjects(const Scene& extra, Scene* scene) {
  scene->tags.insert(scene->tags.end(), extra.tags.begin(), extra.tags.end());
  scene->cones.insert(scene->cones.end(), extra.cones.begin(), extra.cones.end());
  scene->wall_patches.insert(scene->wall_patches.end(), extra.wall_patches.begin(), extra.wall_patches.end());
  scene->floor_marks.insert(scene->floor_marks.end(), extra.floor_marks.begin(), extra.floor_marks.end());
  scene->pallets.insert(scene->pallets.end(), extra.pallets.begin(), extra.pallets.end());
}

SceneTag tagOnWall(const GridWorld& world, int id, double size, double z, double x, double y, double angle,
                   double standoff) {
  const double d = world.castRay(x, y, angle, 10.0);
  if (!std::isfinite(d)) {
    std::ostringstream msg;
    msg << "tag " << id << ": no wall within 10 m of (" << x << ", " << y << ") along " << angle << " rad";
    throw WorldError(msg.str());
  }
  const double hx = x + d * std::cos(angle), hy = y + d * std::sin(angle);
  // The face hit: the grid line (x or y) the hit point lies on; the normal faces the ray.
  const double res = world.resolution();
  const double fx = (hx - world.originX()) / res, fy = (hy - world.originY()) / res;
  const double ex = std::abs(fx - std::round(fx)), ey = std::abs(fy - std::round(fy));
  double nx = 0.0, ny = 0.0;
  if (ex <= ey) {
    nx = std::cos(angle) > 0.0 ? -1.0 : 1.0;
  } else {
    ny = std::sin(angle) > 0.0 ? -1.0 : 1.0;
  }
  SceneTag t;
  t.id = id;
  t.size = size;
  t.z = z;
  t.yaw = std::atan2(ny, nx);
  t.x = (ex <= ey ? std::round(fx) * res + world.originX() : hx) + standoff * nx;
  t.y = (ex <= ey ? hy : std::round(fy) * res + world.originY()) + standoff * ny;
  return t;
}

Scene builtinScene(const std::string& name, const GridWorld& world) {
  Scene s;
  if (name != "maze") return s;
  // The maze's cells (c, r) have their centres at (0.6 c, 0.6 (r - 2)); the robot starts in
  // cell (0, 2) facing +x. Tags on faces it sees while exploring:
  //  0: the east wall of the start cell, straight ahead at the start;
  //  1: the north wall of cell (1, 3), seen along the corridor from (1, 1) and (1, 2);
  //  2: the outer east wall at cell (4, 0), seen along the south corridor from (3, 0);
  //  3: the south wall of cell (2, 2), seen from (2, 2) and (3, 2).
  const double z = 0.10, size = 0.08;
  s.tags.push_back(tagOnWall(world, 0, size, z, 0.0, 0.0, 0.0));
  s.tags.push_back(tagOnWall(world, 1, size, z, 0.6, 0.6, M_PI / 2));
  s.tags.push_back(tagOnWall(world, 2, size, z, 1.8, -1.2, 0.0));
  s.tags.push_back(tagOnWall(world, 3, size, z, 1.2, 0.0, -M_PI / 2));
  // Cones 0.07 m from cell centres (>= 0.2 m from every wall), one of each colour.
  auto cone = [&s](ConeColour c, double x, double y) {
    SceneCone k;
    k.colour = c;
    k.x = x;
    k.y = y;
    k.height = s.cone_height;
    k.radius = s.cone_radius;
    s.cones.push_back(k);
  };
  cone(ConeColour::kRed, 0.0 + 0.07, 1.2 + 0.07);     // cell (0, 4)
  cone(ConeColour::kOrange, 2.4 - 0.07, 1.2 + 0.07);  // cell (4, 4)
  cone(ConeColour::kYellow, 0.0 - 0.07, -1.2 - 0.07); // cell (0, 0)
  cone(ConeColour::kGreen, 0.6 - 0.07, -0.6 - 0.07);  // cell (1, 1)
  cone(ConeColour::kBlue, 1.2 + 0.07, 0.6 - 0.07);    // cell (2, 3)
  cone(ConeColour::kViolet, 1.8 + 0.07, 0.0 + 0.07);  // cell (3, 2)
  return s;
}

Scene makeScene(const std::string& spec, const GridWorld& world) {
  for (const auto& n : builtinWorldNames()) {
    if (spec == n) return builtinScene(spec, world);
  }
  return loadSceneYaml(spec);
}

}  // namespace mbot_sim

// Map files: round trips of every format, map_server loading rules, and one test per class of
// corrupt or inconsistent file (each error names the file, the line or key, and what was
// expected).
#include <gtest/gtest.h>

#include <sys/stat.h>
#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <functional>
#include <sstream>

#include "mbot_mapping/map_io.h"

using namespace mbot_mapping;

namespace {

class TempDir {
 public:
  TempDir() {
    char tmpl[] = "/tmp/mbot_mapping_test_XXXXXX";
    path_ = mkdtemp(tmpl);
  }
  ~TempDir() { std::system(("rm -rf '" + path_ + "'").c_str()); }
  std::string file(const std::string& name) const { return path_ + "/" + name; }
  std::string write(const std::string& name, const std::string& text) const {
    std::ofstream(file(name), std::ios::binary) << text;
    return file(name);
  }

 private:
  std::string path_;
};

// Runs f and checks that it throws MapFileError whose message contains every fragment.
void expectError(const std::function<void()>& f, const std::vector<std::string>& fragments) {
  try {
    f();
    ADD_FAILURE() << "no error thrown";
  } catch (const MapFileError& e) {
    const std::string m = e.what();
    for (const auto& frag : fragments) EXPECT_NE(m.find(frag), std::string::npos) << "'" << frag << "' not in: " << m;
  } catch (const std::exception& e) {
    ADD_FAILURE() << "wrong exception type: " << e.what();
  }
}

const char* kGoodYaml =
    "image: m.pgm\nresolution: 0.05\norigin: [-1.0, -2.0, 0.0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n";

// 3 x 2 image: top row (highest y) black, white, grey; bottom row white, black, 205.
std::string pgm3x2() { return std::string("P5\n3 2\n255\n") + std::string("\x00\xfe\x80\xfe\x00\xcd", 6); }

OccupancyGrid patternGrid() {
  OccupancyGrid g(7, 5, 0.05, -0.35, 1.25);
  int k = 0;
  for (int y = 0; y < 5; ++y) {
    for (int x = 0; x < 7; ++x) g.set(x, y, static_cast<int8_t>((k++ * 37) % 256 - 128));
  }
  g.set(0, 0, -128);
  g.set(1, 0, 127);
  g.set(2, 0, 0);
  return g;
}

}  // namespace

// ---- round trips -----------------------------------------------------------------------------

TEST(BotlabMap, RoundTripIsExact) {
  TempDir d;
  const OccupancyGrid g = patternGrid();
  saveBotlabMap(g, d.file("a.map"));
  const OccupancyGrid h = loadBotlabMap(d.file("a.map"));
  EXPECT_EQ(h.width(), 7);
  EXPECT_EQ(h.height(), 5);
  EXPECT_EQ(h.resolution(), 0.05);
  EXPECT_EQ(h.originX(), -0.35);
  EXPECT_EQ(h.originY(), 1.25);
  EXPECT_EQ(h.cells(), g.cells());
  EXPECT_EQ(h.at(0, 0), -128);
  // Header and row order as in the spec: first row is the lowest y.
  std::ifstream in(d.file("a.map"));
  std::string header, row0;
  std::getline(in, header);
  std::getline(in, row0);
  EXPECT_EQ(header, "-0.35 1.25 7 5 0.05");
  EXPECT_EQ(row0.substr(0, 9), "-128 127 ");
}

TEST(BotlabMap, ReadsAHandWrittenFile) {
  TempDir d;
  const auto p = d.write("h.map", "0.5 -1 3 2 0.1\n1 -2 0\n\n  -128 127 5  \n");
  const OccupancyGrid g = loadBotlabMap(p);
  EXPECT_EQ(g.at(0, 0), 1);
  EXPECT_EQ(g.at(1, 0), -2);
  EXPECT_EQ(g.at(0, 1), -128);
  EXPECT_EQ(g.at(2, 1), 5);
  EXPECT_DOUBLE_EQ(g.originX(), 0.5);
}

TEST(MapServer, LoadFollowsMapServerRules) {
  TempDir d;
  d.write("m.pgm", pgm3x2());
  const auto y = d.write("m.yaml", kGoodYaml);
  MapServerMeta meta;
  const OccupancyMap m = loadMapServer(y, &meta);
  EXPECT_EQ(m.width, 3);
  EXPECT_EQ(m.height, 2);
  EXPECT_DOUBLE_EQ(m.origin_x, -1.0);
  EXPECT_DOUBLE_EQ(m.origin_y, -2.0);
  // Data row 0 = image bottom row.
  EXPECT_EQ(m.data[0], 0);    // white: p = 1/255 < free
  EXPECT_EQ(m.data[1], 100);  // black
  EXPECT_EQ(m.data[2], -1);   // 205: p = 0.196.. between the thresholds
  EXPECT_EQ(m.data[3], 100);
  EXPECT_EQ(m.data[4], 0);
  EXPECT_EQ(m.data[5], -1);   // 0x80: p = 0.498
  EXPECT_EQ(meta.mode, MapMode::kTrinary);
  EXPECT_EQ(meta.image_path, d.file("m.pgm"));
}

TEST(MapServer, NegateScaleAndAsciiImages) {
  TempDir d;
  d.write("m.pgm", "P2\n# a comment\n3 1\n255\n0 255 128\n");
  d.write("s.yaml", std::string(kGoodYaml) + "mode: scale\n");
  OccupancyMap m = loadMapServer(d.file("s.yaml"));
  EXPECT_EQ(m.data[0], 100);
  EXPECT_EQ(m.data[1], 0);
  // p = 127/255 = 0.498: 1 + 98 * (0.498 - 0.196) / (0.65 - 0.196) = 66.2
  EXPECT_EQ(m.data[2], 66);
  std::string neg(kGoodYaml);
  neg.replace(neg.find("negate: 0"), 9, "negate: 1");
  d.write("n.yaml", neg);
  m = loadMapServer(d.file("n.yaml"));
  EXPECT_EQ(m.data[0], 0);
  EXPECT_EQ(m.data[1], 100);
  // 16-bit binary image.
  d.write("w.pgm", std::string("P5\n2 1\n65535\n") + std::string("\xff\xff\x00\x00", 4));
  std::string w(kGoodYaml);
  w.replace(w.find("m.pgm"), 5, "w.pgm");
  d.write("w.yaml", w);
  m = loadMapServer(d.file("w.yaml"));
  EXPECT_EQ(m.data[0], 0);
  EXPECT_EQ(m.data[1], 100);
}

TEST(MapServer, ImagePathIsRelativeToTheYaml) {
  TempDir d;
  mkdir(d.file("sub").c_str(), 0755);
  d.write("sub/m.pgm", pgm3x2());
  const auto y = d.write("sub/m.yaml", kGoodYaml);
  char cwd[4096];
  ASSERT_NE(getcwd(cwd, sizeof(cwd)), nullptr);
  ASSERT_EQ(chdir("/"), 0);
  const OccupancyMap m = loadMapServer(y);
  ASSERT_EQ(chdir(cwd), 0);
  EXPECT_EQ(m.width, 3);
}

TEST(MapServer, TrinaryRoundTripWritesTheThresholdsUsed) {
  TempDir d;
  OccupancyMap m;
  m.width = 4;
  m.height = 3;
  m.resolution = 0.025;
  m.origin_x = -1.5;
  m.origin_y = 0.75;
  m.origin_yaw = 0.3;
  m.data = {100, 0, -1, 70, 30, 10, 100, 0, -1, 90, 25, 0};
  MapServerSaveOptions o;
  o.occupied_thresh = 0.7;
  o.free_thresh = 0.25;
  saveMapServer(m, d.file("t.yaml"), o);
  MapServerMeta meta;
  const OccupancyMap r = loadMapServer(d.file("t.yaml"), &meta);
  EXPECT_DOUBLE_EQ(meta.occupied_thresh, 0.7);
  EXPECT_DOUBLE_EQ(meta.free_thresh, 0.25);
  EXPECT_EQ(meta.image, "t.pgm");
  EXPECT_DOUBLE_EQ(r.origin_yaw, 0.3);
  EXPECT_DOUBLE_EQ(r.resolution, 0.025);
  EXPECT_DOUBLE_EQ(r.origin_x, -1.5);
  // Classified with the same thresholds: >= 70 occupied, <= 25 free, else unknown.
  const std::vector<int8_t> expect = {100, 0, -1, 100, -1, 0, 100, 0, -1, 100, 0, 0};
  EXPECT_EQ(r.data, expect);
}

TEST(MapServer, ScaleAndRawRoundTrips) {
  TempDir d;
  OccupancyMap m;
  m.width = 5;
  m.height = 1;
  m.data = {0, 100, -1, 40, 90};
  MapServerSaveOptions raw;
  raw.mode = MapMode::kRaw;
  saveMapServer(m, d.file("r.yaml"), raw);
  EXPECT_EQ(loadMapServer(d.file("r.yaml")).data, m.data);  // raw keeps every value
  MapServerSaveOptions scale;
  scale.mode = MapMode::kScale;
  saveMapServer(m, d.file("s.yaml"), scale);
  const OccupancyMap s = loadMapServer(d.file("s.yaml"));
  EXPECT_EQ(s.data[0], 0);
  EXPECT_EQ(s.data[1], 100);
  // A grey-only PGM has no unknown in scale mode (map_server takes unknown from alpha): the
  // unknown pixel reads back as the lowest intermediate value, 1.
  EXPECT_EQ(s.data[2], 1);
  EXPECT_NEAR(s.data[3], 1 + 98 * (0.4 - 0.196) / (0.65 - 0.196), 1.0);
  EXPECT_EQ(s.data[4], 100);
}

TEST(AnyMap, ConvertsBetweenFormatsByExtension) {
  TempDir d;
  OccupancyGrid g(6, 4, 0.05, -0.1, -0.2);
  g.set(0, 0, 100);
  g.set(5, 3, -3);
  g.set(2, 1, 7);
  saveAnyMap(g, d.file("a.yaml"));
  const OccupancyGrid y = loadAnyMap(d.file("a.yaml"));
  saveAnyMap(y, d.file("a.map"));
  const OccupancyGrid m = loadAnyMap(d.file("a.map"));
  EXPECT_EQ(m.width(), 6);
  EXPECT_DOUBLE_EQ(m.originX(), -0.1);
  for (int cy = 0; cy < 4; ++cy) {
    for (int cx = 0; cx < 6; ++cx) EXPECT_EQ(m.cellClass(cx, cy), g.cellClass(cx, cy)) << cx << "," << cy;
  }
  EXPECT_EQ(m.at(0, 0), 127);  // trinary occupied -> +127
  EXPECT_EQ(m.at(5, 3), -127);
  expectError([&] { loadAnyMap(d.file("a.png")); }, {"a.png", "unknown map file extension", ".map"});
  expectError([&] { saveAnyMap(g, d.file("x.txt")); }, {"x.txt", "unknown map file extension"});
}

TEST(AnyMap, ARotatedFileIsNeverAGrid) {
  TempDir d;
  d.write("m.pgm", pgm3x2());
  std::string yaml = kGoodYaml;
  yaml.replace(yaml.find("-2.0, 0.0]"), 10, "-2.0, 0.3]");
  const std::string path = d.write("rotated.yaml", yaml);
  // The yaw is a file format matter: asked for, it is returned (convert_map writes it back).
  double yaw = 0.0;
  const OccupancyGrid g = loadAnyMap(path, &yaw);
  EXPECT_DOUBLE_EQ(yaw, 0.3);
  EXPECT_EQ(g.width(), 3);
  saveAnyMap(g, d.file("back.yaml"), yaw);
  EXPECT_DOUBLE_EQ(loadMapServer(d.file("back.yaml")).origin_yaw, 0.3);
  // Not asked for, a rotated map cannot silently become an axis-aligned grid.
  expectError([&] { loadAnyMap(path); }, {"rotated.yaml", "rotated", "0.3"});
  OccupancyMap m = loadMapServer(path);
  EXPECT_THROW(fromOccupancyMap(m), std::invalid_argument);
  m.origin_yaw = 0.0;
  EXPECT_NO_THROW(fromOccupancyMap(m));
  // A BotLab file has no yaw to hold it.
  expectError([&] { saveAnyMap(g, d.file("r.map"), 0.3); }, {"r.map", "no origin yaw"});
}

// ---- corrupt map_server files: one test per class ----------------------------------------------

TEST(MapServerCorrupt, MissingYamlFile) {
  expectError([] { loadMapServer("/nonexistent/dir/map.yaml"); }, {"/nonexistent/dir/map.yaml", "cannot open"});
}

TEST(MapServerCorrupt, InvalidYamlSyntax) {
  TempDir d;
  const auto y = d.write("m.yaml", "image: m.pgm\nresolution: [0.05\norigin: [0, 0, 0]\n");
  expectError([&] { loadMapServer(y); }, {y, "not valid YAML"});
}

TEST(MapServerCorrupt, NotAMapping) {
  TempDir d;
  const auto y = d.write("m.yaml", "- 1\n- 2\n");
  expectError([&] { loadMapServer(y); }, {y, "expected a YAML mapping"});
}

TEST(MapServerCorrupt, MissingKeys) {
  TempDir d;
  d.write("m.pgm", pgm3x2());
  for (const char* key : {"image", "resolution", "origin", "negate", "occupied_thresh", "free_thresh"}) {
    std::string text;
    std::istringstream in(kGoodYaml);
    std::string line;
    while (std::getline(in, line)) {
      if (line.rfind(std::string(key) + ":", 0) != 0) text += line + "\n";
    }
    const auto y = d.write("m.yaml", text);
    expectError([&] { loadMapServer(y); }, {y, std::string("missing required key '") + key + "'"});
  }
}

TEST(MapServerCorrupt, BadNumbers) {
  TempDir d;
  d.write("m.pgm", pgm3x2());
  struct Case {
    std::string from, to, key, expect;
  };
  const std::vector<Case> cases = {
      {"resolution: 0.05", "resolution: abc", "'resolution'", "finite number"},
      {"resolution: 0.05", "resolution: -0.05", "'resolution'", "positive"},
      {"resolution: 0.05", "resolution: .nan", "'resolution'", "finite number"},
      {"origin: [-1.0, -2.0, 0.0]", "origin: [-1.0, -2.0]", "'origin'", "3 numbers"},
      {"origin: [-1.0, -2.0, 0.0]", "origin: [-1.0, x, 0.0]", "'origin[1]'", "finite number"},
      {"negate: 0", "negate: 2", "'negate'", "0 or 1"},
      {"occupied_thresh: 0.65", "occupied_thresh: 1.5", "'occupied_thresh'", "(0, 1]"},
      {"free_thresh: 0.196", "free_thresh: 0.7", "'free_thresh'", "[0, occupied_thresh"},
  };
  for (const auto& c : cases) {
    std::string text(kGoodYaml);
    ASSERT_NE(text.find(c.from), std::string::npos) << c.from;
    text.replace(text.find(c.from), c.from.size(), c.to);
    const auto y = d.write("m.yaml", text);
    expectError([&] { loadMapServer(y); }, {y, c.key, c.expect});
  }
  // The line of the bad key is named.
  std::string text(kGoodYaml);
  text.replace(text.find("resolution: 0.05"), 16, "resolution: -1");
  const auto y = d.write("m.yaml", text);
  expectError([&] { loadMapServer(y); }, {y + ":2:"});
}

TEST(MapServerCorrupt, BadMode) {
  TempDir d;
  d.write("m.pgm", pgm3x2());
  const auto y = d.write("m.yaml", std::string(kGoodYaml) + "mode: fancy\n");
  expectError([&] { loadMapServer(y); }, {y, "'mode'", "trinary, scale or raw", "fancy"});
}

TEST(MapServerCorrupt, MissingOrUnreadableImage) {
  TempDir d;
  const auto y = d.write("m.yaml", kGoodYaml);
  expectError([&] { loadMapServer(y); }, {d.file("m.pgm"), "image of " + y, "cannot open"});
}

TEST(MapServerCorrupt, ImageNotPgm) {
  TempDir d;
  d.write("m.pgm", "\x89PNG\r\n\x1a\n....");
  const auto y = d.write("m.yaml", kGoodYaml);
  expectError([&] { loadMapServer(y); }, {d.file("m.pgm"), "header", "P5' or 'P2"});
}

TEST(MapServerCorrupt, ImageHeaderBroken) {
  TempDir d;
  const auto y = d.write("m.yaml", kGoodYaml);
  d.write("m.pgm", "P5\n3 x\n255\n");
  expectError([&] { loadMapServer(y); }, {d.file("m.pgm"), "header", "height"});
  d.write("m.pgm", "P5\n3 2\n0\n");
  expectError([&] { loadMapServer(y); }, {d.file("m.pgm"), "maxval must be in [1, 65535]"});
}

TEST(MapServerCorrupt, ImageWrongSize) {
  TempDir d;
  const auto y = d.write("m.yaml", kGoodYaml);
  d.write("m.pgm", std::string("P5\n3 2\n255\n") + std::string("\x00\xfe\x80\xfe", 4));  // 4 of 6 bytes
  expectError([&] { loadMapServer(y); }, {d.file("m.pgm"), "expected 6 bytes", "found 4"});
  d.write("m.pgm", pgm3x2() + "xx");
  expectError([&] { loadMapServer(y); }, {d.file("m.pgm"), "expected 6 bytes", "found 8"});
  d.write("m.pgm", "P2\n3 2\n255\n0 1 2 3\n");
  expectError([&] { loadMapServer(y); }, {d.file("m.pgm"), "expected 6 pixel values, found 4"});
  d.write("m.pgm", "P2\n3 1\n255\n0 1 2 3\n");
  expectError([&] { loadMapServer(y); }, {d.file("m.pgm"), "more than 3 pixel values"});
}

TEST(MapServerCorrupt, PixelAboveMaxval) {
  TempDir d;
  const auto y = d.write("m.yaml", kGoodYaml);
  d.write("m.pgm", "P2\n3 1\n100\n0 1 200\n");
  expectError([&] { loadMapServer(y); }, {d.file("m.pgm"), "pixel 2", "exceeds maxval 100"});
}

TEST(MapServerCorrupt, RawModeValuesOutOfRange) {
  TempDir d;
  const auto y = d.write("m.yaml", std::string(kGoodYaml) + "mode: raw\n");
  d.write("m.pgm", "P2\n3 1\n255\n0 100 150\n");
  expectError([&] { loadMapServer(y); }, {d.file("m.pgm"), "pixel 2", "0..100 or 255"});
  d.write("m.pgm", std::string("P5\n1 1\n65535\n") + std::string("\x00\x01", 2));
  expectError([&] { loadMapServer(y); }, {d.file("m.pgm"), "8-bit"});
}

TEST(MapServerCorrupt, UnwritablePaths) {
  OccupancyMap m;
  m.width = 1;
  m.height = 1;
  m.data = {0};
  expectError([&] { saveMapServer(m, "/nonexistent/dir/x.yaml"); }, {"/nonexistent/dir/x.pgm", "cannot write"});
  m.data = {0, 0};
  TempDir d;
  expectError([&] { saveMapServer(m, d.file("x.yaml")); }, {"x.yaml", "expected width*height"});
  MapServerSaveOptions bad;
  bad.free_thresh = 0.9;
  m.data = {0};
  expectError([&] { saveMapServer(m, d.file("x.yaml"), bad); }, {"x.yaml", "free_thresh"});
}

// ---- corrupt BotLab files: one test per class -------------------------------------------------

TEST(BotlabCorrupt, MissingFile) {
  expectError([] { loadBotlabMap("/nonexistent/x.map"); }, {"/nonexistent/x.map", "cannot open"});
}

TEST(BotlabCorrupt, EmptyFile) {
  TempDir d;
  const auto p = d.write("e.map", "\n\n");
  expectError([&] { loadBotlabMap(p); }, {p, ":1:", "empty file", "origin_x origin_y width height meters_per_cell"});
}

TEST(BotlabCorrupt, HeaderWrongCount) {
  TempDir d;
  const auto p = d.write("h.map", "0 0 3 2\n1 2 3\n4 5 6\n");
  expectError([&] { loadBotlabMap(p); }, {p, ":1:", "expected 5 values", "got 4"});
}

TEST(BotlabCorrupt, HeaderBadNumbers) {
  TempDir d;
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"zero 0 3 2 0.05", "origin_x: expected a finite number, got 'zero'"},
      {"0 0 3.5 2 0.05", "width: expected an integer in [1, 100000], got '3.5'"},
      {"0 0 3 -2 0.05", "height: expected an integer"},
      {"0 0 3 2 -0.05", "meters_per_cell: expected a positive number"},
      {"0 0 3 2 inf", "meters_per_cell: expected a finite number"},
  };
  for (const auto& c : cases) {
    const auto p = d.write("h.map", c.first + "\n1 2 3\n4 5 6\n");
    expectError([&] { loadBotlabMap(p); }, {p, ":1:", c.second});
  }
}

TEST(BotlabCorrupt, RowTooShortOrTooLong) {
  TempDir d;
  auto p = d.write("r.map", "0 0 3 2 0.05\n1 2 3\n4 5\n");
  expectError([&] { loadBotlabMap(p); }, {p, ":3:", "row 1", "expected width = 3 values, got 2"});
  p = d.write("r.map", "0 0 3 2 0.05\n1 2 3 4\n4 5 6\n");
  expectError([&] { loadBotlabMap(p); }, {p, ":2:", "row 0", "more than width = 3"});
}

TEST(BotlabCorrupt, BadCellValues) {
  TempDir d;
  auto p = d.write("v.map", "0 0 3 2 0.05\n1 2 3\n4 128 6\n");
  expectError([&] { loadBotlabMap(p); }, {p, ":3:", "row 1, column 1", "outside [-128, 127]"});
  p = d.write("v.map", "0 0 3 2 0.05\n1 2.5 3\n4 5 6\n");
  expectError([&] { loadBotlabMap(p); }, {p, ":2:", "row 0, column 1", "expected an integer", "'2.5'"});
  p = d.write("v.map", "0 0 3 2 0.05\n1 x 3\n4 5 6\n");
  expectError([&] { loadBotlabMap(p); }, {p, ":2:", "'x'"});
}

TEST(BotlabCorrupt, MissingRows) {
  TempDir d;
  const auto p = d.write("m.map", "0 0 3 3 0.05\n1 2 3\n4 5 6\n");
  expectError([&] { loadBotlabMap(p); }, {p, ":4:", "expected 3 rows", "found 2"});
}

TEST(BotlabCorrupt, ExtraRows) {
  TempDir d;
  const auto p = d.write("x.map", "0 0 3 1 0.05\n1 2 3\n4 5 6\n");
  expectError([&] { loadBotlabMap(p); }, {p, ":3:", "unexpected data after the 1 rows"});
}

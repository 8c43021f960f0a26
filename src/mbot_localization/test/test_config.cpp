// The shipped config yaml files: every key is read by the node's parameter table (no unknown
// key), every value equals the code default, the values pass validation, and every parameter
// is documented in the README's parameter table.
#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <sstream>
#include <string>

#include "../src/filter_params.h"
#include "../src/mcl_node_options.h"
#include "../src/slam_node_options.h"
#include "../src/slam_params.h"
#include "../src/yaml_params.h"

using namespace mbot_localization;

namespace {
// Records every parameter's value as text (numbers in a canonical form).
struct Recorder {
  std::map<std::string, std::string> values;
  void put(const std::string& n, const std::string& v) { values[n] = v; }
  void operator()(const std::string& n, std::string* v) { put(n, *v); }
  void operator()(const std::string& n, bool* v) { put(n, *v ? "true" : "false"); }
  void operator()(const std::string& n, int* v) { put(n, std::to_string(*v)); }
  void operator()(const std::string& n, double* v) {
    std::ostringstream s;
    s.precision(12);
    s << *v;
    put(n, s.str());
  }
};

// Reads the yaml into options, then records them; compares with the recorded defaults.
template <typename Options, typename Read>
void checkYamlAgainstDefaults(const std::string& file, Read read) {
  SCOPED_TRACE(file);
  Options defaults, loaded;
  Recorder d, l;
  std::string why;
  ASSERT_TRUE(read(d, &defaults, &why)) << why;
  YamlParams yp(file);
  ASSERT_TRUE(read(yp, &loaded, &why)) << why;
  EXPECT_NO_THROW(yp.checkAllUsed());
  ASSERT_TRUE(read(l, &loaded, &why)) << why;
  ASSERT_EQ(d.values.size(), l.values.size());
  for (const auto& kv : d.values) EXPECT_EQ(kv.second, l.values[kv.first]) << "parameter " << kv.first;
}

std::string readFile(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

struct McLAll {
  MclNodeOptions node;
  ParticleFilterOptions filter;
};
}  // namespace

TEST(Config, McLNodeYamlMatchesDefaults) {
  checkYamlAgainstDefaults<McLAll>(std::string(PACKAGE_DIR) + "/config/mcl_node.yaml", [](auto& get, McLAll* o, std::string* why) {
    return readMclNodeOptions(get, &o->node, why) && readFilterOptions(get, &o->filter, why);
  });
}

namespace {
struct SlamAll {
  SlamNodeOptions node;
  SlamOptions slam = defaultSlamOptions();
};
}  // namespace

TEST(Config, SlamNodeYamlMatchesDefaults) {
  checkYamlAgainstDefaults<SlamAll>(std::string(PACKAGE_DIR) + "/config/slam_node.yaml", [](auto& get, SlamAll* o, std::string* why) {
    return readSlamNodeOptions(get, &o->node, why) && readSlamOptions(get, &o->slam, why);
  });
}

TEST(Config, OfflineParamsFileLoads) {
  SlamOptions o = defaultSlamOptions();
  std::string why;
  YamlParams yp(std::string(PACKAGE_DIR) + "/config/slam_kuemmerle2009.yaml");
  ASSERT_TRUE(readSlamOptions(yp, &o, &why)) << why;
  EXPECT_NO_THROW(yp.checkAllUsed());
  EXPECT_DOUBLE_EQ(o.filter.sensor.max_range, 15.0);
  EXPECT_DOUBLE_EQ(o.mapper.insert.max_range, 15.0);
  EXPECT_DOUBLE_EQ(o.matcher.window_xy, 1.0);
  EXPECT_DOUBLE_EQ(o.loop_window_per_m, 0.05);
  EXPECT_TRUE(o.graph);
  EXPECT_DOUBLE_EQ(o.filter.sensor.sigma_hit, 0.03);
}

TEST(Config, EveryParameterInReadme) {
  const std::string readme = readFile(std::string(PACKAGE_DIR) + "/README.md");
  ASSERT_FALSE(readme.empty());
  Recorder r;
  McLAll m;
  SlamOptions s = defaultSlamOptions();
  std::string why;
  ASSERT_TRUE(readMclNodeOptions(r, &m.node, &why));
  ASSERT_TRUE(readFilterOptions(r, &m.filter, &why));
  ASSERT_TRUE(readSlamOptions(r, &s, &why));
  SlamNodeOptions sn;
  ASSERT_TRUE(readSlamNodeOptions(r, &sn, &why));
  for (const auto& kv : r.values) EXPECT_NE(readme.find("| `" + kv.first + "` |"), std::string::npos) << kv.first;
}

TEST(Config, UnknownKeyAndBadValueAreErrors) {
  const std::string path = ::testing::TempDir() + "/bad_params.yaml";
  {
    std::ofstream f(path);
    f << "num_particles: 10\nnum_partcles: 20\n";
  }
  ParticleFilterOptions o;
  std::string why;
  YamlParams yp(path);
  ASSERT_TRUE(readFilterOptions(yp, &o, &why));
  EXPECT_EQ(o.num_particles, 10);
  EXPECT_THROW(yp.checkAllUsed(), std::runtime_error);
  {
    std::ofstream f(path);
    f << "sensor_model: sonar\n";
  }
  YamlParams y2(path);
  EXPECT_FALSE(readFilterOptions(y2, &o, &why));
  EXPECT_NE(why.find("sensor_model"), std::string::npos);
  {
    std::ofstream f(path);
    f << "resample_ess_fraction: 2.0\n";
  }
  ParticleFilterOptions o3;
  YamlParams y3(path);
  EXPECT_FALSE(readFilterOptions(y3, &o3, &why));
  EXPECT_NE(why.find("resample_ess_fraction"), std::string::npos);
}

// The nodes' parameter tables (src/*_options.h) and the offline tools' options
// (src/tool_options.h): every shipped config/<node>.yaml has every key, no unknown key and the
// code defaults; every parameter is a row of the README's tables; invalid values and unknown
// keys are errors naming them; the tools' flags are the nodes' parameter names.
#include <gtest/gtest.h>

#include <fstream>
#include <string>
#include <vector>

#include "map_saver_options.h"
#include "map_server_options.h"
#include "mapping_node_options.h"
#include "mbot_common/testing/config_check.h"
#include "mbot_common/tool_args.h"
#include "mbot_common/yaml_params.h"
#include "tool_options.h"

using namespace mbot_mapping;
namespace cc = mbot_common::config_check;

namespace {
const std::string kConfig = PACKAGE_DIR "/config/";
const std::string kReadme = PACKAGE_DIR "/README.md";

const auto mappingTable = [](auto& get, MappingNodeOptions* o, std::string* why) {
  return readMappingNodeOptions(get, o, why);
};
const auto serverTable = [](auto& get, MapServerNodeOptions* o, std::string* why) {
  return readMapServerNodeOptions(get, o, why);
};
const auto saverTable = [](auto& get, MapSaverNodeOptions* o, std::string* why) {
  return readMapSaverNodeOptions(get, o, why);
};

// Reads YAML text through a table: false with the reason (invalid value, wrong type or
// unknown key).
template <typename Options, typename Read>
bool readYaml(const std::string& text, Read read, Options* o, std::string* why) {
  try {
    auto yp = mbot_common::YamlParams::fromString(text, "test.yaml");
    if (!read(yp, o, why)) return false;
    yp.checkAllUsed();
    return true;
  } catch (const mbot_common::ParamError& e) {
    *why = e.what();
    return false;
  }
}

template <typename Options, typename Read>
std::string errorOf(const std::string& text, Read read) {
  Options o;
  std::string why;
  EXPECT_FALSE(readYaml(text, read, &o, &why)) << text;
  return why;
}

mbot_common::ToolArgs args(std::vector<std::string> a) { return mbot_common::ToolArgs(std::move(a)); }
}  // namespace

TEST(Config, ShippedYamlEqualsTheCodeDefaults) {
  cc::expectYamlMatchesDefaults<MappingNodeOptions>(kConfig + "mapping_node.yaml", mappingTable);
  cc::expectYamlMatchesDefaults<MapServerNodeOptions>(kConfig + "map_server.yaml", serverTable);
  cc::expectYamlMatchesDefaults<MapSaverNodeOptions>(kConfig + "map_saver.yaml", saverTable);
}

TEST(Config, ReadmeDocumentsEveryParameter) {
  cc::expectReadmeDocuments<MappingNodeOptions>(kReadme, mappingTable);
  cc::expectReadmeDocuments<MapServerNodeOptions>(kReadme, serverTable);
  cc::expectReadmeDocuments<MapSaverNodeOptions>(kReadme, saverTable);
}

TEST(Config, ValuesAreRead) {
  MappingNodeOptions o;
  std::string why;
  ASSERT_TRUE(readYaml("hit_odds: 5\nray_method: step\nstep_cells: 0.25\ndeskew: false\npose_source: topic\n"
                       "log_odds_scale: 0.2\nresolution: 0.1\n",
                       mappingTable, &o, &why))
      << why;
  EXPECT_EQ(o.mapper.insert.hit_odds, 5);
  EXPECT_EQ(o.mapper.insert.ray_method, RayMethod::kStepAlongRay);
  EXPECT_EQ(o.mapper.insert.step_cells, 0.25);
  EXPECT_FALSE(o.mapper.deskew);
  EXPECT_EQ(o.pose_source, "topic");
  EXPECT_EQ(o.values.log_odds_scale, 0.2);
  EXPECT_EQ(o.mapper.grid.resolution, 0.1);
  MapSaverNodeOptions s;
  ASSERT_TRUE(readYaml("mode: scale\nfree_thresh: 0.1\nfile: out.map\n", saverTable, &s, &why)) << why;
  EXPECT_EQ(s.save.mode, MapMode::kScale);
  EXPECT_EQ(s.save.free_thresh, 0.1);
  EXPECT_TRUE(s.botlab());
}

TEST(Config, InvalidValuesNameTheParameter) {
  auto has = [](const std::string& why, const std::string& part) {
    EXPECT_NE(why.find(part), std::string::npos) << why;
  };
  has(errorOf<MappingNodeOptions>("hit_odds: 0\n", mappingTable), "hit_odds must be in [1, 127], got 0");
  has(errorOf<MappingNodeOptions>("ray_method: laser\n", mappingTable), "ray_method must be bresenham or step, got 'laser'");
  has(errorOf<MappingNodeOptions>("resolution: -1\n", mappingTable), "resolution must be in (0, 10] m");
  has(errorOf<MappingNodeOptions>("pose_source: gps\n", mappingTable), "pose_source must be tf or topic, got 'gps'");
  has(errorOf<MappingNodeOptions>("pose_source: topic\npose_topic: ''\n", mappingTable), "pose_topic must be a topic name");
  has(errorOf<MappingNodeOptions>("base_frame: ''\n", mappingTable), "map_frame and base_frame must be non-empty");
  has(errorOf<MappingNodeOptions>("publish_rate: -1\n", mappingTable), "publish_rate must be in (0, 100] Hz, got -1");
  has(errorOf<MappingNodeOptions>("pose_wait: 11\n", mappingTable), "pose_wait must be in [0, 10] s");
  has(errorOf<MappingNodeOptions>("pose_tolerance: 2\n", mappingTable), "pose_tolerance must be in [0, 1] s");
  has(errorOf<MappingNodeOptions>("log_odds_scale: 0\n", mappingTable), "log_odds_scale must be in (0, 10]");
  has(errorOf<MappingNodeOptions>("hit_odds: three\n", mappingTable), "hit_odds");  // wrong type
  has(errorOf<MappingNodeOptions>("hit: 3\n", mappingTable), "unknown parameter 'hit'");
  has(errorOf<MapServerNodeOptions>("frame_id: ''\n", serverTable), "frame_id must be a non-empty frame name");
  has(errorOf<MapServerNodeOptions>("map: x.yaml\n", serverTable), "unknown parameter 'map'");
  has(errorOf<MapSaverNodeOptions>("mode: fancy\n", saverTable), "mode must be trinary, scale or raw, got 'fancy'");
  has(errorOf<MapSaverNodeOptions>("file: x.png\n", saverTable), "file must end in .yaml, .yml or .map, got 'x.png'");
  has(errorOf<MapSaverNodeOptions>("timeout: -1\n", saverTable), "timeout must be >= 0 s");
  has(errorOf<MapSaverNodeOptions>("occupied_thresh: 1.5\n", saverTable), "occupied_thresh must be in (0, 1]");
  // map_server's required file: not part of valid() (the shipped config leaves it to the launch file).
  MapServerNodeOptions s;
  std::string why;
  EXPECT_TRUE(s.valid(&why));
  EXPECT_FALSE(s.complete(&why));
  has(why, "map_file is required");
  s.map_file = "m.yaml";
  EXPECT_TRUE(s.complete(&why));
}

TEST(ToolOptions, FlagsAreTheNodesParameterNames) {
  auto a = args({"--hit_odds", "5", "--miss_odds=2", "--max_range", "8", "--ray_method", "step", "--step_cells", "0.25",
                 "--deskew", "false", "--inf_clears", "true", "--bag", "b.bag"});
  const MappingNodeOptions o = mappingToolOptions(a);
  EXPECT_EQ(o.mapper.insert.hit_odds, 5);
  EXPECT_EQ(o.mapper.insert.miss_odds, 2);
  EXPECT_EQ(o.mapper.insert.max_range, 8.0);
  EXPECT_EQ(o.mapper.insert.ray_method, RayMethod::kStepAlongRay);
  EXPECT_EQ(o.mapper.insert.step_cells, 0.25);
  EXPECT_FALSE(o.mapper.deskew);
  EXPECT_TRUE(o.mapper.insert.inf_clears);
  EXPECT_EQ(a.take("--bag"), "b.bag");  // the tool's own options are left to the tool
  EXPECT_NO_THROW(expectNoMoreArgs(a));
}

TEST(ToolOptions, DefaultsAreTheNodesAndTheGridIsTenMetresSquare) {
  auto a = args({});
  const MappingNodeOptions o = mappingToolOptions(a);
  const MappingNodeOptions d;
  EXPECT_EQ(o.mapper.grid.resolution, d.mapper.grid.resolution);
  EXPECT_EQ(o.mapper.grid.width, 200);
  EXPECT_EQ(o.mapper.grid.height, 200);
  EXPECT_EQ(o.mapper.grid.origin_x, -5.0);
  EXPECT_EQ(o.mapper.insert.hit_odds, d.mapper.insert.hit_odds);
  EXPECT_EQ(o.mapper.insert.miss_odds, d.mapper.insert.miss_odds);
  EXPECT_EQ(o.mapper.insert.max_range, d.mapper.insert.max_range);
  EXPECT_EQ(o.mapper.deskew, d.mapper.deskew);
  EXPECT_EQ(o.base_frame, d.base_frame);
  EXPECT_EQ(o.pose_tolerance, d.pose_tolerance);
  auto b = args({"--resolution", "0.1"});
  EXPECT_EQ(mappingToolOptions(b).mapper.grid.width, 100);  // 10 m at any resolution
  auto c = args({"--resolution", "0.1", "--width", "300"});
  const MappingNodeOptions oc = mappingToolOptions(c);
  EXPECT_EQ(oc.mapper.grid.width, 300);
  EXPECT_EQ(oc.mapper.grid.height, 200);
}

TEST(ToolOptions, ParamsFileThroughTheNodesTable) {
  auto a = args({"--params", kConfig + "mapping_node.yaml", "--hit_odds", "4"});
  const MappingNodeOptions o = mappingToolOptions(a);
  EXPECT_EQ(o.mapper.insert.hit_odds, 4);  // flags after the file
  EXPECT_EQ(o.mapper.grid.width, 200);     // the file's width
  EXPECT_NO_THROW(expectNoMoreArgs(a));
  const std::string bad = ::testing::TempDir() + "/mapping_bad.yaml";
  {
    std::ofstream f(bad);
    f << "hit_odds: 3\nmiss: 1\n";
  }
  auto b = args({"--params", bad});
  try {
    mappingToolOptions(b);
    ADD_FAILURE() << "unknown key accepted";
  } catch (const mbot_common::ParamError& e) {
    EXPECT_NE(std::string(e.what()).find("unknown parameter 'miss'"), std::string::npos) << e.what();
  }
  auto c = args({"--params", ::testing::TempDir() + "/does_not_exist.yaml"});
  EXPECT_THROW(mappingToolOptions(c), mbot_common::ParamError);
  auto s = args({"--params", kConfig + "map_saver.yaml", "--mode", "raw", "--free_thresh", "0.1"});
  const MapServerSaveOptions so = saveToolOptions(s);
  EXPECT_EQ(so.mode, MapMode::kRaw);
  EXPECT_EQ(so.free_thresh, 0.1);
  EXPECT_EQ(so.occupied_thresh, MapServerSaveOptions().occupied_thresh);
}

TEST(ToolOptions, BadFlagsAreErrorsNamingThem) {
  auto expectArgError = [](std::vector<std::string> v, const std::string& part) {
    auto a = args(v);
    try {
      mappingToolOptions(a);
      expectNoMoreArgs(a);
      ADD_FAILURE() << "accepted: " << v.front();
    } catch (const mbot_common::ArgError& e) {
      EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
    }
  };
  expectArgError({"--hit", "3"}, "unknown option --hit");  // the old names are gone
  expectArgError({"--no-deskew"}, "unknown option --no-deskew");
  expectArgError({"--hit_odds", "3.5"}, "--hit_odds: expected an integer");
  expectArgError({"--max_range", "5m"}, "--max_range: expected a number");
  expectArgError({"--deskew", "maybe"}, "--deskew: expected true or false");
  expectArgError({"--ray_method", "dda"}, "ray_method must be bresenham or step");
  expectArgError({"--hit_odds", "0"}, "hit_odds must be in [1, 127]");
  auto s = args({"--occupied_thresh", "2"});
  EXPECT_THROW(saveToolOptions(s), mbot_common::ArgError);
}

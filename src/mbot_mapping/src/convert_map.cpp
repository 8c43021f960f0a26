// convert_map IN OUT [--params map_saver.yaml] [--mode trinary|scale|raw] [--occupied_thresh 0.65]
//             [--free_thresh 0.196]: any map file format to any other, chosen by extension
// (.yaml/.yml map_server, .map BotLab); the options are map_saver's parameters.
#include <cstdio>

#include "mbot_common/tool_args.h"
#include "mbot_mapping/map_io.h"
#include "tool_options.h"

using namespace mbot_mapping;

int main(int argc, char** argv) {
  try {
    mbot_common::ToolArgs a(argc, argv);
    const MapServerSaveOptions so = saveToolOptions(a);
    const auto pos = a.positional();
    if (pos.size() != 2) {
      std::fprintf(stderr,
                   "usage: convert_map IN OUT [--params map_saver.yaml] [--mode trinary|scale|raw] [--occupied_thresh T]\n"
                   "       [--free_thresh T]\n");
      return 1;
    }
    double yaw = 0.0;
    const OccupancyGrid g = loadAnyMap(pos[0], &yaw);
    saveAnyMap(g, pos[1], yaw, so);
    std::printf("convert_map: %s -> %s: %d x %d cells at %g m, %zu occupied, %zu free, %zu unknown\n", pos[0].c_str(),
                pos[1].c_str(), g.width(), g.height(), g.resolution(), g.count(CellClass::kOccupied),
                g.count(CellClass::kFree), g.count(CellClass::kUnknown));
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "convert_map: error: %s\n", e.what());
    return 1;
  }
}

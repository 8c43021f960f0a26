// map_from_bag --bag B.bag --out M.yaml [--scan-topic /scan] [--pose-topic /ground_truth/odom |
//              --pose-tf map] [--base-frame base_link] [--params mapping_node.yaml]
//              [mapping options: mapping_node's parameters as flags, see tool_options.h]
// Builds the map straight from a bag (no roscore), as fast as the CPU allows.
#include <chrono>
#include <cstdio>
#include <iostream>

#include "bag_scans.h"
#include "mbot_common/tool_args.h"
#include "mbot_mapping/map_io.h"
#include "mbot_mapping/mapper.h"
#include "tool_options.h"

using namespace mbot_mapping;

int main(int argc, char** argv) {
  try {
    mbot_common::ToolArgs a(argc, argv);
    if (a.flag("--help") || argc < 2) {
      std::cout << "usage: map_from_bag --bag B.bag --out M.yaml|M.map [--scan-topic /scan]\n"
                   "       [--pose-topic /ground_truth/odom | --pose-tf map] [--base-frame base_link]\n"
                   "       [--params mapping_node.yaml] [--resolution 0.05] [--max_range 5.5] [--hit_odds 3]\n"
                   "       [--miss_odds 1] [--ray_method bresenham|step] [--step_cells 0.5] [--deskew true|false]\n"
                   "       [--inf_clears true|false] [--width N --height N --origin_x X --origin_y Y --grow true|false\n"
                   "        --grow_margin N --max_cells N]\n";
      return argc < 2 ? 1 : 0;
    }
    const MappingNodeOptions no = mappingToolOptions(a);
    const MapperOptions& mo = no.mapper;
    BagScanOptions defaults;
    defaults.base_frame = no.base_frame;
    defaults.pose_tolerance = no.pose_tolerance;
    const BagScanOptions bo = bagScanToolOptions(a, defaults);
    const std::string out = a.take("--out");
    expectNoMoreArgs(a);
    if (bo.bag.empty() || out.empty()) throw mbot_common::ArgError("--bag and --out are required");

    const auto t0 = std::chrono::steady_clock::now();
    auto progress = [](double f) { std::fprintf(stderr, "\rreading bag %5.1f %%", 100.0 * f); };
    const BagScans data = readBagScans(bo, progress);
    std::fprintf(stderr, "\n");
    if (!data.laser_from_tf) {
      std::fprintf(stderr, "warning: no tf %s -> %s in the bag: laser assumed at base_link\n", bo.base_frame.c_str(),
                   data.laser_frame.c_str());
    }
    Mapper mapper(mo);
    const auto t1 = std::chrono::steady_clock::now();
    for (size_t i = 0; i < data.scans.size(); ++i) {
      const auto& s = data.scans[i];
      mapper.addScan(s.scan, s.base_start, s.base_end, data.base_to_laser);
      if (i % 50 == 0 || i + 1 == data.scans.size()) {
        std::fprintf(stderr, "\rmapping scan %zu / %zu", i + 1, data.scans.size());
      }
    }
    const auto t2 = std::chrono::steady_clock::now();
    std::fprintf(stderr, "\n");
    size_t consistent = 0, hits = 0;
    for (const auto& s : data.scans) mapper.countConsistentHits(s.scan, s.base_start, s.base_end, data.base_to_laser, &consistent, &hits);
    saveAnyMap(mapper.grid(), out);
    const double read_s = std::chrono::duration<double>(t1 - t0).count();
    const double map_s = std::chrono::duration<double>(t2 - t1).count();
    const auto& st = mapper.totals();
    const auto& g = mapper.grid();
    std::printf(
        "map_from_bag: %s -> %s\n  bag %.1f s, %zu scans on %s, %zu mapped, %zu without pose (poses from %s)\n"
        "  beams %zu: hits %zu, cleared beyond max range %zu, +Inf cleared %zu, NaN %zu, invalid %zu\n"
        "  map %d x %d at %.3f m, origin (%.3f, %.3f): %zu occupied, %zu free cells; de-skew %s\n"
        "  time: read %.2f s, mapping %.3f s (%.0f scans/s)\n"
        "  wall sharpness: %.4f of %zu hits re-projected onto the final map land in occupied cells\n",
        bo.bag.c_str(), out.c_str(), data.duration, data.scans_in_bag, bo.scan_topic.c_str(), data.scans.size(),
        data.scans_without_pose, bo.pose_tf_frame.empty() ? bo.pose_topic.c_str() : ("tf " + bo.pose_tf_frame).c_str(),
        st.beams, st.hits, st.cleared_long, st.cleared_inf, st.dropped_nan, st.dropped_invalid, g.width(), g.height(),
        g.resolution(), g.originX(), g.originY(), g.count(CellClass::kOccupied), g.count(CellClass::kFree),
        mo.deskew ? "on" : "off", read_s, map_s, map_s > 0 ? data.scans.size() / map_s : 0.0,
        hits ? static_cast<double>(consistent) / hits : 0.0, hits);
    std::printf("{\"scans\": %zu, \"occupied\": %zu, \"free\": %zu, \"hit_consistency\": %.6f}\n", data.scans.size(),
                g.count(CellClass::kOccupied), g.count(CellClass::kFree), hits ? static_cast<double>(consistent) / hits : 0.0);
    return data.scans.empty() ? 2 : 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "map_from_bag: error: %s\n", e.what());
    return 1;
  }
}

// mrpt_crosscheck --bag B.bag [--pose-topic /ground_truth/odom | --pose-tf map] [--scan-topic /scan]
//                 [--world W.yaml] [--save-prefix P] [--params mapping_node.yaml]
//                 [mapping options: mapping_node's parameters as flags, see tool_options.h]
// Builds our grid and MRPT COccupancyGridMap2Ds from the same scans and poses, converts MRPT's
// grids with mrpt-ros1bridge and prints their agreement as one JSON line:
//  - ours_vs_mrpt: every beam from the pose at the scan's stamp (MRPT's normal scan insertion,
//    one pose per scan, against ours with de-skew off);
//  - ours_vs_mrpt_per_beam: the same poses, but MRPT gets each beam as its own observation;
//  - ours_vs_mrpt_deskewed: every beam from its own de-skewed pose (MRPT gets each beam as its
//    own observation) against ours with de-skew on.
// With --world also every map against the world map.
#include <mrpt/maps/COccupancyGridMap2D.h>
#include <mrpt/obs/CObservation2DRangeScan.h>
#include <mrpt/poses/CPose3D.h>

#include <chrono>
#include <cstdio>
#include <iostream>

#include "bag_scans.h"
#include "mbot_mapping/map_compare.h"
#include "mbot_mapping/map_io.h"
#include "mbot_mapping/mapper.h"
#include "mbot_mapping/scan_inserter.h"
#include "mbot_common/tool_args.h"
#include "mrpt_grid.h"
#include "tool_options.h"

using namespace mbot_mapping;
using mbot_common::compose;
using mbot_common::Pose2D;

int main(int argc, char** argv) {
  try {
    mbot_common::ToolArgs a(argc, argv);
    if (a.flag("--help") || argc < 2) {
      std::cout << "usage: mrpt_crosscheck --bag B.bag [--pose-topic /ground_truth/odom | --pose-tf map]\n"
                   "       [--scan-topic /scan] [--base-frame base_link] [--world W.yaml] [--save-prefix P]\n"
                   "       [--mrpt-logodds-per-unit 0.0625] [--params mapping_node.yaml] [--resolution 0.05]\n"
                   "       [--max_range 5.5] [--hit_odds 3] [--miss_odds 1] ... (map_from_bag's mapping options)\n";
      return argc < 2 ? 1 : 0;
    }
    const MappingNodeOptions no = mappingToolOptions(a);
    const MapperOptions& mo = no.mapper;
    BagScanOptions defaults;
    defaults.base_frame = no.base_frame;
    defaults.pose_tolerance = no.pose_tolerance;
    const BagScanOptions bo = bagScanToolOptions(a, defaults);
    const std::string world_path = a.take("--world");
    const std::string save_prefix = a.take("--save-prefix");
    // MRPT int8 cells hold log-odds in units of 1/16 (CLogOddsGridMapLUT::LOGODD_K = 16): with
    // 1/16 our hit / miss odds become exactly the same integer updates in MRPT.
    const double k = a.number("--mrpt-logodds-per-unit", 1.0 / 16.0);
    expectNoMoreArgs(a);
    if (bo.bag.empty()) throw mbot_common::ArgError("--bag is required");

    const BagScans data = readBagScans(bo, [](double f) { std::fprintf(stderr, "\rreading bag %5.1f %%", 100.0 * f); });
    std::fprintf(stderr, "\n");
    MapperOptions skewed = mo;
    skewed.deskew = false;
    MapperOptions deskewed = mo;
    deskewed.deskew = true;
    Mapper ours(skewed), ours_deskewed(deskewed);
    mrpt::maps::COccupancyGridMap2D mrpt_grid, mrpt_per_beam, mrpt_per_beam_skewed;
    configureMrptGrid(ours.grid(), mo.insert, &mrpt_grid, k);
    configureMrptGrid(ours.grid(), mo.insert, &mrpt_per_beam_skewed, k);
    configureMrptGrid(ours.grid(), mo.insert, &mrpt_per_beam, k);
    mrpt::obs::CObservation2DRangeScan obs;
    double t_ours = 0.0, t_mrpt = 0.0;
    for (size_t i = 0; i < data.scans.size(); ++i) {
      const auto& s = data.scans[i];
      const auto t0 = std::chrono::steady_clock::now();
      ours.addScan(s.scan, s.base_start, s.base_end, data.base_to_laser);
      const auto t1 = std::chrono::steady_clock::now();
      toMrptScan(s.scan, data.base_to_laser, &obs);
      mrpt_grid.insertObservation(obs, mrpt::poses::CPose3D(s.base_start.x, s.base_start.y, 0.0, s.base_start.theta, 0.0, 0.0));
      const auto t2 = std::chrono::steady_clock::now();
      ours_deskewed.addScan(s.scan, s.base_start, s.base_end, data.base_to_laser);
      insertPerBeam(s.scan, deskewBeamPoses(s.scan, s.base_start, s.base_end, data.base_to_laser), &mrpt_per_beam);
      insertPerBeam(s.scan, std::vector<Pose2D>(s.scan.ranges.size(), compose(s.base_start, data.base_to_laser)),
                    &mrpt_per_beam_skewed);
      t_ours += std::chrono::duration<double>(t1 - t0).count();
      t_mrpt += std::chrono::duration<double>(t2 - t1).count();
      if (i % 50 == 0 || i + 1 == data.scans.size()) std::fprintf(stderr, "\rscan %zu / %zu", i + 1, data.scans.size());
    }
    std::fprintf(stderr, "\n");
    const OccupancyGrid mrpt_ours = fromMrptGrid(mrpt_grid);
    const OccupancyGrid mrpt_deskewed = fromMrptGrid(mrpt_per_beam);
    const OccupancyGrid mrpt_skewed_per_beam = fromMrptGrid(mrpt_per_beam_skewed);
    if (!save_prefix.empty()) {
      saveAnyMap(ours.grid(), save_prefix + "_ours.yaml");
      saveAnyMap(mrpt_ours, save_prefix + "_mrpt.yaml");
      saveAnyMap(ours_deskewed.grid(), save_prefix + "_ours_deskewed.yaml");
      saveAnyMap(mrpt_deskewed, save_prefix + "_mrpt_deskewed.yaml");
    }
    std::fprintf(stderr,
                 "mrpt_crosscheck: %zu scans (%zu without pose); insertion %.1f us/scan ours, %.1f us/scan MRPT; "
                 "MRPT grid %u x %u at %.3f m\n",
                 data.scans.size(), data.scans_without_pose, 1e6 * t_ours / std::max<size_t>(1, data.scans.size()),
                 1e6 * t_mrpt / std::max<size_t>(1, data.scans.size()), mrpt_grid.getSizeX(), mrpt_grid.getSizeY(),
                 mrpt_grid.getResolution());
    std::string json = "{\"scans\": " + std::to_string(data.scans.size()) +
                       ", \"ours_vs_mrpt\": " + toJson(compareMaps(ours.grid(), mrpt_ours)) +
                       ", \"ours_vs_mrpt_per_beam\": " + toJson(compareMaps(ours.grid(), mrpt_skewed_per_beam)) +
                       ", \"ours_vs_mrpt_deskewed\": " + toJson(compareMaps(ours_deskewed.grid(), mrpt_deskewed));
    if (!world_path.empty()) {
      const OccupancyGrid world = loadAnyMap(world_path);
      json += ", \"ours_vs_world\": " + toJson(compareMaps(ours.grid(), world));
      json += ", \"mrpt_vs_world\": " + toJson(compareMaps(mrpt_ours, world));
      json += ", \"ours_deskewed_vs_world\": " + toJson(compareMaps(ours_deskewed.grid(), world));
      json += ", \"mrpt_deskewed_vs_world\": " + toJson(compareMaps(mrpt_deskewed, world));
    }
    json += "}";
    std::printf("%s\n", json.c_str());
    return data.scans.empty() ? 2 : 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "mrpt_crosscheck: error: %s\n", e.what());
    return 1;
  }
}

// compare_maps A B: the comparison metrics of two map files (.yaml or .map) as one JSON line.
#include <cstdio>

#include "mbot_mapping/map_compare.h"
#include "mbot_mapping/map_io.h"

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: compare_maps A.yaml|A.map B.yaml|B.map\n");
    return 1;
  }
  try {
    const auto a = mbot_mapping::loadAnyMap(argv[1]);
    const auto b = mbot_mapping::loadAnyMap(argv[2]);
    std::printf("%s\n", mbot_mapping::toJson(mbot_mapping::compareMaps(a, b)).c_str());
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "compare_maps: error: %s\n", e.what());
    return 1;
  }
}

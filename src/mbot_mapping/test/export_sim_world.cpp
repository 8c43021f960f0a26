// export_sim_world WORLD OUT.yaml [RESOLUTION]: writes one of mbot_sim's worlds (built-in name
// or map YAML) as a map_server PGM+YAML (occupied / free, no unknown), the ground truth the
// mapping tests compare against. Test helper: links mbot_sim's ROS-free core.
#include <cstdio>
#include <cstdlib>

#include "mbot_mapping/map_io.h"
#include "mbot_sim/world.h"

int main(int argc, char** argv) {
  if (argc < 3 || argc > 4) {
    std::fprintf(stderr, "usage: export_sim_world empty|convex|maze|WORLD.yaml OUT.yaml [resolution, default 0.01]\n");
    return 1;
  }
  try {
    const double res = argc == 4 ? std::atof(argv[3]) : 0.01;
    const mbot_sim::GridWorld w = mbot_sim::makeWorld(argv[1], res);
    mbot_mapping::OccupancyMap m;
    m.width = w.width();
    m.height = w.height();
    m.resolution = w.resolution();
    m.origin_x = w.originX();
    m.origin_y = w.originY();
    m.data.resize(static_cast<size_t>(m.width) * m.height);
    for (int y = 0; y < m.height; ++y) {
      for (int x = 0; x < m.width; ++x) m.data[static_cast<size_t>(y) * m.width + x] = w.occupied(x, y) ? 100 : 0;
    }
    mbot_mapping::saveMapServer(m, argv[2]);
    std::printf("export_sim_world: %s -> %s (%d x %d at %g m, %zu occupied)\n", argv[1], argv[2], m.width, m.height,
                m.resolution, w.occupiedCount());
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "export_sim_world: error: %s\n", e.what());
    return 1;
  }
}

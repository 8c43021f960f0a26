// What the offline runs (mcl_offline, slam_offline, eval_trajectory) share: the usage text, the
// bag and output flags, the --params file read through a node's parameter table, the
// --particles override and reading the bag with a progress line. Tools only (links
// mbot_common_ros).
#pragma once

#include <algorithm>
#include <cstdio>
#include <iostream>
#include <stdexcept>
#include <string>

#include "mbot_common/ros/bag_reader.h"
#include "mbot_common/tool_args.h"
#include "mbot_common/tool_params.h"
#include "mbot_common/yaml_params.h"
#include "mbot_localization/particle_filter.h"

namespace mbot_localization {

/// Without arguments prints `usage` (exit code 1), with --help too (exit code 0); false when
/// neither (the tool goes on).
inline bool usageRequested(int argc, mbot_common::ToolArgs& a, const char* usage, int* exit_code) {
  if (argc >= 2 && !a.flag("--help")) return false;
  std::cout << usage;
  *exit_code = argc < 2 ? 1 : 0;
  return true;
}

/// --bag, --out-poses, --params, --scan-topic, --odom-topic and --particles.
struct OfflineRunArgs {
  mbot_common::BagReadOptions bag;  ///< bag, scan_topic, odom_topic from the flags
  std::string out_poses;
  std::string params;       ///< --params YAML; empty: the code defaults
  double particles = -1.0;  ///< --particles N; <= 0: as in the parameters
};

inline OfflineRunArgs takeOfflineRunArgs(mbot_common::ToolArgs& a) {
  OfflineRunArgs r;
  r.bag.bag = a.take("--bag");
  r.out_poses = a.take("--out-poses");
  r.params = a.take("--params");
  r.bag.scan_topic = a.take("--scan-topic", r.bag.scan_topic);
  r.bag.odom_topic = a.take("--odom-topic", r.bag.odom_topic);
  r.particles = a.number("--particles", -1.0);
  return r;
}

using mbot_common::readParamsFile;

/// --particles N (N > 0): the tracking count, and at least N during global localization.
inline void applyParticleCount(double particles, ParticleFilterOptions* o) {
  if (!(particles > 0)) return;
  o->num_particles = static_cast<int>(particles);
  o->global_particles = std::max(o->global_particles, o->num_particles);
}

/// mbot_common::readBag with a progress line on stderr.
inline mbot_common::BagData readBagWithProgress(const mbot_common::BagReadOptions& o) {
  mbot_common::BagData data =
      mbot_common::readBag(o, [](double f) { std::fprintf(stderr, "\rreading bag %5.1f %%", 100.0 * f); });
  std::fprintf(stderr, "\n");
  return data;
}

}  // namespace mbot_localization

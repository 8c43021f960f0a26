#!/usr/bin/env bash
# Runs the mbot_localization benchmark: time per MCL update against particle count (100 ..
# 10000) for both sensor models, ours and MRPT's CMonteCarloLocalization2D side by side, on
# bags/maze_turns.bag and its world map, pinned to one core. Prints the table.
# Usage: bench/run_bench.sh [particle-updates budget per configuration, default 600000]
set -euo pipefail
bin=""
if command -v catkin_find >/dev/null 2>&1; then
  bin=$(catkin_find --without-underlays mbot_localization bench_mcl 2>/dev/null | head -n1 || true)
  [ -n "$bin" ] || bin=$(catkin_find mbot_localization bench_mcl 2>/dev/null | head -n1 || true)
fi
if [ -z "$bin" ]; then
  echo "bench_mcl not found: build the workspace and source devel/setup.bash" >&2
  exit 1
fi
here=$(cd "$(dirname "$0")" && pwd)
bags=$(cd "$here/../../.." 2>/dev/null && pwd)/bags
if [ ! -f "$bags/maze_turns.bag" ]; then
  bags=$(cd "$(rospack find mbot_localization)/../.." && pwd)/bags
fi
taskset -c 0 "$bin" "$bags/maze_turns.bag" "$bags/maze_world.yaml" "${1:-600000}"
# SLAM on the real datasets (skipped when they are absent).
"$here/slam_datasets.sh"
# MCL on the real datasets (skipped when they are absent).
"$here/mcl_datasets.sh"

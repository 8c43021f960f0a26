#!/bin/bash
# Benchmark of mbot_explore: frontier update incremental vs full and one decision cycle on a
# 20 m x 20 m map at 0.05 m while it changes. Not a test. Usage: run_bench.sh [--steps N]
set -e
BIN=$(catkin_find --first-only mbot_explore bench_explore 2>/dev/null || true)
if [ -z "$BIN" ]; then
  d="$(dirname "$0")/../../../devel/lib/mbot_explore"
  [ -x "$d/bench_explore" ] && BIN="$d/bench_explore"
fi
if [ -z "$BIN" ]; then
  echo "run_bench.sh: bench_explore not found (build the workspace and source devel/setup.bash)" >&2
  exit 1
fi
echo "== mbot_explore: frontier update and decision cycle ($(date -u +%F), $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //'))"
"$BIN" "$@"
# Exploration on generated mazes, ours vs the report's algorithm (EXPLORE_MAZES mazes, default
# 20: about 2 x 20 runs of 1-2 min wall each).
/usr/bin/python3 "$(dirname "$0")/explore_mazes.py"

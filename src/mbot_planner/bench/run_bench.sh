#!/bin/bash
# Plan-time benchmark of mbot_planner: ours vs MRPT PlannerSimple2D on generated mazes
# (3 m, 5 m, 20 m, 50 m at 0.05 m). Not a test. Usage: run_bench.sh [--min-time S]
set -e
BIN=$(catkin_find --first-only mbot_planner bench_planner 2>/dev/null || true)
if [ -z "$BIN" ]; then
  for d in "$(dirname "$0")/../../../devel/lib/mbot_planner" "$(dirname "$0")/../../../devel_planner/lib/mbot_planner"; do
    [ -x "$d/bench_planner" ] && BIN="$d/bench_planner" && break
  done
fi
if [ -z "$BIN" ]; then
  echo "run_bench.sh: bench_planner not found (build the workspace and source devel/setup.bash)" >&2
  exit 1
fi
echo "== mbot_planner: plan time, ours vs MRPT PlannerSimple2D ($(date -u +%F), $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //'))"
"$BIN" "$@"

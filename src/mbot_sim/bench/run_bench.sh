#!/usr/bin/env bash
# Runs the mbot_sim core benchmark (simulated seconds per wall second) and prints its table.
# Usage: bench/run_bench.sh [simulated seconds per configuration, default 60]
set -euo pipefail
bin=""
if command -v catkin_find >/dev/null 2>&1; then
  bin=$(catkin_find --without-underlays mbot_sim bench_sim 2>/dev/null | head -n1 || true)
  [ -n "$bin" ] || bin=$(catkin_find mbot_sim bench_sim 2>/dev/null | head -n1 || true)
fi
if [ -z "$bin" ]; then
  echo "bench_sim not found: build the workspace and source devel/setup.bash" >&2
  exit 1
fi
# One core: pin to CPU 0 when taskset is available (the benchmark is single-threaded anyway).
if command -v taskset >/dev/null 2>&1 && taskset -c 0 true 2>/dev/null; then
  exec taskset -c 0 "$bin" "${1:-60}"
fi
exec "$bin" "${1:-60}"

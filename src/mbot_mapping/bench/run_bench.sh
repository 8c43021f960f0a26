#!/usr/bin/env bash
# Runs the mbot_mapping scan-insertion benchmark (ours vs MRPT, de-skew cost) and prints its table.
# Usage: bench/run_bench.sh [scans per configuration, default 2000]
set -euo pipefail
bin=""
if command -v catkin_find >/dev/null 2>&1; then
  bin=$(catkin_find --without-underlays mbot_mapping bench_insertion 2>/dev/null | head -n1 || true)
  [ -n "$bin" ] || bin=$(catkin_find mbot_mapping bench_insertion 2>/dev/null | head -n1 || true)
fi
if [ -z "$bin" ]; then
  echo "bench_insertion not found: build the workspace and source devel/setup.bash" >&2
  exit 1
fi
exec taskset -c 0 "$bin" "${1:-2000}"

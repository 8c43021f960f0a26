#!/usr/bin/env bash
# Runs every package's benchmarks (src/*/bench/run_bench.sh) and prints their tables.
# Benchmarks never fail the build on timing; a benchmark that cannot run is reported.
cd "$(dirname "$0")/.."
source tools/ros_env.sh
status=0
for b in src/*/bench/run_bench.sh; do
  [ -e "$b" ] || continue
  echo "== $(basename "$(dirname "$(dirname "$b")")")"
  if ! bash "$b"; then
    echo "benchmark $b could not run"
    status=1
  fi
done
exit $status

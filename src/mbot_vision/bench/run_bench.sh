#!/usr/bin/env bash
# Runs the mbot_vision benchmarks (every bench/bench_*.py: tags, cones) on one core and prints
# their tables. Arguments go to each benchmark (e.g. --help).
set -uo pipefail
cd "$(dirname "$0")"
status=0
for b in bench_*.py; do
  echo "-- $b"
  taskset -c 0 /usr/bin/python3 "$b" "$@" || { echo "$b failed"; status=1; }
done
exit $status

#!/bin/bash
# Benchmark of mbot_forklift: pick / place and approach success rates in the simulator, with
# random pallet poses (FORKLIFT_SEEDS seeds per mode, default 20; each run is one of
# mbot_bringup's forklift rostests, about 1 min wall). Not a test.
echo "== mbot_forklift: pick / place in the simulator ($(date -u +%F), $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //'))"
/usr/bin/python3 "$(dirname "$0")/bench_pick_place.py" "$@"

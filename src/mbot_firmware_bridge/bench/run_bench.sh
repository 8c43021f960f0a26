#!/usr/bin/env bash
# Benchmarks of mbot_firmware_bridge's core (not tests): decoder throughput, odometry rate.
set -e
bin=$(catkin_find --first-only mbot_firmware_bridge bench_core 2>/dev/null || true)
if [ -z "$bin" ] || [ ! -x "$bin" ]; then
  echo "bench_core not built (build the workspace first)" >&2
  exit 1
fi
"$bin"

#!/usr/bin/env bash
# Records bags/corridor_loop.bag from the simulator: one lap of the built-in corridor_loop world
# (a 68 m loop of plain 2 m corridors, mbot_sim) by ground truth at 0.5 m/s, turning in place at
# the four corners, and 8 m past the start again so SLAM can close the loop. The hard case of
# long featureless corridors, with exact ground truth (ground_truth/odom).
# Usage: scripts/record_corridor_bag.sh [OUT_DIR, default <repo>/bags]
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
out=${1:-$(cd "$here/../../.." && pwd)/bags}
mkdir -p "$out"
export PATH=/usr/bin:$PATH
rm -f "$out/corridor_loop.bag" "$out/corridor_loop.bag.active"
port=$(/usr/bin/python3 -c "import socket; s=socket.socket(); s.bind(('', 0)); print(s.getsockname()[1])")
export ROS_MASTER_URI=http://localhost:$port
roslaunch -p "$port" mbot_mapping record_sim_bag.launch bag:="$out/corridor_loop.bag" world:=corridor_loop seed:=1 \
  speedup:=3.0 speed:=0.5 topics:="/scan /tf /tf_static /odom /ground_truth/odom" \
  waypoints:="[[28.0, 0.0], [28.0, 6.0], [0.0, 6.0], [0.0, 0.0], [8.0, 0.0]]"
for _ in $(seq 1 50); do [ -f "$out/corridor_loop.bag" ] && break; sleep 0.2; done
rosbag info "$out/corridor_loop.bag"

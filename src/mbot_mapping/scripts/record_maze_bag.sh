#!/usr/bin/env bash
# Re-records bags/maze_turns.bag (and its world map bags/maze_world.{yaml,pgm}) from the
# simulator: a drive through every cell of the built-in maze by ground truth, turning in place
# at 2.5 rad/s at each corner. Usage: scripts/record_maze_bag.sh [OUT_DIR, default <repo>/bags]
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
out=${1:-$(cd "$here/../../.." && pwd)/bags}
mkdir -p "$out"
export PATH=/usr/bin:$PATH
world_tool=$(catkin_find mbot_mapping export_sim_world | head -n1)
"$world_tool" maze "$out/maze_world.yaml" 0.01
rm -f "$out/maze_turns.bag" "$out/maze_turns.bag.active"
port=$(/usr/bin/python3 -c "import socket; s=socket.socket(); s.bind(('', 0)); print(s.getsockname()[1])")
export ROS_MASTER_URI=http://localhost:$port
roslaunch -p "$port" mbot_mapping record_sim_bag.launch bag:="$out/maze_turns.bag" seed:=1 speedup:=3.0
# roslaunch stops rosbag with SIGINT when the driver ends; wait for the file to be closed.
for _ in $(seq 1 50); do [ -f "$out/maze_turns.bag" ] && break; sleep 0.2; done
rosbag info "$out/maze_turns.bag"

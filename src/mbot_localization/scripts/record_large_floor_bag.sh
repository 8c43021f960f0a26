#!/usr/bin/env bash
# Records bags/large_floor.bag from the simulator: mbot_sim's built-in large_floor world (a
# 50 m x 50 m office floor) driven by ground truth at 0.5 m/s, turning in place at each
# waypoint: east along the south corridor with a lap round the table of the meeting room
# (door x = 13), north along the east corridor into the hall by its south door (y = 14) and out
# by its north door (y = 20.5), west along the north corridor, south along the west corridor
# with a visit to room W3 (door y = 12.5), and 9 m past the start again so SLAM can close the
# 108 m loop: 156 m in all, with exact ground truth (ground_truth/odom). Every waypoint and leg
# is >= 0.5 m from walls (door centres: 0.5-0.6 m from the jambs).
# Usage: scripts/record_large_floor_bag.sh [OUT_DIR, default <repo>/bags]
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
out=${1:-$(cd "$here/../../.." && pwd)/bags}
mkdir -p "$out"
export PATH=/usr/bin:$PATH
rm -f "$out/large_floor.bag" "$out/large_floor.bag.active"
port=$(/usr/bin/python3 -c "import socket; s=socket.socket(); s.bind(('', 0)); print(s.getsockname()[1])")
export ROS_MASTER_URI=http://localhost:$port
waypoints="[[13.0, 0.0], [13.0, -3.0], [18.5, -3.0], [18.5, -7.5], [13.0, -7.5], [13.0, 0.0],"
waypoints+=" [28.0, 0.0], [28.0, 14.0], [31.0, 14.0], [31.0, 20.5], [28.0, 20.5], [28.0, 22.0],"
waypoints+=" [-4.0, 22.0], [-4.0, 12.5], [-7.5, 12.5], [-4.0, 12.5], [-4.0, 0.0], [9.0, 0.0]]"
roslaunch -p "$port" mbot_mapping record_sim_bag.launch bag:="$out/large_floor.bag" world:=large_floor seed:=1 \
  speedup:=3.0 speed:=0.5 topics:="/scan /tf /tf_static /odom /ground_truth/odom" waypoints:="$waypoints"
for _ in $(seq 1 50); do [ -f "$out/large_floor.bag" ] && break; sleep 0.2; done
rosbag info "$out/large_floor.bag"

#!/usr/bin/env bash
# Re-records one of the project's bags (bags/README.md) from the simulator, through
# launch/record_sim_bag.launch (seed 1, speed-up 3, driven by ground truth, turning in place at
# each waypoint). Usage: scripts/record_bag.sh NAME [OUT_DIR, default <repo>/bags], NAME one of:
#   maze_turns     the built-in maze, every cell but three at 0.35 m/s, turning at 2.5 rad/s; also
#                  writes its world map maze_world.{yaml,pgm}
#   corridor_loop  one lap of the built-in corridor_loop world (a 68 m loop of plain 2 m
#                  corridors) at 0.5 m/s, and 8 m past the start again so SLAM can close the
#                  loop: the hard case of long featureless corridors
#   large_floor    the built-in large_floor world (a 50 m x 50 m office floor) at 0.5 m/s: east
#                  along the south corridor with a lap round the table of the meeting room (door
#                  x = 13), north along the east corridor into the hall by its south door (y = 14)
#                  and out by its north door (y = 20.5), west along the north corridor, south
#                  along the west corridor with a visit to room W3 (door y = 12.5), and 9 m past
#                  the start again to close the 108 m loop: 156 m in all. Every waypoint and leg
#                  is >= 0.5 m from walls (door centres: 0.5-0.6 m from the jambs).
set -euo pipefail
name=${1:-}
here=$(cd "$(dirname "$0")" && pwd)
out=${2:-$(cd "$here/../../.." && pwd)/bags}
sparse="/scan /tf /tf_static /odom /ground_truth/odom"
case "$name" in
  maze_turns) args=() ;;
  corridor_loop)
    args=(world:=corridor_loop speed:=0.5 topics:="$sparse"
          waypoints:="[[28.0, 0.0], [28.0, 6.0], [0.0, 6.0], [0.0, 0.0], [8.0, 0.0]]") ;;
  large_floor)
    w="[[13.0, 0.0], [13.0, -3.0], [18.5, -3.0], [18.5, -7.5], [13.0, -7.5], [13.0, 0.0],"
    w+=" [28.0, 0.0], [28.0, 14.0], [31.0, 14.0], [31.0, 20.5], [28.0, 20.5], [28.0, 22.0],"
    w+=" [-4.0, 22.0], [-4.0, 12.5], [-7.5, 12.5], [-4.0, 12.5], [-4.0, 0.0], [9.0, 0.0]]"
    args=(world:=large_floor speed:=0.5 topics:="$sparse" waypoints:="$w") ;;
  *) echo "usage: $0 maze_turns|corridor_loop|large_floor [OUT_DIR]" >&2; exit 2 ;;
esac
mkdir -p "$out"
export PATH=/usr/bin:$PATH
if [ "$name" = maze_turns ]; then
  "$(catkin_find mbot_mapping export_sim_world | head -n1)" maze "$out/maze_world.yaml" 0.01
fi
rm -f "$out/$name.bag" "$out/$name.bag.active"
port=$(/usr/bin/python3 -c "import socket; s=socket.socket(); s.bind(('', 0)); print(s.getsockname()[1])")
export ROS_MASTER_URI=http://localhost:$port
roslaunch -p "$port" mbot_bringup record_sim_bag.launch bag:="$out/$name.bag" seed:=1 speedup:=3.0 "${args[@]}"
# roslaunch stops rosbag with SIGINT when the driver ends; wait for the file to be closed.
for _ in $(seq 1 50); do [ -f "$out/$name.bag" ] && break; sleep 0.2; done
rosbag info "$out/$name.bag"

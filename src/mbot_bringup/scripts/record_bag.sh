#!/usr/bin/env bash
# Re-records the project's bags (bags/README.md) from the simulator, through
# launch/record_sim_bag.launch (seed 1; speed-up 3, or 4 for explore; the waypoint drives by
# ground truth, turning in place at each waypoint). Usage: scripts/record_bag.sh NAME [OUT_DIR,
# default <repo>/bags], NAME one of:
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
#   square         four laps of the 1 m square (0,0)-(1,0)-(1,1)-(0,1) counter-clockwise in the
#                  empty world at 0.25 m/s, turning at 1.5 rad/s, by ground truth: odometry
#                  evaluation data (wheel_state, imu)
#   global_loc     the built-in maze from a start that is not the origin, (2.4, -1.2) facing +y
#                  (the south-east cell), 12.6 m at 0.3 m/s (maze_turns' legs backwards) to the
#                  south-west cell: global localization against maze_world.yaml (also written)
#   explore        explore_sim.launch on a generated 4 x 4 maze (maze_gen, maze_seed 3) at
#                  speed-up 4 until COMPLETE; also writes its world map explore_world.{yaml,pgm}
#   camera_tour    mbot_bringup's test world vision_room (two tags, three cones) at 0.2 m/s,
#                  turning at 1 rad/s, with camera/image_raw + camera/camera_info at 4 Hz without pixel
#                  noise (noise made a frame 420 KB in bz2 instead of 15 KB); also
#                  writes the world with its tags and cones as camera_tour_world.{yaml,pgm} and
#                  the tags' sizes (tag_detector_node's tag_sizes_file) as camera_tour_tags.yaml
#   all            every bag above, one after the other
set -euo pipefail
name=${1:-}
here=$(cd "$(dirname "$0")" && pwd)
out=${2:-$(cd "$here/../../.." && pwd)/bags}
names="maze_turns corridor_loop large_floor square global_loc explore camera_tour"
usage="usage: $0 maze_turns|corridor_loop|large_floor|square|global_loc|explore|camera_tour|all [OUT_DIR]"
if [ "$name" = all ]; then
  for n in $names; do "$0" "$n" "$out"; done
  exit 0
fi
sparse="/scan /tf /tf_static /odom /ground_truth/odom"
speedup=3.0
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
  square)
    args=(world:=empty laps:=4 speed:=0.25 turn_rate:=1.5
          waypoints:="[[1.0, 0.0], [1.0, 1.0], [0.0, 1.0], [0.0, 0.0]]") ;;
  global_loc)
    w="[[2.4, 1.2], [2.4, 0.6], [1.8, 0.6], [1.8, 1.2], [0.0, 1.2], [0.0, 0.6], [1.2, 0.6],"
    w+=" [1.2, 0.0], [1.8, 0.0], [1.8, -0.6], [1.2, -0.6], [1.2, -1.2], [0.0, -1.2]]"
    args=(start_x:=2.4 start_y:=-1.2 start_yaw:=1.5708 speed:=0.3 waypoints:="$w") ;;
  explore)
    speedup=4.0
    args=(drive:=explore world:=maze_gen maze_seed:=3 maze_cells:=4 timeout:=600.0) ;;
  camera_tour)
    args=(world:="$here/../test/worlds/vision_room.yaml" camera_rate:=4.0 camera_noise_sigma:=0.0 bz2:=false
          topics:="/scan /tf /tf_static /odom /ground_truth/odom /wheel_state /imu /camera/image_raw /camera/camera_info"
          start_x:=-0.3 start_y:=-0.5 start_yaw:=0.0 speed:=0.2 turn_rate:=1.0
          waypoints:="[[0.3, -0.5], [0.3, 0.6], [-0.3, 0.6], [-0.3, 0.0], [0.2, 0.0]]") ;;
  *) echo "$usage" >&2; exit 2 ;;
esac
mkdir -p "$out"
export PATH=/usr/bin:$PATH
if [ "$name" = maze_turns ] || [ "$name" = global_loc ]; then
  "$(catkin_find mbot_mapping export_sim_world | head -n1)" maze "$out/maze_world.yaml" 0.01
fi
rm -f "$out/$name.bag" "$out/$name.bag.active"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
port=$(/usr/bin/python3 -c "import socket; s=socket.socket(); s.bind(('', 0)); print(s.getsockname()[1])")
export ROS_MASTER_URI=http://localhost:$port
roslaunch -p "$port" mbot_bringup record_sim_bag.launch bag:="$out/$name.bag" seed:=1 speedup:="$speedup" \
  output:="$tmp/run" "${args[@]}"
# roslaunch stops rosbag with SIGINT when the driver ends; wait for the file to be closed.
for _ in $(seq 1 50); do [ -f "$out/$name.bag" ] && break; sleep 0.2; done
case "$name" in
  explore)  # the exploration report's world (the simulator's ground_truth/map, occupied / free)
    grep -q '"status": "COMPLETE"' "$tmp/run/report.json" || { echo "$0: exploration did not complete" >&2; exit 1; }
    cp "$tmp/run/world.pgm" "$out/explore_world.pgm"
    sed "s|^image:.*|image: explore_world.pgm|" "$tmp/run/world.yaml" > "$out/explore_world.yaml" ;;
  camera_tour)  # recorded uncompressed (bz2 cannot keep up with the images): compressed here
    rosbag compress -q -j "$out/$name.bag" && rm -f "$out/$name.orig.bag"
    # the world file itself: its tags and cones are the vision tests' ground truth
    cp "$here/../test/worlds/vision_room.pgm" "$out/camera_tour_world.pgm"
    { echo "# bags/camera_tour.bag's world: a copy of mbot_bringup/test/worlds/vision_room.yaml (record_bag.sh camera_tour)"
      sed "s|^image:.*|image: camera_tour_world.pgm|" "$here/../test/worlds/vision_room.yaml"; } > "$out/camera_tour_world.yaml"
    cp "$here/../test/worlds/vision_room_tags.yaml" "$out/camera_tour_tags.yaml" ;;
esac
rosbag info "$out/$name.bag"

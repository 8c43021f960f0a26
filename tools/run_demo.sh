#!/usr/bin/env bash
# `make demo`: the main job. In the simulated maze the robot explores with SLAM, the planner,
# Pure Pursuit and the frontier explorer until exploration reports COMPLETE or FAILED, then a
# short table is printed (status, time, distance, coverage, return-home error, SLAM error) and
# demo_output/ holds map.yaml/.pgm (the final SLAM map), map_paths.png (the map with the
# estimated and the ground-truth path), rviz_explore.png (rviz screenshot), report.json,
# path.csv and demo.log. rviz shows it on $DISPLAY, or under Xvfb (headless) for the screenshot.
#
# Environment: DEMO (explore | square; default explore), SPEEDUP (default 4; 1 = real time),
# WORLD (default maze: a built-in world or a map_server YAML), SEED (default 0),
# TIMEOUT (sim s, default 900), START ("x y theta", default the world origin),
# MAZE_ARGS (extra roslaunch args, e.g. "maze_cells:=6 maze_seed:=3" with WORLD=maze_gen).
# `DEMO=square` is the stage-one demo: a 1 m square four times on gyrodometry, with the final
# errors of encoder-only (nominal and UMBmark-calibrated), gyrodometry and gyro-always odometry
# side by side (LAPS, default 4; WORLD default empty).
# MISSION (event1 | event2; `make demo MISSION=event1`) runs a competition mission instead:
# Event 1 in the convex world, Event 2 in the maze with its cones (SPEEDUP default 2;
# demo_output/ holds the report.json, the map, path.png or cones.yaml).
set -o pipefail
cd "$(dirname "$0")/.."
source tools/ros_env.sh
out=demo_output
mkdir -p "$out"
demo="${DEMO:-explore}"
[ -n "${MISSION:-}" ] && demo="$MISSION"
case "$demo" in
  explore) shot_name=rviz_explore.png; done_pattern="Exploration report" ;;
  square) shot_name=rviz_square.png; done_pattern="Final odometry error" ;;
  event1) shot_name=rviz_event1.png; done_pattern="Event 1 report" ;;
  event2) shot_name=rviz_event2.png; done_pattern="Event 2 report" ;;
  *) echo "demo: DEMO must be explore or square, MISSION event1 or event2, got '$demo'" >&2; exit 2 ;;
esac
rm -f "$out/$shot_name" "$out/rviz_explore_progress.png"

xvfb_pid=""
if [ -z "${DISPLAY:-}" ]; then
  for n in $(seq 99 120); do [ -e /tmp/.X11-unix/X$n ] || break; done
  Xvfb ":$n" -screen 0 1280x900x24 -nolisten tcp >/dev/null 2>&1 &
  xvfb_pid=$!
  export DISPLAY=":$n"
  sleep 1
  echo "demo: no display; rviz runs headless on Xvfb $DISPLAY"
fi
export LIBGL_ALWAYS_SOFTWARE=1
port=$(free_port)
export ROS_MASTER_URI="http://localhost:$port"

if [ "$demo" = event1 ] || [ "$demo" = event2 ]; then
  rm -f "$out/report.json" "$out/path.csv" "$out/path.png" "$out/map.yaml" "$out/map.pgm" "$out/cones.yaml"
  world="${WORLD:-$([ "$demo" = event1 ] && echo convex || echo maze)}"
  echo "demo: ${demo/event/Event } in world '$world' at speed-up ${SPEEDUP:-2} (log: $out/demo.log)"
  roslaunch -p "$port" mbot_bringup "${demo}_sim.launch" rviz:=true speedup:="${SPEEDUP:-2}" \
    world:="$world" seed:="${SEED:-0}" output:="$PWD/$out" > "$out/demo.log" 2>&1 &
elif [ "$demo" = square ]; then
  roslaunch -p "$port" mbot_bringup square.launch rviz:=true speedup:="${SPEEDUP:-4}" \
    laps:="${LAPS:-4}" world:="${WORLD:-empty}" > "$out/demo.log" 2>&1 &
else
  rm -f "$out/report.json" "$out/path.csv" "$out/map.yaml" "$out/map.pgm" "$out/map_paths.png"
  echo "demo: exploring world '${WORLD:-maze}' at speed-up ${SPEEDUP:-4} (log: $out/demo.log)"
  # shellcheck disable=SC2086 (MAZE_ARGS is a list of roslaunch arguments)
  roslaunch -p "$port" mbot_bringup explore_sim.launch rviz:=true speedup:="${SPEEDUP:-4}" \
    world:="${WORLD:-maze}" seed:="${SEED:-0}" timeout:="${TIMEOUT:-900}" start:="${START:-}" \
    output:="$PWD/$out" ${MAZE_ARGS:-} > "$out/demo.log" 2>&1 &
fi
launch_pid=$!

# Screenshot every few seconds while the run goes; keep the last one that shows something
# (rviz closes when the run ends), and take one more as soon as the result is printed.
shot() {
  [ -n "$xvfb_pid" ] || return 0
  xwd -root -display "$DISPLAY" 2>/dev/null | convert xwd:- "$out/.shot.png" 2>/dev/null || return 0
  mean=$(convert "$out/.shot.png" -format "%[fx:mean]" info: 2>/dev/null || echo 0)
  if awk "BEGIN{exit !($mean > 0.02)}"; then
    # While frontiers are still being explored, also keep the view as rviz_explore_progress.png.
    if [ "$demo" = explore ] && ! grep -q "RETURNING_HOME\|exploration COMPLETE\|exploration FAILED" "$out/demo.log"; then
      cp -f "$out/.shot.png" "$out/rviz_explore_progress.png"
    fi
    mv -f "$out/.shot.png" "$out/$shot_name"; shots=$((shots + 1))
  fi
}
shots=0
last_progress=$(date +%s)
while kill -0 "$launch_pid" 2>/dev/null; do
  if grep -q "$done_pattern\|exploration COMPLETE\|exploration FAILED" "$out/demo.log" 2>/dev/null; then
    sleep 0.7  # rviz draws a few frames per second: let it show the end (the launch ends ~1 s later)
    shot; break
  fi
  if grep -q "RETURNING_HOME" "$out/demo.log" 2>/dev/null; then sleep 1; else sleep 3; fi
  shot
  if [ "$demo" = explore ] && [ $(( $(date +%s) - last_progress )) -ge 30 ]; then
    last_progress=$(date +%s)
    line=$(grep -a "^.\{0,8\}\[ INFO\].*explore_node: \(target\|IN_PROGRESS\|RETURNING\)" "$out/demo.log" | tail -1 | sed 's/\x1b\[[0-9;]*m//g; s/^.*explore_node: //' | cut -c1-100)
    [ -n "$line" ] && echo "demo: ... $line"
  fi
done
wait "$launch_pid"
rc=$?
rm -f "$out/.shot.png"
[ -n "$xvfb_pid" ] && kill "$xvfb_pid" 2>/dev/null

echo "demo: full log in $out/demo.log"
if [ "$demo" = event1 ] || [ "$demo" = event2 ]; then
  title="${demo/event/Event }"
  if [ ! -f "$out/report.json" ]; then
    echo "demo: $title wrote no report (launch exit $rc); last lines of the log:"
    tail -30 "$out/demo.log"
    exit 1
  fi
  sed 's/\x1b\[[0-9;]*m//g' "$out/demo.log" | grep -A16 "^$title report" | grep -v "^\[" || true
  [ -n "$xvfb_pid" ] && [ "$shots" -gt 0 ] && echo "  rviz screenshot: $out/$shot_name"
  echo "  report: $out/report.json, map: $out/map.yaml$([ "$demo" = event1 ] && echo ", paths: $out/path.png" || echo ", cones: $out/cones.yaml")"
  python3 -c 'import json,sys; sys.exit(0 if json.load(open(sys.argv[1]))["status"] == "COMPLETE" else 1)' "$out/report.json"
  exit $?
fi
if [ "$demo" = square ]; then
  if ! grep -A7 "Final odometry error" "$out/demo.log"; then
    echo "demo: the square drive did not finish; last lines of the log:"
    tail -30 "$out/demo.log"
    exit 1
  fi
  [ -n "$xvfb_pid" ] && [ "$shots" -gt 0 ] && echo "demo: rviz screenshot in $out/$shot_name"
  exit 0
fi

if [ ! -f "$out/report.json" ]; then
  echo "demo: the exploration wrote no report (launch exit $rc); last lines of the log:"
  tail -30 "$out/demo.log"
  exit 1
fi
if grep -q "slam_node: 20 scans wait\|scan dropped" "$out/demo.log"; then
  echo "demo: WARNING: slam_node dropped scans (see $out/demo.log); try a lower SPEEDUP"
fi
echo
echo "Exploration of '${WORLD:-maze}' (speed-up ${SPEEDUP:-4}):"
rosrun mbot_bringup plot_exploration "$out" "$out/map_paths.png" || exit 1
[ -n "$xvfb_pid" ] && [ "$shots" -gt 0 ] && echo "  rviz screenshots: $out/$shot_name (end), $out/rviz_explore_progress.png (while exploring)"
echo "  report: $out/report.json, map: $out/map.yaml, path: $out/path.csv"
python3 -c 'import json,sys; sys.exit(0 if json.load(open(sys.argv[1]))["status"] == "COMPLETE" else 1)' "$out/report.json"

#!/usr/bin/env bash
# The main job at this stage: the simulator drives a 1 m square four times following its
# gyrodometry, with encoder-only odometry running beside it on the same data; prints both final
# errors against ground truth. rviz shows it on $DISPLAY, or under Xvfb (headless) with a
# screenshot saved to demo_output/rviz_square.png.
# Environment: SPEEDUP (default 4), LAPS (default 4), WORLD (default empty).
set -o pipefail
cd "$(dirname "$0")/.."
source tools/ros_env.sh
out=demo_output
mkdir -p "$out"
rm -f "$out/rviz_square.png"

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

roslaunch -p "$port" mbot_bringup square.launch rviz:=true speedup:="${SPEEDUP:-4}" \
  laps:="${LAPS:-4}" world:="${WORLD:-empty}" > "$out/demo.log" 2>&1 &
launch_pid=$!

# Screenshot every 2 s while the drive runs; keep the last one that shows something (rviz
# closes when the drive ends), and take one more as soon as the result is printed.
shot() {
  [ -n "$xvfb_pid" ] || return 0
  xwd -root -display "$DISPLAY" 2>/dev/null | convert xwd:- "$out/.shot.png" 2>/dev/null || return 0
  mean=$(convert "$out/.shot.png" -format "%[fx:mean]" info: 2>/dev/null || echo 0)
  if awk "BEGIN{exit !($mean > 0.02)}"; then mv -f "$out/.shot.png" "$out/rviz_square.png"; shots=$((shots + 1)); fi
}
shots=0
while kill -0 "$launch_pid" 2>/dev/null; do
  if grep -q "Final odometry error" "$out/demo.log" 2>/dev/null; then shot; break; fi
  sleep 2
  shot
done
wait "$launch_pid"
rc=$?
[ -n "$xvfb_pid" ] && kill "$xvfb_pid" 2>/dev/null

echo "demo: full log in $out/demo.log"
if ! grep -A3 "Final odometry error" "$out/demo.log"; then
  echo "demo: the square drive did not finish; last lines of the log:"
  tail -30 "$out/demo.log"
  exit 1
fi
[ -n "$xvfb_pid" ] && [ "$shots" -gt 0 ] && echo "demo: rviz screenshot in $out/rviz_square.png"
exit 0

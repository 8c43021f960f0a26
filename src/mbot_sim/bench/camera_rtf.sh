#!/usr/bin/env bash
# The node's real-time factor with speedup 0 (as fast as possible) in the built-in maze, with
# camera/image_raw subscribed (rendered and published at 10 Hz of simulated time) and without
# a subscriber (camera_info only). Needs a built workspace (devel/setup.bash sourced); starts
# its own roscore on port 11399. Usage: bench/camera_rtf.sh [wall seconds per run, default 25]
set -euo pipefail
secs=${1:-25}
export ROS_MASTER_URI=http://localhost:11399
roscore -p 11399 >/dev/null 2>&1 &
core=$!
trap 'kill $core 2>/dev/null || true' EXIT
sleep 3
run() {  # $1: subscribe (yes/no)
  local log; log=$(mktemp)
  roslaunch -p 11399 mbot_sim sim_core.launch world:=maze speedup:=0 output:=screen >"$log" 2>&1 &
  local sim=$!
  local sub=""
  if [ "$1" = yes ]; then
    /usr/bin/python3 - "$secs" <<'PY' &
import sys, time, rospy
rospy.init_node("camera_rtf_sub", anonymous=True)
n = [0]
rospy.Subscriber("camera/image_raw", rospy.AnyMsg, lambda m: n.__setitem__(0, n[0] + 1), queue_size=1)
time.sleep(float(sys.argv[1]) - 2)
print("images received: %d" % n[0])
PY
    sub=$!
  fi
  sleep "$secs"
  [ -n "$sub" ] && wait "$sub" || true
  kill -INT "$sim" 2>/dev/null || true
  wait "$sim" 2>/dev/null || true
  echo "image_raw subscribed: $1: $(grep -o 'real-time factor [0-9.]*' "$log" | tail -n 2 | tr '\n' ' ')"
  rm -f "$log"
}
run no
run yes

# ROS across the robot and a laptop: `source mbot_env.sh ROBOT_HOST` (a name or an IP address)
# in every terminal, on the robot and on the laptop. Sources this workspace's devel/setup.bash,
# then sets ROS_MASTER_URI=http://ROBOT_HOST:11311 and ROS_IP to this machine's address on the
# route to the robot (the robot's own address on the robot) and clears ROS_HOSTNAME.
# Then `rosrun mbot_bringup mbot_check_network` checks the setup. Sourced: never exits the shell.
if [ -z "${1:-}" ]; then
  echo "usage: source mbot_env.sh ROBOT_HOST   (the robot's name or IP address, on both machines)" >&2
  return 1 2>/dev/null || exit 1
fi
_mbot_ws=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
if [ -f "$_mbot_ws/devel/setup.bash" ]; then
  # shellcheck disable=SC1091
  source "$_mbot_ws/devel/setup.bash"
else
  echo "mbot_env: $_mbot_ws/devel/setup.bash is missing: run make build first" >&2
fi
if _mbot_exports=$(PATH=/usr/bin:$PATH rosrun mbot_bringup mbot_check_network --print-env "$1"); then
  eval "$_mbot_exports"
else
  echo "mbot_env: ROS variables left unchanged" >&2
fi
unset _mbot_ws _mbot_exports

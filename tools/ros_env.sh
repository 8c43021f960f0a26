# Sourced by the tools: the workspace's ROS environment on a free master port.
# Debian's python3 first: another python3 on PATH lacks rospy.
export PATH=/usr/bin:/bin:/usr/sbin:/sbin:$PATH
# shellcheck disable=SC1091
source "$(dirname "${BASH_SOURCE[0]}")/../devel/setup.bash"
free_port() { /usr/bin/python3 -c 'import socket; s=socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1]); s.close()'; }

# Sourced by the tools' scripts that run ROS: Debian's interpreter first (a python3 from
# pyenv or a venv cannot import rospy or catkin_pkg), the workspace's devel space (LF_WS,
# default build/ws) and every server on localhost. Sets $repo and $ws.
export PATH="/usr/bin:$PATH"
repo="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
ws="${LF_WS:-$repo/build/ws}"
set +u
# shellcheck disable=SC1091
source "$ws/devel/setup.bash"
set -u
export ROS_IP=127.0.0.1 ROS_HOSTNAME=127.0.0.1

#!/bin/bash
# Creates the catkin workspace (default build/ws, outside the tracked tree) and builds.
set -euo pipefail
# Debian's interpreter first: a python3 from pyenv or a venv cannot import rospy or catkin_pkg.
export PATH="/usr/bin:$PATH"
repo="$(cd "$(dirname "$0")/.." && pwd)"
ws="${LF_WS:-$repo/build/ws}"

mkdir -p "$ws/src" "$ws/devel/lib/python3/dist-packages"
# The package in src/ is a folder of links to the repository's top-level entries, all but
# build/: roslaunch and rostest walk the package folder following links, and a link to the
# repository itself would lead them into the workspaces under build/ and round in a loop.
pkg="$ws/src/leader_follower"
[[ -L "$pkg" ]] && rm "$pkg"
mkdir -p "$pkg"
for link in "$pkg"/*; do
  [[ -L "$link" && ! -e "$link" ]] && rm "$link"
done
for entry in "$repo"/*; do
  [[ "$(basename "$entry")" == build ]] && continue
  ln -sfn "$entry" "$pkg/$(basename "$entry")"
done
cd "$ws"
if [[ ! -f .catkin_tools/profiles/default/config.yaml ]] || [[ ! -f .catkin_tools/.lf_configured ]]; then
  echo "[build] configuring workspace $ws"
  catkin init >/dev/null
  launcher=()
  command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
  # PYTHON_EXECUTABLE for catkin's FindPythonInterp (Debian 12), Python_EXECUTABLE for its
  # FindPython (Debian 13).
  catkin config --cmake-args -DPYTHON_EXECUTABLE=/usr/bin/python3 \
    -DPython_EXECUTABLE=/usr/bin/python3 -DCMAKE_BUILD_TYPE=Release \
    "${launcher[@]}" ${LF_CMAKE_ARGS:-} >/dev/null
  touch .catkin_tools/.lf_configured
fi
echo "[build] catkin build in $ws"
if ! catkin build --no-status --summarize leader_follower; then
  echo "[build] ERROR: the build failed; the compiler output is above, the logs are in $ws/logs/leader_follower/" >&2
  exit 1
fi

#!/bin/bash
# make demo: the whole mission on the small house, headless, recorded to a bag, then the
# pictures and the video made from the bag. LF_DEMO_ARGS adds mission.launch arguments
# (e.g. LF_DEMO_ARGS="real_time_factor:=10 seed:=3"); LF_DEMO_OUT sets the output folder.
# Exits 0 only when the mission's outcome is "succeeded".
set -uo pipefail
# shellcheck source=tools/ros_env.sh
source "$(dirname "$0")/ros_env.sh"
port="${LF_DEMO_PORT:-11511}"
export ROS_MASTER_URI="http://127.0.0.1:$port"
out="${LF_DEMO_OUT:-$repo/output/demo-$(date -u +%Y%m%d-%H%M%S)}"
mkdir -p "$out"
export ROS_HOME="$out/ros_home"

echo "[demo] running the mission headless (roslaunch log: $out/roslaunch.log)"
# shellcheck disable=SC2086
roslaunch -p "$port" leader_follower mission.launch output_dir:="$out" ${LF_DEMO_ARGS:-} \
  >"$out/roslaunch.log" 2>&1
grep -E 'leader: |follower: mode|\[evaluator\]' "$out/roslaunch.log" | sed 's/^/  /'
if [[ ! -f "$out/metrics.json" ]]; then
  echo "[demo] FAILED: the mission wrote no metrics.json; see $out/roslaunch.log"
  exit 1
fi
[[ -f "$out/summary.txt" ]] && cat "$out/summary.txt"
outcome="$(/usr/bin/python3 -c 'import json,sys; print(json.load(open(sys.argv[1]))["outcome"])' \
  "$out/metrics.json")"

if [[ -f "$out/mission.bag" ]]; then
  echo "[demo] exporting pictures and video from the bag"
  if ! /usr/bin/python3 "$repo/python/scripts/export_bag" "$out/mission.bag" --out "$out" \
      >"$out/export.log" 2>&1; then
    if [[ "$outcome" == succeeded ]]; then
      echo "[demo] FAILED: export from the bag; see $out/export.log"
      exit 1
    fi
    # a run that ended early (e.g. outcome error for a bad file) may have recorded nothing
    echo "[demo] no pictures from the bag: $(tail -n 1 "$out/export.log")"
  fi
fi
echo "[demo] outputs in $out:"
(cd "$out" && ls -1 metrics.json summary.txt mission.bag ./*.png ./*.mp4 ./*.gif 2>/dev/null |
  sed 's/^/  /')
if [[ -f "$out/mission.bag" ]]; then
  echo "[demo] to replay in rviz on a machine with a display:"
  echo "  roscore & rosparam set use_sim_time true"
  echo "  rviz -d $repo/config/mission.rviz & rosbag play --clock $out/mission.bag"
fi
echo "[demo] outcome: $outcome"
[[ "$outcome" == succeeded ]]

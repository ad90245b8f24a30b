#!/bin/bash
# make bench: seeded trials of the whole mission on the small house (run_trials), one table
# with the mean, minimum and maximum of every metric and the whole stack's real-time factor.
# LF_TRIALS runs (default 3), LF_PARALLEL at a time (default 1: this machine has 2 cores),
# into LF_BENCH_OUT (default build/bench/<date>); extra arguments go to run_trials.
set -euo pipefail
export PATH="/usr/bin:$PATH"
repo="$(cd "$(dirname "$0")/.." && pwd)"
ws="${LF_WS:-$repo/build/ws}"
set +u
# shellcheck disable=SC1091
source "$ws/devel/setup.bash"
set -u
export ROS_IP=127.0.0.1 ROS_HOSTNAME=127.0.0.1
out="${LF_BENCH_OUT:-$repo/build/bench/$(date -u +%Y%m%d-%H%M%S)}"
echo "[bench] ${LF_TRIALS:-3} runs into $out"
exec /usr/bin/python3 "$repo/python/scripts/run_trials" --runs "${LF_TRIALS:-3}" \
  --parallel "${LF_PARALLEL:-1}" --out "$out" record:=false "$@"

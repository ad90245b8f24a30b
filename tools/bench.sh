#!/bin/bash
# make bench: seeded trials of the whole mission on the small house in lockstep at
# real_time_factor max (run_trials: each run's real-time factor, then one table with the
# mean, minimum and maximum of every metric), then the first seed once more at factor 1,
# side by side with its run at max (tools/compare_runs.py).
# LF_TRIALS runs (default 3), LF_PARALLEL at a time (default 1: this machine has 2 cores),
# LF_FACTOR the factor of the trials (default max), LF_COMPARE=0 skips the run at factor 1,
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
factor="${LF_FACTOR:-max}"
echo "[bench] ${LF_TRIALS:-3} runs at real_time_factor $factor into $out/trials"
status=0
/usr/bin/python3 "$repo/python/scripts/run_trials" --runs "${LF_TRIALS:-3}" \
  --parallel "${LF_PARALLEL:-1}" --out "$out/trials" record:=false \
  "real_time_factor:=$factor" "$@" || status=1
if [[ "${LF_COMPARE:-1}" != 0 ]]; then
  echo "[bench] the first seed again at real_time_factor 1 into $out/factor_1"
  /usr/bin/python3 "$repo/python/scripts/run_trials" --runs 1 --out "$out/factor_1" \
    record:=false "$@" real_time_factor:=1 || status=1
  /usr/bin/python3 "$repo/tools/compare_runs.py" "$out/trials/run_0/metrics.json" \
    "$out/factor_1/run_0/metrics.json" --labels "factor $factor" "factor 1" |
    tee "$out/compare.txt" || status=1
fi
exit "$status"

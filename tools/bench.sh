#!/bin/bash
# make bench: (1) the world suite's trials (tools/bench_suite.py): every world x LF_TOURS
# seeded random tours (default 2) of LF_ROOMS rooms (default 4), one mission at a time in
# lockstep at real-time factor LF_RTF (default max), into LF_BENCH_OUT (default
# build/bench/suite-<date>); a table per world and one overall, written into
# docs/benchmarks.md. LF_WORLDS picks worlds (comma-separated); extra arguments go to
# bench_suite.py (e.g. --own-tours, name:=value). (2) Unless LF_COMPARE=0: the small
# house's own tour at factor max and at factor 1, side by side (tools/compare_runs.py).
set -euo pipefail
# shellcheck source=tools/ros_env.sh
source "$(dirname "$0")/ros_env.sh"
out="${LF_BENCH_OUT:-$repo/build/bench/suite-$(date -u +%Y%m%d-%H%M%S)}"
worlds=()
if [[ -n "${LF_WORLDS:-}" ]]; then worlds=(--worlds "$LF_WORLDS"); fi
echo "[bench] world suite, ${LF_TOURS:-2} random tours per world, into $out"
settings=""
for name in LF_TOURS LF_ROOMS LF_RTF LF_WORLDS; do
  if [[ -n "${!name:-}" ]]; then settings+="$name=${!name} "; fi
done
if [[ $# -gt 0 ]]; then export LF_BENCH_COMMAND="${settings}bash tools/bench.sh $*"; else export LF_BENCH_COMMAND="${settings}make bench"; fi
status=0
/usr/bin/python3 "$repo/tools/bench_suite.py" --tours "${LF_TOURS:-2}" \
  --rooms "${LF_ROOMS:-4}" --real-time-factor "${LF_RTF:-max}" --out "$out" \
  --docs "$repo/docs/benchmarks.md" "${worlds[@]}" "$@" || status=1
if [[ "${LF_COMPARE:-1}" != 0 ]]; then
  for factor in max 1; do
    echo "[bench] the small house's own tour at real_time_factor $factor into $out/factor_$factor"
    /usr/bin/python3 "$repo/python/scripts/run_trials" --runs 1 --out "$out/factor_$factor" \
      record:=false "real_time_factor:=$factor" || status=1
  done
  /usr/bin/python3 "$repo/tools/compare_runs.py" "$out/factor_max/run_0/metrics.json" \
    "$out/factor_1/run_0/metrics.json" --labels "factor max" "factor 1" |
    tee "$out/compare.txt" || status=1
fi
exit "$status"

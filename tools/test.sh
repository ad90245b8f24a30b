#!/bin/bash
# The README's test command: installs what is missing, builds, lints, runs every test
# (gtest, pytest, rostest) and ends with 'N passed, N failed' from the JUnit files.
set -uo pipefail
# Debian's interpreter first: a python3 from pyenv or a venv cannot import rospy or catkin_pkg.
export PATH="/usr/bin:$PATH"
repo="$(cd "$(dirname "$0")/.." && pwd)"
ws="${LF_WS:-$repo/build/ws}"
export ROS_IP=127.0.0.1 ROS_HOSTNAME=127.0.0.1
export ROS_HOME="$ws/ros_home"

step() { echo; echo "==== [test] $*"; }

step "1/4 Debian packages"
bash "$repo/tools/install-deps.sh" || { echo "[test] FAILED: installing Debian packages"; exit 1; }
step "2/4 build"
bash "$repo/tools/build.sh" || { echo "[test] FAILED: build (logs in $ws/logs)"; exit 1; }
step "3/4 lint"
lint_status=0
bash "$repo/tools/lint.sh" || lint_status=$?

step "4/4 tests"
results="$ws/build/leader_follower/test_results"
rm -rf "$results"
# shellcheck disable=SC1091
set +u
source "$ws/devel/setup.bash"
set -u
mkdir -p "$ROS_HOME"
log="$ws/logs/run_tests.log"
cd "$ws/build/leader_follower" || exit 1
if ! make -j"$(nproc)" tests >"$ws/logs/build_tests.log" 2>&1; then
  grep -E -B2 -A8 'error|Error' "$ws/logs/build_tests.log" | head -n 60
  echo "[test] FAILED: a test target did not build; full log: $ws/logs/build_tests.log"
fi
make -j1 run_tests 2>&1 | tee "$log" | grep -E --line-buffered '^\[ *(FAILED|PASSED) *\]|passed|failed|FAILURE|ERROR|Error'
run_status=${PIPESTATUS[0]}
echo "[test] full test output: $log"
mkdir -p "$results/leader_follower"
# run_tests exits 0 when tests fail (they are counted below) but not when a test target
# did not build: that must count as a failure too.
if [[ $run_status -ne 0 ]]; then
  echo "[test] FAILED: 'make run_tests' exited $run_status (a test did not build or could not start); see $log"
  cat >"$results/leader_follower/run_tests.xml" <<XML
<testsuite name="run_tests" tests="1"><testcase classname="run_tests" name="make_run_tests"><failure message="make run_tests exited $run_status"/></testcase></testsuite>
XML
fi
# A lint violation counts as one failed case, so the closing line cannot hide it.
if [[ $lint_status -ne 0 ]]; then
  cat >"$results/leader_follower/lint.xml" <<XML
<testsuite name="lint" tests="1"><testcase classname="lint" name="make_lint"><failure message="make lint found violations"/></testcase></testsuite>
XML
else
  cat >"$results/leader_follower/lint.xml" <<XML
<testsuite name="lint" tests="1"><testcase classname="lint" name="make_lint"/></testsuite>
XML
fi
/usr/bin/python3 "$repo/tools/count_results.py" "$results"

#!/bin/bash
# clang-format for C++, flake8 for Python, catkin_lint for the package; non-zero on violations.
set -uo pipefail
# Debian's interpreter first: a python3 from pyenv or a venv cannot import rospy or catkin_pkg.
export PATH="/usr/bin:$PATH"
repo="$(cd "$(dirname "$0")/.." && pwd)"
cd "$repo"
status=0

mapfile -t cpp_files < <(git ls-files -co --exclude-standard -- 'cpp/*.cpp' 'cpp/*.hpp' 'cpp/*.h')
if [[ ${#cpp_files[@]} -gt 0 ]]; then
  if ! clang-format --dry-run --Werror "${cpp_files[@]}"; then
    echo "[lint] clang-format: run 'make format' to fix the files above"
    status=1
  fi
fi

mapfile -t py_files < <(git ls-files -co --exclude-standard -- '*.py' 'python/scripts/*' 'tools/*.py')
if ! /usr/bin/python3 -m flake8 "${py_files[@]}"; then
  echo "[lint] flake8 found the problems above"
  status=1
fi

if ! catkin_lint -W1 --strict --quiet "$repo" 2>&1; then
  echo "[lint] catkin_lint found the problems above"
  status=1
fi
[[ $status -eq 0 ]] && echo "[lint] clean"
exit $status

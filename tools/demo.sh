#!/bin/bash
# The README's demo command. Until the mission launch exists this runs the most complete
# real part of the stack: it loads the default world's map through the C++ core.
set -euo pipefail
export PATH="/usr/bin:$PATH"
repo="$(cd "$(dirname "$0")/.." && pwd)"
ws="${LF_WS:-$repo/build/ws}"
set +u
source "$ws/devel/setup.bash"
set -u
echo "[demo] the mission launch is not built yet (issue 7); loading the small house map"
/usr/bin/python3 - "$repo/maps/small_house.yaml" <<'PY'
import sys
import numpy as np
from leader_follower import _core
grid = _core.load_occupancy_map(sys.argv[1])
data = grid.data
print(f'[demo] {sys.argv[1]}: {grid.width} x {grid.height} cells at {grid.resolution} m, '
      f'free {np.count_nonzero(data == 0)}, occupied {np.count_nonzero(data == 100)}, '
      f'unknown {np.count_nonzero(data == -1)}')
PY

#!/usr/bin/python3
"""Benchmark of the world simulator core (no ROS): physics ticks per second and the real-time
factor for 1, 2, 10 and 50 Waffles with LDS-01 lasers in the small house, the cost of one
scan, and the peak memory. One process, one thread: "standalone on one core".

Prints the figures, the machine and the command. Run after a build:
    source build/ws/devel/setup.bash && /usr/bin/python3 tools/bench_world.py
"""
import argparse
import math
import os
import platform
import resource
import sys
import tempfile
import time

import numpy as np

from leader_follower import _core, _world
from leader_follower.machine_info import cpu_model

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
MAP = os.path.join(REPO, 'maps', 'small_house.yaml')
CLEARANCE = 0.45  # m of free space around each start (footprint radius ~0.25 m)
SPACING = 0.9     # m between starts


def free_starts(count):
    """Start positions on free cells with clearance, spread over the house, deterministic."""
    grid = _core.load_occupancy_map(MAP)
    data = grid.data
    r = int(math.ceil(CLEARANCE / grid.resolution))
    step = int(round(SPACING / grid.resolution))
    starts = []
    for cy in range(r, grid.height - r, step):
        for cx in range(r, grid.width - r, step):
            if np.all(data[cy - r:cy + r + 1, cx - r:cx + r + 1] == 0):
                starts.append(grid.cell_to_world(cx, cy))
    if len(starts) < count:
        sys.exit('only %d free starts for %d robots' % (len(starts), count))
    stride = len(starts) / count
    return [starts[int(i * stride)] for i in range(count)]


def world_file(count, folder):
    lines = ['map: %s' % MAP, 'robots:']
    for i, (x, y) in enumerate(free_starts(count)):
        lines += ['  - name: r%d' % i, '    pose: {x: %.3f, y: %.3f, yaw: %.3f}' % (x, y, i * 0.7)]
    path = os.path.join(folder, 'bench_%d.yaml' % count)
    with open(path, 'w') as out:
        out.write('\n'.join(lines) + '\n')
    return path


def run(path, seconds):
    """Drives every robot along a wavy path (bumping into walls now and then) with a scan
    whenever its laser is due, as the node does; returns (ticks/s, real-time factor)."""
    world = _world.World.from_file(path, 0)
    robots = world.robots
    ticks = int(round(seconds / world.dt))
    start = time.perf_counter()
    for tick in range(ticks):
        w = math.sin(tick * 0.01)
        for robot in robots:
            world.set_command(robot, 0.22, w)
        world.step()
        for robot in robots:
            if world.scan_due(robot):
                world.scan(robot)
    wall = time.perf_counter() - start
    return ticks / wall, seconds / wall, world.contact_count, world.static_rectangle_count


def scan_cost(path, repeats):
    world = _world.World.from_file(path, 0)
    start = time.perf_counter()
    for _ in range(repeats):
        world.scan(0)
    return (time.perf_counter() - start) / repeats


def main():
    parser = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    parser.add_argument('--robots', type=int, nargs='+', default=[1, 2, 10, 50])
    parser.add_argument('--sim-seconds', type=float, default=60.0,
                        help='sim time per run, s (default 60)')
    args = parser.parse_args()

    print('command: %s' % ' '.join([os.path.basename(sys.executable)] + sys.argv))
    print('machine: %s, %s, %d CPUs, load average %.1f, Python %s' % (
        platform.node(), cpu_model(), os.cpu_count(), os.getloadavg()[0],
        platform.python_version()))
    with tempfile.TemporaryDirectory() as folder:
        header = ('robots', 'ticks/s', 'real-time x', 'contacts', 'wall rects')
        print('%7s %12s %12s %9s %11s' % header)
        for count in args.robots:
            ticks, factor, contacts, rects = run(world_file(count, folder), args.sim_seconds)
            print('%7d %12.0f %12.1f %9d %11d' % (count, ticks, factor, contacts, rects))
        cost = scan_cost(world_file(2, folder), 2000)
        print('one LDS-01 scan (360 rays, 3.5 m) in the small house: %.1f us' % (cost * 1e6))
    peak = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
    print('peak memory (max RSS of this process): %.1f MB' % (peak / 1024.0))


if __name__ == '__main__':
    main()

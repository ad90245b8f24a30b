#!/usr/bin/python3
"""Benchmark of the camera renderer and the ArUco detector (one core, no ROS master).

Renders the small house from the follower driving a loop behind the leader, then runs the
detector on those frames. Prints frames per second, detector milliseconds (median, P95),
the machine and the command.

    /usr/bin/python3 tools/bench_vision.py [--frames N] [--world config/worlds/small_house.yaml]
"""
import argparse
import math
import os
import platform
import statistics
import sys
import time

import numpy as np

from leader_follower import _vision

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def planar(x, y, yaw):
    pose = np.eye(4)
    c, s = math.cos(yaw), math.sin(yaw)
    pose[:2, :2] = [[c, -s], [s, c]]
    pose[0, 3], pose[1, 3] = x, y
    return pose


def scenes(count, start, gap):
    """The leader ahead of the follower on a slow S-curve through the house."""
    mount = _vision.waffle_camera_mount()
    for i in range(count):
        a = 0.6 * math.sin(2 * math.pi * i / count)
        fx, fy = start[0] + 0.3 * math.sin(2 * math.pi * i / count), start[1]
        follower = planar(fx, fy, a)
        leader = planar(fx + gap * math.cos(a), fy + gap * math.sin(a), a + 0.2 * math.sin(i))
        yield [('follower', follower), ('leader', leader)], follower @ mount


def percentile(values, q):
    ordered = sorted(values)
    return ordered[min(len(ordered) - 1, int(round(q / 100.0 * (len(ordered) - 1))))]


def bench_render(renderer, plates, size, frames, start, gap):
    camera = _vision.PinholeCamera.from_hfov(size[0], size[1], 1.3439)
    poses = list(scenes(frames, start, gap))
    images = []
    began = time.perf_counter()
    for robots, camera_in_map in poses:
        images.append(renderer.render(robots, plates, camera_in_map, camera, 'follower'))
    elapsed = time.perf_counter() - began
    return frames / elapsed, images, camera


def bench_detect(images, camera, track_regions):
    detector = _vision.Detector(dictionary=0, fiducial_len=0.15, track_regions=track_regions)
    times, seen = [], 0
    for i, image in enumerate(images):
        began = time.perf_counter()
        found = detector.detect(image, camera, 0.033 * i)
        times.append(1000.0 * (time.perf_counter() - began))
        seen += bool(found)
    return statistics.median(times), percentile(times, 95), seen


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument('--frames', type=int, default=600)
    parser.add_argument('--world', default=os.path.join(ROOT, 'config', 'worlds',
                                                        'small_house.yaml'))
    parser.add_argument('--start', type=float, nargs=2, default=(4.0, 1.0),
                        help='follower start (m, map frame)')
    parser.add_argument('--gap', type=float, default=1.0, help='leader ahead of follower (m)')
    args = parser.parse_args()
    os.sched_setaffinity(0, {min(os.sched_getaffinity(0))})
    renderer = _vision.Renderer.from_world_file(args.world)
    plates = [_vision.MarkerPlate('leader', _vision.upright_plate_offset(-0.04, 0, 0.30, 0.0)),
              _vision.MarkerPlate('leader', _vision.upright_plate_offset(-0.05, 0, 0.30,
                                                                         math.pi))]
    print('command: /usr/bin/python3 ' + ' '.join(sys.argv))
    print('machine: %s, %s, %d cores online (pinned to one), Python %s' % (
        platform.node(), platform.processor() or platform.machine(), os.cpu_count(),
        platform.python_version()))
    for size in ((640, 480), (1280, 960)):
        fps, images, camera = bench_render(renderer, plates, size, args.frames, args.start,
                                           args.gap)
        print('render %dx%d: %.0f frames/s (%d frames)' % (size[0], size[1], fps, args.frames))
        for track in (True, False):
            median, p95, seen = bench_detect(images, camera, track)
            print('  detect %dx%d, %s: median %.2f ms, P95 %.2f ms, marker found in %d/%d' % (
                size[0], size[1], 'region tracking' if track else 'full frame', median, p95,
                seen, len(images)))


if __name__ == '__main__':
    main()

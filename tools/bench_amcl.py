#!/usr/bin/python3
"""Benchmark of the amcl core (no ROS): the cost of one filter update (odometry motion
model, laser model, low-variance resampling, cluster estimate) against the particle count,
on scans of a Waffle driving through the small house (or --world, a name under
config/worlds/) with odometry drift and laser noise at their defaults, max-range returns
checked as config/amcl.yaml's laser_max_range_free does. The particle count is held fixed
(min_particles = max_particles). Times are the CPU time of the calling thread
(time.thread_time), so that a loaded machine lengthens the run, not the figures.

Prints the figures, the machine, the commit and the command. Run after a build:
    source build/ws/devel/setup.bash && /usr/bin/python3 tools/bench_amcl.py
"""
import argparse
import math
import os
import platform
import statistics
import sys
import time

import yaml

from leader_follower import _localization, _world
from leader_follower._core import waffle
from leader_follower.machine_info import commit, cpu_model

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
LASER_IN_BASE = (*waffle.laser_in_base[:2], 0.0)  # base_footprint -> base_scan (x, y, yaw)


def map_and_start(world_file):
    """The world's map YAML path and the leader's start pose (x, y, yaw)."""
    with open(world_file, encoding='utf-8') as stream:
        world = yaml.safe_load(stream)
    path = world['map']
    if not os.path.isabs(path):
        path = os.path.join(os.path.dirname(world_file), path)
    pose = next(r['pose'] for r in world['robots'] if r['name'] == 'leader')
    return path, (float(pose['x']), float(pose['y']), float(pose.get('yaw', 0.0)))


def record_drive(world_file, seconds):
    """Scans and odometry of the leader driving a wall-avoiding path from its start."""
    world = _world.World.from_file(world_file, seed=0)
    samples = []
    while world.time < seconds:
        if world.scan_due('leader'):
            scan = world.scan('leader')
            ranges = list(scan['ranges'])
            ahead = min([r for r in ranges[-30:] + ranges[:30] if r > 0] + [9.0])
            left = min([r for r in ranges[30:120] if r > 0] + [9.0])
            right = min([r for r in ranges[240:330] if r > 0] + [9.0])
            if ahead < 0.7:
                world.set_command('leader', 0.0, 1.2 if left > right else -1.2)
            else:
                world.set_command('leader', waffle.max_linear_speed,
                                  0.3 * math.sin(world.time / 7.0))
            samples.append((scan, world.odometry('leader')))
        world.step(1)
    return samples


def compose(a, b):
    c, s = math.cos(a[2]), math.sin(a[2])
    return (a[0] + c * b[0] - s * b[1], a[1] + s * b[0] + c * b[1], a[2] + b[2])


def time_updates(map_path, leader_start, samples, particles, beams, model):
    start = compose(leader_start, samples[0][1])
    amcl = _localization.Amcl(
        map_path, 0, min_particles=particles, max_particles=particles, laser_max_beams=beams,
        laser_model_type=model, update_min_d=0.0, update_min_a=0.0, resample_interval=1,
        laser_z_hit=0.5, laser_z_rand=0.5, laser_sigma_hit=0.05, laser_max_range_free=True,
        odom_scale_sd_trans=0.01, odom_scale_sd_rot=0.02,
        initial_pose_x=start[0], initial_pose_y=start[1], initial_pose_a=start[2],
        initial_cov_xx=0.01, initial_cov_yy=0.01, initial_cov_aa=0.01)
    times = []
    for scan, odom in samples:
        t0 = time.thread_time()
        amcl.process_scan(scan, odom, LASER_IN_BASE)
        times.append(time.thread_time() - t0)
    return times[1:]  # the first update has no motion


def percentile(values, q):
    ordered = sorted(values)
    return ordered[min(len(ordered) - 1, int(math.ceil(q / 100.0 * len(ordered))) - 1)]


def main():
    parser = argparse.ArgumentParser(description=__doc__.split('\n\n')[0])
    parser.add_argument('--particles', type=int, nargs='+',
                        default=[500, 1000, 2000, 5000, 10000])
    parser.add_argument('--beams', type=int, default=60)
    parser.add_argument('--seconds', type=float, default=60.0,
                        help='sim seconds of driving (5 scans per second)')
    parser.add_argument('--world', default='small_house', help='a name under config/worlds/')
    args = parser.parse_args()
    world_file = os.path.join(REPO, 'config', 'worlds', args.world + '.yaml')
    map_path, leader_start = map_and_start(world_file)
    samples = record_drive(world_file, args.seconds)
    print('command: /usr/bin/python3 tools/bench_amcl.py ' + ' '.join(sys.argv[1:]))
    print('machine: %s, %s, %d CPUs, load average %.1f, Python %s, commit %s' % (
        platform.node(), cpu_model(), os.cpu_count(), os.getloadavg()[0],
        platform.python_version(), commit(REPO)))
    print(f'{len(samples) - 1} updates per row, {args.beams} beams, {args.world}, '
          'max-range returns checked, CPU time of one thread')
    print('%-17s %9s %8s %8s %8s' % ('model', 'particles', 'median', 'p95', 'mean'))
    rows = [('likelihood_field', n) for n in args.particles] + [('beam', 2000)]
    for model, particles in rows:
        times = time_updates(map_path, leader_start, samples, particles, args.beams, model)
        print('%-17s %9d %6.2f ms %5.2f ms %5.2f ms' % (
            model, particles, statistics.median(times) * 1e3, percentile(times, 95) * 1e3,
            statistics.mean(times) * 1e3))


if __name__ == '__main__':
    main()

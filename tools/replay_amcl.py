#!/usr/bin/python3
"""Replays a mission bag's laser scans and odometry through the amcl core (no ROS nodes) and
prints each robot's localization error against the bag's ground truth: the tf the robot's
navigation would use (map -> odom of the last filter update composed with the odometry),
at every scan. A bag records what the robots sensed, so parameters can be compared on the
same drive many times faster than whole missions.

    replay_amcl.py BAG --world WORLD [--robots leader,follower] [--seeds N,N,...]
                   [--series FILE] [name:=value ...]

BAG: a mission's bag (mission.launch record:=true; tools/bench_suite.py record:=true leaves it
in the run's folder). WORLD: the world it ran (a name under config/worlds/ or a world file).
The parameters are config/amcl.yaml's, laser_unknown_is_obstacle the world's
unknown_is_solid, each name:=value overriding one (amcl's names). Each of --seeds (the
filter's seed; a mission's amcl runs with the mission's seed) gives one row per robot, and a
last row the worst P95s over them. --series writes the per-scan errors as CSV (seed, robot,
t, position error m, yaw error deg). Run after a build:
    source build/ws/devel/setup.bash && /usr/bin/python3 tools/replay_amcl.py BAG --world office
"""
import argparse
import bisect
import csv
import math
import os
import platform
import sys

import numpy as np
import rosbag
import yaml

from leader_follower import _localization
from leader_follower._core import waffle
from leader_follower.machine_info import commit, cpu_model

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
LASER_IN_BASE = (*waffle.laser_in_base[:2], 0.0)  # base_footprint -> base_scan (x, y, yaw)
# Node-only keys of config/amcl.yaml (ROS frames and tf, the seed is --seed).
NODE_ONLY = {'transform_tolerance', 'tf_broadcast', 'seed', 'global_frame_id', 'odom_frame_id',
             'base_frame_id'}


def yaw_of(q):
    return math.atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z))


def compose(a, b):
    c, s = math.cos(a[2]), math.sin(a[2])
    return (a[0] + c * b[0] - s * b[1], a[1] + s * b[0] + c * b[1], a[2] + b[2])


def parse_value(text):
    value = yaml.safe_load(text)
    if not isinstance(value, (bool, int, float, str)):
        raise argparse.ArgumentTypeError('%r: expected a number, true/false or a name' % text)
    return value


def parse_args(argv):
    parser = argparse.ArgumentParser(description=__doc__.split('\n\n')[0])
    parser.add_argument('bag')
    parser.add_argument('--world', required=True)
    parser.add_argument('--robots', default='leader,follower')
    parser.add_argument('--seeds', default='0', help='comma-separated filter seeds')
    parser.add_argument('--series', help='CSV file of the per-scan errors')
    parser.add_argument('params', nargs='*', metavar='name:=value')
    args = parser.parse_intermixed_args(argv)
    args.world_file = args.world if args.world.endswith('.yaml') else os.path.join(
        REPO, 'config', 'worlds', args.world + '.yaml')
    overrides = {}
    for item in args.params:
        name, sep, text = item.partition(':=')
        if not sep or not name:
            parser.error('%r: expected name:=value' % item)
        try:
            overrides[name] = parse_value(text)
        except argparse.ArgumentTypeError as error:
            parser.error('%s: %s' % (name, error))
    args.overrides = overrides
    try:
        args.seeds = [int(seed) for seed in args.seeds.split(',') if seed]
    except ValueError:
        parser.error('--seeds %s: expected comma-separated integers' % args.seeds)
    return args


def load_world(world_file):
    """(map YAML path, unknown_is_solid, {robot: (x, y, yaw)}) of a world file."""
    with open(world_file, encoding='utf-8') as stream:
        world = yaml.safe_load(stream)
    map_path = world['map']
    if not os.path.isabs(map_path):
        map_path = os.path.join(os.path.dirname(os.path.abspath(world_file)), map_path)
    starts = {r['name']: (float(r['pose']['x']), float(r['pose']['y']),
                          float(r['pose'].get('yaw', 0.0))) for r in world['robots']}
    return map_path, bool(world.get('unknown_is_solid', True)), starts


def read_bag(path, robots):
    """Per robot: scans [(t, scan dict)], odometry track and ground-truth track, each a list
    of (t, x, y, yaw) sorted by time."""
    data = {r: {'scans': [], 'odom': [], 'truth': []} for r in robots}
    scan_topics = {'/%s/scan' % r: r for r in robots}
    truth_topics = {'/%s/ground_truth' % r: r for r in robots}
    odom_frames = {('%s_tf/odom' % r, '%s_tf/base_footprint' % r): r for r in robots}
    with rosbag.Bag(path) as bag:
        topics = ['/tf', *scan_topics, *truth_topics]
        for topic, msg, _ in bag.read_messages(topics=topics):
            if topic == '/tf':
                for t in msg.transforms:
                    robot = odom_frames.get((t.header.frame_id.lstrip('/'),
                                             t.child_frame_id.lstrip('/')))
                    if robot:
                        tr = t.transform
                        data[robot]['odom'].append((t.header.stamp.to_sec(), tr.translation.x,
                                                    tr.translation.y, yaw_of(tr.rotation)))
            elif topic in scan_topics:
                data[scan_topics[topic]]['scans'].append((msg.header.stamp.to_sec(), {
                    'angle_min': msg.angle_min, 'angle_increment': msg.angle_increment,
                    'range_min': msg.range_min, 'range_max': msg.range_max,
                    'ranges': list(msg.ranges)}))
            else:
                p = msg.pose.pose
                data[truth_topics[topic]]['truth'].append(
                    (msg.header.stamp.to_sec(), p.position.x, p.position.y, yaw_of(p.orientation)))
    for robot in data.values():
        for key in ('scans', 'odom', 'truth'):
            robot[key].sort(key=lambda item: item[0])
    return data


def pose_at(track, times, t, tolerance=1e-3):
    """The track's pose stamped t (within tolerance), or None."""
    i = bisect.bisect_left(times, t - tolerance)
    if i < len(track) and abs(track[i][0] - t) <= tolerance:
        return track[i][1:]
    return None


def amcl_params(world_unknown_is_solid, overrides):
    with open(os.path.join(REPO, 'config', 'amcl.yaml'), encoding='utf-8') as stream:
        params = {k: v for k, v in yaml.safe_load(stream).items() if k not in NODE_ONLY}
    params['laser_unknown_is_obstacle'] = world_unknown_is_solid
    params.update(overrides)
    return params


def replay(robot_data, map_path, start, params, seed):
    """(t, position error m, yaw error deg) per scan with an odometry pose and ground truth."""
    kwargs = dict(params)
    kwargs.setdefault('initial_pose_x', start[0])
    kwargs.setdefault('initial_pose_y', start[1])
    kwargs.setdefault('initial_pose_a', start[2])
    amcl = _localization.Amcl(map_path, seed, **kwargs)
    odom, truth = robot_data['odom'], robot_data['truth']
    odom_times, truth_times = [o[0] for o in odom], [g[0] for g in truth]
    rows = []
    for t, scan in robot_data['scans']:
        pose = pose_at(odom, odom_times, t)
        if pose is None:
            continue
        amcl.process_scan(scan, pose, LASER_IN_BASE)
        if t < truth_times[0] or t > truth_times[-1]:
            continue
        estimate = compose(amcl.map_to_odom(), pose)
        i = min(bisect.bisect_left(truth_times, t), len(truth) - 1)
        gt = truth[i]
        position = math.hypot(estimate[0] - gt[1], estimate[1] - gt[2])
        yaw = abs((estimate[2] - gt[3] + math.pi) % (2.0 * math.pi) - math.pi)
        rows.append((t, position, math.degrees(yaw)))
    return rows


def main(argv=None):
    args = parse_args(sys.argv[1:] if argv is None else argv)
    map_path, unknown_is_solid, starts = load_world(args.world_file)
    params = amcl_params(unknown_is_solid, args.overrides)
    robots = [r for r in args.robots.split(',') if r]
    data = read_bag(args.bag, robots)
    print('command: /usr/bin/python3 tools/replay_amcl.py ' + ' '.join(sys.argv[1:]))
    print('machine: %s, %s, %d CPUs, Python %s, commit %s' % (
        platform.node(), cpu_model(), os.cpu_count(), platform.python_version(), commit(REPO)))
    print('%5s %-9s %6s  %-22s  %-16s' % (
        'seed', 'robot', 'scans', 'position m med/p95/max', 'yaw deg med/p95/max'))
    series = []
    worst = {}
    for seed in args.seeds:
        for robot in robots:
            if not data[robot]['scans'] or not data[robot]['truth']:
                print('%5d %-9s no scans or ground truth in the bag' % (seed, robot))
                continue
            rows = replay(data[robot], map_path, starts[robot], params, seed)
            series += [(seed, robot, *row) for row in rows]
            position = np.array([r[1] for r in rows])
            yaw = np.array([r[2] for r in rows])
            p95 = (np.percentile(position, 95), np.percentile(yaw, 95))
            old = worst.get(robot, (0.0, 0.0))
            worst[robot] = (max(old[0], p95[0]), max(old[1], p95[1]))
            print('%5d %-9s %6d  %.3f / %.3f / %.3f     %.1f / %.1f / %.1f' % (
                seed, robot, len(rows), np.median(position), p95[0], position.max(),
                np.median(yaw), p95[1], yaw.max()))
    for robot, (position, yaw) in worst.items():
        print('worst P95 over seeds, %s: %.3f m, %.1f deg' % (robot, position, yaw))
    if args.series:
        with open(args.series, 'w', newline='', encoding='utf-8') as stream:
            writer = csv.writer(stream)
            writer.writerow(['seed', 'robot', 't', 'position_m', 'yaw_deg'])
            writer.writerows(series)
    return 0


if __name__ == '__main__':
    sys.exit(main())

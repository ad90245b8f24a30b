#!/usr/bin/python3
"""The world suite's trials: every world x N seeded random tours (random_tour), one
mission each (run_trials --runs 1), a table per world and one overall against the targets.

    bench_suite.py [--worlds a,b,...] [--tours N] [--rooms R] [--first-seed S]
                   [--real-time-factor F] [--base-port P] [--out DIR] [--own-tours]
                   [--docs FILE] [name:=value ...]

Tour k of a world is random_tour's with seed S + k; the mission runs with that seed too.
--own-tours adds the world's own tour (config/waypoints/<world>.yaml). --docs writes the
tables, with date, machine, commit and command (LF_BENCH_COMMAND when set, as
tools/bench.sh sets it), into FILE between the suite-bench markers. Exit status 0 when
every target is met in every run, 1 otherwise.
"""
import argparse
import datetime
import json
import os
import platform
import shlex
import subprocess
import sys

from leader_follower import random_tour
from leader_follower.evaluation.summary import write_atomic
from leader_follower.evaluation.trials_suite import TARGETS, format_rows, replace_block, \
    summarise
from leader_follower.machine_info import cpu_model

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
SUITE = ['small_house', 'pillar_arena', 'office', 'narrow_doors', 'open_hall',
         'cluttered_room', 'u_turn_loop', 'bookstore']


def parse_args(argv):
    parser = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    parser.add_argument('--worlds', default=','.join(SUITE))
    parser.add_argument('--tours', type=int, default=2, help='random tours per world')
    parser.add_argument('--rooms', type=int, default=4, help='rooms per random tour')
    parser.add_argument('--first-seed', type=int, default=1)
    parser.add_argument('--real-time-factor', default='max',
                        help="a number, or max (lockstep: as fast as the machine allows)")
    parser.add_argument('--base-port', type=int, default=11611)
    parser.add_argument('--out', default=os.path.join(REPO, 'build', 'bench', 'suite'))
    parser.add_argument('--own-tours', action='store_true', help="also each world's own tour")
    parser.add_argument('--docs', help='markdown file to write the tables into')
    parser.add_argument('launch_args', nargs='*', metavar='name:=value')
    args = parser.parse_intermixed_args(argv)
    args.worlds = [w for w in args.worlds.split(',') if w]
    for world in args.worlds:
        if not os.path.exists(world_file(world)):
            parser.error('--worlds: no world file %s' % world_file(world))
    if args.tours < 0 or args.rooms < 1:
        parser.error('--tours must be >= 0 and --rooms >= 1')
    if not 1024 <= args.base_port <= 65535:
        parser.error('--base-port %d: expected 1024..65535' % args.base_port)
    return args


def world_file(world):
    return os.path.join(REPO, 'config', 'worlds', world + '.yaml')


def run_mission(args, world, tour_file, seed, folder):
    command = [sys.executable, os.path.join(REPO, 'python', 'scripts', 'run_trials'),
               '--runs', '1', '--seed', str(seed), '--base-port', str(args.base_port),
               '--out', folder, 'record:=false', 'world:=' + world, 'waypoints:=' + tour_file,
               'real_time_factor:=%s' % args.real_time_factor, *args.launch_args]
    subprocess.run(command, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    path = os.path.join(folder, 'run_0', 'metrics.json')
    if not os.path.exists(path):
        return None
    with open(path) as stream:
        return json.load(stream)


def tours(args, world):
    """(label, seed, waypoint file, rooms) of a world's trials."""
    folder = os.path.join(args.out, world)
    os.makedirs(folder, exist_ok=True)
    out = []
    if args.own_tours:
        own = os.path.join(REPO, 'config', 'waypoints', world + '.yaml')
        with open(own) as stream:
            rooms = sum(1 for line in stream if line and line[0].isalpha())
        out.append(('own', args.first_seed, own, rooms))
    for k in range(args.tours):
        seed = args.first_seed + k
        path = os.path.join(folder, 'tour_%d.yaml' % seed)
        tour = random_tour.generate(world_file(world), args.rooms, seed)
        random_tour.write_tour(path, tour)
        out.append(('seed %d' % seed, seed, path, len(tour)))
    return out


def commit():
    try:
        head = subprocess.run(['git', '-C', REPO, 'rev-parse', '--short', 'HEAD'],
                              capture_output=True, text=True, check=True).stdout.strip()
        dirty = subprocess.run(['git', '-C', REPO, 'status', '--porcelain', '--', 'python',
                                'config', 'cpp', 'launch', 'maps'],
                               capture_output=True, text=True).stdout.strip()
    except (OSError, subprocess.CalledProcessError):
        return 'unknown'
    return head + (' (with local changes)' if dirty else '')


def main(argv=None):
    args = parse_args(sys.argv[1:] if argv is None else argv)
    command = os.environ.get('LF_BENCH_COMMAND') or shlex.join(
        ['tools/bench_suite.py'] + (sys.argv[1:] if argv is None else list(argv)))
    per_world, everything, lines = {}, [], []
    started_at = commit()   # the code the runs start with; the tree may move on meanwhile
    for world in args.worlds:
        runs = []
        for label, seed, path, rooms in tours(args, world):
            folder = os.path.join(args.out, world, label.replace(' ', '_'))
            metrics = run_mission(args, world, path, seed, folder)
            runs.append((rooms, metrics))
            row = summarise([(rooms, metrics)])
            line = '%s %s: %s' % (world, label, format_rows({'run': row}).splitlines()[-1])
            lines.append(line)
            print('[bench_suite] ' + line, flush=True)
        per_world[world] = summarise(runs)
        everything += runs
    per_world['overall'] = summarise(everything)
    stamp = datetime.datetime.now(datetime.timezone.utc).strftime('%Y-%m-%d %H:%M UTC')
    load = ', '.join('%.1f' % v for v in os.getloadavg())
    ended_at = commit()
    code = started_at if ended_at == started_at else \
        '%s at the start (%s at the end)' % (started_at, ended_at)
    header = ('%s; %s, %d cores (load %s at the end), Python %s; commit %s; camera 640 x 480 '
              'at 30 Hz; real-time factor %s; %d random tours of %d rooms per world%s; '
              'mission.launch arguments: %s.'
              % (stamp, cpu_model(), os.cpu_count(), load, platform.python_version(), code,
                 args.real_time_factor, args.tours, args.rooms,
                 " plus the world's own tour" if args.own_tours else '',
                 ' '.join(args.launch_args) or 'the defaults'))
    targets = ('Targets: every room; 0 collisions; P95 distance while the leader moves <= %.1f m '
               'in every run; tracked >= %d %% overall and >= %d %% in every run; final '
               'distance <= %.1f m; localization error P95 <= %.2f m and <= %.0f deg for every '
               'robot. (x): missed.'
               % (TARGETS['p95'], 100 * TARGETS['tracked_overall'],
                  100 * TARGETS['tracked_run'], TARGETS['final'], TARGETS['localization_m'],
                  TARGETS['localization_deg']))
    text = '\n\n'.join(['    ' + command, header, format_rows(per_world), targets,
                        'Runs:\n\n' + '\n'.join('    ' + line for line in lines)])
    print(text, flush=True)
    write_atomic(os.path.join(args.out, 'suite.md'), text + '\n')
    if args.docs:
        with open(args.docs, encoding='utf-8') as stream:
            doc = stream.read()
        write_atomic(args.docs, replace_block(doc, text))
    return 0 if all(all(r['met'].values()) for r in per_world.values()) else 1


if __name__ == '__main__':
    sys.exit(main())

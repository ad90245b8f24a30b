"""run_trials: seeded runs of the mission launch as tasks on a Dask cluster, each with its
own ROS master on a free port of the worker that runs it, summarised in one table (mean /
min / max of every metric), or one table per combination of a sweep and their ranking.

    run_trials [--runs N] [--seed S] [--sweep SWEEP.yaml]
               [--parallel P | --scheduler tcp://HOST:PORT] [--out DIR] [--worker-out DIR]
               [--timeout S] [--retries R] [--base-port PORT] [--package PKG]
               [--launch FILE] [name:=value ...]

Run i starts `roslaunch -p PORT PKG FILE seed:=S+i output_dir:=FOLDER name:=value` on a
worker (PKG FILE: leader_follower mission.launch by default; a FILE with a / is a path),
PORT the first port from --base-port that is free there, FOLDER run_i in --worker-out
(default: --out) on that worker, with ROS_MASTER_URI=http://ROS_IP:PORT (the worker's
ROS_IP, else 127.0.0.1) and ROS_HOME=FOLDER/ros_home; its metrics.json comes back with the
task. Writes trials.json and trials.txt (per combination of a sweep, plus sweep.txt and
sweep.json). Exit status 0 when every run succeeded (evaluator exit status 0), 1
otherwise, 2 on bad arguments, 130 when interrupted (the table has the runs that ended).
"""
import argparse
import os
import shlex
import socket
import sys
import time
import xml.etree.ElementTree as ElementTree

import yaml

from leader_follower.evaluation import sweep, sweep_rank
from leader_follower.evaluation.summary import write_atomic, write_json
from leader_follower.evaluation.trials import aggregate, format_aggregate, is_success
from leader_follower.evaluation.trials_progress import Progress
from leader_follower.evaluation.trials_task import RunSpec
from leader_follower.machine_info import cpu_model

WORLD_ARG, TOUR_ARG = 'world', 'waypoints'
WORKER_WAIT = 60.0   # s for the first worker of --scheduler


def parse_args(argv):
    parser = argparse.ArgumentParser(prog='run_trials', description=__doc__.split('\n')[0])
    parser.add_argument('--runs', type=int, help='runs (default 3; not with --sweep)')
    parser.add_argument('--seed', type=int, help='seed of the first run (default 1)')
    parser.add_argument('--sweep', help='sweep file: worlds x tours x seeds x parameters')
    parser.add_argument('--parallel', type=int,
                        help='workers of a local Dask cluster (default 1)')
    parser.add_argument('--scheduler', help='address of a Dask scheduler, tcp://HOST:PORT')
    parser.add_argument('--out', default='trials', help='output folder (default ./trials)')
    parser.add_argument('--worker-out', help='folder of the runs on the workers '
                        '(default: the absolute path of --out)')
    parser.add_argument('--timeout', type=float, default=1800.0, help='wall s per run')
    parser.add_argument('--retries', type=int, default=1,
                        help='retries of a run that crashed, timed out or lost its worker')
    parser.add_argument('--base-port', type=int, default=11611,
                        help='first port tried for the ROS master of a run')
    parser.add_argument('--package', default='leader_follower', help='package of --launch')
    parser.add_argument('--launch', default='mission.launch',
                        help='launch file of --package, or a path to one (has a /)')
    parser.add_argument('--seed-arg', default='seed', help='launch argument for the seed')
    parser.add_argument('--output-arg', default='output_dir',
                        help='launch argument for the run folder')
    parser.add_argument('launch_args', nargs='*', metavar='name:=value')
    args = parser.parse_intermixed_args(argv)
    args.launch_args = list({a.split(':=', 1)[0]: a for a in args.launch_args}.values())
    if args.sweep and (args.runs is not None or args.seed is not None):
        parser.error('--runs and --seed: a sweep takes its seeds from the sweep file')
    if args.sweep and not os.path.isfile(args.sweep):
        parser.error(f'--sweep {args.sweep}: no such file')
    args.runs = 3 if args.runs is None else args.runs
    args.seed = 1 if args.seed is None else args.seed
    if args.scheduler and args.parallel is not None:
        parser.error('--parallel and --scheduler: the scheduler\'s workers run the runs')
    args.parallel = 1 if args.parallel is None else args.parallel
    if args.runs < 1 or args.parallel < 1 or args.retries < 0:
        parser.error(f'--runs {args.runs} and --parallel {args.parallel} must be >= 1, '
                     f'--retries {args.retries} >= 0')
    if args.timeout <= 0:
        parser.error(f'--timeout {args.timeout:g}: expected a number of seconds > 0')
    if not 1024 <= args.base_port <= 65535:
        parser.error(f'--base-port {args.base_port}: expected 1024..65535')
    if args.scheduler and not args.scheduler.startswith(('tcp://', 'tls://')):
        parser.error(f'--scheduler {args.scheduler}: expected tcp://HOST:PORT')
    if '/' in args.launch and not os.path.isfile(args.launch):
        parser.error(f'--launch {args.launch}: no such file')
    bad = [a for a in args.launch_args if ':=' not in a]
    if bad:
        parser.error(f'launch arguments must be name:=value, got {bad[0]!r}')
    return args


def launch_path(args):
    if '/' in args.launch:
        return args.launch
    import roslaunch.core
    import roslaunch.rlutil
    try:
        return roslaunch.rlutil.resolve_launch_arguments([args.package, args.launch])[0]
    except roslaunch.core.RLException as error:
        raise sweep.SweepError(f'--launch {args.launch}: {error}') from None


def declared_args(path):
    return {arg.get('name') for arg in ElementTree.parse(path).getroot().findall('arg')}


def package_path(args):
    import rospkg
    try:
        return rospkg.RosPack().get_path(args.package)
    except rospkg.ResourceNotFound:
        raise sweep.SweepError(f'--package {args.package}: no such package') from None


def _spec(args, index, seed, combination='', launch_args=(), tour=None):
    where = (args.launch,) if '/' in args.launch else (args.package, args.launch)
    label = f'{combination}/run_{index}' if combination else f'run_{index}'
    return RunSpec(index=index, seed=seed, combination=combination, where=where,
                   out=os.path.abspath(args.worker_out or args.out),
                   launch_args=tuple(launch_args) + tuple(args.launch_args),
                   seed_arg=args.seed_arg, output_arg=args.output_arg, tour=tour,
                   tour_arg=TOUR_ARG, timeout=args.timeout, base_port=args.base_port,
                   label=label)


def plan(args):
    """[(combination or None, [RunSpec])]; raises SweepError on a bad sweep file."""
    if not args.sweep:
        return [(None, [_spec(args, i, args.seed + i) for i in range(args.runs)])]
    worlds = os.path.join(package_path(args), 'config', 'worlds')
    reserved = {args.seed_arg, args.output_arg, WORLD_ARG, TOUR_ARG}
    combinations, seeds = sweep.load(
        args.sweep, declared_args(launch_path(args)), reserved,
        lambda world: os.path.isfile(os.path.join(worlds, f'{world}.yaml')))
    given = {a.split(':=', 1)[0] for a in args.launch_args}
    clash = given & {a.split(':=', 1)[0] for a in combinations[0].launch_args}
    if clash:
        raise sweep.SweepError(f'{args.sweep}: {sorted(clash)[0]}: set by the sweep and on '
                               'the command line')
    groups = []
    for combination in combinations:
        tour = None
        if combination.random_tour is not None:
            tour = sweep.generate_tour(os.path.join(worlds, f'{combination.world}.yaml'),
                                       combination.random_tour, combination.name)
            write_atomic(os.path.join(args.out, combination.name, 'tour.yaml'),
                         yaml.safe_dump(tour, sort_keys=False))
        groups.append((combination, [
            _spec(args, i, seed, combination.name, combination.launch_args, tour)
            for i, seed in enumerate(seeds)]))
    return groups


def machine():
    load = ', '.join(f'{v:.2f}' for v in os.getloadavg())
    return f'{cpu_model()}, {os.cpu_count()} cores, load {load}, {socket.gethostname()}'


def write_group(args, combination, results, command, cluster, wall, interrupted):
    """Writes trials.json / trials.txt of one combination; returns (text, table)."""
    folder = os.path.join(args.out, combination.name if combination else '')
    ended = [r for r in results if r['outcome'] != 'cancelled']
    for result in ended:
        local = os.path.join(folder, os.path.basename(result.get('folder') or ''),
                             'metrics.json')
        if result.get('folder') and result['metrics'] and not os.path.exists(local):
            write_json(local, result['metrics'])
    outcomes, table = aggregate([r['metrics'] for r in ended])
    lines = [f'command: {command}', f'machine: {machine()}', f'cluster: {cluster}',
             f'total wall time: {wall:.1f} s']
    if combination:
        lines.insert(1, f'combination: {combination.name}')
    if interrupted:
        lines.append(f'interrupted: {len(ended)} of {len(results)} runs ended')
    text = '\n'.join(lines + ['', format_aggregate(outcomes, table, len(ended))])
    write_json(os.path.join(folder, 'trials.json'), {
        'command': command, 'machine': machine(), 'cluster': cluster,
        'combination': combination.name if combination else None,
        'parameters': combination.parameters if combination else None,
        'interrupted': interrupted,
        'runs': [{k: v for k, v in r.items() if k != 'metrics'} for r in results],
        'outcomes': outcomes,
        'aggregate': {name: dict(zip(('mean', 'min', 'max', 'count'), row))
                      for name, row in table.items()}})
    write_atomic(os.path.join(folder, 'trials.txt'), text + '\n')
    return text, table


def describe_cluster(client):
    workers = client.scheduler_info().get('workers', {}).values()
    names = ', '.join(sorted(f"{w.get('host')}/{w.get('name')}" for w in workers))
    return f'Dask scheduler {client.scheduler.address}, {len(workers)} workers ({names})'


def workers_used(scheduler, results):
    names = sorted({f"{r['host']}/{r['worker']}" for r in results if r.get('host')})
    return f"Dask scheduler {scheduler}, runs on {len(names)} workers ({', '.join(names)})"


def main(argv=None):
    argv = sys.argv[1:] if argv is None else list(argv)
    args = parse_args(argv)
    command = shlex.join(['run_trials'] + argv)
    try:
        groups = plan(args)
    except (sweep.SweepError, OSError, ElementTree.ParseError) as error:
        print(f'run_trials: {error}', file=sys.stderr)
        return 2
    from leader_follower.evaluation import trials_cluster
    specs = [spec for _, group in groups for spec in group]
    try:
        client, local = trials_cluster.open_cluster(args.scheduler, args.parallel)
    except (OSError, TimeoutError) as error:
        print(f'run_trials: --scheduler {args.scheduler}: {error}', file=sys.stderr)
        return 2
    try:
        try:
            client.wait_for_workers(1, timeout=WORKER_WAIT)
        except TimeoutError:
            print(f'run_trials: --scheduler {args.scheduler}: no worker within '
                  f'{WORKER_WAIT:g} s', file=sys.stderr)
            return 2
        scheduler = client.scheduler.address
        cluster = describe_cluster(client)
        print(f'[run_trials] {len(specs)} runs in {len(groups)} combination(s) on {cluster}, '
              f'into {os.path.abspath(args.out)}', flush=True)
        for line in trials_cluster.dashboard_lines(client):
            print(line, flush=True)
        began = time.monotonic()
        progress = Progress(len(specs))
        runs, interrupted = trials_cluster.TrialsOnCluster(
            client, specs, args.retries, progress).run()
        progress.close()
    finally:
        client.close()
        if local is not None:
            local.close()
    wall = time.monotonic() - began
    cluster = workers_used(scheduler, [run.result for run in runs])
    results = iter(run.result for run in runs)
    rows, texts = [], []
    for combination, group in groups:
        mine = sorted((next(results) for _ in group), key=lambda r: r['run'])
        text, table = write_group(args, combination, mine, command, cluster, wall,
                                  interrupted)
        texts.append(text)
        rows.append({'name': combination.name if combination else 'trials', 'runs': len(mine),
                     'succeeded': sum(is_success(r['metrics']) for r in mine),
                     'targets': sweep_rank.targets_met(table)})
    if args.sweep:
        summary = sweep_rank.format_summary(rows)
        write_atomic(os.path.join(args.out, 'sweep.txt'),
                     f'command: {command}\nmachine: {machine()}\ncluster: {cluster}\n'
                     f'total wall time: {wall:.1f} s\n\n{summary}\n')
        write_json(os.path.join(args.out, 'sweep.json'), {
            'command': command, 'machine': machine(), 'cluster': cluster,
            'ranking': [{'name': r['name'], 'runs': r['runs'], 'succeeded': r['succeeded'],
                         'targets': {k: {'value': v, 'met': m}
                                     for k, (v, m) in r['targets'].items()}}
                        for r in sweep_rank.rank(rows)]})
        texts.append(summary)
    print('\n\n'.join(texts), flush=True)
    if interrupted:
        return 130
    return 0 if all(row['succeeded'] == row['runs'] for row in rows) else 1

"""run_trials: N seeded runs of the mission launch, optionally in parallel, each with its
own master on its own port, summarised in one table (mean / min / max of every metric).

    run_trials [--runs N] [--parallel P] [--seed S] [--out DIR] [--timeout S]
               [--base-port PORT] [--package PKG] [--launch FILE] [name:=value ...]

Run i starts `roslaunch -p PORT+i PKG FILE seed:=S+i output_dir:=DIR/run_i name:=value`
(PKG FILE: leader_follower mission.launch by default; a FILE with a / is a path)
with ROS_MASTER_URI=http://127.0.0.1:PORT+i and ROS_HOME=DIR/run_i/ros_home, and is read
back from DIR/run_i/metrics.json (the evaluator's). Writes DIR/trials.json and
DIR/trials.txt. Exit status 0 when every run succeeded, 1 otherwise, 2 on bad arguments.
"""
import argparse
import concurrent.futures
import json
import os
import platform
import shlex
import signal
import socket
import subprocess
import sys
import time

from leader_follower.evaluation.summary import write_atomic, write_json
from leader_follower.evaluation.trials import aggregate, format_aggregate


def parse_args(argv):
    parser = argparse.ArgumentParser(prog='run_trials', description=__doc__.split('\n')[0])
    parser.add_argument('--runs', type=int, default=3)
    parser.add_argument('--parallel', type=int, default=1, help='runs at the same time')
    parser.add_argument('--seed', type=int, default=1, help='seed of the first run')
    parser.add_argument('--out', default='trials', help='output folder (default ./trials)')
    parser.add_argument('--timeout', type=float, default=1800.0, help='wall s per run')
    parser.add_argument('--base-port', type=int, default=11611)
    parser.add_argument('--package', default='leader_follower', help='package of --launch')
    parser.add_argument('--launch', default='mission.launch',
                        help='launch file of --package, or a path to one (has a /)')
    parser.add_argument('--seed-arg', default='seed', help='launch argument for the seed')
    parser.add_argument('--output-arg', default='output_dir',
                        help='launch argument for the run folder')
    parser.add_argument('launch_args', nargs='*', metavar='name:=value')
    args = parser.parse_intermixed_args(argv)
    args.launch_args = list({a.split(':=', 1)[0]: a for a in args.launch_args}.values())
    if args.runs < 1 or args.parallel < 1:
        parser.error(f'--runs {args.runs} and --parallel {args.parallel} must be >= 1')
    if not 1024 <= args.base_port <= 65535 - args.runs:
        parser.error(f'--base-port {args.base_port}: expected 1024..{65535 - args.runs}')
    if '/' in args.launch and not os.path.isfile(args.launch):
        parser.error(f'--launch {args.launch}: no such file')
    bad = [a for a in args.launch_args if ':=' not in a]
    if bad:
        parser.error(f'launch arguments must be name:=value, got {bad[0]!r}')
    return args


def port_free(port):
    with socket.socket() as probe:
        probe.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)
        try:
            probe.bind(('127.0.0.1', port))
        except OSError:
            return False
    return True


def _stop(process, grace=20.0):
    """SIGINT to the run's process group (roslaunch and its nodes), then SIGKILL."""
    for sig, wait in ((signal.SIGINT, grace), (signal.SIGKILL, 5.0)):
        try:
            os.killpg(process.pid, sig)
        except ProcessLookupError:
            return
        try:
            process.wait(wait)
            return
        except subprocess.TimeoutExpired:
            continue


def run_one(index, port, args):
    folder = os.path.abspath(os.path.join(args.out, f'run_{index}'))
    os.makedirs(os.path.join(folder, 'ros_home'), exist_ok=True)
    metrics_path = os.path.join(folder, 'metrics.json')
    if os.path.exists(metrics_path):
        os.unlink(metrics_path)
    env = dict(os.environ, ROS_MASTER_URI=f'http://127.0.0.1:{port}', ROS_IP='127.0.0.1',
               ROS_HOSTNAME='127.0.0.1', ROS_HOME=os.path.join(folder, 'ros_home'))
    env.pop('ROS_NAMESPACE', None)
    where = [args.launch] if '/' in args.launch else [args.package, args.launch]
    command = ['roslaunch', '-p', str(port), *where,
               f'{args.seed_arg}:={args.seed + index}', f'{args.output_arg}:={folder}',
               *args.launch_args]
    began = time.monotonic()
    with open(os.path.join(folder, 'launch.log'), 'w') as log:
        log.write(shlex.join(command) + '\n')
        log.flush()
        process = subprocess.Popen(command, env=env, stdout=log, stderr=subprocess.STDOUT,
                                   stdin=subprocess.DEVNULL, start_new_session=True)
        try:
            process.wait(args.timeout)
            timed_out = False
        except subprocess.TimeoutExpired:
            timed_out = True
            _stop(process)
    wall = time.monotonic() - began
    metrics = None
    if os.path.exists(metrics_path):
        with open(metrics_path) as stream:
            metrics = json.load(stream)
    result = {'run': index, 'seed': args.seed + index, 'port': port, 'folder': folder,
              'wall_time_total': wall, 'launch_exit': process.returncode,
              'timed_out': timed_out, 'outcome': (metrics or {}).get('outcome', 'error')}
    return result, metrics


def machine():
    cpu = platform.processor() or platform.machine()
    try:
        with open('/proc/cpuinfo') as stream:
            cpu = next(line.split(':', 1)[1].strip() for line in stream
                       if line.startswith('model name'))
    except (OSError, StopIteration):
        pass
    load = ', '.join(f'{v:.2f}' for v in os.getloadavg())
    return f'{cpu}, {os.cpu_count()} cores, load {load}, {platform.platform()}'


def choose_ports(args):
    ports, port = [], args.base_port
    while len(ports) < args.runs and port < 65535:
        if port_free(port):
            ports.append(port)
        port += 1
    return ports


def main(argv=None):
    args = parse_args(sys.argv[1:] if argv is None else argv)
    ports = choose_ports(args)
    if len(ports) < args.runs:
        print(f'run_trials: not enough free ports from {args.base_port}', file=sys.stderr)
        return 2
    os.makedirs(args.out, exist_ok=True)
    command = shlex.join(['run_trials'] + (sys.argv[1:] if argv is None else list(argv)))
    print(f'[run_trials] {args.runs} runs, {args.parallel} at a time, ports {ports[0]}..'
          f'{ports[-1]}, into {os.path.abspath(args.out)}', flush=True)
    began = time.monotonic()
    with concurrent.futures.ThreadPoolExecutor(args.parallel) as pool:
        futures = [pool.submit(run_one, i, ports[i], args) for i in range(args.runs)]
        results = []
        for future in concurrent.futures.as_completed(futures):
            result, metrics = future.result()
            results.append((result, metrics))
            rtf = (metrics or {}).get('real_time_factor')
            print(f"[run_trials] run {result['run']} (seed {result['seed']}): "
                  f"{result['outcome']}, {result['wall_time_total']:.1f} s wall"
                  + (f', real-time factor {rtf:.2f}' if rtf else '')
                  + f", log {os.path.join(result['folder'], 'launch.log')}", flush=True)
    results.sort(key=lambda pair: pair[0]['run'])
    outcomes, table = aggregate([metrics for _, metrics in results])
    text = '\n'.join([f'command: {command}', f'machine: {machine()}',
                      f'total wall time: {time.monotonic() - began:.1f} s', '',
                      format_aggregate(outcomes, table, args.runs)])
    write_json(os.path.join(args.out, 'trials.json'),
               {'command': command, 'machine': machine(), 'runs': [r for r, _ in results],
                'outcomes': outcomes,
                'aggregate': {name: dict(zip(('mean', 'min', 'max', 'count'), row))
                              for name, row in table.items()}})
    write_atomic(os.path.join(args.out, 'trials.txt'), text + '\n')
    print(text, flush=True)
    return 0 if outcomes.get('succeeded', 0) == args.runs else 1

"""One run of the mission launch as a Dask task, on whichever worker it lands: its own ROS
master on a free port of that worker, its own folder and ROS_HOME there; returns what
happened and the run's metrics.json. The launch runs under run_guard, so it stops with the
task (timeout, stop request) and with the worker process (killed, lost)."""
import contextlib
import dataclasses
import fcntl
import json
import os
import shlex
import socket
import subprocess
import sys
import tempfile
import time

import yaml

from leader_follower.evaluation.summary import write_atomic, write_json

PORT_LOCKS = os.path.join(tempfile.gettempdir(), 'leader_follower-ros-ports')
PORT_SPAN = 1000      # ports tried from base_port on
POLL = 2.0            # s between checks of the timeout and the stop request
GRACE = 20.0          # s from SIGINT to SIGKILL when a run is stopped


@dataclasses.dataclass
class RunSpec:
    index: int                   # run number within its combination
    seed: int
    out: str                     # folder on the worker that holds the combinations
    combination: str = ''        # sub-folder of `out` ('' for plain trials)
    where: tuple = ('leader_follower', 'mission.launch')  # roslaunch PKG FILE, or (PATH,)
    launch_args: tuple = ()      # name:=value
    seed_arg: str = 'seed'
    output_arg: str = 'output_dir'
    tour: dict = None            # waypoints to write into the run folder, or None
    tour_arg: str = 'waypoints'
    timeout: float = 1800.0      # wall s
    base_port: int = 11611
    call_id: str = ''            # one per run_trials call: events topic, stop event
    label: str = ''              # combination/run_i, for messages


def port_free(port, host):
    with socket.socket() as probe:
        probe.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)
        try:
            probe.bind((host, port))
        except OSError:
            return False
    return True


@contextlib.contextmanager
def reserved_port(base_port, host):
    """(port, lock file descriptor): a port that is free on this machine and locked against
    the other runs here, for as long as a process holds the descriptor."""
    os.makedirs(PORT_LOCKS, exist_ok=True)
    for port in range(base_port, min(base_port + PORT_SPAN, 65536)):
        with open(os.path.join(PORT_LOCKS, f'{port}.lock'), 'a') as lock:
            try:
                fcntl.flock(lock, fcntl.LOCK_EX | fcntl.LOCK_NB)
            except OSError:
                continue
            if port_free(port, host):
                yield port, lock.fileno()
                return
    raise RuntimeError(f'no free port in {base_port}..{base_port + PORT_SPAN - 1}')


def claim_folder(spec, key):
    """run_i, or run_i_2, run_i_3... when an earlier attempt of this run_trials call has run_i."""
    base = os.path.join(spec.out, spec.combination, f'run_{spec.index}')
    for number in range(1, 100):
        folder = base if number == 1 else f'{base}_{number}'
        marker = os.path.join(folder, 'attempt.json')
        try:
            with open(marker) as stream:
                if json.load(stream).get('call_id') == spec.call_id:
                    continue
        except (OSError, ValueError):
            pass
        os.makedirs(os.path.join(folder, 'ros_home'), exist_ok=True)
        for stale in ('metrics.json', 'summary.txt'):
            with contextlib.suppress(FileNotFoundError):
                os.unlink(os.path.join(folder, stale))
        write_json(marker, {'call_id': spec.call_id, 'key': key})
        return folder
    raise RuntimeError(f'{base}: 99 attempts in one run_trials call')


def _worker():
    """(worker name, address, host name, worker), or local names outside a Dask worker."""
    try:
        from distributed import get_worker
        worker = get_worker()
        return str(worker.name), worker.address, socket.gethostname(), worker
    except (ImportError, ValueError):
        return 'local', '', socket.gethostname(), None


def _stop_requested(spec, worker):
    if worker is None or not spec.call_id:
        return False
    from distributed import Event
    try:
        return Event(f'{spec.call_id}-stop').is_set()
    except Exception:  # noqa: B902 - a scheduler that is gone cannot ask for more runs
        return True


def _command(spec, port, folder):
    args = [f'{spec.seed_arg}:={spec.seed}', f'{spec.output_arg}:={folder}',
            *spec.launch_args]
    if spec.tour is not None:
        tour = os.path.join(folder, 'tour.yaml')
        write_atomic(tour, yaml.safe_dump(spec.tour, sort_keys=False))
        args.append(f'{spec.tour_arg}:={tour}')
    return ['roslaunch', '-p', str(port), *spec.where, *args]


def run_task(spec, key=''):
    """Runs `spec` here; returns the result dict (with 'metrics': the run's metrics.json or
    None, and 'reason': None, or why the run has no outcome of its own)."""
    name, address, host, worker = _worker()
    ros_ip = os.environ.get('ROS_IP', '127.0.0.1')
    if worker is not None and spec.call_id:
        worker.log_event(spec.call_id, {'event': 'start', 'key': key, 'name': name,
                                        'address': address, 'host': host,
                                        'label': spec.label, 'time': time.time()})
    if _stop_requested(spec, worker):
        return {'run': spec.index, 'seed': spec.seed, 'combination': spec.combination,
                'worker': name, 'worker_address': address, 'host': host,
                'reason': 'stopped: run_trials was interrupted', 'outcome': 'cancelled',
                'metrics': None}
    folder = claim_folder(spec, key)
    with reserved_port(spec.base_port, ros_ip) as (port, lock):
        env = dict(os.environ, ROS_MASTER_URI=f'http://{ros_ip}:{port}', ROS_IP=ros_ip,
                   ROS_HOSTNAME=ros_ip, ROS_HOME=os.path.join(folder, 'ros_home'))
        env.pop('ROS_NAMESPACE', None)
        command = _command(spec, port, folder)
        began = time.monotonic()
        status, ended_by = _launch(spec, command, env, folder, worker, lock)
    wall = time.monotonic() - began
    metrics = None
    with contextlib.suppress(OSError, ValueError):
        with open(os.path.join(folder, 'metrics.json')) as stream:
            metrics = json.load(stream)
    reason = {'timeout': f'timed out after {spec.timeout:g} s wall',
              'stop': 'stopped: run_trials was interrupted'}.get(ended_by)
    if reason is None and metrics is None:
        reason = f'launch exited with status {status} without metrics.json'
    return {'run': spec.index, 'seed': spec.seed, 'combination': spec.combination,
            'worker': name, 'worker_address': address, 'host': host, 'port': port,
            'folder': folder, 'log': os.path.join(folder, 'launch.log'),
            'wall_time_total': wall, 'launch_exit': status,
            'timed_out': ended_by == 'timeout', 'reason': reason,
            'outcome': (metrics or {}).get('outcome', 'error'), 'metrics': metrics}


def _launch(spec, command, env, folder, worker, lock):
    """Runs the launch under run_guard; returns (exit status, None | 'timeout' | 'stop').
    The guard holds the port's lock too, so that a launch outliving a lost worker keeps
    its port from the next run of this machine until it has stopped."""
    guard = [sys.executable, '-m', 'leader_follower.evaluation.run_guard', str(GRACE)]
    with open(os.path.join(folder, 'launch.log'), 'w') as log:
        log.write(shlex.join(command) + '\n')
        log.flush()
        process = subprocess.Popen(guard + command, env=env, stdout=log,
                                   stderr=subprocess.STDOUT, stdin=subprocess.PIPE,
                                   pass_fds=(lock,))
        deadline = time.monotonic() + spec.timeout
        ended_by = None
        while True:
            try:
                process.wait(max(0.0, min(POLL, deadline - time.monotonic())))
                break
            except subprocess.TimeoutExpired:
                pass
            if time.monotonic() >= deadline:
                ended_by = 'timeout'
            elif _stop_requested(spec, worker):
                ended_by = 'stop'
            if ended_by:
                process.stdin.close()
                process.wait()
                break
        if process.stdin and not process.stdin.closed:
            process.stdin.close()
    return process.returncode, ended_by

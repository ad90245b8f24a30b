#!/usr/bin/python3
"""Where the wall time of one whole mission goes: the CPU seconds of every process of the
launch (each node, nodelet manager and the master), the world simulator's own split
(physics, sensor data, waiting for lockstep participants) and the real-time factor.

Run (workspace sourced): /usr/bin/python3 tools/profile_mission.py [--port 11650]
    [--timeout 900] [name:=value ...]       (mission.launch arguments; default
                                             real_time_factor:=max record:=false)
Prints the machine, load, commit and command, then one table.
"""
import argparse
import json
import os
import re
import shlex
import signal
import subprocess
import sys
import tempfile
import time

from leader_follower.machine_info import commit, cpu_model

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
TICKS = os.sysconf('SC_CLK_TCK')
REPORT = re.compile(r'physics ([\d.]+), sensor data ([\d.]+) .*waiting ([\d.]+) in (\d+) '
                    r'waits; (\d+) timeouts')


def children(root):
    """Every process below root (by parent pid)."""
    parents = {}
    for entry in os.listdir('/proc'):
        if entry.isdigit():
            try:
                with open(f'/proc/{entry}/stat') as stream:
                    fields = stream.read().rsplit(')', 1)[1].split()
                parents[int(entry)] = int(fields[1])
            except (OSError, IndexError):
                continue
    found, frontier = set(), {root}
    while frontier:
        frontier = {pid for pid, parent in parents.items() if parent in frontier} - found
        found |= frontier
    return found


def sample(pid):
    """(name, CPU seconds) of a process, or None when it is gone."""
    try:
        with open(f'/proc/{pid}/stat') as stream:
            fields = stream.read().rsplit(')', 1)[1].split()
        with open(f'/proc/{pid}/cmdline') as stream:
            argv = stream.read().split('\0')
    except OSError:
        return None
    if not argv[0]:
        return None  # exiting: no command line any more
    name = next((a.split(':=', 1)[1] for a in argv if a.startswith('__name:=')), None)
    if name is None:
        name = os.path.basename(argv[1] if len(argv) > 1 and 'python' in argv[0] else argv[0])
    return name, (int(fields[11]) + int(fields[12])) / TICKS


def main():
    parser = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    parser.add_argument('--port', type=int, default=11650)
    parser.add_argument('--timeout', type=float, default=900.0, help='wall s')
    parser.add_argument('launch_args', nargs='*', metavar='name:=value')
    args = parser.parse_args()
    out = tempfile.mkdtemp(prefix='profile_mission_')
    command = ['roslaunch', '-p', str(args.port), 'leader_follower', 'mission.launch',
               f'output_dir:={out}', 'real_time_factor:=max', 'record:=false',
               *args.launch_args]
    env = dict(os.environ, ROS_MASTER_URI=f'http://127.0.0.1:{args.port}', ROS_IP='127.0.0.1',
               ROS_HOSTNAME='127.0.0.1', ROS_HOME=os.path.join(out, 'ros_home'))
    log_path = os.path.join(out, 'launch.log')
    cpu = {}
    began = time.monotonic()
    with open(log_path, 'w') as log:
        process = subprocess.Popen(command, env=env, stdout=log, stderr=subprocess.STDOUT,
                                   stdin=subprocess.DEVNULL, start_new_session=True)
        while process.poll() is None and time.monotonic() - began < args.timeout:
            for pid in children(process.pid):
                seen = sample(pid)
                if seen:
                    cpu[pid] = seen
            time.sleep(0.5)
        if process.poll() is None:
            os.killpg(process.pid, signal.SIGINT)
            process.wait(30)
    wall = time.monotonic() - began
    try:
        with open(os.path.join(out, 'metrics.json')) as stream:
            metrics = json.load(stream)
    except (OSError, ValueError):
        print(f'profile_mission: the mission wrote no metrics; see {log_path}', file=sys.stderr)
        return 1
    with open(log_path) as stream:
        report = REPORT.search(stream.read())
    sim = metrics['sim_time']['duration']
    print(f'profile_mission: {cpu_model()}, {os.cpu_count()} cores, load '
          + ', '.join(f'{v:.2f}' for v in os.getloadavg()) + f', commit {commit(REPO)}')
    print('command: ' + shlex.join([sys.executable] + sys.argv))
    print(f"mission: {metrics['outcome']}, {sim:.1f} s of sim time in {wall:.1f} s of wall time "
          f"(launch included); evaluator's real-time factor {metrics['real_time_factor']:.2f}")
    per_name = {}
    for name, seconds in cpu.values():
        per_name[name] = per_name.get(name, 0.0) + seconds
    total = sum(per_name.values())
    print(f"\n{'process':<24} {'CPU s':>7} {'ms per sim s':>13} {'share':>6}")
    for name, seconds in sorted(per_name.items(), key=lambda item: -item[1]):
        print(f'{name:<24} {seconds:>7.2f} {seconds / sim * 1000:>13.1f} '
              f'{seconds / total * 100:>5.1f}%')
    print(f"{'all':<24} {total:>7.2f} {total / sim * 1000:>13.1f}")
    if report:
        physics, sensors, waiting, waits, timeouts = report.groups()
        print(f'\nworld_simulator (wall s): physics {physics}, sensor data {sensors}, '
              f'waiting for participants {waiting} in {waits} waits, {timeouts} timeouts')
    return 0


if __name__ == '__main__':
    sys.exit(main())

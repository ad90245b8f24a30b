"""run_trials --scheduler against a Dask LocalCluster of 2 workers on 127.0.0.1: two quick
missions on two workers, and a run whose worker is killed mid-run and is retried."""
import json
import os
import re
import signal
import subprocess
import sys
import time

import pytest

distributed = pytest.importorskip('distributed')

from leader_follower.evaluation.trials_task import port_free  # noqa: E402

RUN_TRIALS = os.path.join(os.path.dirname(__file__), '..', '..', 'python', 'scripts',
                          'run_trials')


@pytest.fixture
def cluster():
    local = distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                                     host='127.0.0.1', scheduler_port=0,
                                     dashboard_address=None)
    client = distributed.Client(local)
    yield local, client
    client.close()
    local.close()


def _interruptible():
    """In the child: Ctrl-C's default. A shell that starts the tests in the background
    (`make test &`) ignores SIGINT in them, and the child would inherit that."""
    signal.signal(signal.SIGINT, signal.SIG_DFL)


def _run_trials(address, out, *argv):
    command = [sys.executable, RUN_TRIALS, '--scheduler', address, '--out', str(out), *argv]
    return subprocess.Popen(command, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                            text=True, preexec_fn=_interruptible)


def _wait_for(condition, limit, what):
    deadline = time.monotonic() + limit
    while not condition():
        assert time.monotonic() < deadline, f'no {what} within {limit} s'
        time.sleep(0.2)


def test_two_quick_missions_on_two_workers(cluster, tmp_path):
    local, _ = cluster
    out = tmp_path / 'two'
    process = _run_trials(local.scheduler_address, out, '--runs', '2', '--timeout', '150',
                          '--base-port', '12161', 'world:=quick_test', 'record:=false',
                          'real_time_factor:=10')
    printed, _ = process.communicate(timeout=330)
    assert process.returncode == 0, printed
    runs = json.loads((out / 'trials.json').read_text())['runs']
    assert [run['run'] for run in runs] == [0, 1]
    assert all(run['reason'] is None and not run['attempts'] for run in runs)
    assert len({run['worker_address'] for run in runs}) == 2
    for run in runs:
        metrics = json.loads((out / f"run_{run['run']}" / 'metrics.json').read_text())
        assert metrics['exit_status'] == 0 and metrics['rooms']['all_reached']
        assert run['outcome'] == metrics['outcome']
    assert '2/2 done, 0 running, 0 failed' in printed


def test_a_run_whose_worker_is_killed_is_retried_on_another(cluster, tmp_path):
    local, client = cluster
    out = tmp_path / 'killed'
    process = _run_trials(local.scheduler_address, out, '--runs', '1', '--timeout', '90',
                          '--base-port', '12171', '--launch', 'eval_trial_standin.launch',
                          'real_time_factor:=3', 'contacts:=false')
    try:
        log = out / 'run_0' / 'launch.log'
        _wait_for(log.exists, 60, 'launch of run 0')
        processing = {}
        _wait_for(lambda: processing.update(
            {a: k for a, k in client.processing().items() if k}) or processing, 30, 'task')
        (victim,) = processing
        pid = client.run(os.getpid, workers=[victim])[victim]
        _wait_for(lambda: 'standin_stack' in log.read_text(), 30, 'nodes of run 0')
        os.kill(pid, signal.SIGKILL)
        printed, _ = process.communicate(timeout=150)
    finally:
        if process.poll() is None:
            process.kill()
    assert process.returncode == 0, printed
    (run,) = json.loads((out / 'trials.json').read_text())['runs']
    assert [a['reason'] for a in run['attempts']] == ['lost its worker']
    assert run['attempts'][0]['address'] == victim != run['worker_address']
    assert run['attempts'][0]['worker'] in ('0', '1')   # the LocalCluster's worker names
    assert run['reason'] is None and run['folder'] == str(out / 'run_0_2')
    assert json.loads((out / 'run_0_2' / 'metrics.json').read_text())['exit_status'] == 0
    assert 'lost its worker, retrying' in printed
    port = int(re.search(r'roslaunch -p (\d+)', log.read_text()).group(1))
    _wait_for(lambda: port_free(port, '127.0.0.1'), 40, 'end of the lost run')


def test_ctrl_c_stops_the_runs_left_and_writes_the_table_of_those_ended(cluster, tmp_path):
    local, _ = cluster
    out = tmp_path / 'interrupted'
    process = _run_trials(local.scheduler_address, out, '--runs', '3', '--timeout', '90',
                          '--base-port', '12181', '--launch', 'eval_trial_standin.launch',
                          'contacts:=false')
    try:
        last = out / 'run_2' / 'launch.log'
        _wait_for(last.exists, 120, 'launch of run 2')
        process.send_signal(signal.SIGINT)
        printed, _ = process.communicate(timeout=90)
    finally:
        if process.poll() is None:
            process.kill()
    assert process.returncode == 130, printed
    summary = json.loads((out / 'trials.json').read_text())
    ended = [run for run in summary['runs'] if run['outcome'] != 'cancelled']
    assert summary['interrupted'] and 1 <= len(ended) <= 2
    assert sum(summary['outcomes'].values()) == len(ended)
    for run in ended:
        metrics = json.loads((out / f"run_{run['run']}" / 'metrics.json').read_text())
        assert metrics['exit_status'] == 0 and run['outcome'] == metrics['outcome']
    (stopped,) = [run for run in summary['runs'] if run['run'] == 2]
    assert stopped['outcome'] == 'cancelled' and stopped['worker'] is not None
    assert f'interrupted: {len(ended)} of 3 runs ended' in (out / 'trials.txt').read_text()
    port = int(re.search(r'roslaunch -p (\d+)', last.read_text()).group(1))
    _wait_for(lambda: port_free(port, '127.0.0.1'), 40, 'end of the stopped run')

import json
import os

import pytest

from leader_follower.evaluation import trials_runner
from leader_follower.evaluation.trials import aggregate, flatten, format_aggregate


def _run(rooms, rtf, outcome='succeeded', loss=None):
    return {'outcome': outcome, 'exit_status': 0, 'real_time_factor': rtf,
            'rooms': {'reached': rooms, 'all_reached': rooms == 3, 'names_reached': ['a']},
            'distance': {'p95': 1.2, 'band': [0.5, 1.5]},
            'tracking': {'longest_loss': loss, 'loss_events': [{'start': 1.0}]},
            'parameters': {'time_limit': 900.0}}


def test_flatten_keeps_numbers_and_drops_lists_and_parameters():
    flat = flatten(_run(3, 8.0, loss=2.5))
    assert flat == {'real_time_factor': 8.0, 'rooms.reached': 3.0, 'rooms.all_reached': 1.0,
                    'distance.p95': 1.2, 'tracking.longest_loss': 2.5}


def test_aggregate_mean_min_max_and_missing_runs():
    outcomes, table = aggregate([_run(3, 8.0, loss=1.0), _run(2, 6.0, 'time_limit'), None])
    assert outcomes == {'succeeded': 1, 'time_limit': 1, 'error': 1}
    assert table['rooms.reached'] == (2.5, 2.0, 3.0, 2)
    assert table['rooms.all_reached'] == (0.5, 0.0, 1.0, 2)
    assert table['real_time_factor'] == (7.0, 6.0, 8.0, 2)
    assert table['tracking.longest_loss'] == (1.0, 1.0, 1.0, 1)
    text = format_aggregate(outcomes, table, 3)
    assert text.splitlines()[-1] == '3 runs: 1 error, 1 succeeded, 1 time_limit'


def test_launch_arguments_mix_with_options_and_the_last_value_wins():
    args = trials_runner.parse_args(['record:=false', '--runs', '2', 'seed_extra:=1',
                                     'record:=true'])
    assert args.runs == 2 and args.launch_args == ['record:=true', 'seed_extra:=1']


def test_bad_arguments_are_refused(capsys):
    for argv in (['--runs', '0'], ['--base-port', '80'], ['--launch', '/no/such.launch'],
                 ['--timeout', '0'], ['--retries', '-1'], ['--scheduler', 'host:8786'],
                 ['--parallel', '2', '--scheduler', 'tcp://127.0.0.1:8786'],
                 ['--sweep', '/no/such.yaml'], ['seed=3']):
        with pytest.raises(SystemExit) as stop:
            trials_runner.parse_args(argv)
        assert stop.value.code == 2
    assert "name:=value, got 'seed=3'" in capsys.readouterr().err


LAUNCH = ['--launch', 'eval_trial_standin.launch']


def test_two_parallel_runs_on_their_own_masters(tmp_path, capsys):
    out = tmp_path / 'trials'
    status = trials_runner.main(['--runs', '2', '--parallel', '2', '--out', str(out),
                                 '--timeout', '90', '--base-port', '12111', *LAUNCH])
    printed = capsys.readouterr().out
    assert status == 1, printed  # the scripted run has a wall collision: failed, not succeeded
    summary = json.loads((out / 'trials.json').read_text())
    assert summary['outcomes'] == {'failed': 2}
    ports = sorted(r['port'] for r in summary['runs'])
    assert ports[0] >= 12111 and ports[0] < ports[1]  # each run has its own master
    assert all(r['host'] and r['worker'] is not None for r in summary['runs'])
    rooms = summary['aggregate']['rooms.reached']
    assert rooms['mean'] == rooms['min'] == rooms['max'] == 2.0
    assert summary['aggregate']['real_time_factor']['min'] > 1.0
    assert summary['aggregate']['collisions.robot_wall']['max'] == 1.0
    for run in summary['runs']:
        assert os.path.isfile(os.path.join(run['folder'], 'metrics.json'))
    assert 'machine:' in printed and 'rooms.reached' in printed


def test_time_limit_run_is_reported_and_fails_the_trials(tmp_path, capsys):
    out = tmp_path / 'limited'
    status = trials_runner.main(['--runs', '1', '--out', str(out), '--timeout', '60',
                                 '--base-port', '12121', *LAUNCH, 'time_limit:=5'])
    assert status == 1
    metrics = json.loads((out / 'run_0' / 'metrics.json').read_text())
    assert metrics['outcome'] == 'time_limit' and metrics['exit_status'] == 2
    assert metrics['sim_time']['end'] == pytest.approx(5.0, abs=0.5)
    assert '1 runs: 1 time_limit' in capsys.readouterr().out


def test_timeout_interrupts_the_run_and_the_evaluator_keeps_its_metrics(tmp_path, capsys):
    out = tmp_path / 'slow'   # 33 s of sim time at real time, stopped after 20 s, twice
    status = trials_runner.main(['--runs', '1', '--out', str(out), '--timeout', '20',
                                 '--base-port', '12131', *LAUNCH, 'real_time_factor:=1.0'])
    assert status == 1
    run = json.loads((out / 'trials.json').read_text())['runs'][0]
    assert run['timed_out'] and run['outcome'] == 'interrupted'
    assert run['reason'] == 'timed out after 20 s wall'
    assert [a['reason'] for a in run['attempts']] == ['timed out after 20 s wall'] * 2
    assert run['folder'] == str(out / 'run_0_2')  # the retry has a folder of its own
    for folder in ('run_0', 'run_0_2'):
        metrics = json.loads((out / folder / 'metrics.json').read_text())
        assert metrics['exit_status'] == 3 and 0.0 < metrics['sim_time']['end'] < 20.0
    assert 'timed out after 20 s wall, retrying' in capsys.readouterr().out


def test_bad_evaluator_parameter_ends_the_launch_with_its_reason(tmp_path, capsys):
    out = tmp_path / 'bad'
    status = trials_runner.main(['--runs', '1', '--out', str(out), '--timeout', '60',
                                 '--base-port', '12141', '--retries', '0', *LAUNCH,
                                 'time_limit:=-1'])
    assert status == 1
    metrics = json.loads((out / 'run_0' / 'metrics.json').read_text())
    assert metrics['outcome'] == 'error' and metrics['exit_status'] == 4
    assert metrics['errors'] == ['/evaluator: time_limit = -1: expected a number > 0']
    log = (out / 'run_0' / 'launch.log').read_text()
    assert '/evaluator: time_limit = -1: expected a number > 0' in log
    assert 'exit code 4' in log
    assert '1 runs: 1 error' in capsys.readouterr().out

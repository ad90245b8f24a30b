"""The sweep file: strict reading, expansion into combinations, random tours through the
generator's interface (a stand-in here), ranking on the mission's targets."""
import io
import sys
import types

import pytest
import yaml

from leader_follower.evaluation import sweep, sweep_rank, trials_runner
from leader_follower.evaluation.trials_progress import Progress, format_duration, time_left
from leader_follower.evaluation.trials_task import _command

DECLARED = {'world', 'waypoints', 'seed', 'output_dir', 'following_distance', 'record',
            'real_time_factor'}
RESERVED = {'world', 'waypoints', 'seed', 'output_dir'}
WORLDS = {'quick_test', 'small_house'}


def _load(tmp_path, text):
    path = tmp_path / 'sweep.yaml'
    path.write_text(text)
    return sweep.load(str(path), DECLARED, RESERVED, WORLDS.__contains__)


GOOD = """
worlds: [quick_test, small_house]
tours:
  - world
  - random: {rooms: 2, seed: [1, 2], clearance: 0.4}
seeds: [1, 2, 3]
parameters:
  following_distance: [0.6, 0.8]
launch_args: {record: false, real_time_factor: 10}
"""


def test_worlds_tours_and_values_expand_in_file_order(tmp_path):
    combinations, seeds = _load(tmp_path, GOOD)
    assert seeds == [1, 2, 3]
    assert len(combinations) == 2 * 3 * 2
    first, second, third = combinations[:3]
    assert first.name == 'quick_test-world-following_distance=0.6'
    assert second.name == 'quick_test-world-following_distance=0.8'
    assert third.name == 'quick_test-random2-seed1-following_distance=0.6'
    assert first.launch_args == ['world:=quick_test', 'record:=false', 'real_time_factor:=10',
                                 'following_distance:=0.6']
    assert first.random_tour is None and first.parameters == {'following_distance': 0.6}
    assert third.random_tour == {'rooms': 2, 'seed': 1, 'clearance': 0.4}
    assert combinations[-1].name == 'small_house-random2-seed2-following_distance=0.8'
    assert len({c.name for c in combinations}) == len(combinations)


@pytest.mark.parametrize('text, message', [
    ('worlds: [quick_test]\nseeds: [1]\nrooms: 3\n', "rooms: 3: unknown key"),
    ('worlds: quick_test\nseeds: [1]\n', "worlds: 'quick_test': expected a non-empty list"),
    ('worlds: [attic]\nseeds: [1]\n', "worlds: 'attic': no such world"),
    ('worlds: [quick_test]\n', 'seeds: None: missing'),
    ('worlds: [quick_test]\nseeds: [1, 1]\n', 'seeds: [1, 1]: expected every seed once'),
    ('worlds: [quick_test]\nseeds: [1.5]\n', 'seeds: [1.5]: expected a non-empty list of int'),
    ('worlds: [quick_test]\nseeds: [1]\nparameters: {speed: [1]}\n',
     "parameters.speed: 'speed': not an argument of the launch file"),
    ('worlds: [quick_test]\nseeds: [1]\nparameters: {seed: [1]}\n',
     "parameters.seed: 'seed': set by the sweep itself"),
    ('worlds: [quick_test]\nseeds: [1]\nparameters: {following_distance: 0.6}\n',
     'parameters.following_distance: 0.6: expected a non-empty list of values'),
    ('worlds: [quick_test]\nseeds: [1]\nlaunch_args: {record: [true]}\n',
     'launch_args.record: [True]: expected a single value'),
    ('worlds: [quick_test]\nseeds: [1]\nparameters: {record: [true]}\n'
     'launch_args: {record: false}\n', 'launch_args.record: False: also swept in parameters'),
    ('worlds: [quick_test]\nseeds: [1]\ntours: [ring]\n', "tours: 'ring': expected 'world'"),
    ('worlds: [quick_test]\nseeds: [1]\ntours: [{random: {rooms: 0, seed: 1}}]\n',
     'tours.random.rooms: 0: expected an integer >= 1'),
    ('worlds: [quick_test]\nseeds: [1]\ntours: [{random: {rooms: 2}}]\n',
     'tours.random.seed: None: missing'),
    ('worlds: [quick_test]\nseeds: [1]\ntours: [{random: {rooms: 2, seed: 1, gap: 1}}]\n',
     'tours.random.gap: 1: unknown key'),
    ('worlds: [quick_test]\nseeds: [1]\ntours: [{random: {rooms: 2, seed: 1, '
     'clearance: -1}}]\n', 'tours.random.clearance: -1: expected a number >= 0'),
    ('- quick_test\n', "(top level): ['quick_test']: expected a mapping"),
    ('worlds: [quick_test\n', 'not valid YAML (line 2)'),
])
def test_a_bad_sweep_file_is_one_line_naming_file_key_and_value(tmp_path, text, message):
    with pytest.raises(sweep.SweepError) as error:
        _load(tmp_path, text)
    text = str(error.value)
    assert text.startswith(f"{tmp_path / 'sweep.yaml'}: ") and '\n' not in text
    assert message in text


def _stand_in(calls):
    def generate(world_file, rooms, seed, min_spacing=1.0, clearance=0.3):
        calls.append((world_file, rooms, seed, min_spacing, clearance))
        return {f'room{i}': {'position': {'x': float(i + seed), 'y': 1.0, 'z': 0.0},
                             'orientation': {'x': 0.0, 'y': 0.0, 'z': 0.0, 'w': 1.0}}
                for i in range(rooms)}
    return types.SimpleNamespace(generate=generate)


def test_a_random_tour_without_the_generator_is_a_clear_error(monkeypatch):
    monkeypatch.setitem(sys.modules, 'leader_follower.random_tour', None)
    with pytest.raises(sweep.SweepError, match='needs leader_follower.random_tour'):
        sweep.generate_tour('w.yaml', {'rooms': 2, 'seed': 1}, 'quick_test-random2-seed1')


def test_the_runner_writes_each_random_tour_and_gives_it_to_the_runs(tmp_path, monkeypatch):
    calls = []
    monkeypatch.setitem(sys.modules, 'leader_follower.random_tour', _stand_in(calls))
    path = tmp_path / 'sweep.yaml'
    path.write_text('worlds: [quick_test]\ntours: [{random: {rooms: 2, seed: 7, '
                    'clearance: 0.5}}]\nseeds: [4, 5]\n')
    args = trials_runner.parse_args(['--sweep', str(path), '--out', str(tmp_path / 'out'),
                                     'record:=false'])
    ((combination, specs),) = trials_runner.plan(args)
    assert combination.name == 'quick_test-random2-seed7'
    world_file, rooms, seed, _, clearance = calls[0]
    assert world_file.endswith('config/worlds/quick_test.yaml')
    assert (rooms, seed, clearance) == (2, 7, 0.5)
    tour = yaml.safe_load((tmp_path / 'out' / combination.name / 'tour.yaml').read_text())
    assert list(tour) == ['room0', 'room1'] and tour['room0']['position']['x'] == 7.0
    assert [(s.index, s.seed) for s in specs] == [(0, 4), (1, 5)]
    assert specs[0].tour == tour
    assert specs[0].launch_args == ('world:=quick_test', 'record:=false')
    folder = tmp_path / 'run'
    command = _command(specs[0], 12199, str(folder))
    assert command[-1] == f"waypoints:={folder / 'tour.yaml'}"
    assert yaml.safe_load((folder / 'tour.yaml').read_text()) == tour


def test_a_launch_argument_of_the_sweep_cannot_be_given_again(tmp_path, capsys):
    path = tmp_path / 'sweep.yaml'
    path.write_text('worlds: [quick_test]\nseeds: [1]\nparameters: {record: [true]}\n')
    assert trials_runner.main(['--sweep', str(path), 'record:=false']) == 2
    assert capsys.readouterr().err == (f'run_trials: {path}: record: set by the sweep and on '
                                       'the command line\n')


def _table(all_reached, collisions, p95, tracked, final):
    return {'rooms.all_reached': (all_reached, all_reached, all_reached, 3),
            'collisions.total': (collisions, 0.0, collisions, 3),
            'distance_leader_moving.p95': (p95 - 0.1, p95 - 0.2, p95, 3),
            'tracking.tracked_share': (tracked, tracked, tracked, 3),
            'final_distance': (final, final, final, 3)}


def test_combinations_rank_on_the_targets_met_then_the_runs_that_succeeded():
    rows = [{'name': 'far', 'runs': 3, 'succeeded': 3,
             'targets': sweep_rank.targets_met(_table(1.0, 2.0, 1.7, 0.95, 0.9))},
            {'name': 'near', 'runs': 3, 'succeeded': 2,
             'targets': sweep_rank.targets_met(_table(1.0, 0.0, 1.4, 0.92, 0.8))},
            {'name': 'nearer', 'runs': 3, 'succeeded': 3,
             'targets': sweep_rank.targets_met(_table(1.0, 0.0, 1.45, 0.91, 0.7))},
            {'name': 'empty', 'runs': 3, 'succeeded': 0, 'targets': sweep_rank.targets_met({})}]
    assert [row['name'] for row in sweep_rank.rank(rows)] == ['nearer', 'near', 'far', 'empty']
    far = rows[0]['targets']
    assert far['0 collisions'] == (2.0, False)
    assert far['P95 distance, leader moving <= 1.5 m'] == (1.7, False)
    lines = sweep_rank.format_summary(rows).splitlines()
    assert lines[2].startswith('| 1 | nearer | 3/3 | 5/5 | 1.00 | 0.00 | 1.45 | 0.91 | 0.70 |')
    assert '| 3 | far | 3/3 | 3/5 | 1.00 | 2.00 ! | 1.70 ! |' in lines[4]
    assert lines[5] == '| 4 | empty | 0/3 | 0/5 | - | - | - | - | - |'


def test_time_left_spreads_the_remaining_runs_over_the_slots():
    assert time_left(4, [10.0], [], 2) is None
    assert time_left(4, [10.0, 50.0], [30.0, 50.0], 2) == pytest.approx((4 * 40 + 30) / 2)
    assert format_duration(None) == 'time left: after the first run'
    assert format_duration(42.4) == '~42 s left'
    assert format_duration(3725) == '~1 h 02 min left'


def test_progress_lines_when_not_a_terminal_and_one_rewritten_line_on_one():
    plain = io.StringIO()
    progress = Progress(4, plain)
    progress.update(0, 2, 0, 0, None)
    progress.update(0, 2, 0, 0, None)
    progress.update(1, 2, 1, 1, 65.0)
    assert plain.getvalue().splitlines() == [
        '[run_trials] 0/4 done, 2 running, 0 failed, time left: after the first run',
        '[run_trials] 1/4 done, 2 running, 1 failed, 1 retried, ~1 min 05 s left']

    class Terminal(io.StringIO):
        def isatty(self):
            return True
    terminal = Terminal()
    progress = Progress(2, terminal)
    progress.update(0, 1, 0, 0, None)
    progress.message('[run_trials] run_0: completed')
    progress.close()
    assert terminal.getvalue().count('\r\x1b[K') == 2
    assert terminal.getvalue().endswith('[run_trials] run_0: completed\n'
                                        '[run_trials] 0/2 done, 1 running, 0 failed, '
                                        'time left: after the first run\n')

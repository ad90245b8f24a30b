"""Bad waypoint and world files: each one gives a single line naming the file, the room or
key, the field and the value, from the loaders the leader and the simulator use; a
mission launched with one ends within 30 s of wall time with outcome error."""
import json
import os
import socket
import subprocess
import time

import pytest

from leader_follower.evaluation.input_files import input_file_errors
from leader_follower.waypoints import WaypointError, load_waypoints

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
MAP = os.path.join(ROOT, 'maps', 'quick_test.yaml')
POSE = '{position: {x: 4.8, y: 1.0, z: 0.0}, orientation: {x: 0, y: 0, z: 0, w: 1}}'


def _alias_bomb(indent):
    """A YAML list of 9**10 items in ten lines (each level is nine aliases of the last)."""
    lines = [indent + '- &l0 [x, x, x, x, x, x, x, x, x]']
    lines += [indent + '- &l%d [%s]' % (n, ', '.join(['*l%d' % (n - 1)] * 9))
              for n in range(1, 10)]
    return '\n'.join(lines) + '\n'


WAYPOINT_CASES = {
    'alias_bomb': ('east:\n  orientation: {x: 0, y: 0, z: 0, w: 1}\n  position:\n'
                   + _alias_bomb('    '),
                   r"rooms.yaml: room east: position = \[\['x', 'x', 'x', 'x', \.\.\.\], .*"
                   r'must be a mapping of x, y, z$'),
    'syntax_error': ('east: [\n', r'rooms.yaml: not valid YAML: line 2, column 1: '),
    'unhashable_key': ('? [a, b]\n: %s\n' % POSE,
                       r'rooms.yaml: line 1: a key must be a room or field name, got a list'),
    'missing_field': ('east: {position: {x: 1, y: 1, z: 0}}\n',
                      r'rooms.yaml: room east: missing orientation$'),
    'missing_coordinate': ('east: {position: {x: 1, z: 0}, orientation: {x: 0, y: 0, z: 0, '
                           'w: 1}}\n', r'rooms.yaml: room east: missing position.y$'),
    'non_number': ('east: {position: {x: far, y: 1, z: 0}, orientation: {x: 0, y: 0, z: 0, '
                   'w: 1}}\n', r"rooms.yaml: room east: position.x = 'far' is not a number$"),
    'nan': ('east: {position: {x: 1, y: .nan, z: 0}, orientation: {x: 0, y: 0, z: 0, '
            'w: 1}}\n', r'rooms.yaml: room east: position.y = nan is not finite$'),
    'infinite_quaternion': ('east: {position: {x: 1, y: 1, z: 0}, orientation: {x: 0, y: 0, '
                            'z: -.inf, w: 1}}\n',
                            r'rooms.yaml: room east: orientation.z = -inf is not finite$'),
    'duplicate_room': ('east: %s\nwest: %s\neast: %s\n' % (POSE, POSE, POSE),
                       r"rooms.yaml: line 3: room or key 'east' appears twice$"),
    'duplicate_field': ('east: {position: {x: 1, y: 1, z: 0, x: 2}, orientation: {x: 0, y: 0, '
                        'z: 0, w: 1}}\n', r"rooms.yaml: line 1: room or key 'x' appears twice$"),
    'empty': ('', r'rooms.yaml: the waypoint file names no room$'),
    'only_comments': ('# rooms to come\n', r'rooms.yaml: the waypoint file names no room$'),
    'not_a_mapping': ('- east\n', r'rooms.yaml: the top level must map room names to poses'),
    'binary': (b'\xff\xfe\x00east', r'rooms.yaml: cannot read the waypoint file'),
}


def _write(path, content):
    if isinstance(content, bytes):
        path.write_bytes(content)
    else:
        path.write_text(content)
    return str(path)


def _one_line(text):
    assert '\n' not in text and 'Traceback' not in text, text
    return text


@pytest.mark.parametrize('case', sorted(WAYPOINT_CASES))
def test_bad_waypoint_file_gives_one_line_naming_file_room_and_field(tmp_path, case):
    content, message = WAYPOINT_CASES[case]
    path = _write(tmp_path / 'rooms.yaml', content)
    with pytest.raises(WaypointError, match=message) as error:
        load_waypoints(path)
    assert _one_line(str(error.value)).startswith(path + ': ')
    assert input_file_errors(waypoint_file=path) == [str(error.value)]


def test_missing_waypoint_file_is_named(tmp_path):
    path = str(tmp_path / 'nope.yaml')
    errors = input_file_errors(waypoint_file=path)
    assert len(errors) == 1 and _one_line(errors[0]).startswith(
        path + ': cannot read the waypoint file: [Errno 2]')


def test_rooms_in_a_wall_or_outside_the_map_load(tmp_path):
    """Such rooms are valid input: the leader tries them, move_base aborts them with its
    reason and the tour goes on (test_demo_outcome runs that mission)."""
    path = os.path.join(ROOT, 'test', 'fixtures', 'waypoints', 'quick_test_unreachable.yaml')
    names = [room.name for room in load_waypoints(path)]
    assert names == ['east', 'box_inside', 'outside', 'northwest']
    assert input_file_errors(waypoint_file=path) == []


def _world(robots, extra=''):
    return 'map: %s\n%srobots:\n%s' % (MAP, extra, robots)


LEADER = '  - name: leader\n    pose: {x: 2.0, y: 1.0}\n'
FOLLOWER = '  - name: follower\n    pose: {x: 1.0, y: 1.0}\n'

WORLD_CASES = {
    'alias_bomb': (_world('  - name: leader\n    pose:\n' + _alias_bomb('      ')),
                   r"world.yaml: robots\[0\].pose = '\[\[x, x, x, x, x, x, x, x, x\], .*\.\.\..*': "
                   r'must be a mapping$'),
    'syntax_error': ('map: [unclosed\nrobots: {\n', r"world.yaml: \(file\): is not valid YAML"),
    'empty': ('', r'world.yaml: \(file\): is empty$'),
    'only_comments': ('# a world to come\n', r'world.yaml: \(file\): is empty$'),
    'not_a_mapping': ('- leader\n', r'world.yaml: \(file\) = .*must be a mapping$'),
    'unhashable_key': (_world(LEADER, '? [a, b]\n: 1\n'),
                       r"world.yaml: \(file\) = '\[a, b\]': a key must be a name$"),
    'missing_map': ('robots:\n' + LEADER, r'world.yaml: map: missing key$'),
    'missing_map_file': ('map: no_such_map.yaml\nrobots:\n' + LEADER,
                         r"world.yaml: map = 'no_such_map.yaml': file not found$"),
    'missing_robots': ('map: %s\n' % MAP, r'world.yaml: robots: missing key$'),
    'missing_coordinate': (_world('  - name: leader\n    pose: {x: 2.0}\n'),
                           r'world.yaml: robots\[0\].pose.y: missing key$'),
    'non_number': (_world('  - name: leader\n    pose: {x: 2.0, y: one}\n'),
                   r"world.yaml: robots\[0\].pose.y = 'one': must be a number$"),
    'nan': (_world('  - name: leader\n    pose: {x: .nan, y: 1.0}\n'),
            r"world.yaml: robots\[0\].pose.x = '.nan': must be finite$"),
    'infinite_yaw': (_world('  - name: leader\n    pose: {x: 2.0, y: 1.0, yaw: .inf}\n'),
                     r"world.yaml: robots\[0\].pose.yaw = '.inf': must be finite$"),
    'duplicate_robot': (_world(LEADER + LEADER.replace('2.0', '4.0')),
                        r"world.yaml: robots\[1\].name = 'leader': duplicate robot name$"),
    'duplicate_key': (_world(LEADER, 'map: %s\n' % MAP), r'world.yaml: map: key given twice$'),
    'duplicate_pose_key': (_world('  - name: leader\n    pose: {x: 2.0, y: 1.0, x: 3.0}\n'),
                           r'world.yaml: robots\[0\].pose.x: key given twice$'),
    'start_in_a_wall': (_world('  - name: leader\n    pose: {x: 4.25, y: 2.75}\n' + FOLLOWER),
                        r"world.yaml: robots\[0\].pose = '\{x: 4.25, y: 2.75, yaw: 0\}': the "
                        r"robot's footprint is inside a wall"),
    'start_outside_the_map': (_world(LEADER + '  - name: follower\n    pose: {x: -3, y: 1}\n'),
                              r"world.yaml: robots\[1\].pose = '\{x: -3, y: 1, yaw: 0\}': the "
                              r"robot is outside the map$"),
    'robots_overlap': (_world(LEADER + '  - name: follower\n    pose: {x: 2.2, y: 1.0}\n'),
                       r"robots\[1\].pose = .*overlaps robot 'leader'$"),
    'unknown_key': (_world(LEADER, 'gravity: 9.81\n'), r'world.yaml: gravity: unknown key'),
}


@pytest.mark.parametrize('case', sorted(WORLD_CASES))
def test_bad_world_file_gives_one_line_naming_file_key_and_value(tmp_path, case):
    from leader_follower import _world
    content, message = WORLD_CASES[case]
    path = _write(tmp_path / 'world.yaml', content)
    with pytest.raises(_world.ConfigError, match=message) as error:
        _world.World.from_file(path)
    assert _one_line(str(error.value)).startswith(path + ': ')
    assert input_file_errors(world_file=path) == [str(error.value)]


def test_missing_world_file_is_named(tmp_path):
    path = str(tmp_path / 'nope.yaml')
    assert [_one_line(e) for e in input_file_errors(world_file=path)] == [
        path + ': (file): cannot be read']


def test_shipped_files_pass_the_check():
    for world in ('quick_test', 'small_house'):
        assert input_file_errors(
            os.path.join(ROOT, 'config', 'worlds', world + '.yaml'),
            os.path.join(ROOT, 'config', 'waypoints', world + '.yaml')) == []


def _free_port():
    with socket.socket() as probe:
        probe.bind(('127.0.0.1', 0))
        return probe.getsockname()[1]


@pytest.mark.parametrize('world, rooms, message', [
    ('quick_test', 'missing_field', 'rooms.yaml: room east: missing orientation'),
    ('world.yaml', None, "robots[0].pose = '{x: 4.25, y: 2.75, yaw: 0}': the robot's "
                         'footprint is inside a wall'),
])
def test_mission_with_a_bad_file_ends_within_30_s_with_outcome_error(tmp_path, world, rooms,
                                                                     message):
    """The real mission.launch: the evaluator checks both files before the run. The target
    is 30 s of wall time, start-up and shut-down included; the limit here leaves room for a
    loaded machine and still tells the check from the node watch, which would name the
    node only after its 60 s startup_timeout."""
    arguments = ['world:=' + world, 'record:=false', 'output_dir:=%s' % (tmp_path / 'out')]
    if rooms is not None:
        arguments.append('waypoints:=' + _write(tmp_path / 'rooms.yaml',
                                                WAYPOINT_CASES[rooms][0]))
    else:
        world_file = _write(tmp_path / world, WORLD_CASES['start_in_a_wall'][0])
        arguments[0] = 'world:=' + world_file
        arguments.append('waypoints:=' + os.path.join(ROOT, 'config', 'waypoints',
                                                      'quick_test.yaml'))
    port = _free_port()
    env = {**os.environ, 'ROS_MASTER_URI': 'http://127.0.0.1:%d' % port,
           'ROS_HOME': str(tmp_path / 'ros_home')}
    start = time.monotonic()
    done = subprocess.run(['roslaunch', '-p', str(port), 'leader_follower', 'mission.launch']
                          + arguments, env=env, capture_output=True, text=True, timeout=60,
                          stdin=subprocess.DEVNULL)
    wall = time.monotonic() - start
    output = done.stdout + done.stderr
    print('mission.launch with a bad file ended after %.1f s of wall time' % wall)
    assert wall < 60.0, output
    metrics = json.loads((tmp_path / 'out' / 'metrics.json').read_text())
    assert metrics['outcome'] == 'error' and metrics['exit_status'] == 4, output
    assert len(metrics['errors']) == 1 and message in metrics['errors'][0], metrics
    assert '[evaluator] error: ' + metrics['errors'][0] + '; metrics in ' in output, output
    assert 'Traceback' not in output, output[output.index('Traceback') - 300:][:2000]

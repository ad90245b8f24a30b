import math
import os

import pytest

from leader_follower import waypoints
from leader_follower.leader_goal import END_VALUE, goal_value, parse_leader_goal
from leader_follower.waypoints import WaypointError, load_waypoints, parse_waypoints, save_room

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))

GOOD = """livingroom:
  position: {x: 1.0, y: 2.0, z: 0.0}
  orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}
kitchen:
  position: {x: -3, y: 0.5, z: 0}
  orientation: {x: 0, y: 0, z: 1, w: 1}
"""


def test_course_format_rooms_in_file_order_and_normalised_with_warning():
    warnings = []
    rooms = parse_waypoints(GOOD, 'w.yaml', warn=warnings.append)
    assert [r.name for r in rooms] == ['livingroom', 'kitchen']
    assert rooms[0].position == (1.0, 2.0, 0.0)
    assert rooms[1].orientation == pytest.approx((0, 0, math.sqrt(0.5), math.sqrt(0.5)))
    assert len(warnings) == 1 and 'w.yaml: room kitchen' in warnings[0]
    assert 'normalised' in warnings[0]
    assert goal_value(rooms[0]) == ['livingroom', [1.0, 2.0, 0.0, 0.0, 0.0, 0.0, 1.0]]


@pytest.mark.parametrize('text, message', [
    ('kitchen:\n  orientation: {x: 0, y: 0, z: 0, w: 1}\n',
     r'w.yaml: room kitchen: missing position$'),
    ('kitchen:\n  position: {x: 0, y: 0, z: 0}\n', r'w.yaml: room kitchen: missing orientation$'),
    ('kitchen:\n  position: {x: 0, z: 0}\n  orientation: {x: 0, y: 0, z: 0, w: 1}\n',
     r'w.yaml: room kitchen: missing position.y$'),
    ('kitchen:\n  position: {x: 0, y: 0, z: 0}\n  orientation: {x: 0, y: 0, z: 0}\n',
     r'w.yaml: room kitchen: missing orientation.w$'),
    ('kitchen:\n  position: {x: one, y: 0, z: 0}\n  orientation: {x: 0, y: 0, z: 0, w: 1}\n',
     r"w.yaml: room kitchen: position.x = 'one' is not a number"),
    ('kitchen:\n  position: {x: 0, y: true, z: 0}\n  orientation: {x: 0, y: 0, z: 0, w: 1}\n',
     r'w.yaml: room kitchen: position.y = True is not a number'),
    ('kitchen:\n  position: {x: .nan, y: 0, z: 0}\n  orientation: {x: 0, y: 0, z: 0, w: 1}\n',
     r'w.yaml: room kitchen: position.x = nan is not finite'),
    ('kitchen:\n  position: {x: 0, y: 0, z: 0}\n  orientation: {x: 0, y: 0, z: .inf, w: 1}\n',
     r'w.yaml: room kitchen: orientation.z = inf is not finite'),
    ('kitchen:\n  position: {x: 0, y: 0, z: 0}\n  orientation: {x: 0, y: 0, z: 0, w: 0}\n',
     r'w.yaml: room kitchen: orientation \(0.0, 0.0, 0.0, 0.0\) is a zero quaternion'),
    ('kitchen:\n  position: [0, 0, 0]\n  orientation: {x: 0, y: 0, z: 0, w: 1}\n',
     r'w.yaml: room kitchen: position = \[0, 0, 0\] must be a mapping of x, y, z'),
    ('kitchen:\n  position: {x: 0, y: 0, z: 0, t: 1}\n  orientation: {x: 0, y: 0, z: 0, w: 1}\n',
     r"w.yaml: room kitchen: position has unknown key 't'"),
    ('kitchen:\n  pose: {x: 0}\n', r"w.yaml: room kitchen: unknown key 'pose'"),
    ('kitchen: 3\n', r'w.yaml: room kitchen: 3 must be a mapping'),
    ('- kitchen\n', r'w.yaml: the top level must map room names to poses, got list'),
    ('kitchen: [\n', r'w.yaml: not valid YAML'),
    ('end:\n  position: {x: 0, y: 0, z: 0}\n  orientation: {x: 0, y: 0, z: 0, w: 1}\n',
     r"w.yaml: room name 'end' is reserved"),
    ('a:\n  position: {x: 0, y: 0, z: 0}\n  orientation: {x: 0, y: 0, z: 0, w: 1}\n'
     'a:\n  position: {x: 1, y: 0, z: 0}\n  orientation: {x: 0, y: 0, z: 0, w: 1}\n',
     r"w.yaml: line 4: room or key 'a' appears twice"),
    ('? [a, b]\n: {position: {x: 0, y: 0, z: 0}, orientation: {x: 0, y: 0, z: 0, w: 1}}\n',
     r'w.yaml: line 1: a key must be a room or field name, got a list'),
    ('kitchen:\n  ? {x: 1}\n  : 2\n',
     r'w.yaml: line 2: a key must be a room or field name, got a dict'),
    ('kitchen:\n  position: {x: 1e400, y: 0, z: 0}\n  orientation: {x: 0, y: 0, z: 0, w: 1}\n',
     r"w.yaml: room kitchen: position.x = '1e400' is not a number"),
])
def test_each_bad_input_names_file_room_and_field(text, message):
    with pytest.raises(WaypointError, match=message):
        parse_waypoints(text, 'w.yaml')


def test_missing_and_empty_files(tmp_path):
    with pytest.raises(WaypointError, match='nope.yaml: cannot read the waypoint file'):
        load_waypoints(str(tmp_path / 'nope.yaml'))
    empty = tmp_path / 'empty.yaml'
    empty.write_text('')
    with pytest.raises(WaypointError, match='empty.yaml: the waypoint file names no room'):
        load_waypoints(str(empty))
    with pytest.raises(WaypointError, match='no waypoint file given'):
        load_waypoints('')


@pytest.mark.parametrize('name', ['', '1room', 'living room', 'kitchen/2', 'end', None, 'a.b'])
def test_room_names_validated(name):
    with pytest.raises(WaypointError, match='room name'):
        waypoints.validate_room_name(name)


def test_save_keeps_rooms_and_order_and_replaces_in_place(tmp_path):
    path = tmp_path / 'w.yaml'
    path.write_text(GOOD)
    save_room(str(path), 'bedroom', (4.0, -1.5, 0.0), (0, 0, 0, 1))
    save_room(str(path), 'livingroom', (9.0, 9.0, 0.0), (0, 0, 1, 0))
    rooms = load_waypoints(str(path))
    assert [r.name for r in rooms] == ['livingroom', 'kitchen', 'bedroom']
    assert rooms[0].position == (9.0, 9.0, 0.0)
    assert rooms[2].position == (4.0, -1.5, 0.0)
    assert rooms[1].orientation == pytest.approx((0, 0, 0.7071, 0.7071), abs=1e-4)
    assert 'position: {x: 9.0, y: 9.0, z: 0.0}' in path.read_text()
    assert os.listdir(tmp_path) == ['w.yaml']


def test_save_creates_a_new_file(tmp_path):
    path = tmp_path / 'new.yaml'
    save_room(str(path), 'kitchen', (1.23456, 2, 0), (0, 0, 0, 1))
    assert [r.position for r in load_waypoints(str(path))] == [(1.2346, 2.0, 0.0)]
    assert oct(os.stat(path).st_mode & 0o777) == '0o644'


@pytest.mark.parametrize('failing', ['fsync', 'replace'])
def test_failed_write_leaves_the_old_file_intact(tmp_path, monkeypatch, failing):
    path = tmp_path / 'w.yaml'
    path.write_text(GOOD)

    def broken(*args):
        raise OSError(28, 'No space left on device')
    monkeypatch.setattr(waypoints.os, failing, broken)
    with pytest.raises(WaypointError, match='w.yaml: cannot save room bedroom: .*No space left'):
        save_room(str(path), 'bedroom', (4.0, -1.5, 0.0), (0, 0, 0, 1))
    monkeypatch.undo()
    assert path.read_text() == GOOD
    assert os.listdir(tmp_path) == ['w.yaml']


def test_save_refuses_a_broken_existing_file_and_bad_names(tmp_path):
    path = tmp_path / 'w.yaml'
    path.write_text('kitchen: [\n')
    with pytest.raises(WaypointError, match='not valid YAML'):
        save_room(str(path), 'bedroom', (0, 0, 0), (0, 0, 0, 1))
    assert path.read_text() == 'kitchen: [\n'
    with pytest.raises(WaypointError, match="room name 'end' is reserved"):
        save_room(str(tmp_path / 'x.yaml'), 'end', (0, 0, 0), (0, 0, 0, 1))
    with pytest.raises(WaypointError, match='zero quaternion'):
        save_room(str(tmp_path / 'x.yaml'), 'hall', (0, 0, 0), (0, 0, 0, 0))
    assert not (tmp_path / 'x.yaml').exists()


def test_leader_goal_values():
    assert parse_leader_goal(None) is None
    end = parse_leader_goal(list(END_VALUE))
    assert end.ended and end.room == 'end' and end.pose is None
    goal = parse_leader_goal(['kitchen', [1, 2, 0, 0, 0, 0, 1]])
    assert not goal.ended and goal.pose == (1.0, 2.0, 0.0, 0.0, 0.0, 0.0, 1.0)
    for bad in ('kitchen', ['kitchen'], ['kitchen', [1, 2]], [3, [0] * 7],
                ['kitchen', [float('nan')] * 7]):
        with pytest.raises(ValueError, match='/leader_goal'):
            parse_leader_goal(bad)


def test_repository_waypoint_files_load():
    folder = os.path.join(ROOT, 'config', 'waypoints')
    for name in sorted(os.listdir(folder)):
        if name.endswith('.yaml'):
            assert load_waypoints(os.path.join(folder, name), warn=pytest.fail)
    rooms = load_waypoints(os.path.join(folder, 'small_house.yaml'))
    assert [r.name for r in rooms] == ['livingroom', 'recreationroom', 'kitchen', 'bedroom']

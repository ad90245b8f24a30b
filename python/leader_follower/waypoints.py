"""The course's waypoint files: rooms in file order, each a position and an orientation.

    livingroom:
      position: {x: 1.0, y: 2.0, z: 0.0}
      orientation: {x: 0.0, y: 0.0, z: 0.0, w: 1.0}

Reading is strict (every error names the file, the room and the field); writing is atomic
(a temporary file in the same folder, then a rename), so a failed save leaves the old file.
"""
import math
import os
import re
import reprlib
import tempfile
from dataclasses import dataclass

import yaml

ROOM_NAME = re.compile(r'^[A-Za-z][A-Za-z0-9_]*$')
END_ROOM = 'end'
FIELDS = {'position': ('x', 'y', 'z'), 'orientation': ('x', 'y', 'z', 'w')}
# A value in a message: at most a few items per level and a few levels, so that a value
# built from YAML aliases (millions of items) is shown at once.
_SHOW = reprlib.Repr()
_SHOW.maxlevel, _SHOW.maxlist, _SHOW.maxdict, _SHOW.maxstring, _SHOW.maxother = 2, 4, 4, 60, 60


class WaypointError(ValueError):
    """A waypoint file or room name that cannot be used; the text says where and why."""


@dataclass(frozen=True)
class Room:
    name: str
    position: tuple      # (x, y, z), m, map frame
    orientation: tuple   # unit quaternion (x, y, z, w)

    def as_list(self):
        """[x, y, z, qx, qy, qz, qw], the course's /leader_goal pose layout."""
        return [float(v) for v in self.position + self.orientation]


class _UniqueKeyLoader(yaml.SafeLoader):
    """SafeLoader that refuses a key given twice (plain YAML keeps the last silently)."""

    def construct_mapping(self, node, deep=False):
        seen = set()
        for key_node, _ in node.value:
            key = self.construct_object(key_node, deep=deep)
            if not isinstance(key, (str, int, float, bool)) and key is not None:
                raise WaypointError('line %d: a key must be a room or field name, got a %s'
                                    % (key_node.start_mark.line + 1, type(key).__name__))
            if key in seen:
                raise WaypointError('line %d: room or key %r appears twice'
                                    % (key_node.start_mark.line + 1, key))
            seen.add(key)
        return super().construct_mapping(node, deep=deep)


def validate_room_name(name):
    """The name itself, or WaypointError saying which names are allowed."""
    if not isinstance(name, str) or not ROOM_NAME.match(name):
        raise WaypointError('room name %r is not allowed: use a letter followed by letters, '
                            'digits or _ (e.g. kitchen, living_room2)' % (name,))
    if name == END_ROOM:
        raise WaypointError('room name %r is reserved: /leader_goal uses it for the end '
                            'of the tour' % END_ROOM)
    return name


def _number(path, room, field, key, value):
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise WaypointError('%s: room %s: %s.%s = %s is not a number'
                            % (path, room, field, key, _SHOW.repr(value)))
    if not math.isfinite(value):
        raise WaypointError('%s: room %s: %s.%s = %r is not finite'
                            % (path, room, field, key, value))
    return float(value)


def _vector(path, room, field, entry):
    if field not in entry:
        raise WaypointError('%s: room %s: missing %s' % (path, room, field))
    value = entry[field]
    if not isinstance(value, dict):
        raise WaypointError('%s: room %s: %s = %s must be a mapping of %s'
                            % (path, room, field, _SHOW.repr(value), ', '.join(FIELDS[field])))
    unknown = sorted(set(value) - set(FIELDS[field]), key=str)
    if unknown:
        raise WaypointError('%s: room %s: %s has unknown key %r'
                            % (path, room, field, unknown[0]))
    for key in FIELDS[field]:
        if key not in value:
            raise WaypointError('%s: room %s: missing %s.%s' % (path, room, field, key))
    return tuple(_number(path, room, field, k, value[k]) for k in FIELDS[field])


def parse_room(path, name, entry, warn=None):
    try:
        validate_room_name(name)
    except WaypointError as error:
        raise WaypointError('%s: %s' % (path, error)) from None
    if not isinstance(entry, dict):
        raise WaypointError('%s: room %s: %s must be a mapping with position and orientation'
                            % (path, name, _SHOW.repr(entry)))
    unknown = sorted(set(entry) - set(FIELDS), key=str)
    if unknown:
        raise WaypointError('%s: room %s: unknown key %r (expected position, orientation)'
                            % (path, name, unknown[0]))
    position = _vector(path, name, 'position', entry)
    q = _vector(path, name, 'orientation', entry)
    norm = math.sqrt(sum(v * v for v in q))
    if norm < 1e-6:
        raise WaypointError('%s: room %s: orientation %s is a zero quaternion' % (path, name, q))
    if abs(norm - 1.0) > 1e-3:
        if warn:
            warn('%s: room %s: orientation %s has length %.4f; normalised'
                 % (path, name, q, norm))
        q = tuple(v / norm for v in q)
    return Room(name, position, q)


def _one_line(error):
    """'line L, column C: problem (context)' of a YAMLError, which prints on several."""
    mark = getattr(error, 'problem_mark', None)
    problem = getattr(error, 'problem', None) or str(error).splitlines()[0]
    where = 'line %d, column %d: ' % (mark.line + 1, mark.column + 1) if mark else ''
    context = getattr(error, 'context', None)
    return where + problem + (' (%s)' % context if context else '')


def parse_waypoints(text, path='<string>', warn=None):
    try:
        data = yaml.load(text, Loader=_UniqueKeyLoader)
    except WaypointError as error:
        raise WaypointError('%s: %s' % (path, error)) from None
    except yaml.YAMLError as error:
        raise WaypointError('%s: not valid YAML: %s' % (path, _one_line(error))) from None
    if data is None:
        return []
    if not isinstance(data, dict):
        raise WaypointError('%s: the top level must map room names to poses, got %s'
                            % (path, type(data).__name__))
    return [parse_room(path, name, entry, warn) for name, entry in data.items()]


def load_waypoints(path, warn=None, allow_empty=False):
    """The rooms of a waypoint file, in file order."""
    if not path:
        raise WaypointError('no waypoint file given (mission.launch needs waypoints:=FILE '
                            'when world is the path of a world file)')
    try:
        with open(path, encoding='utf-8') as stream:
            text = stream.read()
    except (OSError, UnicodeDecodeError) as error:
        raise WaypointError('%s: cannot read the waypoint file: %s' % (path, error)) from None
    rooms = parse_waypoints(text, path, warn)
    if not rooms and not allow_empty:
        raise WaypointError('%s: the waypoint file names no room' % path)
    return rooms


def _format_number(value):
    return repr(round(float(value), 4) + 0.0)


def dump_waypoints(rooms):
    lines = []
    for room in rooms:
        x, y, z = (_format_number(v) for v in room.position)
        qx, qy, qz, qw = (_format_number(v) for v in room.orientation)
        lines += ['%s:' % room.name,
                  '  position: {x: %s, y: %s, z: %s}' % (x, y, z),
                  '  orientation: {x: %s, y: %s, z: %s, w: %s}' % (qx, qy, qz, qw)]
    return '\n'.join(lines) + '\n'


def write_atomically(path, text):
    """Write text to path through a temporary file in the same folder and a rename."""
    folder = os.path.dirname(os.path.abspath(path))
    mode = os.stat(path).st_mode & 0o777 if os.path.exists(path) else 0o644
    handle, temporary = tempfile.mkstemp(prefix='.%s.' % os.path.basename(path), dir=folder)
    try:
        with os.fdopen(handle, 'w', encoding='utf-8') as stream:
            stream.write(text)
            stream.flush()
            os.fsync(stream.fileno())
        os.chmod(temporary, mode)
        os.replace(temporary, path)
    except BaseException:
        if os.path.exists(temporary):
            os.unlink(temporary)
        raise


def save_room(path, name, position, orientation, warn=None):
    """Add or replace one room, keeping the others and their order; returns the rooms."""
    validate_room_name(name)
    rooms = load_waypoints(path, warn, allow_empty=True) if os.path.exists(path) else []
    entry = {'position': dict(zip(FIELDS['position'], position)),
             'orientation': dict(zip(FIELDS['orientation'], orientation))}
    room = parse_room(path, name, entry, warn)
    names = [r.name for r in rooms]
    if name in names:
        rooms[names.index(name)] = room
    else:
        rooms.append(room)
    try:
        write_atomically(path, dump_waypoints(rooms))
    except OSError as error:
        raise WaypointError('%s: cannot save room %s: %s' % (path, name, error)) from None
    return rooms

"""The course's /leader_goal parameter: [room, [x, y, z, qx, qy, qz, qw]], or the end.

ROS parameters cannot hold None (XML-RPC), so the end of the tour is ["end", []]; the same
state goes out on /leader/mission_state.
"""
import math
from collections import namedtuple

END_ROOM = 'end'
END_VALUE = [END_ROOM, []]

LeaderGoal = namedtuple('LeaderGoal', 'room pose ended')


def goal_value(room):
    """The parameter value for a waypoints.Room."""
    return [room.name, room.as_list()]


def parse_leader_goal(value):
    """LeaderGoal for a parameter value, None when unset; ValueError says what is wrong."""
    if value is None:
        return None
    if not isinstance(value, (list, tuple)) or len(value) != 2:
        raise ValueError('/leader_goal = %r: expected [room, [x, y, z, qx, qy, qz, qw]] '
                         'or ["end", []]' % (value,))
    room, pose = value
    if not isinstance(room, str):
        raise ValueError('/leader_goal = %r: the room name must be a string' % (value,))
    if room == END_ROOM:
        return LeaderGoal(room, None, True)
    if not isinstance(pose, (list, tuple)) or len(pose) != 7:
        raise ValueError('/leader_goal = %r: the pose must be 7 numbers '
                         '[x, y, z, qx, qy, qz, qw]' % (value,))
    if any(isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v)
           for v in pose):
        raise ValueError('/leader_goal = %r: the pose must be finite numbers' % (value,))
    return LeaderGoal(room, tuple(float(v) for v in pose), False)

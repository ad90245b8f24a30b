"""A scripted run with known metrics: the message stream, as plain events, that the
evaluator's tests and the bag export's tests replay (no simulator needed).

The leader drives at 0.2 m/s from (0, 0) to the kitchen (3, 0) and on to the bedroom
(3, 3); the follower trails 1.0 m behind along the same path. The marker is not seen
between 10 s and 13 s (one loss of 3 s), the follower touches a wall at 20 s (reported
twice, one collision), and stops at 33 s, after the tour ended at 31 s.
"""
import math

SPEED = 0.2
LAG = 1.0
ROOMS = (('kitchen', 3.0, 0.0), ('bedroom', 3.0, 3.0))
TOUR_START = 1.0
LOSS = (10.0, 13.0)
CONTACT_TIMES = (20.0, 20.2)
STOP_TIME = 33.0
END_TIME = 40.0
CAMERA_RATE = 30.0

EXPECTED = {
    'rooms_reached': 2, 'tour_time': 30.0, 'final_distance': 1.0, 'losses': 1,
    'longest_loss': 3.0, 'collisions_wall': 1, 'collisions_robot': 0,
}


def _on_path(s):
    """Point and heading at arc length s along the leader's path (clamped to its ends)."""
    s = min(max(s, -LAG), 6.0)
    if s <= 3.0:
        return s, 0.0, 0.0
    return 3.0, s - 3.0, math.pi / 2


def leader_pose(t):
    return _on_path(SPEED * min(max(t - TOUR_START, 0.0), 30.0))


def follower_pose(t):
    s = SPEED * min(max(t - TOUR_START, 0.0), STOP_TIME - TOUR_START) - LAG
    return _on_path(min(s, 6.0 - LAG))


def _mission_events():
    (room_a, ax, ay), (room_b, bx, by) = ROOMS
    yield TOUR_START, 'mission', (room_a, 0, 2, False, ax, ay)
    yield TOUR_START + 15.0, 'mission', (room_b, 1, 2, False, bx, by)
    yield TOUR_START + 30.0, 'mission', ('end', 2, 2, True, 0.0, 0.0)


def _mode_events():
    yield 0.5, 'mode', ('detect_follow', 'marker seen')
    yield LOSS[0] + 1.0, 'mode', ('rotate_search', 'marker lost')
    yield LOSS[0] + 2.0, 'mode', ('explore', 'search timed out')
    yield LOSS[1], 'mode', ('detect_follow', 'marker seen')
    yield STOP_TIME, 'mode', ('stopped', 'mission ended')


def events(pose_rate=50.0, camera_rate=CAMERA_RATE, end=END_TIME, contacts=True):
    """Time-sorted (t, kind, payload) tuples; kinds: pose, camera, mission, mode, contact.

    pose: (robot, x, y, yaw); camera: detected (bool); mission: (room, index, count,
    ended, goal x, goal y); mode: (mode, reason); contact: (body_a, body_b, x, y).
    contacts: False leaves the scripted wall collision out (a run that then succeeds).
    """
    out = list(_mission_events()) + list(_mode_events())
    if contacts:
        out += [(t, 'contact', ('follower', 'wall', 2.0, 0.2)) for t in CONTACT_TIMES]
    for i in range(int(end * pose_rate) + 1):
        t = i / pose_rate
        out.append((t, 'pose', ('leader',) + leader_pose(t)))
        out.append((t, 'pose', ('follower',) + follower_pose(t)))
    for i in range(int(0.5 * camera_rate), int(end * camera_rate) + 1):
        t = i / camera_rate
        out.append((t, 'camera', not LOSS[0] < t < LOSS[1]))
    out.sort(key=lambda event: event[0])
    return out


def fill_log(log, stream):
    """Feeds a stream of events() into a RunLog, as the evaluator node would."""
    for t, kind, payload in stream:
        if kind == 'pose':
            log.add_pose(payload[0], t, *payload[1:])
        elif kind == 'camera' and payload:
            log.add_detection(t)
        elif kind == 'mission':
            log.add_mission(t, *payload)
        elif kind == 'mode':
            log.add_mode(t, *payload)
        elif kind == 'contact':
            log.add_contact(t, *payload)
    return log

"""The leader's tour of the rooms, in file order, with navigation and announcing passed in,
and the progress through it that a respawned leader resumes from."""
from collections import namedtuple

from leader_follower.leader_goal import END_VALUE, goal_value


class TourProgress(namedtuple('TourProgress', 'rooms index reached failed')):
    """Where the tour stands: the room names of the tour, the index of the room being driven
    to (len(rooms) once the tour has ended), and the rooms reached and failed so far."""

    def as_param(self):
        return {'rooms': list(self.rooms), 'index': self.index, 'reached': list(self.reached),
                'failed': list(self.failed)}

    @classmethod
    def from_param(cls, value, rooms):
        """The progress stored in `value` for a tour of `rooms`; None when `value` is unset.
        ValueError says why it cannot be resumed (another tour, or a malformed value)."""
        if value is None:
            return None
        names = [room.name for room in rooms]
        if not isinstance(value, dict) or set(value) != {'rooms', 'index', 'reached', 'failed'}:
            raise ValueError('tour progress %r: expected {rooms, index, reached, failed}'
                             % (value,))
        if list(value['rooms']) != names:
            raise ValueError('tour progress is for the rooms %s, not %s'
                             % (', '.join(value['rooms']), ', '.join(names)))
        index = value['index']
        if isinstance(index, bool) or not isinstance(index, int) or not 0 <= index <= len(names):
            raise ValueError('tour progress index %r: expected 0..%d' % (index, len(names)))
        done = list(value['reached']) + list(value['failed'])
        if sorted(done) != sorted(names[:index]):
            raise ValueError('tour progress: reached and failed rooms %s do not match the rooms '
                             'before index %d' % (', '.join(done), index))
        return cls(tuple(names), index, tuple(value['reached']), tuple(value['failed']))


def run_tour(rooms, navigate, announce, log, continue_after_abort=True, is_shutdown=None,
             retries=0, resume=None, record=None):
    """Drive to each room; returns (reached, failed) room-name lists.

    navigate(room) -> (succeeded, text) blocks until move_base answers; announce(room,
    index, value) sets /leader_goal and the mission state (room None: the end); a room that
    fails is tried again up to `retries` times (the follower may have been in the way).
    resume: a TourProgress to continue from (the room it names is driven to again);
    record(progress) is called with the new TourProgress before each room and at the end.
    """
    names = tuple(room.name for room in rooms)
    start = resume.index if resume is not None else 0
    reached = list(resume.reached) if resume is not None else []
    failed = list(resume.failed) if resume is not None else []
    if resume is not None:
        log('info', 'resuming the tour at room %d of %d (%d reached, %d not reached before)'
            % (start + 1, len(rooms), len(reached), len(failed)))
    for index in range(start, len(rooms)):
        room = rooms[index]
        if is_shutdown is not None and is_shutdown():
            log('warn', 'shutdown before room %s' % room.name)
            return reached, failed
        if record is not None:
            record(TourProgress(names, index, tuple(reached), tuple(failed)))
        announce(room, index, goal_value(room))
        log('info', 'room %d/%d: driving to %s at (%.2f, %.2f)'
            % (index + 1, len(rooms), room.name, room.position[0], room.position[1]))
        succeeded, text = navigate(room)
        for attempt in range(1, retries + 1):
            if succeeded or (is_shutdown is not None and is_shutdown()):
                break
            log('warn', '%s not reached: %s; trying again (%d of %d)'
                % (room.name, text or 'no reason given', attempt, retries))
            succeeded, text = navigate(room)
        if succeeded:
            reached.append(room.name)
            log('info', '%s reached' % room.name)
            continue
        failed.append(room.name)
        log('warn', '%s not reached: %s' % (room.name, text or 'no reason given'))
        if not continue_after_abort:
            log('warn', 'stopping the tour after the abort (~continue_after_abort is false)')
            break
    if record is not None:
        record(TourProgress(names, len(rooms), tuple(reached),
                            tuple(failed) + names[len(reached) + len(failed):]))
    announce(None, len(rooms), list(END_VALUE))
    log('info', 'tour ended: %d of %d rooms reached%s'
        % (len(reached), len(rooms), (' (not reached: %s)' % ', '.join(failed)) if failed else ''))
    return reached, failed


def wait_for_follower(distance, within, timeout, now, sleep, is_shutdown, period=0.1):
    """Wait before the first room until the follower is `within` m: distance() gives the
    leader-follower distance in m, or None while a pose is not known yet; now() and
    sleep(s) are in sim time. Returns (close, last distance or None): close is False when
    `timeout` s passed first (timeout <= 0: no limit) or on shutdown."""
    deadline = now() + timeout
    last = None
    while not is_shutdown():
        measured = distance()
        last = measured if measured is not None else last
        if last is not None and last <= within:
            return True, last
        if timeout > 0 and now() >= deadline:
            return False, last
        sleep(period)
    return False, last

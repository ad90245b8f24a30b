"""The leader's tour of the rooms, in file order, with navigation and announcing passed in."""
from leader_follower.leader_goal import END_VALUE, goal_value


def run_tour(rooms, navigate, announce, log, continue_after_abort=True, is_shutdown=None,
             retries=0):
    """Drive to each room; returns (reached, failed) room-name lists.

    navigate(room) -> (succeeded, text) blocks until move_base answers; announce(room,
    index, value) sets /leader_goal and the mission state (room None: the end); a room that
    fails is tried again up to `retries` times (the follower may have been in the way).
    """
    reached, failed = [], []
    for index, room in enumerate(rooms):
        if is_shutdown is not None and is_shutdown():
            log('warn', 'shutdown before room %s' % room.name)
            return reached, failed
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
    announce(None, len(rooms), list(END_VALUE))
    log('info', 'tour ended: %d of %d rooms reached%s'
        % (len(reached), len(rooms), (' (not reached: %s)' % ', '.join(failed)) if failed else ''))
    return reached, failed

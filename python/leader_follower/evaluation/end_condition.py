"""When a run is over, and the exit status that says why."""

COMPLETED = 'completed'
TIME_LIMIT = 'time_limit'
INTERRUPTED = 'interrupted'

EXIT_STATUS = {COMPLETED: 0, TIME_LIMIT: 1, 'config_error': 2, INTERRUPTED: 3,
               'write_error': 4}


class EndCondition:
    """Over when the mission has ended and the follower has stayed stopped for
    `settle_time`, or when `time_limit` sim seconds have passed since `start`."""

    def __init__(self, time_limit, settle_time):
        self.time_limit = time_limit
        self.settle_time = settle_time
        self._start = None
        self._stopped_since = None

    def check(self, now, mission_ended, follower_mode):
        """Returns COMPLETED, TIME_LIMIT or None (go on) at sim time `now`."""
        if self._start is None:
            self._start = now
        if mission_ended and follower_mode == 'stopped':
            if self._stopped_since is None:
                self._stopped_since = now
            if now - self._stopped_since >= self.settle_time:
                return COMPLETED
        else:
            self._stopped_since = None
        if now - self._start >= self.time_limit:
            return TIME_LIMIT
        return None

"""When a run is over, the outcomes a run can end with, and the exit status of each."""

SUCCEEDED = 'succeeded'      # every criterion of outcome.judge met
FAILED = 'failed'            # the mission ended, and the metrics name what failed
TIME_LIMIT = 'time_limit'    # time_limit sim seconds passed before the mission ended
INTERRUPTED = 'interrupted'  # the evaluator was shut down from outside (Ctrl-C)
ERROR = 'error'              # a node died or never started, sim time stalled, a bad parameter

OUTCOMES = (SUCCEEDED, FAILED, TIME_LIMIT, INTERRUPTED, ERROR)
EXIT_STATUS = {SUCCEEDED: 0, FAILED: 1, TIME_LIMIT: 2, INTERRUPTED: 3, ERROR: 4}

MISSION_OVER = 'mission_over'  # check()'s answer when the mission is over: judge it


class EndCondition:
    """Over when the mission has ended and the follower has stayed stopped for
    `settle_time`, or when `time_limit` sim seconds have passed since `start`."""

    def __init__(self, time_limit, settle_time):
        self.time_limit = time_limit
        self.settle_time = settle_time
        self._start = None
        self._stopped_since = None

    def check(self, now, mission_ended, follower_mode):
        """Returns MISSION_OVER, TIME_LIMIT or None (go on) at sim time `now`."""
        if self._start is None:
            self._start = now
        if mission_ended and follower_mode == 'stopped':
            if self._stopped_since is None:
                self._stopped_since = now
            if now - self._stopped_since >= self.settle_time:
                return MISSION_OVER
        else:
            self._stopped_since = None
        if now - self._start >= self.time_limit:
            return TIME_LIMIT
        return None

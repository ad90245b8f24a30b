"""Watches one move_base goal at a time (plain logic, times in s of sim time as input).

A goal is given up when it has been active for longer than `goal_timeout`, or when
move_base has said nothing about it (no status listing it, no feedback) for longer than
`silence_timeout`: a stuck goal or a silent server must not hold the follower for ever.
A timeout of 0 turns that check off.
"""
import math


class GoalWatchdog:
    def __init__(self, goal_timeout, silence_timeout):
        for name, value in (('goal_timeout', goal_timeout),
                            ('silence_timeout', silence_timeout)):
            if isinstance(value, bool) or not isinstance(value, (int, float)) or \
                    not math.isfinite(value) or value < 0:
                raise ValueError('follower: ~%s = %r must be a number >= 0 (s, sim time; '
                                 '0 turns the check off)' % (name, value))
        self.goal_timeout = float(goal_timeout)
        self.silence_timeout = float(silence_timeout)
        self._sent = self._heard = None

    def sent(self, now):
        """A new goal went out at `now`; it replaces the one watched before."""
        self._sent = self._heard = now

    def heard(self, now):
        """move_base reported on the watched goal (status or feedback) at `now`."""
        if self._sent is not None:
            self._heard = max(self._heard, now)

    def ended(self):
        """The watched goal finished or was cancelled: nothing to watch."""
        self._sent = self._heard = None

    def watching(self):
        return self._sent is not None

    def check(self, now):
        """None while the watched goal is fine (or there is none); otherwise the reason to
        give it up, after which nothing is watched until the next sent()."""
        if self._sent is None:
            return None
        reason = None
        if self.goal_timeout > 0 and now - self._sent > self.goal_timeout:
            reason = 'goal still active after %.1f s > goal_timeout %.1f s' % (
                now - self._sent, self.goal_timeout)
        elif self.silence_timeout > 0 and now - self._heard > self.silence_timeout:
            reason = 'move_base silent about the goal for %.1f s > silence_timeout %.1f s' % (
                now - self._heard, self.silence_timeout)
        if reason is not None:
            self.ended()
        return reason

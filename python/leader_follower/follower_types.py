"""The follower state machine's parameters, inputs and commands (plain data, no rospy)."""
import math
from collections import namedtuple
from dataclasses import dataclass, fields
from typing import Optional

from leader_follower.goal_geometry import HEADING_MODES, Pose2D

DETECT_FOLLOW = 'detect_follow'
ROTATE_SEARCH = 'rotate_search'
EXPLORE = 'explore'
STOPPED = 'stopped'
MODES = (DETECT_FOLLOW, ROTATE_SEARCH, EXPLORE, STOPPED)

WAFFLE_MAX_ANGULAR = 1.82  # rad/s

# Navigation status of the follower's latest move_base goal.
NAV_IDLE, NAV_ACTIVE, NAV_SUCCEEDED, NAV_FAILED = 'idle', 'active', 'succeeded', 'failed'


@dataclass
class FollowerParams:
    following_distance: float = 0.8     # m, leader centre to goal
    stop_distance: float = 0.5          # m, closer than this: cancel the goal and stand still
    backoff_distance: float = 0.4       # m, closer than this: back away
    backoff_speed: float = 0.05         # m/s
    min_backoff_clearance: float = 0.15  # m free behind the robot's rear edge to back away
    min_turn_clearance: float = 0.28    # m from the centre to the nearest laser return to
    #                                     turn in place (Waffle circumscribed radius 0.25)
    freshness: float = 0.3              # s (sim), an older detection counts as lost
    startup_grace: float = 3.0          # s (sim), wait this long for the first detection
    lost_grace: float = 1.0             # s (sim), stand still this long after a loss
    goal_displacement: float = 0.2      # m, smaller goal moves send no new goal
    goal_heading_change: float = 0.35   # rad, smaller heading changes send no new goal
    min_goal_interval: float = 0.5      # s (sim), between two goals sent to move_base
    search_speed: float = 0.9           # rad/s, rotate&search turn rate
    search_angle: float = 2 * math.pi   # rad, how far rotate&search turns before exploring
    catch_up_distance: float = 1.0      # m, after the tour: this close to the leader is done
    end_timeout: float = 60.0           # s (sim) after the tour's end: stop even if not caught up
    goal_heading: str = 'leader'        # 'leader' (from the marker) or 'line_of_sight'
    finish_goal_when_lost: bool = True  # drive on to the last follow goal before searching
    chase_when_lost: bool = True        # then towards where the leader was last seen

    def validate(self, where='follower'):
        """Raise ValueError naming the parameter and its value."""
        for f in fields(self):
            value = getattr(self, f.name)
            if f.type is float and (isinstance(value, bool) or not isinstance(value, (int, float))
                                    or not math.isfinite(value) or value < 0):
                raise ValueError('%s: ~%s = %r must be a non-negative number'
                                 % (where, f.name, value))
        if not 0 < self.search_speed <= WAFFLE_MAX_ANGULAR:
            raise ValueError('%s: ~search_speed = %r must be in (0, %.2f] rad/s (the Waffle)'
                             % (where, self.search_speed, WAFFLE_MAX_ANGULAR))
        if not self.backoff_distance <= self.stop_distance < self.following_distance:
            raise ValueError(
                '%s: need ~backoff_distance (%r) <= ~stop_distance (%r) < ~following_distance (%r)'
                % (where, self.backoff_distance, self.stop_distance, self.following_distance))
        if self.catch_up_distance < self.following_distance + self.goal_displacement:
            raise ValueError(
                '%s: ~catch_up_distance (%r) must be >= ~following_distance + ~goal_displacement '
                '(%r): closer than that no goal is sent, so the follower would never stop'
                % (where, self.catch_up_distance, self.following_distance + self.goal_displacement))
        if self.goal_heading not in HEADING_MODES:
            raise ValueError('%s: ~goal_heading = %r must be one of %s'
                             % (where, self.goal_heading, ', '.join(HEADING_MODES)))
        if self.search_angle <= 0:
            raise ValueError('%s: ~search_angle = %r must be positive' % (where, self.search_angle))
        return self


@dataclass
class Inputs:
    now: float                              # sim time, s
    follower: Optional[Pose2D] = None       # follower base in the map
    leader: Optional[Pose2D] = None         # leader estimated from the latest detection
    detection_stamp: Optional[float] = None  # image stamp of that detection, s
    leader_goal: object = None              # leader_goal.LeaderGoal or None
    mission_ended: bool = False             # /leader/mission_state says the tour ended
    nav: str = NAV_IDLE
    turn_clearance: Optional[float] = None  # m, clearance.turn_clearance of the latest scan
    rear_clearance: Optional[float] = None  # m, clearance.rear_clearance of the latest scan


SendGoal = namedtuple('SendGoal', 'pose reason')
CancelGoal = namedtuple('CancelGoal', 'reason')
Velocity = namedtuple('Velocity', 'linear angular')
ModeChange = namedtuple('ModeChange', 'mode previous reason')
Note = namedtuple('Note', 'text')
Exit = namedtuple('Exit', 'message')

"""The follower state machine's parameters, inputs and commands (plain data, no rospy)."""
import math
from collections import namedtuple
from dataclasses import dataclass, fields
from typing import Optional, Tuple

from leader_follower._core import waffle
from leader_follower.goal_geometry import Pose2D

DETECT_FOLLOW = 'detect_follow'
ROTATE_SEARCH = 'rotate_search'
EXPLORE = 'explore'
STOPPED = 'stopped'
MODES = (DETECT_FOLLOW, ROTATE_SEARCH, EXPLORE, STOPPED)

WAFFLE_MAX_ANGULAR = waffle.max_angular_speed  # rad/s

# Navigation status of the follower's latest move_base goal.
NAV_IDLE, NAV_ACTIVE, NAV_SUCCEEDED, NAV_FAILED = 'idle', 'active', 'succeeded', 'failed'


@dataclass
class FollowerParams:
    following_distance: float = 0.8     # m, leader centre to goal, along the leader's trail
    stop_distance: float = 0.5          # m, closer than this: cancel the goal and stand still
    backoff_distance: float = 0.4       # m, closer than this: back away
    backoff_speed: float = 0.05         # m/s
    min_backoff_clearance: float = 0.15  # m free behind the robot's rear edge to back away
    min_turn_clearance: float = 0.28    # m from the centre to the nearest laser return to
    #                                     turn in place (Waffle circumscribed radius 0.25)
    freshness: float = 0.3              # s (sim), an older detection counts as lost
    startup_grace: float = 3.0          # s (sim), wait this long for the first detection
    lost_timeout: float = 4.0           # s (sim), detect_follow's limit without a detection
    predict_limit: float = 1.5          # s (sim), follow the predicted leader this long
    near_wait: float = 0.5              # s (sim) after that, wait this long for a near leader
    tracker_gate: float = 0.5           # m (+ max_leader_speed * dt): farther is an outlier
    max_leader_speed: float = 0.35      # m/s, the tracker's velocity bound
    crumb_spacing: float = 0.15         # m between two breadcrumbs of the leader's trail
    trail_reach: float = 0.35           # m, crumbs the follower came this close to are done
    trail_shortcut: float = 0.9         # m, a crumb this close whose way along the trail is
    #                                     over 3x longer (the leader came back past): done too
    lookahead: float = 2.0              # m along the trail, the farthest goal from the follower
    line_of_sight_clearance: float = 0.25  # m: marker in sight and the straight way to the
    #                                     goal this clear on the map: the goal on the line of
    #                                     sight, not along the trail; 0: the trail always
    speed_lead: float = 1.5             # s: a moving leader's goal is this x its speed closer
    view_limit: float = 0.45            # rad off the camera axis: turn towards the leader
    view_turn_distance: float = 1.6     # m, such turns only when the leader is this close
    view_turn_pause: float = 2.0        # s (sim) after one such turn before the next
    face_tolerance: float = 0.2         # rad, standing still: face the leader to within this
    turn_gain: float = 1.5              # 1/s, turn rate per rad of bearing error
    max_turn_speed: float = 1.2         # rad/s
    goal_displacement: float = 0.2      # m, smaller goal moves send no new goal
    goal_heading_change: float = 0.35   # rad, smaller heading changes send no new goal
    min_goal_interval: float = 0.5      # s (sim), between two goals sent to move_base
    search_speed: float = 0.9           # rad/s, rotate&search turn rate
    search_angle: float = 2 * math.pi   # rad, how far rotate&search turns before exploring
    explore_timeout: float = 60.0       # s (sim), explore's limit before searching again
    catch_up_distance: float = 1.0      # m, after the tour: this close to the leader is done
    end_timeout: float = 60.0           # s (sim) after the tour's end: stop even if not caught up
    give_way_distance: float = 1.5      # m, a leader this near may need the follower's place
    give_way_approach_speed: float = 0.08  # m/s of the leader towards the follower: on its way
    give_way_lateral: float = 0.7       # m, ... when the follower is this near its line
    give_way_stuck_time: float = 5.0    # s with a goal and no progress: the leader is stuck
    give_way_stuck_motion: float = 0.3  # m, moving less than this in stuck_time: no progress
    give_way_goal_far: float = 1.0      # m, a goal this far from the leader is not reached yet
    give_way_speed: float = 0.15        # m/s, backing along the follower's own trail
    give_way_max_back: float = 3.0      # m backed per give-way episode at most
    give_way_hold: float = 1.5          # s off the leader's way before an episode ends
    give_way_timeout: float = 30.0      # s, an episode's limit (and the pause after it)
    give_way_margin: float = 0.3        # m, an episode's leader stays on the way this farther
    give_way_watch: float = 3.0         # s after an episode: turn towards the leader going by

    def validate(self, where='follower'):
        """Raise ValueError naming the parameter and its value."""
        for f in fields(self):
            value = getattr(self, f.name)
            if f.type is float and (isinstance(value, bool) or not isinstance(value, (int, float))
                                    or not math.isfinite(value) or value < 0):
                raise ValueError('%s: ~%s = %r must be a non-negative number'
                                 % (where, f.name, value))
        for name in ('search_speed', 'max_turn_speed'):
            if not 0 < getattr(self, name) <= WAFFLE_MAX_ANGULAR:
                raise ValueError('%s: ~%s = %r must be in (0, %.2f] rad/s (the Waffle)'
                                 % (where, name, getattr(self, name), WAFFLE_MAX_ANGULAR))
        if not self.backoff_distance <= self.stop_distance < self.following_distance:
            raise ValueError(
                '%s: need ~backoff_distance (%r) <= ~stop_distance (%r) < ~following_distance (%r)'
                % (where, self.backoff_distance, self.stop_distance, self.following_distance))
        if self.catch_up_distance < self.following_distance + self.goal_displacement:
            raise ValueError(
                '%s: ~catch_up_distance (%r) must be >= ~following_distance + ~goal_displacement '
                '(%r): closer than that no goal is sent, so the follower would never stop'
                % (where, self.catch_up_distance, self.following_distance + self.goal_displacement))
        for name in ('search_angle', 'lost_timeout', 'predict_limit', 'crumb_spacing',
                     'explore_timeout', 'lookahead'):
            if getattr(self, name) <= 0:
                raise ValueError('%s: ~%s = %r must be positive'
                                 % (where, name, getattr(self, name)))
        for name in ('predict_limit', 'give_way_watch'):
            if getattr(self, name) > self.lost_timeout:
                raise ValueError('%s: ~%s (%r) must be <= ~lost_timeout (%r)'
                                 % (where, name, getattr(self, name), self.lost_timeout))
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
    free_space: object = None               # free_space.FreeSpace of the map, None without
    front_clearance: Optional[float] = None  # m, clearance.front_clearance of the latest scan
    nearest_x: Optional[float] = None  # m, clearance.nearest_x: ahead (+) or behind (-)
    # rad the robot can turn in place (left, right): clearance.turn_room of the latest scan
    turn_room: Optional[Tuple[float, float]] = None


SendGoal = namedtuple('SendGoal', 'pose reason')
CancelGoal = namedtuple('CancelGoal', 'reason')
Velocity = namedtuple('Velocity', 'linear angular')
ModeChange = namedtuple('ModeChange', 'mode previous reason')
Note = namedtuple('Note', 'text')
Exit = namedtuple('Exit', 'message')
